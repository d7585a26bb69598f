// dem_platform: one platform simulation. Parses the options, builds the top, sets the global
// quantum once, runs, and writes the report (docs/user-guide.md).
#include <sys/stat.h>
#include <unistd.h>

#include <ctime>


#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include <boost/program_options.hpp>
#include <systemc>
#include <tlm>

#include "cli/front_end.hpp"
#include "engine/column_engine.hpp"
#include "io/numbers.hpp"
#include "top/bulk_measures.hpp"
#include "top/checkpoint.hpp"
#include "host/cost_model.hpp"
#include "reference/reference.hpp"
#include "outputs/debugger.hpp"
#include "outputs/png_output.hpp"
#include "outputs/progress.hpp"
#include "outputs/run_record.hpp"
#include "top/report.hpp"
#include "outputs/signal_tracer.hpp"
#include "outputs/state_dump.hpp"
#include "top/sram_faults.hpp"
#include "outputs/timeline_tracer.hpp"
#include "top/top.hpp"
#include "outputs/vcd_tracer.hpp"
#include "outputs/vtk_output.hpp"

namespace po = boost::program_options;
using namespace demvp;

namespace {

constexpr int kMaxThreads = 256;
constexpr int64_t kMaxEvery = 1000000000000;  // steps between periodic outputs

struct Options {
  cli::ConfigOptions config;  // --config, --set
  std::string report, vcd, trace_steps = "0:0", debugger, state_out, vtk_dir;
  std::string checkpoint_dir, restart, timeline, png_dir;
  std::string outdir, command_line;  // the run's folder (RunRecord), the command line for the report
  bool force = false;
  int64_t log_every = 10;
  int64_t vtk_every = 0, checkpoint_every = 0;
  static constexpr int64_t kUnset = INT64_MIN;
  int64_t png_every = kUnset, png_size = 1024;
  double png_speed_max = 0;  // 0: default_speed_max
  std::vector<std::string> faults, dumps, column_dumps;
  int checkpoint_keep = 0;  // 0: every checkpoint written stays
  bool print_config = false, no_software = false, quiet = false, software_on_host = false;
  bool strict = false, verbose = false;
  int threads = 0;  // 0: every core the machine has
  uint64_t vcd_max_bytes = 256ull << 20, timeline_max_bytes = 256ull << 20;
};

// Particles of a snapshot with a non-finite position, velocity or spin.
int64_t count_nonfinite(const Snapshot& s) {
  int64_t n = 0;
  for (size_t i = 0; i < s.size(); ++i)
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.vx[i]) ||
        !std::isfinite(s.vy[i]) || !std::isfinite(s.omega[i]))
      ++n;
  return n;
}

// Every path the run reads and writes, checked together before the simulation starts by the
// output layer (software/io/output_set.hpp, docs/robustness.md "Output paths"): the file outputs
// and their temporary names, the files the directory outputs will hold (the run's folder, the VTK
// files and collections, the PNG images, the checkpoints of the steps this run reaches), the
// inputs.
void check_outputs(const Options& opt, const Config& cfg, int64_t start_step) {
  io::OutputSet set;
  set.force(opt.force);
  set.input("--config", opt.config.file);
  set.input("--restart", opt.restart);
  set.file("--report", opt.report);
  set.file("--state-out", opt.state_out);
  set.file("--vcd", opt.vcd);
  set.file("--timeline", opt.timeline);
  set.file("--debugger", opt.debugger);
  // The run's folder: --outdir, or the numbered one the run will take (RunRecord::create).
  if (!opt.outdir.empty()) set.dir("--outdir", opt.outdir, RunRecord::names(), false);
  else set.new_dir("the run folder", RunRecord::next_folder(), RunRecord::names());
  set.dir("--vtk-dir", opt.vtk_dir, VtkOutput::names());
  set.dir("--png-dir", opt.png_dir, PngOutput::names());
  const int64_t steps = cfg.run.steps;
  set.dir("--checkpoint-dir", opt.checkpoint_dir, {"checkpoint-#.ckpt"}, true,
          [start_step, steps](const std::string& n) { return checkpoint_written(n, start_step, steps); });
  set.check();
}

// The configuration of the run: the checkpoint's on --restart (only run.steps may change, to go
// further), else the file's (or the defaults) with the --set overrides; validated.
Config load_run_config(const Options& opt, Checkpoint& ckpt) {
  Config cfg;
  if (!opt.restart.empty()) {
    if (!opt.config.file.empty())
      throw ConfigError("--restart takes the configuration from the checkpoint; --config is not allowed with it");
    ckpt = read_checkpoint(opt.restart);
    cfg = parse_config_text(ckpt.config_text, opt.restart);
    cfg.source = ckpt.config_source;
    for (const std::string& s : opt.config.sets) {
      const size_t eq = s.find('=');
      std::string key = s.substr(0, eq);
      key.erase(0, key.find_first_not_of(" \t"));
      key.erase(key.find_last_not_of(" \t") + 1);
      if (key != "run.steps")
        throw ConfigError("--set '" + s + "' with --restart: allowed: only run.steps (the rest of the "
                          "configuration is the checkpoint's)");
      apply_override(cfg, s);
    }
    if (cfg.run.steps < ckpt.step)
      throw ConfigError("--set run.steps = " + std::to_string(cfg.run.steps) + " with --restart '" + opt.restart +
                        "': allowed: run.steps >= " + std::to_string(ckpt.step) + ", the checkpoint's step");
  } else {
    cfg = opt.config.load();
  }
  validate(cfg);
  return cfg;
}

