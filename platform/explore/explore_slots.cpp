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

struct Case {
  std::string scenario, policy;
  int bits = 0, slots = 0;
  std::vector<size_t> points;  // indices into the plan, one per realisation
  Config cfg;                  // of the first realisation
};

// The column slot the resource model prices: the XCV2000E's 128 particles (section 4.3.9), also
// for the implosion, which runs with 256 so that no column overflows (docs/results.md).
constexpr int kPricedCapacity = 128;

// The study's ranges (docs/results.md, "Contact slots"); throws std::invalid_argument.
void check_spec(const SlotsSpec& spec) {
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
}

// Realisation r of a case: the word's formats, the slots and their policy, the write back's
// cycles for the record, and the scenario (the deposit at the stiffness kn_deposit).
Point case_point(const Plan& p, const SlotsSpec& spec, const Case& cs, int r, const std::string& kn_deposit) {
  const int w = cs.bits, n = cs.slots;
  const std::string& pol = cs.policy;
  Point pt;
  pt.shown = {{"scenario", cs.scenario}, {"fpga.word_bits", std::to_string(w)}, {"fpga.slots", std::to_string(n)},
              {"fpga.slot_policy", pol}, {"realisation", std::to_string(r)}};
  pt.sets = word_formats(w);
  pt.sets.emplace_back("fpga.slots", std::to_string(n));
  pt.sets.emplace_back("fpga.slot_policy", pol);
  // Slot counts other than six and the first and nearest policies keep neighbour ids, which only
  // the full SRAM record carries (docs/record-layout.md).
  if (pol != "sector") pt.sets.emplace_back("fpga.record_layout", "full");
  // The write back moves one block-RAM entry per fast cycle (section 4.3.5): a record of
  // three or four entries takes as many cycles.
  const int db = pol == "nearest" ? hw::slot_distance_bits(w - 6) : 0;
  pt.sets.emplace_back("fpga.wb_cycles_per_particle", std::to_string(hw::bram_entries_per_particle(n, w, db)));
  if (cs.scenario == "implosion") {
    // docs/results.md "Contact slots": 50 rows in a 51 d high box at 5 m/s, kn = 1e4 N/m,
    // gamma_n = 50, reflecting walls; 256-particle columns so that none overflows.
    pt.sets.emplace_back("physics.kn", "10000");
    pt.sets.emplace_back("scenario.particles", std::to_string(spec.implosion_particles));
    pt.sets.emplace_back("scenario.kind", "implosion");
    pt.sets.emplace_back("scenario.spacing", csv_number(1.0 + 0.01 * r, "%.2f"));
    pt.sets.emplace_back("run.steps", std::to_string(spec.implosion_steps));
    pt.sets.emplace_back("scenario.speed", "5");
    pt.sets.emplace_back("physics.gamma_n", "50");
    pt.sets.emplace_back("physics.walls", "reflect");
    pt.sets.emplace_back("scenario.height", "51");
    pt.sets.emplace_back("fpga.bram_capacity", "256");
  } else {  // the word-length study's deposit
    pt.sets.emplace_back("physics.kn", kn_deposit);
    pt.sets.emplace_back("scenario.particles", std::to_string(spec.deposit_particles));
    add_deposit_sets(pt.sets, r, spec.deposit_steps);
  }
  pt.id = point_id(pt.shown);
  pt.extra_args = {"--debugger", (p.out / "points" / pt.id / "debugger.csv").string()};
  return pt;
}

// One case's realisations added to the plan (a ConfigError names the key and its range).
Case plan_case(Plan& p, const SlotsSpec& spec, const Config& base, const std::string& scen, int w, int n,
               const std::string& pol, const std::string& kn_deposit) {
  Case cs;
  cs.scenario = scen;
  cs.bits = w;
  cs.slots = n;
  cs.policy = pol;
  for (int r = 1; r <= spec.realisations; ++r) {
    const Point pt = case_point(p, spec, cs, r, kn_deposit);
    const Config c = with_sets(base, pt.sets);
    validate(c);
    if (r == 1) cs.cfg = c;
    cs.points.push_back(p.points.size());
    p.points.push_back(pt);
  }
  return cs;
}

