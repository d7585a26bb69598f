// The paper's section-5 reproduction: the benchmark at 50,000 .. 200,000
// particles on one and two boards, each point a dem_platform run through the sweep machinery
// (resumable), laid out like the paper's Tables 5 and 6, with a Fig. 10-style plot.
// docs/results.md, docs/exploration.md.
#pragma once

#include <string>
#include <vector>

#include "explore/explore_sweep.hpp"

namespace demvp::explore {

// The paper's particle counts: 50,000 to 200,000 in steps of 25,000.
std::vector<long> section5_particles();
// "5000,10000" -> {5000, 10000}; throws std::invalid_argument on anything but positive integers.
std::vector<long> parse_particle_list(const std::string& text);

// Two points per particle count, in that order: one board with the software reference, two boards
// without it (the software time does not depend on the board count). Ids "particles-N_boards-B".
std::vector<Point> section5_points(const std::vector<long>& particles);

struct Section5Row {
  long particles = 0;
  long columns = 0;
  double software_s = 0;        // host cost model on the reference's work (one-board run)
  double hw1_s = 0, compute1_s = 0, speedup1 = 0;  // simulated_time_s, phases.compute_s
  double hw2_s = 0, compute2_s = 0, speedup2 = 0;  // two boards; speedup2 = hw1 / hw2
  std::string binding_unit1, binding_resource2;
  long lost1 = 0, overflows1 = 0, lost2 = 0, overflows2 = 0;
};

// From the points' reports (results[2i] one board, results[2i+1] two boards, all ok).
std::vector<Section5Row> section5_rows(const std::vector<Point>& points, const std::vector<PointResult>& results);
std::string section5_csv(const std::vector<Section5Row>& rows);
// steps: the run's steps (1000 is the paper's; anything else is said in a banner).
std::string section5_markdown(const std::vector<Section5Row>& rows, long steps, const std::string& command);

}  // namespace demvp::explore
