// dem_explore: architecture exploration over dem_platform runs: parameter sweeps run in
// parallel subprocesses (resumable), job lists for GNU parallel / Slurm and their collection, the
// contact-check-unit study (Fig. 9), the binding-unit / CCU-knee search, and the section-5
// reproduction (--reproduce section5, docs/results.md). docs/exploration.md.
#include <unistd.h>

#include <boost/program_options.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli/front_end.hpp"
#include "config/config.hpp"
#include "io/numbers.hpp"
#include "io/output_set.hpp"
#include "explore/explore_design.hpp"
#include "explore/explore_reproduce.hpp"
#include "explore/explore_slots.hpp"
#include "explore/explore_study.hpp"
#include "explore/explore_sweep.hpp"
#include "explore/explore_wordlength.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace demvp::explore;
using demvp::Json;
using demvp::field;
using demvp::members;
using demvp::num;
using demvp::text;

#ifndef DEMVP_SOURCE_DIR
#define DEMVP_SOURCE_DIR "."
#endif

namespace {

struct Options {
  std::string config, out, emit_jobs, collect, study, balance_table, platform, gnuplot_script;
  std::string reproduce, particles, command, bits, scenarios, stiffness, part, slots, run_point;
  std::vector<std::string> grid;
  double kn = 0;
  std::vector<std::string> sweeps, sets;
  int jobs = 0;
  int threads = 1;
  int steps = 0;
  int max_ccus = 16;
  bool binding = false;
  bool quiet = false;
};

using BadInput = demvp::cli::UsageError;

KeyValues parse_sets(const std::vector<std::string>& sets) {
  KeyValues kv;
  for (const std::string& s : sets) {
    const size_t eq = s.find('=');
    if (eq == std::string::npos || eq == 0) throw BadInput("--set '" + s + "' must be section.key=value");
    const std::string k = s.substr(0, eq), v = s.substr(eq + 1);
    bool found = false;
    for (auto& x : kv)
      if (x.first == k) { x.second = v; found = true; }
    if (!found) kv.emplace_back(k, v);
  }
  return kv;
}

// This executable, by absolute path (what the job lines call).
fs::path self_path() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw std::runtime_error("cannot resolve /proc/self/exe: " + ec.message());
  return self;
}

Plan base_plan(const Options& o) {
  Plan p;
  if (!o.platform.empty()) {
    p.platform = fs::absolute(o.platform).string();
  } else {
    p.platform = (self_path().parent_path() / "dem_platform").string();
  }
  if (access(p.platform.c_str(), X_OK) != 0) throw BadInput("dem_platform not found at '" + p.platform + "'");
  if (!o.config.empty()) {
    if (!fs::is_regular_file(o.config)) throw BadInput("configuration '" + o.config + "' not found");
    p.config = fs::absolute(o.config).lexically_normal().string();
  }
  p.sets = parse_sets(o.sets);
  p.threads = o.threads;
  if (o.steps > 0) {
    KeyValues s{{"run.steps", std::to_string(o.steps)}};
    for (auto& kv : p.sets)
      if (kv.first == "run.steps") kv.second = s[0].second;
    bool has = false;
    for (auto& kv : p.sets) has |= kv.first == "run.steps";
    if (!has) p.sets.push_back(s[0]);
  }
  if (o.out.empty()) throw BadInput("--out DIR is required");
  p.out = fs::absolute(o.out).lexically_normal();
  return p;
}

// --jobs, by default as many simulations as the cores hold at --threads each.
int jobs_of(const Options& o) {
  if (o.jobs > 0) return o.jobs;
  const int n = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, n / o.threads);
}

bool progress_of(const Options& o) { return !o.quiet && isatty(STDERR_FILENO); }

int finish(const Plan& p, const std::vector<PointResult>& res, const RunCounts& c, bool quiet) {
  const int bad = write_results(p, res);
  if (!quiet)
    std::printf("dem_explore: %zu points: %d run, %d skipped, %d failed; results in %s\n", p.points.size(), c.run,
                c.skipped, bad, (p.out / "results.csv").c_str());
  for (size_t i = 0; i < res.size(); ++i)
    if (res[i].status != "ok" && !(c.signal && res[i].status == "missing"))
      std::fprintf(stderr, "dem_explore: point %s %s (exit code %d): %s\n", p.points[i].id.c_str(),
                   res[i].status.c_str(), res[i].exit_code, res[i].error.c_str());
  if (c.signal) {
    std::fprintf(stderr, "dem_explore: stopped by signal %d: the running points were stopped (their checkpoints "
                 "are in their point directories), %s lists the points done; run the same command again to "
                 "resume\n", c.signal, (p.out / "results.csv").c_str());
    return 128 + c.signal;
  }
  return bad ? 1 : 0;
}

