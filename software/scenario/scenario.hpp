// Particle generation (paper section 4.2: the host "generates the requested particles").
// Every scenario is a pure function of the configuration and scenario.seed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.hpp"

namespace demvp {

struct ParticleInit {
  uint32_t id;       // unique, 0..N-1, generation order
  double x, y;       // m, domain coordinates: 0 <= x < width, 0 <= y < height
  double vx, vy;     // m/s
  double omega;      // rad/s
  bool fixed;        // type flag: fixed particles never move (docs/physics.md: walls)
};

struct Domain {
  double width = 0, height = 0;  // m; walls at x = 0, x = width, y = 0, y = height
};

struct Assembly {
  Domain domain;
  std::vector<ParticleInit> particles;
  std::vector<std::string> warnings;  // e.g. column overflow likely (paper section 4.3.9)
};

// Generates the scenario of cfg.scenario. Throws ConfigError if the particles do not fit.
Assembly generate(const Config& cfg);

// Particles per column the host expects for a column of width col_min_width at the scenario's
// packing; above fpga.bram_capacity the hardware would overflow (the paper's host warning).
double expected_column_population(const Config& cfg, double column_width_diameters);

}  // namespace demvp