// The checkpoint options, and what --software-on-host cannot do.
void check_checkpoint_options(const Options& opt) {
  if (opt.checkpoint_every < 0)
    throw ConfigError("--checkpoint-every " + std::to_string(opt.checkpoint_every) + ": allowed: N >= 1");
  if (opt.checkpoint_keep < 0)
    throw ConfigError("--checkpoint-keep " + std::to_string(opt.checkpoint_keep) +
                      ": allowed: N >= 1 (the newest N of the run's checkpoints stay), or 0 (all)");
  if (opt.checkpoint_keep > 0 && opt.checkpoint_dir.empty())
    throw ConfigError("--checkpoint-keep needs --checkpoint-dir DIR");
  if (opt.software_on_host && (opt.checkpoint_every > 0 || !opt.checkpoint_dir.empty() || !opt.restart.empty()))
    throw ConfigError("--software-on-host cannot checkpoint or restart (the host's float reference is not "
                      "part of the platform state)");
}

// The report's inputs known before the run; the configuration (with --verbose) and the
// generator's warnings printed.
RunInfo begin_info(const Options& opt, const Config& cfg, const Assembly& assembly) {
  RunInfo info;
  info.config_text = print_config(cfg);
  info.warnings = assembly.warnings;
  if (!opt.quiet) {
    // The configuration only when asked (it is always in the report's "config").
    if (opt.verbose) std::cout << "effective configuration:\n" << info.config_text;
    for (const std::string& w : assembly.warnings) std::cerr << "warning: " << w << "\n";
  }
  return info;
}

// The report's "run" object: what ran, where and when (docs/user-guide.md, "The report").
Json run_object(const Options& opt, const std::string& folder, int64_t restart_step) {
  Json r = Json::object();
  r["program"] = "dem_platform";
  r["version"] = cli::project_version();
  r["git_commit"] = cli::git_commit();
  r["command_line"] = opt.command_line;
  char date[32];
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &utc);
  r["date_utc"] = date;
  char host[256] = {};
  if (gethostname(host, sizeof host - 1) != 0) host[0] = 0;
  r["host"] = host;
  r["threads"] = opt.threads;
  r["folder"] = folder;
  if (!opt.restart.empty()) {  // where the run continued from (the rest of the report is the run's own)
    Json from = Json::object();
    from["checkpoint"] = opt.restart;
    from["step"] = static_cast<int64_t>(restart_step);
    r["restarted_from"] = from;
  }
  return r;
}

// The steps the VCD and the timeline trace (--trace-steps), first to last.
struct TraceWindow {
  int64_t first = 0, last = 0;
};

TraceWindow trace_window(const Options& opt, const Config& cfg) {
  TraceWindow w;
  if (opt.vcd.empty() && opt.timeline.empty()) return w;
  // "A:B" (steps A to B) or "A" (step A alone): plain digits, nothing else.
  const std::string allowed = "': allowed: A:B (steps A to B) or A (step A alone), plain digits, "
                              "0 <= A <= B < run.steps = " + std::to_string(cfg.run.steps);
  const size_t colon = opt.trace_steps.find(':');
  auto number = [&](const std::string& t, int64_t& v) {
    if (t.empty() || t.size() > 18 || t.find_first_not_of("0123456789") != std::string::npos)
      throw ConfigError("--trace-steps '" + echo_value(opt.trace_steps) + allowed);
    v = std::stoll(t);
  };
  number(opt.trace_steps.substr(0, colon), w.first);
  if (colon == std::string::npos) w.last = w.first;
  else number(opt.trace_steps.substr(colon + 1), w.last);
  if (w.last < w.first || w.last >= std::max<int64_t>(cfg.run.steps, 1))
    throw ConfigError("--trace-steps '" + echo_value(opt.trace_steps) + allowed);
  return w;
}

// The PNG options (true when images are asked for), the exclusive outputs, and every output
// path (check_outputs), before anything is built.
bool check_output_options(const Options& opt) {
  const bool png_on = opt.png_every != Options::kUnset || !opt.png_dir.empty();
  if (png_on) {
    if (opt.png_every == Options::kUnset) throw ConfigError("--png-dir needs --png-every N (N >= 1)");
    if (opt.png_every < 1)
      throw ConfigError("--png-every " + std::to_string(opt.png_every) + ": allowed: N >= 1 (steps between images)");
    if (opt.png_dir.empty()) throw ConfigError("--png-every needs --png-dir DIR");
    if (opt.png_size < 32 || opt.png_size > 8192)
      throw ConfigError("--png-size " + std::to_string(opt.png_size) +
                        ": allowed: 32 .. 8192 (pixels of the domain's longer side)");
    if (!(opt.png_speed_max >= 0) || !std::isfinite(opt.png_speed_max))
      throw ConfigError("--png-speed-max: allowed: a finite speed > 0 in m/s (0 or absent: automatic)");
  }
  if (opt.software_on_host && !opt.debugger.empty())
    throw ConfigError("--software-on-host and --debugger exclude each other");
  if (opt.software_on_host && (!opt.faults.empty() || !opt.dumps.empty() || !opt.column_dumps.empty()))
    throw ConfigError("--software-on-host runs no board: --inject-fault, --dump-sram and --dump-column need the boards");
  if (opt.log_every < 1) throw ConfigError("--log-every " + std::to_string(opt.log_every) + ": allowed: N >= 1 (steps between rows)");
  RunRecord::check(opt.outdir, opt.force);
  return png_on;
}

