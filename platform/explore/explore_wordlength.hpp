// The word-length study (dem_explore --study wordlength, docs/results.md "Word length"): the
// datapath of section 4.3.10 at fpga.word_bits = 12..24 with the Q formats scaled as
// docs/fixed-point.md sets them, on the implosion and the deposit, against the float reference
// (the debugger, platform/apps/dem_platform.cpp), with the FPGA cost from the resource model
// (sc_models/resources/resources.hpp).
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "explore/explore_sweep.hpp"
#include "resources/resources.hpp"

namespace demvp::explore {

struct WordlengthSpec {
  std::vector<int> bits{12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24};  // fpga.word_bits
  long particles = 500;         // discs per run
  int implosion_steps = 400;    // through the maximum compression and the rebound
  int deposit_steps = 800;      // until the pile has settled
  int realisations = 3;         // seeds 1..n (deposit), lattice spacings 1.01..1.0n (implosion)
  std::vector<std::string> scenarios{"implosion", "deposit"};
  std::vector<std::string> stiffnesses{"limit", "common"};
  double common_kn = 0;         // N/m; 0: the 16-bit word's own limit (physics.kn = max at 16 bits)
};

// The debugger CSV of one run (platform/apps/dem_platform.cpp, class Debugger), by column name.
struct Series {
  std::map<std::string, std::vector<double>> col;
  const std::vector<double>& at(const std::string& k) const {
    const auto it = col.find(k);
    if (it == col.end()) throw std::runtime_error("debugger CSV lacks the column '" + k + "'");
    return it->second;
  }
  size_t rows() const { return col.empty() ? 0 : col.begin()->second.size(); }
};
Series read_series(const fs::path& path);

// The bulk measures of one run (docs/results.md, "Word length", "Measures"), for the platform
// (who = "hw") or the float reference ("sw"); d is the disc diameter in m.
struct Bulk {
  double compression_step = 0, compression_depth = 0, rebound_ke = 0, pile_height_d = 0;
  // Adds b's measures divided by n (the mean over n realisations, one at a time).
  void add_mean(const Bulk& b, double n) {
    compression_step += b.compression_step / n;
    compression_depth += b.compression_depth / n;
    rebound_ke += b.rebound_ke / n;
    pile_height_d += b.pile_height_d / n;
  }
};
Bulk bulk_of(const Series& s, const std::string& who, double d);
// |hw - sw| / |sw| (infinite when sw = 0 and hw differs).
double rel(double hw, double sw);

// The Q formats of a w-bit word, scaled from the 16-bit defaults so that every range stays what it
// is at 16 bits (docs/fixed-point.md): positions Q5.(w-6) (+-32 d), velocities and forces with
// w+2 fraction bits (+-0.125 d/step), the distance LUT with 2^(w-6) entries (its resolution near
// contact follows the position's).
KeyValues word_formats(int w);

// The pieces the word-length and the contact-slot studies (platform/explore/explore_slots.cpp)
// share.
// The configuration of a study's plan: its file (or the defaults) with the global overrides.
Config study_config(const Plan& p);
// base with the overrides kv, in order.
Config with_sets(const Config& base, const KeyValues& kv);
// The common stiffness: the 16-bit word's own limit (physics.kn = max with the 16-bit formats,
// on the implosion), the platform's default design point.
double common_stiffness(const Config& base);
// The deposit of realisation r (seed r) over `steps` steps (docs/results.md, "Word length").
void add_deposit_sets(KeyValues& sets, int r, int steps);
// The means (maxima for max_pos_diff_d, sums for the counts) over a case's realisations, from
// their debugger CSVs and reports; d is the disc diameter in m.
struct RunMeans {
  double mean_pos_diff_d = 0, max_pos_diff_d = 0, speed_ratio = 0, centroid_diff_d = 0;
  double hw_contacts = 0, sw_contacts = 0;  // summed over every step
  double saturations = 0, overflows = 0, touching_overflows = 0, replacements = 0, touching_replacements = 0;
  double lost = 0, time_per_step_s = 0;
  Bulk hw, sw;
};
RunMeans run_means(const Plan& p, const std::vector<PointResult>& res, const std::vector<size_t>& points, double d);
// The largest relative difference of the scenario's bulk measures (the implosion's compression
// step, depth and rebound; the deposit's pile height), platform against float reference.
double bulk_worst(const Bulk& hw, const Bulk& sw, bool implosion);
// A case's CSV fields hw_compression_step .. bulk_within_1pct (no separator after the last).
std::string bulk_fields(const Bulk& hw, const Bulk& sw, bool implosion);
// The resource model's design of configuration c, priced with columns of `capacity` particles.
resources::Design priced_design(const Config& c, int capacity);
// A study's table p.out/NAME.csv (printed unless quiet) and its plot NAME.png / NAME.svg.
void write_study_table(const Plan& p, const std::string& name, const std::string& csv, bool quiet,
                       const std::string& gnuplot_script);

// Runs the study into p.out (points/..., wordlength.csv, wordlength.png/svg); returns 0 when every
// point ran. p holds the platform, configuration, global overrides and output directory.
int wordlength_study(Plan p, const WordlengthSpec& spec, int jobs, bool progress, bool quiet,
                     const std::string& gnuplot_script);

}  // namespace demvp::explore
