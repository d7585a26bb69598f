// The hardware's number formats and the constants its constant-coefficient multipliers hold
// (docs/fixed-point.md). All datapath quantities are in "step units": lengths in disc diameters,
// time in time steps, mass in disc masses, so that the integrator needs no multiplier by dt and
// the stiffness is the dimensionless per-step constant kn dt^2 / m.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/physics.hpp"
#include "config/config.hpp"
#include "datapath/fixed.hpp"

namespace demvp::hw {

struct Formats {
  int w = 16;
  fx::Format pos;  // x (relative to the column's left boundary) and y (relative to mid-height), d
  fx::Format vel;  // velocity in d/step; forces share it as velocity increments per step
  fx::Format nrm;  // components of the unit normal, w-2 fraction bits
  fx::Round prod = fx::Round::rnd_inf;  // products, quotients, sums: symmetric rounding
  fx::Round move = fx::Round::trn_zero; // position update: fpga.movement_rounding
};

// Saturation counters, per unit and field (every saturating operation increments one).
enum class Sat : int {
  fu_dv,      // relative velocity
  fu_normal,  // unit normal (divider)
  fu_fn,      // normal force
  fu_fs,      // shear spring
  fu_ft,      // tangential force
  fu_fsum,    // summed force Fx, Fy
  fu_msum,    // summed moment
  fu_wall,    // wall force
  mu_v,       // velocity
  mu_omega,   // angular velocity
  mu_pos,     // position
  host_load,  // host conversion of SI state into the datapath formats
  count
};
const char* sat_name(Sat s);
struct SatCounts {
  std::array<uint64_t, static_cast<size_t>(Sat::count)> n{};
  uint64_t& operator[](Sat s) { return n[static_cast<size_t>(s)]; }
  uint64_t operator[](Sat s) const { return n[static_cast<size_t>(s)]; }
  uint64_t total() const;
  SatCounts& operator+=(const SatCounts& o);
};

struct Constants {
  Formats fmt;
  fx::Kcm kn, kt, cn, ct, mu, alpha;  // per-step stiffness, damping, friction, local damping
  fx::Kcm omega_to_angle;             // vel-format rad/step -> binary angle (2^w = one turn)
  int64_t gravity = 0;                // velocity increment per step, vel raw (acts in -y)
  int64_t diameter = 0;               // 2R, pos raw
  int64_t radius = 0;                 // R, pos raw
  int64_t d2_contact = 0;             // (2R)^2 at 2 pos.f fraction bits
  int lut_shift = 0;                  // d^2 >> lut_shift addresses the distance LUT
  std::vector<int32_t> lut;           // centre distance for each d^2 bin, pos raw
  int64_t width = 0;                  // domain width, pos raw (x is relative to 0 = left wall)
  int64_t half_height = 0;            // y in [-half_height, +half_height]
  WallKind walls = WallKind::spring;
  double dt = 0, diameter_m = 0;      // SI conversions
};

Constants make_constants(const Config& cfg, const Physics& phys);

// Human-readable table of the formats and constants (docs and the run's report).
std::string describe(const Constants& k);

}  // namespace demvp::hw