// --strict: an SRAM fault in no column's area (bytes the hardware never reads) cannot change
// the run; refused rather than reported as having no effect.
void refuse_idle_fault(PlatformTop& top, const FaultInjector::Fault& f) {
  if (f.bram >= 0 || f.side >= 0) return;
  uint64_t in_area = 0;
  sc::Board& b = top.board(f.board);
  const std::string what = "--inject-fault bank=" + std::to_string(f.bank) + ",offset=" + std::to_string(f.offset) +
                           ",bit=" + std::to_string(f.bit) + " with --strict: ";
  if (b.column_at(f.bank, f.offset, in_area) < 0)
    throw ConfigError(what + "the byte lies in no column's area of board " + std::to_string(f.board) +
                      " (the hardware never reads it); allowed: a byte of a column area (--dump-sram shows them)");
  // The record layout's field table: a bit in none of its fields is padding, never decoded.
  const int at = static_cast<int>(in_area % b.record().bytes()) * 8 + f.bit;
  for (const auto& fd : b.record().fields())
    if (at >= fd.byte_offset * 8 + fd.bit && at < fd.byte_offset * 8 + fd.bit + fd.bits) return;
  throw ConfigError(what + "the bit is padding of the " + hw::to_string(b.record().layout()) +
                    " record (no field holds it); allowed: a bit of a field (docs/record-layout.md)");
}

// --strict: an SRAM fault on a byte of a column area past the records the column holds when the
// fault lands is never read, and is refused. The count is known before the run for the faults
// that land first: at the earliest step of every SRAM fault, when no exchange or block-RAM fault
// comes in a step up to it (nothing has changed the run by then). The untimed functional engine
// (hw::ColumnEngine, which the platform matches bit for bit: tests/cli/test_platform_matches_engine.sh)
// runs to that step first. Later faults, and every fault of a restarted run (whose engine state
// is the checkpoint's), are reported after the run as past their column's records.
void refuse_unused_bytes(PlatformTop& top, const Config& cfg, const Assembly& assembly,
                         const std::vector<FaultInjector::Fault>& faults) {
  int64_t first = INT64_MAX;
  for (const FaultInjector::Fault& f : faults)
    if (f.bram < 0 && f.side < 0) first = std::min(first, f.step);
  if (first == INT64_MAX) return;
  for (const FaultInjector::Fault& f : faults)
    if ((f.bram >= 0 || f.side >= 0) && f.step <= first) return;
  hw::ColumnEngine engine(cfg, assembly);
  for (int64_t s = 0; s < first && !cli::stop_signal(); ++s) engine.run(1);
  if (cli::stop_signal()) return;  // the run stops at its first step boundary
  for (const FaultInjector::Fault& f : faults) {
    if (f.bram >= 0 || f.side >= 0 || f.step != first) continue;
    sc::Board& b = top.board(f.board);
    uint64_t in_area = 0;
    const int k = b.column_at(f.bank, f.offset, in_area);
    if (k < 0) continue;  // refused by refuse_idle_fault
    const uint64_t rb = b.record().bytes(), n = static_cast<uint64_t>(engine.population(k));
    if (in_area / rb < n) continue;
    const uint64_t start = b.column_location(k).second;
    throw ConfigError("--inject-fault bank=" + std::to_string(f.bank) + ",offset=" + std::to_string(f.offset) +
                      ",bit=" + std::to_string(f.bit) + ",step=" + std::to_string(f.step) +
                      " with --strict: the byte is in record " + std::to_string(in_area / rb) + " of column " +
                      std::to_string(k) + "'s area, which holds " + std::to_string(n) + " records after step " +
                      std::to_string(f.step) + " (the functional engine run to that step): bytes past them are "
                      "never read; allowed: a byte of those records" +
                      (n ? ", offset=" + std::to_string(start) + " .. " + std::to_string(start + n * rb - 1) : std::string()) +
                      " of bank " + std::to_string(f.bank) + ", or no --strict (reported as past its records)");
  }
}

// The kernel's settings, the signal handlers and the platform; a restart's state loaded into it.
// SIGINT/SIGTERM: the run stops at the next step boundary, reads back, and writes a report marked
// incomplete; the exit code says which signal.
// The faults (--inject-fault) are checked against the configuration and the built platform,
// and every output path (check_outputs) only after the platform is built: a board whose columns
// do not fit its SRAM refuses the run before anything is written.
// The particles are the boards' (and the host's buffer's) once the engines are built, unless the
// float reference (after the run), the debugger or --strict's second engine starts from them.
bool assembly_given_back(const Options& opt) {
  return (opt.no_software || opt.software_on_host) && opt.debugger.empty() && !opt.strict;
}