// Every point's configuration, resolved and validated as dem_platform would (the file, the --set
// overrides, the point's swept values) before any point runs: an unknown key or a value out of
// range is one error naming the point, not a failure of every point.
void check_points(const Plan& p) {
  demvp::Config base;
  try {
    if (!p.config.empty()) base = demvp::load_config_file(p.config);
  } catch (const demvp::ConfigError& e) {
    throw BadInput(e.what());
  }
  for (const Point& pt : p.points) {
    demvp::Config cfg = base;
    try {
      for (const auto& [k, v] : p.sets) demvp::apply_override(cfg, k + "=" + v);
    } catch (const demvp::ConfigError& e) {
      throw BadInput(std::string(e.what()) + " (nothing was run)");
    }
    std::string point;
    for (const auto& [k, v] : pt.shown) point += (point.empty() ? "" : " ") + k + "=" + v;
    try {
      for (const auto& [k, v] : pt.sets) {
        try {
          demvp::apply_override(cfg, k + "=" + v);
        } catch (const demvp::ConfigError& e) {
          // apply_override names its argument as "--set 'K=V': "; here it is a swept value.
          std::string why = e.what();
          const std::string prefix = "--set '" + k + "=" + v + "': ";
          if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
          throw demvp::ConfigError(why);
        }
      }
      demvp::validate(cfg);
    } catch (const demvp::ConfigError& e) {
      throw BadInput("--sweep point " + point + ": " + e.what() + " (nothing was run)");
    }
  }
}

// The files dem_explore itself writes into --out (the points' files are under points/).
const demvp::io::Names kExploreWrites{
    "sweep.json", "results.csv", "results.json", "fig9.csv", "fig9.png", "fig9.svg", "table.md", "table.csv",
    "section5.png", "section5.svg", "gnuplot.out", "gnuplot.err", "design.csv", "design_pareto.csv",
    "design_summary.txt", "design.png", "design.svg", "config.ini", "config.err", "wordlength.csv",
    "wordlength.png", "wordlength.svg", "slots.csv", "slots.png", "slots.svg"};

// Every path the command reads and writes, checked together before anything runs by the output
// layer (software/io/output_set.hpp): the inputs, --emit-jobs, the files in --out, and no input
// inside --out's points/ (each point's directory is cleared of its earlier outcome).
void check_paths(const Options& o) {
  demvp::io::OutputSet set;
  set.input("--config", o.config);
  set.input("--platform", o.platform);
  set.input("--gnuplot-script", o.gnuplot_script);
  set.input("--balance-table", o.balance_table);
  set.file("--emit-jobs", o.emit_jobs);
  if (o.collect.empty()) set.dir("--out", o.out, kExploreWrites, false);
  else set.dir("--collect", o.collect, {"results.csv", "results.json"}, false);
  set.check();
  const std::string out = o.collect.empty() ? o.out : o.collect;
  if (out.empty()) return;
  std::error_code ec;
  const fs::path points = fs::weakly_canonical(fs::absolute(out) / "points", ec);
  for (const auto& [option, path] : {std::pair<const char*, std::string>{"--config", o.config},
                                     {"--emit-jobs", o.emit_jobs}, {"--platform", o.platform}}) {
    if (path.empty()) continue;
    const fs::path c = fs::weakly_canonical(fs::absolute(path), ec);
    const auto [a, b] = std::mismatch(points.begin(), points.end(), c.begin(), c.end());
    if (a == points.end())
      throw BadInput(std::string(option) + " '" + path + "' lies inside '" + points.string() +
                     "', which the points' runs write; allowed: a path outside it");
  }
}

