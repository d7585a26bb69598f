// The configuration the functional engine's tests start from (one place): no damping, no
// gravity, a stiffness below the 16-bit limit for speed 1 (docs/fixed-point.md).
#pragma once

#include "config/config.hpp"

namespace demvp::test {

inline Config engine_config() {
  Config c;
  c.physics.kn_is_max = false;
  c.physics.kn = 100;
  c.physics.local_damping = 0;
  c.physics.gamma_n = 0;
  c.physics.dt_fraction = 0.05;
  c.physics.gravity_is_auto = false;
  c.physics.gravity = 0;
  c.scenario.speed = 1.0;
  return c;
}

}  // namespace demvp::test