std::unique_ptr<PlatformTop> build_platform(const Options& opt, const Config& cfg,
                                            Assembly& assembly, const Checkpoint& ckpt,
                                            RunInfo& info) {
  std::vector<FaultInjector::Fault> faults;
  for (const std::string& f : opt.faults) faults.push_back(parse_fault(f, cfg, opt.restart.empty() ? 0 : ckpt.step));
  for (const std::string& d : opt.dumps) parse_dump(d, cfg);
  for (const std::string& d : opt.column_dumps) parse_column_dump(d, cfg);
  tlm::tlm_global_quantum::instance().set(sc_core::sc_time(1, sc_core::SC_US));
  sc_core::sc_report_handler::set_actions("/OSCI/SystemC", sc_core::SC_INFO, sc_core::SC_DO_NOTHING);
  cli::catch_stop_signals();
  auto top = std::make_unique<PlatformTop>(
      "top", cfg, assembly, !opt.debugger.empty(), opt.software_on_host,
      [] { return cli::stop_signal() != 0; },
      [&] {
        if (assembly_given_back(opt)) std::vector<ParticleInit>().swap(assembly.particles);
      });
  for (const FaultInjector::Fault& f : faults) {
    if (opt.strict) refuse_idle_fault(*top, f);
    top->fault_injector().add(f);
  }
  if (opt.strict && opt.restart.empty()) refuse_unused_bytes(*top, cfg, assembly, faults);
  for (const std::string& d : opt.column_dumps) check_column_dump(*top, parse_column_dump(d, cfg));
  top->use_threads(opt.threads);
  check_outputs(opt, cfg, opt.restart.empty() ? 0 : ckpt.step);
  // Before a restart's state is loaded: the engine holds the generated assembly, the run's start.
  info.energy_at_start = mechanical_energy(top->engine());
  if (!opt.restart.empty()) {
    restore_checkpoint(*top, ckpt, opt.restart);
    if (!opt.quiet) std::cout << "restarting from " << opt.restart << " at step " << ckpt.step << "\n";
  }
  return top;
}

// What a run attaches to the platform besides the report, alive until the report is written
// (the members in the order they are made).
struct Outputs {
  std::string ckpt_error, ckpt_last;
  std::vector<std::string> ckpt_written;  // this run's checkpoints, oldest first
  std::unique_ptr<VcdTracer> vcd;
  std::unique_ptr<TimelineTracer> timeline;
  std::unique_ptr<VtkOutput> vtk;
  std::unique_ptr<Progress> progress;
  std::unique_ptr<Debugger> dbg;
  std::unique_ptr<PngOutput> png;
  std::unique_ptr<StepLog> log;
};

// The step log (log.txt of the run's folder): a row at the start, every --log-every steps and at
// the last step done, from the engine at each step boundary.
void attach_step_log(const Options& opt, const Config& cfg, int64_t start_step, const RunRecord& rec,
                     PlatformTop& top, Outputs& out, std::chrono::steady_clock::time_point wall0) {
  std::string header = "# dem_platform step log: " + cfg.source + ", " + std::to_string(cfg.run.steps) +
                       " steps, a row every " + std::to_string(opt.log_every) + " (--log-every)\n";
  if (opt.software_on_host) header += "# --software-on-host: the boards run no steps\n";
  out.log = std::make_unique<StepLog>(rec.path("log.txt"), opt.log_every, header);
  if (opt.software_on_host) return;
  StepLog& log = *out.log;
  auto wall = [wall0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(); };
  const hw::EngineStats& st0 = top.engine().stats();
  log.row(start_step, 0.0, mechanical_energy(top.engine()).kinetic, 0, st0.lost.size(), wall());
  auto touching = std::make_shared<uint64_t>(st0.touching);
  const int64_t last = cfg.run.steps;
  top.set_boundary_hook([&log, &top, touching, last, wall](int64_t s, bool stopping) {
    const hw::EngineStats& st = top.engine().stats();
    const uint64_t step_contacts = st.touching - *touching;
    *touching = st.touching;
    if (s % log.every() != 0 && s != last && !stopping) return;
    log.row(s, sc_core::sc_time_stamp().to_seconds(), mechanical_energy(top.engine()).kinetic, step_contacts,
            st.lost.size(), wall());
  });
}

// Checkpoints: every N steps, and when a signal stops the run (into --checkpoint-dir, or the
// current directory). A write error stops the simulation with a clear error.
void attach_checkpoints(const Options& opt, const Config& cfg, PlatformTop& top, Outputs& out) {
  const std::string ckpt_dir = opt.checkpoint_dir.empty() ? "." : opt.checkpoint_dir;
  if (!opt.checkpoint_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(opt.checkpoint_dir, ec);
    if (ec) throw ConfigError("--checkpoint-dir '" + opt.checkpoint_dir + "': " + ec.message());
  }
  if (opt.software_on_host) return;
  top.set_boundary_hook([&opt, &cfg, &top, &out, ckpt_dir](int64_t steps, bool stopping) {
    const bool periodic = opt.checkpoint_every > 0 && steps % opt.checkpoint_every == 0;
    const bool last = !opt.checkpoint_dir.empty() && steps == cfg.run.steps;
    if (!periodic && !stopping && !last) return;
    const std::string path = ckpt_dir + "/" + checkpoint_name(steps);
    std::string err;
    if (!write_file_atomic(path, make_checkpoint(top, cfg, steps), err)) {
      out.ckpt_error = "checkpoint after step " + std::to_string(steps) + ": " + err;
      if (!stopping) sc_core::sc_stop();  // a signal's stop still writes the report
      return;
    }
    out.ckpt_last = path;
    // --checkpoint-keep N: only the newest N of this run's checkpoints stay.
    out.ckpt_written.push_back(path);
    while (opt.checkpoint_keep > 0 && out.ckpt_written.size() > static_cast<size_t>(opt.checkpoint_keep)) {
      std::remove(out.ckpt_written.front().c_str());
      out.ckpt_written.erase(out.ckpt_written.begin());
    }
  });
}