const char* const kHeader =
    "scenario,bits,slots,policy,runs,mean_pos_diff_d,max_pos_diff_d,contacts_ratio,slot_overflows,"
    "touching_overflows,slot_replacements,touching_replacements,touching_lost,lost_particles,saturations,"
    "time_per_step_s,slices,slices_ccus,entries_per_particle,brams,bram_bits,fits,priced_capacity,"
    "hw_compression_step,sw_compression_step,hw_compression_depth,sw_compression_depth,hw_rebound_ke,"
    "sw_rebound_ke,hw_pile_height_d,sw_pile_height_d,bulk_max_rel_diff_pct,bulk_within_1pct\n";

// A case's row of slots.csv: the realisations' means against the float reference, the slots'
// losses, and the resource model's cost at kPricedCapacity.
std::string case_row(const Plan& p, const std::vector<PointResult>& res, const Case& cs) {
  const Config& c = cs.cfg;
  const resources::Design dsg = priced_design(c, kPricedCapacity);
  const resources::Estimate est = resources::estimate(dsg);
  const resources::Device dev;
  const RunMeans m = run_means(p, res, cs.points, 2 * c.physics.radius);
  std::ostringstream o;
  o << cs.scenario << "," << cs.bits << "," << cs.slots << "," << cs.policy << ","
    << cs.points.size() << "," << csv_number(m.mean_pos_diff_d) << ","
    << csv_number(m.max_pos_diff_d) << ","
    << csv_number(m.sw_contacts > 0 ? m.hw_contacts / m.sw_contacts : NAN) << ","
    << csv_number(m.overflows, "%.0f") << "," << csv_number(m.touching_overflows, "%.0f") << ","
    << csv_number(m.replacements, "%.0f") << "," << csv_number(m.touching_replacements, "%.0f")
    << "," << csv_number(m.touching_overflows + m.touching_replacements, "%.0f") << ","
    << csv_number(m.lost, "%.0f") << "," << csv_number(m.saturations, "%.0f") << ","
    << csv_number(m.time_per_step_s, "%.10g") << "," << est.slices << "," << est.slices_ccus << ","
    << resources::entries_per_particle(dsg) << "," << est.brams << "," << est.brams * dev.bram_bits
    << "," << (est.fits ? 1 : 0) << "," << kPricedCapacity << ","
    << bulk_fields(m.hw, m.sw, cs.scenario == "implosion") << "\n";
  return o.str();
}

}  // namespace

int slots_study(Plan p, const SlotsSpec& spec, int jobs, bool progress, bool quiet,
                const std::string& gnuplot_script) {
  check_spec(spec);
  const Config base = study_config(p);
  // The deposit's stiffness is the word-length study's common one (the 16-bit word's own limit).
  const std::string kn_deposit = csv_number(common_stiffness(base), "%.17g");

  p.keys = {"scenario", "fpga.word_bits", "fpga.slots", "fpga.slot_policy", "realisation"};
  p.points.clear();
  std::vector<Case> cases;
  for (const std::string& scen : spec.scenarios)
    for (const int w : spec.bits)
      for (const int n : spec.slots)
        for (const std::string& pol : spec.policies)
          cases.push_back(plan_case(p, spec, base, scen, w, n, pol, kn_deposit));
  std::vector<PointResult> res;
  RunCounts counts;
  const int bad = run_study_plan(p, jobs, progress, quiet, res, counts);
  if (bad) return 1;

  std::string csv = kHeader;
  for (const Case& cs : cases) csv += case_row(p, res, cs);
  write_study_table(p, "slots", csv, quiet, gnuplot_script);
  return 0;
}

}  // namespace demvp::explore
