// The configuration the float reference's tests build their systems with (one place).
#pragma once

#include "config/config.hpp"

namespace demvp::test {

inline Config make_config(double kn, double gamma_n, double mu, double alpha, double dt_fraction,
                          WallKind walls = WallKind::spring, double gravity = 0.0) {
  Config c;
  c.physics.radius = 0.5;
  c.physics.mass = 1.0;
  c.physics.kn = kn;
  c.physics.kn_is_max = false;
  c.physics.kt_ratio = 2.0 / 7.0;
  c.physics.friction = mu;
  c.physics.local_damping = alpha;
  c.physics.gamma_n = gamma_n;
  c.physics.gamma_t_ratio = 0.5;
  c.physics.dt_fraction = dt_fraction;
  c.physics.gravity = gravity;
  c.physics.gravity_is_auto = false;
  c.physics.walls = walls;
  return c;
}

}  // namespace demvp::test
