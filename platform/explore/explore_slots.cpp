#include "explore/explore_slots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/physics.hpp"
#include "config/config.hpp"
#include "engine/record.hpp"
#include "explore/explore_wordlength.hpp"
#include "resources/resources.hpp"

namespace demvp::explore {

namespace {

std::string num(double v, const char* f = "%.6g") { return csv_number(v, f); }

struct Case {
  std::string scenario, policy;
  int bits = 0, slots = 0;
  std::vector<size_t> points;  // indices into the plan, one per realisation
  Config cfg;                  // of the first realisation
};

// The column slot the resource model prices: the XCV2000E's 128 particles (section 4.3.9), also
// for the implosion, which runs with 256 so that no column overflows (docs/results.md).
constexpr int kPricedCapacity = 128;

}  // namespace

int slots_study(Plan p, const SlotsSpec& spec, int jobs, bool progress, bool quiet,
                const std::string& gnuplot_script) {
  if (spec.slots.empty() || spec.bits.empty() || spec.policies.empty() || spec.scenarios.empty())
    throw std::invalid_argument("--slots, --bits and --scenarios need at least one value");
  for (const int n : spec.slots)
    if (n < 1 || n > 10)
      throw std::invalid_argument("--slots: " + std::to_string(n) +
                                  ": allowed: 1 .. 10 (fpga.slots; the record holds at most ten, "
                                  "sc_models/engine/record.hpp)");
  for (const int w : spec.bits)
    if (w < 12 || w > 24) throw std::invalid_argument("--bits: word length " + std::to_string(w) + ": allowed: 12 .. 24");
  for (const std::string& s : spec.scenarios)
    if (s != "implosion" && s != "deposit")
      throw std::invalid_argument("--scenarios: '" + s + "': allowed: implosion, deposit");
  for (const std::string& s : spec.policies)
    if (s != "first" && s != "nearest") throw std::invalid_argument("policy '" + s + "': allowed: first, nearest");
  if (spec.implosion_particles < 10 || spec.implosion_particles > 20000 || spec.deposit_particles < 10 ||
      spec.deposit_particles > 20000)
    throw std::invalid_argument("--particles: allowed: 10 .. 20000");
  if (spec.implosion_steps < 2 || spec.deposit_steps < 2) throw std::invalid_argument("--steps: allowed: at least 2");
  Config base;
  if (!p.config.empty()) base = load_config_file(p.config);
  for (const auto& [k, v] : p.sets) apply_override(base, k + "=" + v);
  auto with = [&](const KeyValues& kv) {
    Config c = base;
    for (const auto& [k, v] : kv) apply_override(c, k + "=" + v);
    return c;
  };
  // The deposit's stiffness is the word-length study's common one (the 16-bit word's own limit).
  KeyValues f16 = word_formats(16);
  f16.emplace_back("scenario.kind", "implosion");
  const std::string kn_deposit = num(max_stiffness(with(f16)), "%.17g");

  p.keys = {"scenario", "fpga.word_bits", "fpga.slots", "fpga.slot_policy", "realisation"};
  p.points.clear();
  std::vector<Case> cases;
  for (const std::string& scen : spec.scenarios)
    for (const int w : spec.bits)
      for (const int n : spec.slots)
        for (const std::string& pol : spec.policies) {
          Case cs;
          cs.scenario = scen;
          cs.bits = w;
          cs.slots = n;
          cs.policy = pol;
          for (int r = 1; r <= spec.realisations; ++r) {
            Point pt;
            pt.shown = {{"scenario", scen}, {"fpga.word_bits", std::to_string(w)}, {"fpga.slots", std::to_string(n)},
                        {"fpga.slot_policy", pol}, {"realisation", std::to_string(r)}};
            pt.sets = word_formats(w);
            pt.sets.emplace_back("fpga.slots", std::to_string(n));
            pt.sets.emplace_back("fpga.slot_policy", pol);
            // The write back moves one block-RAM entry per fast cycle (section 4.3.5): a record of
            // three or four entries takes as many cycles.
            const int db = pol == "nearest" ? hw::slot_distance_bits(w - 6) : 0;
            pt.sets.emplace_back("fpga.wb_cycles_per_particle", std::to_string(hw::bram_entries_per_particle(n, w, db)));
            if (scen == "implosion") {
              // docs/results.md "Contact slots": 50 rows in a 51 d high box at 5 m/s, kn = 1e4 N/m,
              // gamma_n = 50, reflecting walls; 256-particle columns so that none overflows.
              pt.sets.emplace_back("physics.kn", "10000");
              pt.sets.emplace_back("scenario.particles", std::to_string(spec.implosion_particles));
              pt.sets.emplace_back("scenario.kind", "implosion");
              pt.sets.emplace_back("scenario.spacing", num(1.0 + 0.01 * r, "%.2f"));
              pt.sets.emplace_back("run.steps", std::to_string(spec.implosion_steps));
              pt.sets.emplace_back("scenario.speed", "5");
              pt.sets.emplace_back("physics.gamma_n", "50");
              pt.sets.emplace_back("physics.walls", "reflect");
              pt.sets.emplace_back("scenario.height", "51");
              pt.sets.emplace_back("fpga.bram_capacity", "256");
            } else {  // the word-length study's deposit
              pt.sets.emplace_back("physics.kn", kn_deposit);
              pt.sets.emplace_back("scenario.particles", std::to_string(spec.deposit_particles));
              pt.sets.emplace_back("scenario.kind", "deposit");
              pt.sets.emplace_back("scenario.seed", std::to_string(r));
              pt.sets.emplace_back("scenario.height", "20");
              pt.sets.emplace_back("scenario.packing", "0.4");
              pt.sets.emplace_back("physics.gravity", "auto");
              pt.sets.emplace_back("physics.local_damping", "0.3");
              pt.sets.emplace_back("run.steps", std::to_string(spec.deposit_steps));
            }
            pt.id = point_id(pt.shown);
            pt.extra_args = {"--debugger", (p.out / "points" / pt.id / "debugger.csv").string()};
            const Config c = with(pt.sets);
            validate(c);  // a ConfigError names the key and its range
            if (r == 1) cs.cfg = c;
            cs.points.push_back(p.points.size());
            p.points.push_back(pt);
          }
          cases.push_back(cs);
        }
  std::vector<PointResult> res;
  RunCounts counts;
  const int bad = run_study_plan(p, jobs, progress, quiet, res, counts);
  if (bad) return 1;

  std::ostringstream o;
  o << "scenario,bits,slots,policy,runs,mean_pos_diff_d,max_pos_diff_d,contacts_ratio,slot_overflows,"
       "touching_overflows,slot_replacements,touching_replacements,touching_lost,lost_particles,saturations,"
       "time_per_step_us,slices,slices_ccus,entries_per_particle,brams,bram_bits,fits,priced_capacity,"
       "hw_compression_step,sw_compression_step,hw_compression_depth,sw_compression_depth,hw_rebound_ke,"
       "sw_rebound_ke,hw_pile_height_d,sw_pile_height_d,bulk_max_rel_diff_pct,bulk_within_1pct\n";
  for (const Case& cs : cases) {
    const Config& c = cs.cfg;
    resources::Design dsg;
    dsg.ccus = c.fpga.ccus;
    dsg.word_bits = c.fpga.word_bits;
    dsg.bram_capacity = kPricedCapacity;
    dsg.lut_bits = c.fpga.lut_bits;
    dsg.contact_slots = c.fpga.slots;
    dsg.nearest = c.fpga.slot_policy == SlotPolicy::nearest;
    dsg.pos_frac_bits = c.fpga.pos_frac_bits;
    const resources::Estimate est = resources::estimate(dsg);
    const resources::Device dev;
    const double d = 2 * c.physics.radius, n = static_cast<double>(cs.points.size());
    double mpd = 0, xpd = 0, hc = 0, sc = 0, sat = 0, ovf = 0, tovf = 0, rep_n = 0, trep = 0, lost = 0, tps = 0;
    Bulk hw, sw;
    for (const size_t i : cs.points) {
      const Series s = read_series(point_dir(p, p.points[i]) / "debugger.csv");
      const size_t last = s.rows() - 1;
      mpd += s.at("mean_position_diff_m")[last] / d / n;
      xpd = std::max(xpd, s.at("max_position_diff_m")[last] / d);
      for (size_t k = 0; k <= last; ++k) {
        hc += s.at("hw_contacts")[k];
        sc += s.at("sw_contacts")[k];
      }
      hw.add_mean(bulk_of(s, "hw", d), n);
      sw.add_mean(bulk_of(s, "sw", d), n);
      const Json& rep = res[i].report;
      sat += demvp::num(rep, "saturations", "total");
      ovf += demvp::num(rep, "slot_overflows");
      tovf += demvp::num(rep, "slot_overflows_touching");
      rep_n += demvp::num(rep, "slot_replacements");  // absent (0) under `first`
      trep += demvp::num(rep, "slot_replacements_touching");
      lost += demvp::num(rep, "lost_particles");
      tps += demvp::num(rep, "time_per_step_s") / n;
    }
    const bool imp = cs.scenario == "implosion";
    const double worst = imp ? std::max({rel(hw.compression_step, sw.compression_step),
                                         rel(hw.compression_depth, sw.compression_depth),
                                         rel(hw.rebound_ke, sw.rebound_ke)})
                             : rel(hw.pile_height_d, sw.pile_height_d);
    o << cs.scenario << "," << cs.bits << "," << cs.slots << "," << cs.policy << "," << cs.points.size() << ","
      << num(mpd) << "," << num(xpd) << "," << num(sc > 0 ? hc / sc : NAN) << "," << num(ovf, "%.0f") << ","
      << num(tovf, "%.0f") << "," << num(rep_n, "%.0f") << "," << num(trep, "%.0f") << "," << num(tovf + trep, "%.0f")
      << "," << num(lost, "%.0f") << "," << num(sat, "%.0f") << "," << num(tps * 1e6) << "," << est.slices << ","
      << est.slices_ccus << "," << resources::entries_per_particle(dsg) << "," << est.brams << ","
      << est.brams * dev.bram_bits << "," << (est.fits ? 1 : 0) << "," << kPricedCapacity << ",";
    if (imp)
      o << num(hw.compression_step) << "," << num(sw.compression_step) << "," << num(hw.compression_depth) << ","
        << num(sw.compression_depth) << "," << num(hw.rebound_ke) << "," << num(sw.rebound_ke) << ",,,";
    else
      o << ",,,,,," << num(hw.pile_height_d) << "," << num(sw.pile_height_d) << ",";
    o << num(100 * worst) << "," << (worst <= 0.01 ? 1 : 0) << "\n";
  }
  const fs::path csv = p.out / "slots.csv";
  {
    std::ofstream f(csv);
    f << o.str();
    if (!f) throw std::runtime_error("cannot write " + csv.string());
  }
  if (!quiet) std::printf("%s", o.str().c_str());
  if (!fs::is_regular_file(gnuplot_script)) {
    std::fprintf(stderr, "dem_explore: warning: gnuplot script '%s' not found; no plot\n", gnuplot_script.c_str());
  } else {
    const std::string vars = "csv='" + csv.string() + "'; png='" + (p.out / "slots.png").string() + "'; svg='" +
                             (p.out / "slots.svg").string() + "'";
    const int g = run_command({"gnuplot", "-e", vars, gnuplot_script}, (p.out / "gnuplot.out").string(),
                              (p.out / "gnuplot.err").string());
    if (g != 0)
      std::fprintf(stderr, "dem_explore: warning: gnuplot failed (exit code %d, see %s); no plot\n", g,
                   (p.out / "gnuplot.err").c_str());
  }
  if (!quiet) std::printf("dem_explore: %s, %s\n", csv.c_str(), (p.out / "slots.png").c_str());
  return 0;
}

}  // namespace demvp::explore