// The VCD and the timeline of the trace window, every board (scopes top.board0, top.board1, ...).
void attach_traces(const Options& opt, const TraceWindow& w, PlatformTop& top, Outputs& out) {
  if (!opt.vcd.empty()) {
    out.vcd = std::make_unique<VcdTracer>("vcd", opt.vcd, w.first, w.last, opt.vcd_max_bytes);
    trace_platform(top, *out.vcd, top.boards());
  }
  if (!opt.timeline.empty()) {
    out.timeline = std::make_unique<TimelineTracer>("timeline", opt.timeline, w.first, w.last, opt.timeline_max_bytes);
    trace_platform(top, *out.timeline, top.boards());
  }
}

// Particles and contacts for ParaView every --vtk-every steps: after each step, through the
// host's step hook (several boards) or the platform's boundary hook (one board).
void attach_vtk(const Options& opt, const Config& cfg, int64_t start_step, PlatformTop& top, Outputs& out) {
  if (opt.vtk_every <= 0 && opt.vtk_dir.empty()) return;
  if (opt.vtk_every < 1 || opt.vtk_dir.empty())
    throw ConfigError("--vtk-every N and --vtk-dir DIR go together; allowed: N >= 1");
  std::error_code ec;
  std::filesystem::create_directories(opt.vtk_dir, ec);
  if (ec) throw ConfigError("--vtk-dir '" + opt.vtk_dir + "': " + ec.message());
  out.vtk = std::make_unique<VtkOutput>(opt.vtk_dir, opt.vtk_every);
  VtkOutput& vtk = *out.vtk;
  vtk.maybe_write(top.readout().observed(start_step == 0), start_step);
  if (cfg.platform.boards > 1) {
    auto previous = top.host().on_step;
    top.host().on_step = [&vtk, &top, previous](int64_t s) {
      if (previous) previous(s);
      if (vtk.due(s)) vtk.maybe_write(top.readout().observed(), s);
    };
  } else {
    top.set_boundary_hook([&vtk, &top](int64_t s, bool) {
      if (vtk.due(s)) vtk.maybe_write(top.readout().observed(), s);
    });
  }
}

// The paper's debugger (--debugger): the float reference stepped beside the platform after
// every step, its particles and contacts beside the platform's (--vtk-dir).
void attach_debugger(const Options& opt, const Config& cfg, const Assembly& assembly, int64_t start_step,
                     PlatformTop& top, Outputs& out) {
  if (opt.debugger.empty()) return;
  out.dbg = std::make_unique<Debugger>(cfg, assembly, io::temp_name(opt.debugger));
  if (!out.dbg->ok())
    throw ConfigError("--debugger '" + opt.debugger + "': cannot write it: " + std::strerror(errno));
  Debugger& dbg = *out.dbg;
  VtkOutput* vtk = out.vtk.get();
  if (vtk && start_step == 0) vtk->maybe_write_reference(dbg.reference(), 0);
  auto previous = top.host().on_step;  // keep --vtk-every's hook (several boards)
  top.host().on_step = [&dbg, &top, vtk, previous](int64_t s) {
    if (previous) previous(s);
    dbg.step(s, top.readout().observed());
    if (vtk) vtk->maybe_write_reference(dbg.reference(), s);
  };
}

// PNG images every --png-every steps and at the start; after the debugger's hook, so that the
// reference has reached the step when the image is drawn.
void attach_png(const Options& opt, const Config& cfg, int64_t start_step, PlatformTop& top, Outputs& out) {
  std::error_code ec;
  std::filesystem::create_directories(opt.png_dir, ec);
  if (ec) throw ConfigError("--png-dir '" + opt.png_dir + "': " + ec.message());
  PngStyle style;
  style.size_px = static_cast<int>(opt.png_size);
  style.speed_max = opt.png_speed_max > 0 ? opt.png_speed_max
                                          : default_speed_max(top.engine().snapshot(), top.engine().physics());
  out.png = std::make_unique<PngOutput>(opt.png_dir, opt.png_every, style);
  PngOutput& png = *out.png;
  Debugger* dbg = out.dbg.get();
  auto draw = [&png, &top, dbg, start_step](int64_t s) {
    if (!png.due(s)) return;
    const hw::EngineView& e = top.readout().observed(s == 0 && start_step == 0);
    if (!dbg) return png.maybe_write(e, s);
    const Snapshot ref = dbg->reference().snapshot();
    png.maybe_write(e, s, &ref);
  };
  if (start_step == 0) draw(0);
  else if (png.due(start_step)) png.maybe_write(top.readout().observed(), start_step);  // a restart: the reference is not there yet
  if (cfg.platform.boards > 1 || dbg) {
    auto previous = top.host().on_step;
    top.host().on_step = [draw, previous](int64_t s) {
      if (previous) previous(s);
      draw(s);
    };
  } else {
    top.set_boundary_hook([draw](int64_t s, bool) { draw(s); });
  }
}

