// The design search (dem_explore --study design, docs/results.md "The best design that fits"): a
// coarse grid over the contact check unit count, the two clocks, the column capacity, the word
// length, the column schedule and the pair count; every point priced by the resource model
// (sc_models/resources/resources.hpp) against one part, and every point that fits run on the
// section-5 benchmark workload (configs/benchmark.ini, scaled down) by the platform. Outputs the
// table of every point, the Pareto front of time per step against slices, its plot, and the
// fastest point that fits.
#pragma once

#include <string>
#include <vector>

#include "explore/explore_sweep.hpp"

namespace demvp::explore {

struct DesignSpec {
  std::string part = "XCV2000E";                       // resources::parts()
  std::vector<int> ccus{1, 2, 4, 8, 16, 64};           // fpga.ccus
  // The clocks as fractions of the part's limit at the point's word length
  // (resources::clock_limit_hz): 1 = the limit.
  std::vector<double> fast{0.5, 1.0};                  // fpga.fast_clock_hz
  std::vector<double> slow{0.5, 1.0};                  // fpga.slow_clock_hz
  std::vector<int> capacity{128, 208, 256};            // fpga.bram_capacity (particles)
  std::vector<int> word{16, 18, 20};                   // fpga.word_bits (Q formats as word_formats)
  std::vector<std::string> schedule{"paper", "dataflow"};     // fpga.schedule
  std::vector<std::string> pairs{"ordered", "unordered"};     // fpga.cc_pairs
  long particles = 10000;                              // scenario.particles of the workload
  int steps = 10;                                      // run.steps of the workload
};

// The grid's dimension names, as --grid NAME=LIST takes them, with their allowed values.
std::string design_grid_help();
// Applies "NAME=LIST" (LIST as parse_spec: a..b, a..b:step or v1,v2,...) to spec; throws
// std::invalid_argument naming the allowed names and ranges.
void set_design_grid(DesignSpec& spec, const std::string& arg);

// Runs the study into p.out (points/..., results.csv, design.csv, design_pareto.csv,
// design_summary.txt, design.png/svg); returns 0 when every point that was run ran. p holds the
// platform, the configuration (the workload), global overrides and the output directory.
// Throws std::invalid_argument for a bad part or grid.
int design_study(Plan p, const DesignSpec& spec, int jobs, bool progress, bool quiet,
                 const std::string& gnuplot_script);

}  // namespace demvp::explore
