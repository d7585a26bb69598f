#include "explore/explore_design.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "common/physics.hpp"
#include "config/config.hpp"
#include "explore/explore_wordlength.hpp"
#include "resources/resources.hpp"

namespace demvp::explore {

namespace {

// A CSV field without separators: commas and line breaks of a message become ';' and ' '.
std::string plain(std::string s) {
  for (char& c : s) {
    if (c == ',') c = ';';
    if (c == '\n' || c == '\r' || c == '"') c = ' ';
  }
  return s;
}

std::string part_names() {
  std::string s;
  for (const resources::Device& d : resources::parts()) s += (s.empty() ? "" : ", ") + d.name;
  return s;
}

int to_int(const std::string& name, const std::string& v, int lo, int hi) {
  size_t used = 0;
  long x = 0;
  try {
    x = std::stol(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty() || x < lo || x > hi)
    throw std::invalid_argument("--grid " + name + ": '" + v + "': allowed: integers " + std::to_string(lo) + " .. " +
                                std::to_string(hi));
  return static_cast<int>(x);
}

double to_fraction(const std::string& name, const std::string& v) {
  size_t used = 0;
  double x = 0;
  try {
    x = std::stod(v, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != v.size() || v.empty() || !(x > 0) || x > 1)
    throw std::invalid_argument("--grid " + name + ": '" + v +
                                "': allowed: fractions of the part's clock limit in (0, 1], e.g. 0.5,1");
  return x;
}

// One grid point: its parameters, cost and (when run) its index in the plan.
struct Cell {
  // The point's FPGA settings (fpga.ccus, the clocks, fpga.bram_capacity, fpga.word_bits,
  // fpga.schedule, fpga.cc_pairs; set through the key table), what it is priced and run with.
  Config settings;
  double fast_limit_hz = 0, slow_limit_hz = 0;
  bool paper = false;
  resources::Estimate est;
  long plan_index = -1;  // into p.points; -1: not run
  std::string note;      // why not run, or the failure
  std::string status;    // ok, failed, not_run
  double tps_us = NAN;
  std::string binding;
  double lost = NAN, overflows = NAN;
  bool pareto = false, fastest = false;
};

bool is_paper(const Cell& c) {
  const FpgaConfig& f = c.settings.fpga;
  return f.ccus == 4 && f.fast_clock_hz == 30e6 && f.slow_clock_hz == 7.5e6 && f.bram_capacity == 128 &&
         f.word_bits == 16 && f.schedule == Schedule::paper && f.cc_pairs == CcPairs::ordered;
}

std::string value(const Cell& c, const char* key) { return key_value(c.settings, key); }

const char* kHeader =
    "point,paper,ccus,fast_clock_hz,slow_clock_hz,bram_capacity,word_bits,schedule,cc_pairs,slices,brams,"
    "bram_bits,fits,status,time_per_step_s,binding_unit,lost_particles,slot_overflows,pareto,fastest,"
    "fast_clock_limit_hz,slow_clock_limit_hz,note\n";

std::string row(size_t k, const Cell& c, const resources::Device& dev) {
  std::ostringstream o;
  const FpgaConfig& f = c.settings.fpga;
  o << k + 1 << "," << (c.paper ? 1 : 0) << "," << f.ccus << ","
    << csv_number(f.fast_clock_hz, "%.0f") << "," << csv_number(f.slow_clock_hz, "%.0f") << ","
    << f.bram_capacity << "," << f.word_bits << "," << value(c, "fpga.schedule") << ","
    << value(c, "fpga.cc_pairs") << "," << c.est.slices << "," << c.est.brams << ","
    << c.est.brams * dev.bram_bits << "," << (c.est.fits ? 1 : 0) << "," << c.status << ","
    << csv_number(c.tps_us * 1e-6, "%.10g") << "," << c.binding << "," << csv_number(c.lost, "%.0f")
    << "," << csv_number(c.overflows, "%.0f") << "," << (c.pareto ? 1 : 0) << ","
    << (c.fastest ? 1 : 0) << "," << csv_number(std::floor(c.fast_limit_hz + 1e-6), "%.0f") << ","
    << csv_number(std::floor(c.slow_limit_hz + 1e-6), "%.0f") << "," << plain(c.note) << "\n";
  return o.str();
}

std::string describe(const Cell& c) {
  std::ostringstream o;
  const FpgaConfig& f = c.settings.fpga;
  o << "fpga.ccus=" << f.ccus << " fpga.fast_clock_hz=" << csv_number(f.fast_clock_hz, "%.0f")
    << " fpga.slow_clock_hz=" << csv_number(f.slow_clock_hz, "%.0f")
    << " fpga.bram_capacity=" << f.bram_capacity << " fpga.word_bits=" << f.word_bits
    << " fpga.schedule=" << value(c, "fpga.schedule")
    << " fpga.cc_pairs=" << value(c, "fpga.cc_pairs");
  return o.str();
}

}  // namespace

std::string design_grid_help() {
  return "ccus (fpga.ccus, 1 .. 64), fast and slow (fpga.fast_clock_hz, fpga.slow_clock_hz as fractions in "
         "(0, 1] of the part's limit at the point's word length), capacity (fpga.bram_capacity, 1 .. 4096 "
         "particles), word (fpga.word_bits, 12 .. 24), schedule (paper, dataflow), pairs (ordered, unordered)";
}

void set_design_grid(DesignSpec& spec, const std::string& arg) {
  const size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw std::invalid_argument("--grid '" + arg + "': must be NAME=LIST; the names: " + design_grid_help());
  const std::string name = arg.substr(0, eq);
  const std::vector<std::string> v = parse_spec(arg.substr(eq + 1));
  if (v.empty()) throw std::invalid_argument("--grid " + name + ": no value");
  if (name == "ccus") {
    spec.ccus.clear();
    for (const std::string& x : v) spec.ccus.push_back(to_int(name, x, 1, 64));
  } else if (name == "fast" || name == "slow") {
    std::vector<double>& d = name == "fast" ? spec.fast : spec.slow;
    d.clear();
    for (const std::string& x : v) d.push_back(to_fraction(name, x));
  } else if (name == "capacity") {
    spec.capacity.clear();
    for (const std::string& x : v) spec.capacity.push_back(to_int(name, x, 1, 4096));
  } else if (name == "word") {
    spec.word.clear();
    // 12 .. 24: the word-length study's range (platform/explore/explore_wordlength.cpp).
    for (const std::string& x : v) spec.word.push_back(to_int(name, x, 12, 24));
  } else if (name == "schedule" || name == "pairs") {
    const std::string a = name == "schedule" ? "paper" : "ordered", b = name == "schedule" ? "dataflow" : "unordered";
    std::vector<std::string>& d = name == "schedule" ? spec.schedule : spec.pairs;
    d.clear();
    for (const std::string& x : v) {
      if (x != a && x != b) throw std::invalid_argument("--grid " + name + ": '" + x + "': allowed: " + a + ", " + b);
      d.push_back(x);
    }
  } else {
    throw std::invalid_argument("--grid '" + name + "': unknown; the names: " + design_grid_help());
  }
}

namespace {

// The part the study prices against, after the workload's size is checked.
resources::Device design_part(const DesignSpec& spec) {
  resources::Device dev;
  if (!resources::find_part(spec.part, dev))
    throw std::invalid_argument("--part '" + spec.part + "': unknown; allowed: " + part_names() +
                                " (sc_models/resources/resources.hpp)");
  if (spec.particles < 100 || spec.particles > 10000000)
    throw std::invalid_argument("--particles " + std::to_string(spec.particles) + ": allowed: 100 .. 10000000");
  if (spec.steps < 1) throw std::invalid_argument("--steps " + std::to_string(spec.steps) + ": allowed: at least 1");
  return dev;
}

// The workload's size: every point sets it, before its own keys.
KeyValues workload_size(const DesignSpec& spec) {
  return {{"scenario.particles", std::to_string(spec.particles)}, {"run.steps", std::to_string(spec.steps)}};
}

// The workload: the configuration with the global overrides and the study's size.
Config design_base(const Plan& p, const KeyValues& size) {
  Config base;
  if (!p.config.empty()) base = load_config_file(p.config);
  for (const auto& [k, v] : p.sets) apply_override(base, k + "=" + v);
  for (const auto& [k, v] : size) apply_override(base, k + "=" + v);
  return base;
}

// physics.kn for every point: physics.kn = max is the word's own limit; every word runs the
// 16-bit one (the paper's design point), so that all points simulate the same material with the
// same time step. Empty when the configuration names a stiffness.
std::string common_kn_text(const Config& base) {
  if (!base.physics.kn_is_max) return "";
  Config c16 = base;
  for (const auto& [k, v] : word_formats(16)) apply_override(c16, k + "=" + v);
  return csv_number(max_stiffness(c16), "%.17g");
}

// The grid point of word w, capacity cap, n CCUs, a schedule and pair count, with the clocks at
// the fractions ff, sf of the part's limits at w.
Cell make_cell(const resources::Device& dev, int w, int cap, int n, const std::string& sch, const std::string& pr,
               double ff, double sf) {
  Cell c;
  const char* where = "dem_explore --study design";
  set_key(c.settings, "fpga.word_bits", std::to_string(w), where);
  set_key(c.settings, "fpga.bram_capacity", std::to_string(cap), where);
  set_key(c.settings, "fpga.ccus", std::to_string(n), where);
  set_key(c.settings, "fpga.schedule", sch, where);
  set_key(c.settings, "fpga.cc_pairs", pr, where);
  c.fast_limit_hz = resources::clock_limit_hz(dev.fast_clock_max_hz, w);
  c.slow_limit_hz = resources::clock_limit_hz(dev.slow_clock_max_hz, w);
  // Whole hertz, rounded down so that a point at the limit does not exceed it.
  c.settings.fpga.fast_clock_hz = std::floor(c.fast_limit_hz * ff + 1e-6);
  c.settings.fpga.slow_clock_hz = std::floor(c.slow_limit_hz * sf + 1e-6);
  return c;
}

// The grid's points in grid order, the paper's design marked (or appended).
std::vector<Cell> grid_cells(const DesignSpec& spec, const resources::Device& dev) {
  std::vector<Cell> cells;
  for (const int w : spec.word)
    for (const int cap : spec.capacity)
      for (const int n : spec.ccus)
        for (const std::string& sch : spec.schedule)
          for (const std::string& pr : spec.pairs)
            for (const double ff : spec.fast)
              for (const double sf : spec.slow) cells.push_back(make_cell(dev, w, cap, n, sch, pr, ff, sf));
  bool have_paper = false;
  for (Cell& c : cells) have_paper |= (c.paper = is_paper(c));
  // The paper's design (section 5: 4 CCUs, 30 / 7.5 MHz, 128-particle columns, 16 bits, its
  // schedule and N^2 pairs) is always a point, appended when the grid does not hold it.
  if (!have_paper && resources::clock_limit_hz(dev.fast_clock_max_hz, 16) >= 30e6 &&
      resources::clock_limit_hz(dev.slow_clock_max_hz, 16) >= 7.5e6) {
    cells.push_back(make_cell(dev, 16, 128, 4, "paper", "ordered",
                              30e6 / resources::clock_limit_hz(dev.fast_clock_max_hz, 16),
                              7.5e6 / resources::clock_limit_hz(dev.slow_clock_max_hz, 16)));
    cells.back().settings.fpga.fast_clock_hz = 30e6;
    cells.back().settings.fpga.slow_clock_hz = 7.5e6;
    cells.back().paper = true;
  }
  if (cells.size() > kMaxSweepPoints) throw std::invalid_argument("--grid: more than 100000 points");
  return cells;
}

// The grid points not run, and why.
struct Pruned {
  int misfit = 0, misfit_slices = 0, misfit_brams = 0, invalid = 0;
};

// The resource model's design of ccus contact check units at word w with columns of cap particles.
resources::Design grid_design(int ccus, int w, int cap) {
  resources::Design d;
  d.fpga.ccus = ccus;
  d.fpga.word_bits = w;
  d.fpga.bram_capacity = cap;
  for (const auto& [k, v] : word_formats(w))
    if (k == "fpga.lut_bits") d.fpga.lut_bits = std::stoi(v);
  return d;
}

// Prices c with the resource model; a point that does not fit is marked not run, with why.
bool fits_part(Cell& c, const resources::Device& dev, Pruned& pruned) {
  const FpgaConfig& f = c.settings.fpga;
  c.est = resources::estimate(grid_design(f.ccus, f.word_bits, f.bram_capacity), dev);
  if (c.est.fits) return true;
  c.status = "not_run";
  std::string why;
  if (c.est.slices > dev.slices) {
    why = std::to_string(c.est.slices) + " slices > " + std::to_string(dev.slices);
    ++pruned.misfit_slices;
  }
  if (c.est.brams > dev.brams) {
    why += (why.empty() ? "" : " and ") + std::to_string(c.est.brams) + " block RAMs > " + std::to_string(dev.brams);
    ++pruned.misfit_brams;
  }
  c.note = "does not fit the " + dev.name + ": " + why;
  ++pruned.misfit;
  return false;
}

// The plan's point of a cell: the workload's size, the word's formats, the common stiffness and
// the cell's keys.
Point cell_point(const Cell& c, const KeyValues& size, const std::string& kn_text) {
  Point pt;
  const FpgaConfig& f = c.settings.fpga;
  pt.shown = {{"fpga.word_bits", std::to_string(f.word_bits)},
              {"fpga.bram_capacity", std::to_string(f.bram_capacity)},
              {"fpga.ccus", std::to_string(f.ccus)},
              {"fpga.schedule", value(c, "fpga.schedule")},
              {"fpga.cc_pairs", value(c, "fpga.cc_pairs")},
              {"fpga.fast_clock_hz", csv_number(f.fast_clock_hz, "%.0f")},
              {"fpga.slow_clock_hz", csv_number(f.slow_clock_hz, "%.0f")}};
  pt.sets = size;
  for (const auto& kv : word_formats(f.word_bits)) pt.sets.push_back(kv);
  if (!kn_text.empty()) pt.sets.emplace_back("physics.kn", kn_text);
  for (const auto& kv : pt.shown)
    if (kv.first != "fpga.word_bits") pt.sets.push_back(kv);
  pt.id = point_id(pt.shown);
  return pt;
}

// Pruning: the resource model first (a point that does not fit is not run), then the
// configuration's own checks; the points left make the plan.
Pruned plan_cells(Plan& p, std::vector<Cell>& cells, const Config& base, const KeyValues& size,
                  const std::string& kn_text, const resources::Device& dev) {
  p.keys = {"fpga.word_bits", "fpga.bram_capacity", "fpga.ccus", "fpga.schedule", "fpga.cc_pairs",
            "fpga.fast_clock_hz", "fpga.slow_clock_hz"};
  p.points.clear();
  Pruned pruned;
  for (Cell& c : cells) {
    if (!fits_part(c, dev, pruned)) continue;
    const Point pt = cell_point(c, size, kn_text);
    Config cfg = base;
    try {
      for (const auto& [k, v] : pt.sets) apply_override(cfg, k + "=" + v);
      validate(cfg);
    } catch (const ConfigError& e) {
      c.status = "not_run";
      c.note = std::string("invalid configuration: ") + e.what();
      ++pruned.invalid;
      continue;
    }
    c.plan_index = static_cast<long>(p.points.size());
    p.points.push_back(pt);
  }
  return pruned;
}

// Time per step: the simulated time of each run, from its report.
void read_cells(std::vector<Cell>& cells, const std::vector<PointResult>& res) {
  for (Cell& c : cells) {
    if (c.plan_index < 0) continue;
    const PointResult& r = res[static_cast<size_t>(c.plan_index)];
    if (r.status != "ok") {
      c.status = "failed";
      c.note = "exit code " + std::to_string(r.exit_code) + ": " + r.error;
      continue;
    }
    c.status = "ok";
    c.tps_us = demvp::num(r.report, "time_per_step_s") * 1e6;
    c.binding = demvp::text(r.report, "binding_unit");
    c.lost = demvp::num(r.report, "lost_particles");
    c.overflows = demvp::num(r.report, "slot_overflows");
  }
}

// The Pareto front of time per step against slices: the points no other run point beats in one
// and equals or beats in the other. Points equal in both are one design for the front: the one
// with the fewest block-RAM bits represents them (then the first in grid order).
void mark_pareto(std::vector<Cell>& cells, const std::vector<size_t>& ok) {
  for (const size_t i : ok) {
    const Cell& a = cells[i];
    bool dominated = false;
    for (const size_t j : ok) {
      if (j == i) continue;
      const Cell& b = cells[j];
      const bool le = b.est.slices <= a.est.slices && b.tps_us <= a.tps_us;
      const bool lt = b.est.slices < a.est.slices || b.tps_us < a.tps_us;
      const bool tie_wins = b.est.slices == a.est.slices && b.tps_us == a.tps_us &&
                            (b.est.brams < a.est.brams || (b.est.brams == a.est.brams && j < i));
      if ((le && lt) || tie_wins) {
        dominated = true;
        break;
      }
    }
    cells[i].pareto = !dominated;
  }
}

// The fastest point that fits: the shortest time per step, then the fewest slices, block RAMs,
// then the first in grid order; -1 when none ran.
long fastest_cell(const std::vector<Cell>& cells, const std::vector<size_t>& ok) {
  long fastest = -1;
  for (const size_t i : ok) {
    if (fastest < 0) { fastest = static_cast<long>(i); continue; }
    const Cell& a = cells[i];
    const Cell& b = cells[static_cast<size_t>(fastest)];
    if (a.tps_us < b.tps_us || (a.tps_us == b.tps_us && (a.est.slices < b.est.slices ||
                                                         (a.est.slices == b.est.slices && a.est.brams < b.est.brams))))
      fastest = static_cast<long>(i);
  }
  return fastest;
}

// The cheapest point within 1 % of the fastest: the fewest slices, then block RAMs, then the
// shortest time, then the first in grid order; -1 when none ran.
long cheapest_cell(const std::vector<Cell>& cells, const std::vector<size_t>& ok, long fastest) {
  long cheapest = -1;
  for (const size_t i : ok) {
    const Cell& a = cells[i];
    if (!(a.tps_us <= 1.01 * cells[static_cast<size_t>(fastest)].tps_us)) continue;
    if (cheapest < 0) { cheapest = static_cast<long>(i); continue; }
    const Cell& b = cells[static_cast<size_t>(cheapest)];
    if (a.est.slices < b.est.slices ||
        (a.est.slices == b.est.slices &&
         (a.est.brams < b.est.brams || (a.est.brams == b.est.brams && a.tps_us < b.tps_us))))
      cheapest = static_cast<long>(i);
  }
  return cheapest;
}

// What the study found, for its summary.
struct Found {
  std::vector<size_t> ok;  // the points that ran, in grid order
  long fastest = -1, cheapest = -1, paper = -1;
  size_t front = 0;        // points on the Pareto front
};

// design.csv (every point) and design_pareto.csv (the front, by slices); returns the front's size.
size_t write_tables(const Plan& p, const std::vector<Cell>& cells, const resources::Device& dev) {
  std::string all = kHeader, front = kHeader;
  std::vector<size_t> fr;
  for (size_t i = 0; i < cells.size(); ++i) {
    all += row(i, cells[i], dev);
    if (cells[i].pareto) fr.push_back(i);
  }
  std::stable_sort(fr.begin(), fr.end(), [&](size_t a, size_t b) { return cells[a].est.slices < cells[b].est.slices; });
  for (const size_t i : fr) front += row(i, cells[i], dev);
  write_study_file(p.out / "design.csv", all);
  write_study_file(p.out / "design_pareto.csv", front);
  return fr.size();
}

// What the block RAM allows: the largest column capacity that fits at each word of the grid
// (the resource model alone; slices do not depend on the capacity).
std::string capacity_line(const DesignSpec& spec, const resources::Device& dev) {
  const int ccus = *std::min_element(spec.ccus.begin(), spec.ccus.end());
  std::ostringstream s;
  s << "largest fpga.bram_capacity that fits (resource model, " << ccus << " CCUs):";
  for (const int w : spec.word) {
    resources::Design d = grid_design(ccus, w, 0);
    int best = 0;
    for (int cap = 1; cap <= 4096; ++cap) {
      d.fpga.bram_capacity = cap;
      if (resources::estimate(d, dev).fits) best = cap;
    }
    s << " " << w << " bits: " << (best ? std::to_string(best) : std::string("none")) << (best == 4096 ? " (the key's maximum)" : "")
      << (w == spec.word.back() ? "\n" : ";");
  }
  return s.str();
}

// One named point of the summary: its keys and time, or why it has none.
std::string cell_line(const char* what, long i, const std::vector<Cell>& cells, const resources::Device& dev) {
  std::ostringstream s;
  if (i < 0) {
    s << what << ": none\n";
    return s.str();
  }
  const Cell& c = cells[static_cast<size_t>(i)];
  s << what << ": point " << i + 1 << ": " << describe(c) << ": ";
  if (c.status == "ok")
    s << csv_number(c.tps_us, "%.4f") << " us per step, " << c.est.slices << " slices, "
      << c.est.brams << " block RAMs (" << c.est.brams * dev.bram_bits << " bits), binding unit "
      << c.binding << ", " << csv_number(c.lost, "%.0f") << " particles lost\n";
  else
    s << c.status << " (" << c.note << ")\n";
  return s.str();
}

// design_summary.txt: the part, the workload, the counts, the capacities and the named points.
std::string summary(const Plan& p, const DesignSpec& spec, const resources::Device& dev, const std::vector<Cell>& cells,
                    const Found& f, const Pruned& pruned, const RunCounts& counts, int bad) {
  std::ostringstream s;
  s << "part: " << dev.name << " (" << dev.slices << " slices, " << dev.brams << " block RAMs of "
    << dev.bram_bits << " bits; clock limits at 16 bits " << csv_number(dev.fast_clock_max_hz / 1e6)
    << " / " << csv_number(dev.slow_clock_max_hz / 1e6) << " MHz, scaled by 16/word_bits)\n";
  s << "workload: " << (p.config.empty() ? std::string("the defaults") : p.config)
    << " with scenario.particles=" << spec.particles << " run.steps=" << spec.steps;
  for (const auto& [k, v] : p.sets) s << " " << k << "=" << v;
  s << "\n";
  s << "points: " << cells.size() << " in the grid; " << p.points.size() << " run (" << counts.run << " now, "
    << counts.skipped << " done before), " << f.ok.size() << " ok, " << bad << " failed; not run: " << pruned.misfit
    << " do not fit (" << pruned.misfit_slices << " over the slices, " << pruned.misfit_brams
    << " over the block RAM), " << pruned.invalid << " invalid configurations\n";
  s << capacity_line(spec, dev);
  s << "pareto front (time per step against slices): " << f.front << " points\n";
  s << cell_line("fastest that fits", f.fastest, cells, dev);
  s << cell_line("cheapest within 1 % of the fastest", f.cheapest, cells, dev);
  s << cell_line("the paper's design", f.paper, cells, dev);
  if (f.fastest >= 0 && f.paper >= 0 && cells[static_cast<size_t>(f.paper)].status == "ok")
    s << "speedup of the fastest over the paper's design: "
      << csv_number(cells[static_cast<size_t>(f.paper)].tps_us /
                        cells[static_cast<size_t>(f.fastest)].tps_us,
                    "%.3f")
      << "\n";
  return s.str();
}

// design.png / design.svg: the points and the front against the part's slices. Without a point
// that ran there is nothing to plot (a missing script is named all the same).
void plot_design(const Plan& p, const resources::Device& dev, const std::string& gnuplot_script, bool any_ok) {
  if (!any_ok && fs::is_regular_file(gnuplot_script)) return;
  const std::string vars = "csv='" + (p.out / "design.csv").string() + "'; pareto='" +
                           (p.out / "design_pareto.csv").string() + "'; png='" + (p.out / "design.png").string() +
                           "'; svg='" + (p.out / "design.svg").string() + "'; part='" + dev.name +
                           "'; slices_max=" + std::to_string(dev.slices);
  run_gnuplot(p.out, gnuplot_script, vars);
}

}  // namespace

int design_study(Plan p, const DesignSpec& spec, int jobs, bool progress, bool quiet,
                 const std::string& gnuplot_script) {
  const resources::Device dev = design_part(spec);
  const KeyValues size = workload_size(spec);
  const Config base = design_base(p, size);
  const std::string kn_text = common_kn_text(base);
  std::vector<Cell> cells = grid_cells(spec, dev);
  const Pruned pruned = plan_cells(p, cells, base, size, kn_text, dev);

  std::vector<PointResult> res;
  RunCounts counts;
  const int bad = run_study_plan(p, jobs, progress, /*quiet=*/true, res, counts);
  if (counts.signal) {
    std::fprintf(stderr, "dem_explore: stopped by signal %d; run the same command again to resume\n", counts.signal);
    return 128 + counts.signal;
  }

  read_cells(cells, res);
  Found f;
  for (size_t i = 0; i < cells.size(); ++i) {
    if (cells[i].status == "ok") f.ok.push_back(i);
    if (cells[i].paper) f.paper = static_cast<long>(i);
  }
  mark_pareto(cells, f.ok);
  f.fastest = fastest_cell(cells, f.ok);
  if (f.fastest >= 0) cells[static_cast<size_t>(f.fastest)].fastest = true;
  f.cheapest = cheapest_cell(cells, f.ok, f.fastest);
  f.front = write_tables(p, cells, dev);

  const std::string s = summary(p, spec, dev, cells, f, pruned, counts, bad);
  write_study_file(p.out / "design_summary.txt", s);
  if (!quiet) std::printf("%s", s.c_str());
  plot_design(p, dev, gnuplot_script, !f.ok.empty());
  if (!quiet)
    std::printf("dem_explore: %s, %s, %s, %s\n", (p.out / "design.csv").c_str(), (p.out / "design_pareto.csv").c_str(),
                (p.out / "design_summary.txt").c_str(), (p.out / "design.png").c_str());
  return bad ? 1 : 0;
}

}  // namespace demvp::explore
