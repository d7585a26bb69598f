// Physical parameters of a run, resolved from the configuration once, in one place: both
// engines (float reference and the 16-bit hardware datapath) take their constants from here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.hpp"

namespace demvp {

struct Physics {
  double radius, diameter, mass, inertia;  // inertia = m R^2 / 2 (solid disc)
  double kn, kt;                           // N/m
  double friction;
  double local_damping;
  double gamma_n, gamma_t;                 // N s/m
  double dt;                               // s
  double gravity;                          // m/s^2, in -y
  WallKind walls;
  double width, height;                    // domain, m
};

// The largest normal stiffness the fixed-point datapath allows (docs/fixed-point.md):
// at the benchmark's initial speed v, one time step dt = f sqrt(m/kn) must move a disc by at
// least q = fpga.min_step_lsb LSB of position, so that the movement update's rounding loses at
// most 1/q of a step's motion per axis (q = 1 is the hard limit: beyond it a disc at the
// benchmark speed does not move at all), so
//   v f sqrt(m / kn) >= q d 2^-F   =>   kn <= m (v f 2^F / (q d))^2.
double max_stiffness(const Config& cfg);

Physics resolve_physics(const Config& cfg, double width, double height);

// Engine-independent view of the state, ordered by particle id, SI units.
struct Snapshot {
  std::vector<uint32_t> id;
  std::vector<double> x, y, vx, vy, omega;
  size_t size() const { return id.size(); }
};

}  // namespace demvp
