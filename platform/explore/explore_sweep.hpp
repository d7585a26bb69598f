// dem_explore's sweep machinery: sweep specs, the cross product of points, running each point as a
// dem_platform subprocess, the done check (resume), job lists for GNU parallel / Slurm, and the
// merged results.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "config/config.hpp"
#include "outputs/json.hpp"

namespace demvp::explore {

namespace fs = std::filesystem;
using KeyValues = std::vector<std::pair<std::string, std::string>>;

// The most values of one sweep and the most points of a plan (the product of its sweeps).
constexpr unsigned long long kMaxSweepPoints = 100000;
// "a..b", "a..b:step" (integers) or "v1,v2,..."; throws std::invalid_argument.
std::vector<std::string> parse_spec(const std::string& spec);
// "key=SPEC"; throws std::invalid_argument.
std::pair<std::string, std::vector<std::string>> parse_sweep(const std::string& arg);

struct Point {
  std::string id;
  KeyValues shown;  // the values that label the point (its swept values)
  KeyValues sets;   // the --set overrides of the point (swept values and any derived ones)
  bool software = false;  // run the float reference too (no --no-software): software_time_s, speedup
  std::vector<std::string> extra_args;  // further dem_platform arguments (e.g. --debugger FILE)
};

// A file-system-safe id from the shown values, e.g. "fpga.ccus-2_run.steps-3".
std::string point_id(const KeyValues& shown);
std::vector<Point> cross_product(const std::vector<std::pair<std::string, std::vector<std::string>>>& sweeps);

struct Plan {
  std::string platform;  // absolute path of dem_platform
  std::string config;    // absolute path of the configuration, empty for the defaults
  KeyValues sets;        // global --set overrides (before the point's own)
  std::vector<std::string> keys;  // the shown keys, in column order
  std::vector<Point> points;      // in row order
  fs::path out;          // absolute
  // dem_platform --threads of every point (not part of a point's identity: its results do not
  // depend on it). 1: each point on one core, so that --jobs points use --jobs cores.
  int threads = 1;
};

fs::path point_dir(const Plan& p, const Point& pt);
// The --set overrides of a point: the plan's, then the point's own, one per key (the last wins).
KeyValues point_sets(const Plan& p, const Point& pt);
// The plan's configuration (its file, or the defaults) and a point's (that with point_sets, set
// through the key table): what the point's run is given, so that what a study reads of a
// point's settings comes from the settings, not from its report. Throw ConfigError.
Config plan_config(const Plan& p);
Config point_config(const Config& plan, const Plan& p, const Point& pt);
// The report's name of contact check unit i (sc_models/modules/unit_table.cpp: the unit's name
// and its index, one per fpga.ccus).
inline std::string ccu_unit_name(int i) { return "contact_check_unit" + std::to_string(i); }
std::vector<std::string> point_argv(const Plan& p, const Point& pt);
// point_argv with the plan's --threads: what is run.
std::vector<std::string> run_argv(const Plan& p, const Point& pt);

struct PointResult {
  std::string status = "missing";  // ok, failed, missing
  int exit_code = -1;
  std::string error;
  bool skipped = false;
  Json report;
};

// A point is done when its args.txt matches the plan, its report.sum is the POSIX cksum of its
// report, and the report parses completely with the required keys, "complete": true and, in its
// configuration, every --set value of the point's arguments.
bool point_done(const Plan& p, const Point& pt, Json* report);
// Reads a point's outcome from its directory (report, exit_code, stderr).
PointResult load_point(const Plan& p, const Point& pt);

struct RunCounts {
  int run = 0, skipped = 0, failed = 0;
  int signal = 0;  // SIGINT or SIGTERM stopped the plan (the running points were stopped too)
};
RunCounts run_plan(const Plan& p, int jobs, bool progress, std::vector<PointResult>& results);

void write_plan(const Plan& p);           // DIR/sweep.json
bool read_plan(const fs::path& dir, Plan& p, std::string& error);
// One line per point not done: `explore --out OUT --run-point ID --threads T -q` (absolute paths),
// which runs the point as run_plan does.
void emit_jobs(const Plan& p, const fs::path& jobs_file, const std::string& explore);
// Point `id` of the plan as run_plan runs it (skipped when done, else continued from its latest
// checkpoint or started, SIGINT/SIGTERM forwarded); returns its exit code (0: done, 128 + signal
// when a signal stopped it), -1 when the plan has no such point.
int run_point_of_plan(const Plan& p, const std::string& id, bool quiet);
// DIR/results.csv and DIR/results.json; returns the number of points not ok.
int write_results(const Plan& p, const std::vector<PointResult>& results);

// A study's plan from start to results: writes the plan, runs it, writes the results, names
// every point not ok on stderr (and, unless quiet, prints the counts); returns the points not ok
// and the counts (a signal's stop included).
int run_study_plan(const Plan& p, int jobs, bool progress, bool quiet, std::vector<PointResult>& results,
                   RunCounts& counts);
// A number for a study's CSV: printf's format f, empty when not finite.
std::string csv_number(double v, const char* f = "%.6g");

std::string scalar_text(const Json& j);
std::string shell_quote(const std::string& s);
// Runs argv (argv[0] searched in PATH if it has no '/'), stdout/stderr to files; returns the exit
// code (128 + signal if killed, 127 if it could not start).
int run_command(const std::vector<std::string>& argv, const std::string& out_file, const std::string& err_file);
// A study's plot: gnuplot -e vars script, its output in dir/gnuplot.out and dir/gnuplot.err. A
// missing script or a failing gnuplot is a warning on stderr (no plot), not an error; returns
// gnuplot's exit code, 1 when the script is missing.
int run_gnuplot(const fs::path& dir, const std::string& script, const std::string& vars);
// A study's output file f, replaced by text; throws std::runtime_error naming f when it cannot.
void write_study_file(const fs::path& f, const std::string& text);

}  // namespace demvp::explore