// After the simulation: the run must have reached the host's end (or a signal's stop), and
// every file output is completed (renamed into place) or its error thrown.
void finish_outputs(const Options& opt, PlatformTop& top, Outputs& out) {
  out.progress.reset();
  if (!out.ckpt_error.empty() && cli::stop_signal() == 0) throw std::runtime_error(out.ckpt_error);
  if (!top.host().finished()) throw std::runtime_error("the simulation stopped before the host finished");
  if (!opt.software_on_host) top.readout().adopt_readback();  // what the host read back over PCI
  std::string err;
  if (out.vcd && !out.vcd->finish(err)) throw std::runtime_error(err);
  if (out.timeline && !out.timeline->finish(err)) throw std::runtime_error(err);
  if (out.dbg) {
    const std::string tmp = out.dbg->path();
    const bool written = out.dbg->close();
    out.dbg.reset();
    const std::string failure = written ? "" : "cannot write the debugger CSV '" + opt.debugger + "' (disk full?)";
    if (!finish_atomic(tmp, opt.debugger, failure, err)) throw std::runtime_error(err);
  }
  if (out.vtk) out.vtk->finish();
  if (!opt.state_out.empty() && !write_file_atomic(opt.state_out, dump_state(top.engine()), err))
    throw std::runtime_error(err);
}

// Whether the run is complete, and the software side of the report: the host's own float
// reference (--software-on-host), or the float reference run now and timed by the cost model
// (unless --no-software or a signal stopped the run).
void software_figures(const Options& opt, const Config& cfg, const Assembly& assembly, PlatformTop& top,
                      RunInfo& info) {
  // Stopped early by a signal: the report says so (steps done < run.steps).
  info.complete = top.board(0).control().steps_done() >= cfg.run.steps || opt.software_on_host;
  if (opt.software_on_host) {
    info.software_on_host = true;
    info.reference_nonfinite = count_nonfinite(top.software()->reference()->snapshot());
    info.software_run = true;
    info.software_counts = top.software()->reference()->counts();
    info.software_time_s = top.host().phases().total.to_seconds();
  } else if (!opt.no_software) {
    if (cli::stop_signal() != 0) {  // stopped before the reference (or in the read-back): no speedup
      info.complete = false;
      return;
    }
    ReferenceSim ref(cfg, assembly);
    for (int64_t s = 0; s < cfg.run.steps && cli::stop_signal() == 0; ++s) ref.step();
    if (cli::stop_signal() != 0) {  // stopped: no speedup, and the report says it is incomplete
      info.complete = false;
      return;
    }
    info.reference_nonfinite = count_nonfinite(ref.snapshot());
    info.software_run = true;
    info.software_counts = ref.counts();
    info.software_time_s = HostCostModel(cfg.host).seconds(ref.counts());
  }
}

// The exit code after the report: 128 + the signal that stopped the run, 3 when --strict finds
// a failure the hardware would have hidden, else 0.
int exit_code(const Options& opt, const Config& cfg, const RunInfo& info, const Outputs& out, const Json& report) {
  if (cli::stop_signal() != 0) {
    if (!out.ckpt_error.empty()) std::cerr << "dem_platform: error: " << out.ckpt_error << "\n";
    const bool in_reference = integer(report, "steps") >= cfg.run.steps;  // the platform was done
    std::cerr << "dem_platform: stopped by signal " << cli::stop_signal()
              << (in_reference ? " in the software reference, after the platform's " : " after ")
              << integer(report, "steps") << " of " << cfg.run.steps << " steps"
              << (info.complete ? "" : "; the report is marked incomplete")
              << (out.ckpt_last.empty() ? "" : "; checkpoint " + out.ckpt_last + " (continue with --restart)") << "\n";
    return 128 + cli::stop_signal();
  }
  if (opt.strict) {
    // Only what changes the physics: candidates refused beyond the slots that do not touch are
    // routine in a packed assembly and change nothing (docs/robustness.md).
    const std::vector<std::string> failures = physics_failures(report);
    if (!failures.empty()) {
      std::cerr << "dem_platform: --strict: the hardware would have hidden ";
      for (size_t i = 0; i < failures.size(); ++i) std::cerr << (i ? ", " : "") << failures[i];
      std::cerr << "\n";
      return 3;
    }
  }
  return 0;
}

