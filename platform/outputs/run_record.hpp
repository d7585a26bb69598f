// The record a dem_platform run leaves in its output folder (docs/user-guide.md, "The run's
// folder"), as gem5 leaves m5out/ and LAMMPS log.lammps:
//   report.json   the JSON report (docs/report-schema.json)
//   config.ini    the fully resolved configuration: `dem_platform --config config.ini` re-runs the run
//   log.txt       the step log, one row every --log-every steps (StepLog)
//   summary.txt   the printed summary
// By default a new numbered folder under runs/ in the current directory (runs/0001, runs/0002,
// ...), so that no earlier run's files are overwritten; --outdir DIR names the folder, and one
// that already holds a run is refused unless --force.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace demvp {

class RunRecord {
 public:
  static constexpr const char* kRoot = "runs";  // the default folder of the numbered runs
  // The files that make a folder hold a run.
  static bool holds_run(const std::string& dir);
  // The files of the folder after a run (the output layer checks them), and whether a name is
  // one of them.
  static const std::vector<std::string>& names();
  static bool writes(const std::string& name);
  // The folder a run without --outdir takes: the next free number under kRoot (the one above
  // the highest there), e.g. "runs/0001".
  static std::string next_folder();
  // Before anything runs: refuses (ConfigError) an --outdir that is not a directory or a new
  // name, or that holds a run without --force.
  static void check(const std::string& outdir, bool force);
  // Creates the folder: `outdir` (with its parents), or with `outdir` empty the next free number
  // under kRoot (next_folder(), made with mkdir, so that two runs started together never share
  // one: the later one takes the number after).
  static RunRecord create(const std::string& outdir);

  const std::string& dir() const { return m_dir; }
  std::string path(const char* name) const { return m_dir + "/" + name; }
  // One file of the folder, written whole (NAME.tmp, renamed); throws std::runtime_error.
  void write(const char* name, const std::string& text) const;

 private:
  explicit RunRecord(std::string dir) : m_dir(std::move(dir)) {}
  std::string m_dir;
};

// The step log (log.txt): a header, then a LAMMPS-style table with one row at the start and
// every `every` steps, and the last step:
//   step  time_s  kinetic_J  contacts  lost  wall_s
// step: steps done; time_s: simulated time at that step boundary (download included); kinetic_J:
// the particles' translational kinetic energy; contacts: true contacts the force update
// evaluated in the step that ended there (0 at the start); lost: particles lost so far; wall_s:
// wall-clock seconds since the run began. Each row is flushed as it is written.
class StepLog {
 public:
  StepLog(const std::string& path, int64_t every, const std::string& header);  // throws std::runtime_error
  ~StepLog();
  StepLog(const StepLog&) = delete;
  StepLog& operator=(const StepLog&) = delete;
  int64_t every() const { return m_every; }
  void row(int64_t step, double time_s, double kinetic_j, uint64_t contacts, uint64_t lost, double wall_s);
  int64_t last_step() const { return m_last; }
  // Closes the file; false with `error` when a row could not be written.
  bool finish(std::string& error);

 private:
  std::string m_path;
  std::FILE* m_f = nullptr;
  int64_t m_every, m_last = -1;
  bool m_ok = true;
};

}  // namespace demvp