int cmd_sweep(const Options& o) {
  Plan p = base_plan(o);
  std::vector<std::pair<std::string, std::vector<std::string>>> sw;
  try {
    for (const std::string& s : o.sweeps) sw.push_back(parse_sweep(s));
    p.points = cross_product(sw);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  for (const auto& s : sw) p.keys.push_back(s.first);
  if (p.points.size() > 100000) throw BadInput("more than 100000 points");
  check_points(p);
  write_plan(p);
  if (!o.emit_jobs.empty()) {
    emit_jobs(p, fs::absolute(o.emit_jobs), self_path().string());
    if (!o.quiet)
      std::printf("dem_explore: %zu job lines in %s; merge with dem_explore --collect %s\n", p.points.size(),
                  fs::absolute(o.emit_jobs).c_str(), p.out.c_str());
    return 0;
  }
  std::vector<PointResult> res;
  const RunCounts c = run_plan(p, jobs_of(o), progress_of(o), res);
  return finish(p, res, c, o.quiet);
}

// --run-point ID --out DIR: one point of DIR/sweep.json, as the built-in runner runs it (what
// the --emit-jobs lines call); the exit code is the point's.
int cmd_run_point(const Options& o) {
  if (!o.config.empty() || !o.sweeps.empty() || !o.sets.empty() || !o.emit_jobs.empty() || !o.study.empty() ||
      !o.reproduce.empty() || !o.platform.empty() || o.steps > 0 || o.jobs > 0 || o.binding)
    throw BadInput("--run-point takes the point from --out's sweep.json; allowed with it: --out, --threads, -q");
  if (o.out.empty()) throw BadInput("--run-point needs --out DIR (the sweep's directory)");
  Plan p;
  std::string err;
  if (!read_plan(o.out, p, err)) throw BadInput(err);
  p.out = p.out.lexically_normal();
  p.threads = o.threads;
  const int rc = run_point_of_plan(p, o.run_point, o.quiet);
  if (rc < 0)
    throw BadInput("--run-point '" + o.run_point + "': no such point in " + (p.out / "sweep.json").string());
  return rc;
}

int cmd_collect(const Options& o) {
  Plan p;
  std::string err;
  if (!read_plan(o.collect, p, err)) throw BadInput(err);
  std::vector<PointResult> res;
  RunCounts c;
  for (const Point& pt : p.points) {
    res.push_back(load_point(p, pt));
    if (res.back().status == "ok") ++c.skipped;
  }
  const int bad = write_results(p, res);
  if (!o.quiet)
    std::printf("dem_explore: collected %zu points: %d ok, %d not ok; results in %s\n", p.points.size(), c.skipped,
                bad, (p.out / "results.csv").c_str());
  for (size_t i = 0; i < res.size(); ++i)
    if (res[i].status != "ok")
      std::fprintf(stderr, "dem_explore: point %s %s: %s\n", p.points[i].id.c_str(), res[i].status.c_str(),
                   res[i].error.c_str());
  return bad ? 1 : 0;
}

double busy(const Json& rep, const std::string& unit) { return num(rep, "units", unit, "busy_s"); }

double per_column(const Json& rep, const demvp::Config& cfg) {
  return num(rep, "columns") * static_cast<double>(cfg.run.steps);
}

// The longest busy time of the point's contact check units (they share a column's pairs evenly).
double ccu_busy(const Json& rep, const demvp::Config& cfg) {
  double m = 0;
  for (int i = 0; i < cfg.fpga.ccus; ++i) m = std::max(m, busy(rep, ccu_unit_name(i)));
  return m;
}

void print_fig9(const std::vector<Fig9Row>& rows) {
  std::printf("particles/column  balanced CCUs  movement+interface us  contact check us (1..%zu CCUs)\n",
              rows.empty() ? size_t{0} : rows[0].cc_s.size());
  for (const Fig9Row& r : rows) {
    std::printf("%8d (%6.1f)  %13s  %21.2f ", r.m, r.population,
                r.balanced ? std::to_string(r.balanced).c_str() : "none", r.mi_s * 1e6);
    for (const double c : r.cc_s) std::printf(" %8.2f", c * 1e6);
    std::printf("\n");
  }
}

void plot_fig9(const Options& o, const fs::path& dir, int nccu) {
  const std::string script = o.gnuplot_script.empty() ? std::string(DEMVP_SOURCE_DIR) + "/scripts/fig9.gnuplot"
                                                      : o.gnuplot_script;
  const std::string vars = "csv='" + (dir / "fig9.csv").string() + "'; png='" + (dir / "fig9.png").string() +
                           "'; svg='" + (dir / "fig9.svg").string() + "'; nccu=" + std::to_string(nccu);
  run_gnuplot(dir, script, vars);
}

// --study wordlength (platform/explore/explore_wordlength.cpp, docs/results.md "Word length").
int cmd_wordlength(const Options& o) {
  Plan p = base_plan(o);
  WordlengthSpec spec;
  try {
    if (!o.bits.empty()) {
      spec.bits.clear();
      for (const std::string& b : parse_spec(o.bits)) {
        size_t used = 0;
        spec.bits.push_back(std::stoi(b, &used));
        if (used != b.size()) throw std::invalid_argument("--bits: '" + b + "' is not an integer");
      }
    }
    if (!o.particles.empty()) {
      size_t used = 0;
      spec.particles = std::stol(o.particles, &used);
      if (used != o.particles.size()) throw std::invalid_argument("--particles '" + o.particles + "' is not a number");
    }
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--study wordlength: ") + e.what());
  } catch (const std::out_of_range&) {
    throw BadInput("--study wordlength: --bits or --particles out of range");
  }
  if (o.steps > 0) spec.implosion_steps = spec.deposit_steps = o.steps;
  try {
    if (!o.scenarios.empty()) spec.scenarios = parse_spec(o.scenarios);
    if (!o.stiffness.empty()) spec.stiffnesses = parse_spec(o.stiffness);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--study wordlength: ") + e.what());
  }
  spec.common_kn = o.kn;
  const std::string script = o.gnuplot_script.empty() ? std::string(DEMVP_SOURCE_DIR) + "/scripts/wordlength.gnuplot"
                                                      : o.gnuplot_script;
  try {
    return wordlength_study(p, spec, jobs_of(o), progress_of(o), o.quiet, script);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  } catch (const demvp::ConfigError& e) {
    throw BadInput(e.what());
  }
}

// --study design (platform/explore/explore_design.cpp, docs/results.md "The best design that fits").
int cmd_design(const Options& o) {
  Options oo = o;
  if (oo.config.empty()) oo.config = std::string(DEMVP_SOURCE_DIR) + "/configs/benchmark.ini";
  DesignSpec spec;
  try {
    if (!o.part.empty()) spec.part = o.part;
    for (const std::string& g : o.grid) set_design_grid(spec, g);
    if (!o.particles.empty()) {
      size_t used = 0;
      spec.particles = std::stol(o.particles, &used);
      if (used != o.particles.size()) throw std::invalid_argument("--particles '" + o.particles + "' is not a number");
    }
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--study design: ") + e.what());
  } catch (const std::out_of_range&) {
    throw BadInput("--study design: --particles out of range");
  }
  if (o.steps > 0) spec.steps = o.steps;
  oo.steps = 0;  // the study sets run.steps itself
  Plan p = base_plan(oo);
  const std::string script = o.gnuplot_script.empty() ? std::string(DEMVP_SOURCE_DIR) + "/scripts/design.gnuplot"
                                                      : o.gnuplot_script;
  try {
    return design_study(p, spec, jobs_of(o), progress_of(o), o.quiet, script);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--study design: ") + e.what());
  } catch (const demvp::ConfigError& e) {
    throw BadInput(e.what());
  }
}

// --study slots (platform/explore/explore_slots.cpp, docs/results.md "Contact slots"): --slots, --bits,
// --scenarios; --particles and --steps scale both scenarios.
int cmd_slots(const Options& o) {
  Plan p = base_plan(o);
  SlotsSpec spec;
  auto ints = [](const std::string& opt, const std::string& text) {
    std::vector<int> v;
    for (const std::string& b : parse_spec(text)) {
      size_t used = 0;
      v.push_back(std::stoi(b, &used));
      if (used != b.size()) throw std::invalid_argument(opt + ": '" + b + "' is not an integer");
    }
    return v;
  };
  try {
    if (!o.slots.empty()) spec.slots = ints("--slots", o.slots);
    if (!o.bits.empty()) spec.bits = ints("--bits", o.bits);
    if (!o.scenarios.empty()) spec.scenarios = parse_spec(o.scenarios);
    if (!o.particles.empty()) {
      size_t used = 0;
      spec.implosion_particles = spec.deposit_particles = std::stol(o.particles, &used);
      if (used != o.particles.size()) throw std::invalid_argument("--particles '" + o.particles + "' is not a number");
    }
    if (o.steps > 0) spec.implosion_steps = spec.deposit_steps = o.steps;
    const std::string script = o.gnuplot_script.empty() ? std::string(DEMVP_SOURCE_DIR) + "/scripts/slots.gnuplot"
                                                        : o.gnuplot_script;
    return slots_study(p, spec, jobs_of(o), progress_of(o), o.quiet, script);
  } catch (const std::invalid_argument& e) {
    throw BadInput(std::string("--study slots: ") + e.what());
  } catch (const std::out_of_range&) {
    throw BadInput("--study slots: --slots, --bits or --particles out of range");
  } catch (const demvp::ConfigError& e) {
    throw BadInput(std::string("--study slots: ") + e.what());
  }
}

// The CCU study's grid (Fig. 9): 1 .. kFig9Ccus contact check units, columns of M = 25 .. 250
// particles, kFig9Columns columns, each kLatticeColumns implosion lattice columns wide.
constexpr int kFig9Ccus = 8, kFig9Columns = 16, kLatticeColumns = 5;
// Both pair counts of the contact check (section 4.3.2), each a row block of the plan.
const char* const kPairModes[2] = {"ordered", "unordered"};

// The configuration the CCU study starts from: its file with the global overrides.
demvp::Config ccu_base(const Plan& p) {
  demvp::Config base;
  try {
    if (!p.config.empty()) base = demvp::load_config_file(p.config);
    for (const auto& [k, v] : p.sets) demvp::apply_override(base, k + "=" + v);
  } catch (const demvp::ConfigError& e) {
    throw BadInput(e.what());
  }
  return base;
}

// The point of M particles per column, one pair mode and n CCUs.
Point ccu_point(int m, const char* mode, int n, const std::string& steps) {
  Point pt;
  pt.shown = {{"M", std::to_string(m)}, {"fpga.cc_pairs", mode}, {"fpga.ccus", std::to_string(n)}};
  // Implosion lattice of M/5 rows (spacing 1.01 d, height M/5 x 1.01 + 0.5 d): the host's layout
  // puts whole lattice columns into a column up to fpga.col_target = M, so every column is five
  // lattice columns wide and holds exactly M; 16 columns; thresholds at M and 0 (no boundary
  // moves), block RAM above M.
  char height[32];
  std::snprintf(height, sizeof height, "%.2f", (m / kLatticeColumns) * 1.01 + 0.5);
  pt.sets = {{"scenario.kind", "implosion"},
             {"scenario.height", height},
             {"scenario.spacing", "1.01"},
             {"scenario.particles", std::to_string(kFig9Columns * m)},
             {"fpga.bram_capacity", "256"},
             {"fpga.col_low", "0"},
             {"fpga.col_target", std::to_string(m)},
             {"fpga.col_high", std::to_string(m)},
             {"fpga.ccus", std::to_string(n)},
             {"fpga.cc_pairs", mode},
             {"run.steps", steps}};
  pt.id = point_id(pt.shown);
  return pt;
}

// Fig. 9's rows from the runs: per M, each CCU count's contact check time per column in both
// pair modes, the movement and interface time and the balanced count in the configured mode.
std::vector<Fig9Row> fig9_rows(const Plan& p, const std::vector<PointResult>& res, size_t configured) {
  std::vector<Fig9Row> rows;
  const demvp::Config base = plan_config(p);
  for (size_t i = 0; i < p.points.size(); i += 2 * kFig9Ccus) {
    Fig9Row r;
    r.m = std::atoi(p.points[i].shown[0].second.c_str());
    double mi = 0;
    for (size_t mode = 0; mode < 2; ++mode)
      for (int n = 0; n < kFig9Ccus; ++n) {
        const size_t at = i + mode * kFig9Ccus + static_cast<size_t>(n);
        const Json& rep = res[at].report;
        const demvp::Config cfg = point_config(base, p, p.points[at]);
        const double k = per_column(rep, cfg);
        (mode == 0 ? r.cc_ordered_s : r.cc_unordered_s).push_back(ccu_busy(rep, cfg) / k);
        if (mode != configured) continue;
        mi += (busy(rep, "movement_update_unit") + busy(rep, "interface_unit") / 2) / k;
        r.population = num(rep, "particles") / num(rep, "columns");
      }
    r.cc_s = configured == 0 ? r.cc_ordered_s : r.cc_unordered_s;
    r.mi_s = mi / kFig9Ccus;
    r.balanced = balanced_ccus(r.cc_s, r.mi_s);
    rows.push_back(r);
  }
  return rows;
}

// --study ccu (Fig. 9, docs/exploration.md): the contact check units' time against the movement
// and interface units' over the column population.
int cmd_ccu(const Options& o) {
  Plan p = base_plan(o);
  const std::string steps = o.steps > 0 ? std::to_string(o.steps) : "3";
  // Both pair counts are run; the configured one (the configuration's fpga.cc_pairs after --set)
  // gives the ccN_us curves and the balanced count.
  const size_t configured = ccu_base(p).fpga.cc_pairs == demvp::CcPairs::ordered ? 0 : 1;
  p.keys = {"M", "fpga.cc_pairs", "fpga.ccus"};
  for (int m = 25; m <= 250; m += 25)
    for (const char* mode : kPairModes)
      for (int n = 1; n <= kFig9Ccus; ++n) p.points.push_back(ccu_point(m, mode, n, steps));
  write_plan(p);
  std::vector<PointResult> res;
  const RunCounts c = run_plan(p, jobs_of(o), progress_of(o), res);
  const int rc = finish(p, res, c, o.quiet);
  if (rc != 0) return rc;
  const std::vector<Fig9Row> rows = fig9_rows(p, res, configured);
  const fs::path csv = p.out / "fig9.csv";
  write_study_file(csv, fig9_csv(rows));
  if (!o.quiet) print_fig9(rows);
  plot_fig9(o, p.out, kFig9Ccus);
  if (!o.quiet) std::printf("dem_explore: %s, %s, %s\n", csv.c_str(), (p.out / "fig9.png").c_str(),
                            (p.out / "fig9.svg").c_str());
  return 0;
}

int cmd_study(const Options& o) {
  if (o.study == "wordlength") return cmd_wordlength(o);
  if (o.study == "design") return cmd_design(o);
  if (o.study == "slots") return cmd_slots(o);
  if (o.study != "ccu")
    throw BadInput("--study '" + o.study + "': the studies are 'ccu', 'wordlength', 'slots' and 'design'");
  return cmd_ccu(o);
}

// --reproduce section5 (platform/explore/explore_reproduce.cpp, docs/results.md): the benchmark at the
// paper's particle counts (or --particles), one board with the software reference and two boards.
int cmd_reproduce(const Options& o) {
  if (o.reproduce != "section5") throw BadInput("--reproduce '" + o.reproduce + "': the only one is 'section5'");
  Options oo = o;
  if (oo.config.empty()) oo.config = std::string(DEMVP_SOURCE_DIR) + "/configs/benchmark.ini";
  if (oo.steps <= 0) oo.steps = 1000;
  Plan p = base_plan(oo);
  std::vector<long> particles;
  try {
    particles = o.particles.empty() ? section5_particles() : parse_particle_list(o.particles);
  } catch (const std::invalid_argument& e) {
    throw BadInput(e.what());
  }
  p.keys = {"scenario.particles", "platform.boards"};
  p.points = section5_points(particles);
  write_plan(p);
  std::vector<PointResult> res;
  const RunCounts c = run_plan(p, jobs_of(o), progress_of(o), res);
  const int rc = finish(p, res, c, o.quiet);
  if (rc != 0) return rc;
  const std::vector<Section5Row> rows = section5_rows(p.points, res);
  auto put = [](const fs::path& f, const std::string& t) { demvp::io::write_file_atomic(f.string(), t); };
  const std::string md = section5_markdown(rows, oo.steps, o.command);
  put(p.out / "table.md", md);
  put(p.out / "table.csv", section5_csv(rows));
  const std::string script = o.gnuplot_script.empty() ? std::string(DEMVP_SOURCE_DIR) + "/scripts/section5.gnuplot"
                                                      : o.gnuplot_script;
  if (!fs::is_regular_file(script)) {
    std::fprintf(stderr, "dem_explore: warning: gnuplot script '%s' not found; no plot\n", script.c_str());
  } else {
    const std::string vars = "csv='" + (p.out / "table.csv").string() + "'; png='" +
                             (p.out / "section5.png").string() + "'; svg='" + (p.out / "section5.svg").string() +
                             "'; steps=" + std::to_string(oo.steps);
    const int g = run_command({"gnuplot", "-e", vars, script}, (p.out / "gnuplot.out").string(),
                              (p.out / "gnuplot.err").string());
    if (g != 0)
      std::fprintf(stderr, "dem_explore: warning: gnuplot failed (exit code %d, see %s); no plot\n", g,
                   (p.out / "gnuplot.err").c_str());
  }
  if (!o.quiet) std::printf("%sdem_explore: %s, %s, %s\n", md.c_str(), (p.out / "table.md").c_str(),
                            (p.out / "table.csv").c_str(), (p.out / "section5.png").c_str());
  return 0;
}

int cmd_balance_table(const Options& o) {
  std::vector<Fig9Row> rows;
  std::string err;
  if (!read_fig9_csv(o.balance_table, rows, err)) throw BadInput(err);
  for (const Fig9Row& r : rows) std::printf("M=%d balanced_ccus=%d\n", r.m, r.balanced);
  return 0;
}

int cmd_binding(const Options& o) {
  Options oo = o;
  bool temp = false;
  if (oo.out.empty()) {
    char tmpl[] = "/tmp/dem_explore_binding.XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("cannot create a temporary directory");
    oo.out = tmpl;
    temp = true;
  }
  Plan p = base_plan(oo);
  if (o.max_ccus < 1 || o.max_ccus > 64) throw BadInput("--max-ccus must be 1..64");
  // The configured CCU count: the setting of the plan's configuration (its file and --set).
  int configured = 0;
  try {
    const demvp::Config cfg = point_config(plan_config(p), p, Point{});
    demvp::validate(cfg);
    configured = cfg.fpga.ccus;
  } catch (const demvp::ConfigError& e) {
    throw BadInput(std::string("the configuration does not load: ") + e.what());
  }
  fs::create_directories(p.out);
  p.keys = {"fpga.ccus"};
  p.points = cross_product({{"fpga.ccus", parse_spec("1.." + std::to_string(o.max_ccus))}});
  write_plan(p);
  std::vector<PointResult> res;
  const RunCounts c = run_plan(p, jobs_of(o), progress_of(o), res);
  int rc = finish(p, res, c, true);
  if (rc != 0) return rc;
  std::vector<double> t;
  for (const PointResult& r : res) t.push_back(num(r.report, "time_per_step_s"));
  const int knee = knee_ccus(t, 0.01);
  std::printf("ccus  time_per_step_s  binding_unit\n");
  for (size_t i = 0; i < res.size(); ++i)
    std::printf("%4zu  %15.6g  %s%s\n", i + 1, t[i], text(res[i].report, "binding_unit").c_str(),
                static_cast<int>(i + 1) == configured ? "   <- configured" : "");
  if (configured >= 1 && configured <= o.max_ccus)
    std::printf("binding unit at fpga.ccus=%d: %s\n", configured,
                text(res[static_cast<size_t>(configured - 1)].report, "binding_unit").c_str());
  std::printf("knee: %d CCUs (more units shorten a step by less than 1 %%; at %d CCUs the %s binds)\n", knee, knee,
              text(res[static_cast<size_t>(knee - 1)].report, "binding_unit").c_str());
  if (temp) {
    std::error_code ec;
    fs::remove_all(p.out, ec);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  demvp::io::ignore_sigpipe();
  Options o;
  const demvp::cli::Program program{
      "dem_explore",
      "--config FILE --out DIR [--sweep SECTION.KEY=SPEC]... [--set SECTION.KEY=VALUE]... [OPTION]...\n"
      "       dem_explore --study ccu|wordlength|slots|design --out DIR [OPTION]...\n"
      "       dem_explore --reproduce section5 --out DIR [--particles LIST]\n"
      "       dem_explore --collect DIR\n"
      "       dem_explore --out DIR --run-point ID [--threads N]   (what --emit-jobs lines run)",
      "Architecture exploration over dem_platform runs (docs/exploration.md): parameter sweeps run in\n"
      "parallel subprocesses (resumable; every point's configuration checked before any runs), job\n"
      "lists for GNU parallel or Slurm and their collection, the contact-check-unit, word-length,\n"
      "slot and design studies, and the section-5 reproduction (docs/results.md).",
      {"dem_explore --config configs/small.ini --sweep fpga.ccus=1..4 --steps 3 --out sweep",
       "dem_explore --config configs/small.ini --sweep fpga.ccus=1,2 --emit-jobs jobs.txt --out sweep",
       "dem_explore --collect sweep",
       "dem_explore --reproduce section5 --out section5"},
      {{1, "a run-time failure, or a point that failed (results.csv says which)"},
       {-1, "stopped by signal N: run the same command again to resume"}}};
  po::options_description desc("options");
  desc.add_options()
      ("config", po::value(&o.config), "initialisation file (INI) of every point")
      ("sweep", po::value(&o.sweeps)->composing(), "section.key=SPEC, SPEC a..b, a..b:step or v1,v2,... (repeatable)")
      ("set", po::value(&o.sets)->composing(), "override section.key=value in every point (repeatable)")
      ("out", po::value(&o.out), "output directory (points/<id>/report.json, results.csv, results.json)")
      ("jobs,j", demvp::io::integer_value(&o.jobs, 1, 4096, "--jobs"), "parallel simulations (default: the cores / --threads)")
      ("threads", demvp::io::integer_value(&o.threads, 1, 256, "--threads"), "dem_platform --threads of each simulation (default 1: --jobs "
                                          "simulations use --jobs cores; 1 .. 256)")
      ("steps", demvp::io::integer_value(&o.steps, 1, 1000000000, "--steps"), "shorthand for --set run.steps=N")
      ("emit-jobs", po::value(&o.emit_jobs), "write one shell command per point to this file instead of running")
      ("run-point", po::value(&o.run_point), "run the point of this id of --out's sweep.json as the built-in "
                                             "runner does (continued from its checkpoint): what --emit-jobs lines call")
      ("collect", po::value(&o.collect), "merge the reports of DIR (after --emit-jobs) into results.csv/json")
      ("study", po::value(&o.study), "'ccu': the contact-check-unit study (Fig. 9); 'wordlength': accuracy and cost "
                                     "against fpga.word_bits (docs/results.md); 'slots': accuracy and cost against fpga.slots "
                                     "and fpga.slot_policy; 'design': the fastest design that fits a part (--part, --grid); into --out")
      ("part", po::value(&o.part), "--study design: the FPGA, XCV2000E (default) or XCVU9P "
                                   "(sc_models/resources/resources.hpp)")
      ("grid", po::value(&o.grid)->composing(), "--study design: NAME=LIST replaces one dimension of the grid "
                                                "(ccus, fast, slow, capacity, word, schedule, pairs; docs/exploration.md)")
      ("bits", po::value(&o.bits), "--study wordlength: word lengths, A..B or a list (default 12..24); "
                                   "--study slots: (default 16,24)")
      ("slots", po::value(&o.slots), "--study slots: fpga.slots values (default 6,7,8,10), each with "
                                     "fpga.slot_policy = first and nearest")
      ("scenarios", po::value(&o.scenarios), "--study wordlength: implosion,deposit (default both)")
      ("stiffness", po::value(&o.stiffness), "--study wordlength: limit,common (default both)")
      ("kn", demvp::io::real_value(&o.kn, 1e-12, 1e15, "--kn"), "--study wordlength: the common stiffness in N/m (default: the 16-bit limit)")
      ("binding", po::bool_switch(&o.binding), "which unit binds, and the CCU count past which more units stop helping")
      ("max-ccus", demvp::io::integer_value(&o.max_ccus, 1, 64, "--max-ccus"), "--binding: largest CCU count tried (default 16)")
      ("balance-table", po::value(&o.balance_table), "balanced CCU counts from a fig9.csv-style table")
      ("reproduce", po::value(&o.reproduce), "'section5': the paper's benchmark at 50,000..200,000 particles, 1 and 2 boards, into --out (table.md, table.csv, section5.png/svg)")
      ("particles", po::value(&o.particles), "--reproduce: comma-separated particle counts instead of the paper's 50000..200000; "
       "--study wordlength: discs per run (default 500); --study design: particles of the workload (default 10000)")
      ("platform", po::value(&o.platform), "dem_platform to run (default: next to dem_explore)")
      ("gnuplot-script", po::value(&o.gnuplot_script), "the Fig. 9 gnuplot script (default scripts/fig9.gnuplot)")
      ("quiet,q", po::bool_switch(&o.quiet), "no progress or summary");
  return demvp::cli::run(program, desc, argc, argv, [&](const po::variables_map&) {
    if (o.jobs < 0) throw BadInput("--jobs must be positive");
    if (o.threads < 1 || o.threads > 256)
      throw BadInput("--threads " + std::to_string(o.threads) + ": allowed: 1 .. 256");
    if ((!o.part.empty() || !o.grid.empty()) && o.study != "design")
      throw BadInput("--part and --grid belong to --study design");
    check_paths(o);
    if (!o.collect.empty()) return cmd_collect(o);
    if (!o.run_point.empty()) return cmd_run_point(o);
    if (!o.balance_table.empty()) return cmd_balance_table(o);
    if (!o.study.empty()) return cmd_study(o);
    if (!o.reproduce.empty()) {
      o.command = "dem_explore";
      for (int i = 1; i < argc; ++i) o.command += " " + shell_quote(argv[i]);
      return cmd_reproduce(o);
    }
    if (o.binding) return cmd_binding(o);
    return cmd_sweep(o);
  });
}