// One run: configuration, checks of every option and output, the platform and what is attached
// to it, the simulation, the outputs and the report, the exit code.
int run(const Options& opt) {
  const auto wall0 = std::chrono::steady_clock::now();
  Checkpoint ckpt;
  const Config cfg = load_run_config(opt, ckpt);
  check_checkpoint_options(opt);
  if (opt.print_config) {
    for (const std::string& n : io::repeated_sets(opt.config.sets)) std::cout << "# " << n << "\n";
    std::cout << print_config_with_origins(cfg);
    return 0;
  }
  Assembly assembly = generate(cfg);
  RunInfo info = begin_info(opt, cfg, assembly);
  const TraceWindow window = trace_window(opt, cfg);
  const bool png_on = check_output_options(opt);

  const std::unique_ptr<PlatformTop> top = build_platform(opt, cfg, assembly, ckpt, info);
  const int64_t start_step = opt.restart.empty() ? 0 : ckpt.step;
  // The run's folder, once every input and output is checked: the configuration first.
  const RunRecord rec = RunRecord::create(opt.outdir);
  rec.write("config.ini", info.config_text);
  info.run = run_object(opt, rec.dir(), start_step);
  Outputs out;
  attach_step_log(opt, cfg, start_step, rec, *top, out, wall0);
  attach_checkpoints(opt, cfg, *top, out);
  attach_traces(opt, window, *top, out);
  attach_vtk(opt, cfg, start_step, *top, out);
  if (isatty(STDERR_FILENO) && !opt.quiet)
    out.progress = std::make_unique<Progress>("progress", top->board(0).control().s_step, start_step,
                                              cfg.run.steps);
  attach_debugger(opt, cfg, assembly, start_step, *top, out);
  if (png_on) attach_png(opt, cfg, start_step, *top, out);
  // The particles are the boards' (and the host's buffer's) from here on; the float reference
  // after the run starts from the generated ones.
  if (opt.no_software || opt.software_on_host) std::vector<ParticleInit>().swap(assembly.particles);

  sc_core::sc_start();
  finish_outputs(opt, *top, out);
  software_figures(opt, cfg, assembly, *top, info);
  info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const Json report = make_report(*top, info);
  std::string summary = summary_text(report);  // the faults included
  std::string dumps;
  for (const std::string& d : opt.dumps) dumps += dump_sram(*top, parse_dump(d, cfg));
  for (const std::string& d : opt.column_dumps) dumps += dump_column(*top, parse_column_dump(d, cfg));
  // The report and every file before the talk: a reader of stdout that goes away costs no file.
  std::string err;
  if (!out.log->finish(err)) throw std::runtime_error(err);
  const std::string json = dump_json(report);
  rec.write("report.json", json);
  rec.write("summary.txt", summary + dumps);
  if (!opt.report.empty() && !write_file_atomic(opt.report, json, err))
    throw std::runtime_error(err);
  if (!opt.quiet) std::cout << summary;
  std::cout << dumps;  // asked for: printed under -q too
  if (!opt.quiet) std::cout << "run folder: " << rec.dir() << " (report.json, config.ini, log.txt, summary.txt)\n";
  const int rc = exit_code(opt, cfg, info, out, report);
  if (!io::stdout_ok()) {
    std::cerr << "dem_platform: error: cannot write the summary to standard output: " << std::strerror(errno)
              << "; the run folder, the report and every output are written\n";
    return rc != 0 ? rc : 1;
  }
  return rc;
}

}  // namespace

// The program's own main: the SystemC library's main would let the kernel print its copyright
// banner before sc_main runs; with this variable set it stays silent.
int main(int argc, char* argv[]) {
  setenv("SYSTEMC_DISABLE_COPYRIGHT_MESSAGE", "1", 1);
  return sc_core::sc_elab_and_sim(argc, argv);
}

const cli::Program kProgram{
    "dem_platform",
    "[--config FILE] [--set SECTION.KEY=VALUE]... [OPTION]...",
    "Simulates the DEM accelerator platform (the boards, the PCI bus and the host) on the\n"
    "configuration (configs/*.ini and --set; docs/configuration.md), prints the summary and writes\n"
    "the JSON report (docs/user-guide.md).",
    {"dem_platform --config configs/small.ini",
     "dem_platform --config configs/small.ini --set scenario.particles=400 --set run.steps=3 --report r.json",
     "dem_platform --config configs/benchmark.ini --set platform.boards=2 --strict",
     "dem_platform --config configs/small.ini --vcd first.vcd --trace-steps 0:0"},
    {{0, "the run completed"},
     {3, "--strict: the hardware would have hidden a failure that changes the physics"},
     {-1, "stopped by signal N (SIGINT 2, SIGTERM 15): the report is marked incomplete"}}};

