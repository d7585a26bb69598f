#include "explore/explore_wordlength.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "common/physics.hpp"
#include "config/config.hpp"
#include "resources/resources.hpp"

namespace demvp::explore {

namespace {

std::string csv_quoted(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (const char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

Series read_series(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read the debugger CSV '" + path.string() + "'");
  std::string line;
  std::vector<std::string> head;
  if (!std::getline(f, line)) throw std::runtime_error(path.string() + ": empty");
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) head.push_back(c);
  }
  Series s;
  int ln = 1;
  while (std::getline(f, line)) {
    ++ln;
    std::stringstream ss(line);
    std::string c;
    size_t k = 0;
    while (std::getline(ss, c, ',') && k < head.size()) {
      char* end = nullptr;
      const double v = std::strtod(c.c_str(), &end);
      if (c.empty() || *end) throw std::runtime_error(path.string() + ":" + std::to_string(ln) + ": not a number");
      s.col[head[k++]].push_back(v);
    }
    if (k != head.size()) throw std::runtime_error(path.string() + ":" + std::to_string(ln) + ": short row");
  }
  if (s.rows() == 0) throw std::runtime_error(path.string() + ": no steps");
  return s;
}

// The bulk measures of one run, for the platform (prefix "hw_") or the float reference ("sw_"),
// defined in docs/results.md ("Word length"):
//   compression_step  the step of the smallest radius of gyration (first one if tied)
//   compression_depth 1 - (smallest radius of gyration) / (radius of gyration after step 1)
//   rebound_ke        kinetic energy after the last step / kinetic energy after step 1
//   pile_height_d     2 x (mean centre height after the last step) / d
Bulk bulk_of(const Series& s, const std::string& who, double d) {
  const std::vector<double>& step = s.at("step");
  const std::vector<double>& rg = s.at(who + "_gyration_radius_m");
  const std::vector<double>& ke = s.at(who + "_kinetic_energy_J");
  const std::vector<double>& cy = s.at(who + "_centroid_y_m");
  Bulk b;
  const size_t imin = static_cast<size_t>(std::min_element(rg.begin(), rg.end()) - rg.begin());
  b.compression_step = step[imin];
  b.compression_depth = rg.front() > 0 ? 1 - rg[imin] / rg.front() : 0;
  b.rebound_ke = ke.front() > 0 ? ke.back() / ke.front() : 0;
  b.pile_height_d = 2 * cy.back() / d;
  return b;
}

double rel(double hw, double sw) { return sw != 0 ? std::fabs(hw - sw) / std::fabs(sw) : (hw == 0 ? 0 : INFINITY); }

Config study_config(const Plan& p) {
  Config base;
  if (!p.config.empty()) base = load_config_file(p.config);
  for (const auto& [k, v] : p.sets) apply_override(base, k + "=" + v);
  return base;
}

Config with_sets(const Config& base, const KeyValues& kv) {
  Config c = base;
  for (const auto& [k, v] : kv) apply_override(c, k + "=" + v);
  return c;
}

double common_stiffness(const Config& base) {
  KeyValues f16 = word_formats(16);
  f16.emplace_back("scenario.kind", "implosion");
  return max_stiffness(with_sets(base, f16));
}

void add_deposit_sets(KeyValues& sets, int r, int steps) {
  sets.emplace_back("scenario.kind", "deposit");
  sets.emplace_back("scenario.seed", std::to_string(r));
  sets.emplace_back("scenario.height", "20");
  sets.emplace_back("scenario.packing", "0.4");
  sets.emplace_back("physics.gravity", "auto");
  sets.emplace_back("physics.local_damping", "0.3");
  sets.emplace_back("run.steps", std::to_string(steps));
}

RunMeans run_means(const Plan& p, const std::vector<PointResult>& res, const std::vector<size_t>& points, double d) {
  RunMeans m;
  const double n = static_cast<double>(points.size());
  for (const size_t i : points) {
    const Series s = read_series(point_dir(p, p.points[i]) / "debugger.csv");
    const size_t last = s.rows() - 1;
    m.mean_pos_diff_d += s.at("mean_position_diff_m")[last] / d / n;
    m.max_pos_diff_d = std::max(m.max_pos_diff_d, s.at("max_position_diff_m")[last] / d);
    m.speed_ratio += s.at("hw_mean_speed_mps")[last] / s.at("sw_mean_speed_mps")[last] / n;
    m.centroid_diff_d += s.at("centroid_diff_m")[last] / d / n;
    for (size_t k = 0; k <= last; ++k) {
      m.hw_contacts += s.at("hw_contacts")[k];
      m.sw_contacts += s.at("sw_contacts")[k];
    }
    m.hw.add_mean(bulk_of(s, "hw", d), n);
    m.sw.add_mean(bulk_of(s, "sw", d), n);
    const Json& rep = res[i].report;
    m.saturations += demvp::num(rep, "saturations", "total");
    m.overflows += demvp::num(rep, "slot_overflows");
    m.touching_overflows += demvp::num(rep, "slot_overflows_touching");
    m.replacements += demvp::num(rep, "slot_replacements");  // absent (0) under `first`
    m.touching_replacements += demvp::num(rep, "slot_replacements_touching");
    m.lost += demvp::num(rep, "lost_particles");
    m.time_per_step_s += demvp::num(rep, "time_per_step_s") / n;
  }
  return m;
}

double bulk_worst(const Bulk& hw, const Bulk& sw, bool implosion) {
  if (implosion)
    return std::max({rel(hw.compression_step, sw.compression_step), rel(hw.compression_depth, sw.compression_depth),
                     rel(hw.rebound_ke, sw.rebound_ke)});
  return rel(hw.pile_height_d, sw.pile_height_d);
}

std::string bulk_fields(const Bulk& hw, const Bulk& sw, bool implosion) {
  std::ostringstream o;
  if (implosion)
    o << csv_number(hw.compression_step) << "," << csv_number(sw.compression_step) << ","
      << csv_number(hw.compression_depth) << "," << csv_number(sw.compression_depth) << ","
      << csv_number(hw.rebound_ke) << "," << csv_number(sw.rebound_ke) << ",,,";
  else
    o << ",,,,,," << csv_number(hw.pile_height_d) << "," << csv_number(sw.pile_height_d) << ",";
  const double worst = bulk_worst(hw, sw, implosion);
  o << csv_number(100 * worst) << "," << (worst <= 0.01 ? 1 : 0);
  return o.str();
}

resources::Design priced_design(const Config& c, int capacity) {
  resources::Design dsg;
  dsg.fpga = c.fpga;
  dsg.fpga.bram_capacity = capacity;
  return dsg;
}

void write_study_table(const Plan& p, const std::string& name, const std::string& csv_text, bool quiet,
                       const std::string& gnuplot_script) {
  const fs::path csv = p.out / (name + ".csv");
  write_study_file(csv, csv_text);
  if (!quiet) std::printf("%s", csv_text.c_str());
  const std::string vars = "csv='" + csv.string() + "'; png='" + (p.out / (name + ".png")).string() + "'; svg='" +
                           (p.out / (name + ".svg")).string() + "'";
  run_gnuplot(p.out, gnuplot_script, vars);
  if (!quiet) std::printf("dem_explore: %s, %s\n", csv.c_str(), (p.out / (name + ".png")).c_str());
}

namespace {

struct Case {
  std::string scenario, stiffness;
  int bits = 0;
  std::vector<size_t> points;  // indices into the plan, one per realisation
  std::string refused;         // validate()'s message when the configuration is not allowed
  Config cfg;                  // of the first realisation
};

// The study's ranges (docs/results.md, "Word length"); throws std::invalid_argument.
void check_spec(const WordlengthSpec& spec) {
  if (spec.bits.empty()) throw std::invalid_argument("--bits: no word length");
  for (const int w : spec.bits)
    if (w < 12 || w > 24)
      throw std::invalid_argument("--bits: word length " + std::to_string(w) +
                                  ": allowed: 12 .. 24 (fpga.word_bits <= 24: the slots' force fields are 24 bits "
                                  "wide, sc_models/engine/record.hpp; below 12 bits positions keep fewer than 6 "
                                  "fraction bits)");
  if (spec.particles < 10 || spec.particles > 20000)
    throw std::invalid_argument("--particles " + std::to_string(spec.particles) + ": allowed: 10 .. 20000");
  if (spec.implosion_steps < 2 || spec.deposit_steps < 2)
    throw std::invalid_argument("--steps: allowed: at least 2");
  for (const std::string& s : spec.scenarios)
    if (s != "implosion" && s != "deposit")
      throw std::invalid_argument("--scenarios: '" + s + "': allowed: implosion, deposit");
  for (const std::string& s : spec.stiffnesses)
    if (s != "limit" && s != "common")
      throw std::invalid_argument("--stiffness: '" + s + "': allowed: limit, common");
  if (spec.scenarios.empty() || spec.stiffnesses.empty())
    throw std::invalid_argument("--scenarios and --stiffness need at least one value");
  if (!(spec.common_kn >= 0) || !std::isfinite(spec.common_kn))
    throw std::invalid_argument("--kn: allowed: a positive finite stiffness in N/m");
}

// Realisation r of a case: the word's formats, its stiffness (the limit: physics.kn = max; else
// kn_common_text) and its scenario.
Point case_point(const Plan& p, const WordlengthSpec& spec, const Case& cs, int r, const std::string& kn_common_text) {
  Point pt;
  pt.shown = {{"scenario", cs.scenario}, {"stiffness", cs.stiffness}, {"fpga.word_bits", std::to_string(cs.bits)},
              {"realisation", std::to_string(r)}};
  pt.sets = word_formats(cs.bits);
  pt.sets.emplace_back("physics.kn", cs.stiffness == "limit" ? std::string("max") : kn_common_text);
  pt.sets.emplace_back("scenario.particles", std::to_string(spec.particles));
  if (cs.scenario == "implosion") {
    // The implosion lattice has no random element: its realisations are three spacings.
    pt.sets.emplace_back("scenario.kind", "implosion");
    pt.sets.emplace_back("scenario.spacing", csv_number(1.0 + 0.01 * r, "%.2f"));
    pt.sets.emplace_back("run.steps", std::to_string(spec.implosion_steps));
  } else {
    add_deposit_sets(pt.sets, r, spec.deposit_steps);
  }
  pt.id = point_id(pt.shown);
  pt.extra_args = {"--debugger", (p.out / "points" / pt.id / "debugger.csv").string()};
  return pt;
}

// One case's realisations added to the plan; a configuration validate() refuses plans none of
// them and keeps the refusal.
Case plan_case(Plan& p, const WordlengthSpec& spec, const Config& base, const std::string& scen,
               const std::string& stiff, int w, const std::string& kn_common_text) {
  Case cs;
  cs.scenario = scen;
  cs.stiffness = stiff;
  cs.bits = w;
  for (int r = 1; r <= spec.realisations; ++r) {
    const Point pt = case_point(p, spec, cs, r, kn_common_text);
    Config c;
    try {
      c = with_sets(base, pt.sets);
      validate(c);
    } catch (const ConfigError& e) {
      cs.refused = e.what();
      break;
    }
    if (r == 1) cs.cfg = c;
    cs.points.push_back(p.points.size());
    p.points.push_back(pt);
  }
  if (!cs.refused.empty()) {  // drop the realisations already planned
    for (size_t k = 0; k < cs.points.size(); ++k) p.points.pop_back();
    cs.points.clear();
    cs.cfg = with_sets(base, word_formats(w));
  }
  return cs;
}

const char* const kHeader =
    "scenario,stiffness,bits,pos_frac_bits,vel_frac_bits,lut_bits,kn_Npm,kn_max_Npm,kn_hard_Npm,status,runs,"
    "mean_pos_diff_d,max_pos_diff_d,speed_ratio,centroid_diff_d,contacts_ratio,saturations,slot_overflows,"
    "touching_overflows,lost_particles,time_per_step_s,slices,brams,bram_bits,fits,"
    "hw_compression_step,sw_compression_step,hw_compression_depth,sw_compression_depth,hw_rebound_ke,"
    "sw_rebound_ke,hw_pile_height_d,sw_pile_height_d,bulk_max_rel_diff_pct,bulk_within_1pct,note\n";

// A case's row of wordlength.csv: its formats and stiffness, then either the refusal or the
// realisations' means against the float reference, with the resource model's cost.
std::string case_row(const Plan& p, const std::vector<PointResult>& res, const Case& cs, double kn_common) {
  const Config& c = cs.cfg;
  const double kn_max = max_stiffness(c);
  const double q = c.fpga.min_step_lsb;
  const resources::Estimate est = resources::estimate(priced_design(c, c.fpga.bram_capacity));
  const resources::Device dev;
  std::ostringstream o;
  o << cs.scenario << "," << cs.stiffness << "," << cs.bits << "," << c.fpga.pos_frac_bits << ","
    << c.fpga.vel_frac_bits << "," << c.fpga.lut_bits << ","
    << (cs.stiffness == "limit" ? csv_number(kn_max) : csv_number(kn_common)) << ","
    << csv_number(kn_max) << "," << csv_number(kn_max * q * q) << ",";
  if (!cs.refused.empty()) {
    o << "refused,0,,,,,,,,,,," << est.slices << "," << est.brams << "," << est.brams * dev.bram_bits << ","
      << (est.fits ? 1 : 0) << ",,,,,,,,,," << csv_quoted(cs.refused) << "\n";
    return o.str();
  }
  const RunMeans m = run_means(p, res, cs.points, 2 * c.physics.radius);
  o << "ok," << cs.points.size() << "," << csv_number(m.mean_pos_diff_d) << ","
    << csv_number(m.max_pos_diff_d) << "," << csv_number(m.speed_ratio) << ","
    << csv_number(m.centroid_diff_d) << ","
    << csv_number(m.sw_contacts > 0 ? m.hw_contacts / m.sw_contacts : NAN) << ","
    << csv_number(m.saturations, "%.0f") << "," << csv_number(m.overflows, "%.0f") << ","
    << csv_number(m.touching_overflows, "%.0f") << "," << csv_number(m.lost, "%.0f") << ","
    << csv_number(m.time_per_step_s, "%.10g") << "," << est.slices << "," << est.brams << ","
    << est.brams * dev.bram_bits << "," << (est.fits ? 1 : 0) << ","
    << bulk_fields(m.hw, m.sw, cs.scenario == "implosion") << ",\n";
  return o.str();
}

}  // namespace

KeyValues word_formats(int w) {
  return {{"fpga.word_bits", std::to_string(w)},
          {"fpga.pos_frac_bits", std::to_string(w - 6)},
          {"fpga.vel_frac_bits", std::to_string(w + 2)},
          {"fpga.lut_bits", std::to_string(w - 6)}};
}

int wordlength_study(Plan p, const WordlengthSpec& spec, int jobs, bool progress, bool quiet,
                     const std::string& gnuplot_script) {
  check_spec(spec);
  const Config base = study_config(p);
  const double kn_common = spec.common_kn > 0 ? spec.common_kn : common_stiffness(base);
  const std::string kn_common_text = csv_number(kn_common, "%.17g");

  p.keys = {"scenario", "stiffness", "fpga.word_bits", "realisation"};
  p.points.clear();
  std::vector<Case> cases;
  for (const std::string& scen : spec.scenarios)
    for (const std::string& stiff : spec.stiffnesses)
      for (const int w : spec.bits) cases.push_back(plan_case(p, spec, base, scen, stiff, w, kn_common_text));
  std::vector<PointResult> res;
  RunCounts counts;
  const int bad = run_study_plan(p, jobs, progress, quiet, res, counts);
  if (bad) return 1;

  std::string csv = kHeader;
  for (const Case& cs : cases) csv += case_row(p, res, cs, kn_common);
  write_study_table(p, "wordlength", csv, quiet, gnuplot_script);
  return 0;
}

}  // namespace demvp::explore