int sc_main(int argc, char* argv[]) {
  io::ignore_sigpipe();
  Options opt;
  po::options_description desc("options");
  opt.config.add_to(desc);
  desc.add_options()
      ("print-config", po::bool_switch(&opt.print_config), "print the resolved configuration and exit")
      ("outdir", po::value(&opt.outdir),
       "the run's folder: report.json, config.ini (re-runs the run), log.txt (step log), summary.txt "
       "(default: a new numbered folder under runs/)")
      ("force", po::bool_switch(&opt.force), "allow an --outdir that already holds a run (its files are replaced); replace read-only output files")
      ("log-every", io::integer_value(&opt.log_every, 1, kMaxEvery, "--log-every"), "a row of the step log (log.txt) every N steps (default 10)")
      ("report", po::value(&opt.report), "write the JSON report to this file too")
      ("vcd", po::value(&opt.vcd), "write a VCD trace of the --trace-steps window")
      ("trace-steps", po::value(&opt.trace_steps), "A:B, the steps A to B to trace, or A, step A alone (default 0:0, the first)")
      ("vcd-max-bytes", io::unsigned_value(&opt.vcd_max_bytes, 1, 1ull << 50, "--vcd-max-bytes"), "refuse a VCD larger than this (default 256 MiB)")
      ("timeline", po::value(&opt.timeline),
       "write a Chrome trace-event JSON (Perfetto UI) of the --trace-steps window, every board")
      ("timeline-max-bytes", io::unsigned_value(&opt.timeline_max_bytes, 1, 1ull << 50, "--timeline-max-bytes"),
       "refuse a timeline larger than this (default 256 MiB)")
      ("debugger", po::value(&opt.debugger), "run the float reference side by side; per-step CSV to this file")
      ("state-out", po::value(&opt.state_out), "write the final particle state (text) to this file")
      ("vtk-every", io::integer_value(&opt.vtk_every, 1, kMaxEvery, "--vtk-every"), "write particles for ParaView every N steps (with --vtk-dir)")
      ("vtk-dir", po::value(&opt.vtk_dir),
       "directory of the VTK particle and contact files and their .pvd collections (created); "
       "with --debugger also the float reference's")
      ("checkpoint-every", io::integer_value(&opt.checkpoint_every, 1, kMaxEvery, "--checkpoint-every"),
       "write a checkpoint every N steps (into --checkpoint-dir)")
      ("checkpoint-dir", po::value(&opt.checkpoint_dir),
       "directory of the checkpoints (created): a checkpoint there when a signal stops the run and at "
       "the end, and every --checkpoint-every N steps (default: a signal's in the current directory)")
      ("checkpoint-keep", io::integer_value(&opt.checkpoint_keep, 0, 1000000000, "--checkpoint-keep"),
       "keep only the newest N checkpoints this run wrote into --checkpoint-dir (default 0: all)")
      ("restart", po::value(&opt.restart),
       "continue the run saved in this checkpoint (its configuration; --set run.steps=N to go further)")
      ("png-every", io::integer_value(&opt.png_every, 1, kMaxEvery, "--png-every"), "draw the assembly to PNG every N steps and at step 0 (with --png-dir)")
      ("png-dir", po::value(&opt.png_dir), "directory of the step_NNNNNNNN.png images (created)")
      ("png-size", io::integer_value(&opt.png_size, 32, 8192, "--png-size"), "PNG: pixels of the domain's longer side (32 .. 8192, default 1024)")
      ("png-speed-max", io::real_value(&opt.png_speed_max, 0, 1e9, "--png-speed-max"),
       "PNG: m/s at the top of the colour scale (default: the fastest disc at step 0)")
      ("inject-fault", po::value(&opt.faults)->composing(),
       "bank=B,offset=O,bit=K,step=S[,board=N]: flip bit K of byte O of SRAM bank B after S steps; "
       "exchange=N.left|N.right,offset=O,bit=K,step=S: of the edge column board N sends in step S; "
       "bram=S,offset=O,bit=K,step=N[,board=N]: of block-RAM slot S's contents when a column is loaded "
       "into it in step N (repeatable; docs/robustness.md)")
      ("dump-sram", po::value(&opt.dumps)->composing(),
       "[N.]B:OFFSET:LEN: after the run, print LEN bytes of bank B (board N) and the records in them, decoded "
       "(repeatable; printed under -q too)")
      ("dump-column", po::value(&opt.column_dumps)->composing(),
       "B:K: after the run, print the records of column K in board B's SRAM, decoded, with their bank and "
       "offset (repeatable; printed under -q too)")
      ("no-software", po::bool_switch(&opt.no_software), "skip the software reference (no speedup)")
      ("software-on-host", po::bool_switch(&opt.software_on_host),
       "the host runs the float reference instead of the boards (simulated time = cost model)")
      ("strict", po::bool_switch(&opt.strict),
       "exit 3 if the hardware would hide a failure that changes the physics: lost particles, true "
       "contacts refused for want of a slot, saturations, reference aliases, domain exits, position "
       "clamps, steps with overlaps but no contacts, a non-finite reference, energy gained with damping")
      ("threads", io::integer_value(&opt.threads, 1, kMaxThreads, "--threads"),
       "worker threads for the boards' functional work (1: none, the units compute it themselves; "
       "default: every core); the simulated times, the physics and the report do not depend on it")
      ("verbose,v", po::bool_switch(&opt.verbose), "print the effective configuration before the summary")
      ("quiet,q", po::bool_switch(&opt.quiet), "print nothing but errors");
  opt.command_line = cli::command_line(argc, argv);
  return cli::run(kProgram, desc, argc, argv, [&](const po::variables_map& vm) {
    // Options that shape an output need that output.
    const std::pair<const char*, bool> needs[] = {
        {"trace-steps", opt.vcd.empty() && opt.timeline.empty()}, {"vcd-max-bytes", opt.vcd.empty()},
        {"timeline-max-bytes", opt.timeline.empty()}, {"png-size", opt.png_dir.empty()},
        {"png-speed-max", opt.png_dir.empty()}, {"checkpoint-keep", opt.checkpoint_dir.empty()}};
    const char* output_of[] = {"--vcd FILE or --timeline FILE", "--vcd FILE", "--timeline FILE",
                               "--png-every N --png-dir DIR", "--png-every N --png-dir DIR", "--checkpoint-dir DIR"};
    for (size_t i = 0; i < std::size(needs); ++i)
      if (vm.count(needs[i].first) && needs[i].second)
        throw ConfigError(std::string("--") + needs[i].first + " shapes an output that is not asked for; it needs " +
                          output_of[i]);
    if (!vm.count("threads")) opt.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    if (opt.threads < 1 || opt.threads > kMaxThreads)
      throw ConfigError("--threads " + std::to_string(opt.threads) + ": allowed: 1 .. " + std::to_string(kMaxThreads));
    return run(opt);
  });
}
