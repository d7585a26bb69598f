// The [physics] section: the discs, the contact model and the time step (section 2).
// The struct: the parameters and their defaults; kPhysicsParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

enum class WallKind { spring, reflect };

struct PhysicsConfig {
  double radius = 0.5;
  double mass = 1.0;
  double kn = 0;          // 0 while kn_is_max: the value is max_stiffness (config.hpp)
  bool kn_is_max = true;  // the file says kn = max
  double kt_ratio = 2.0 / 7.0;
  double friction = 0.5;
  double local_damping = 0.1;
  double gamma_n = 0.0;
  double gamma_t_ratio = 0.5;
  double dt_fraction = 0.1;
  double gravity = 0.0;         // 0 while gravity_is_auto
  bool gravity_is_auto = true;  // the file says gravity = auto
  WallKind walls = WallKind::spring;
};

inline constexpr Param<PhysicsConfig> kPhysicsParams[] = {
    param::number<&PhysicsConfig::radius>("radius", "m", param::left_open(0, 1e6),
                                          "Disc radius R (all discs equal)."),
    param::number<&PhysicsConfig::mass>("mass", "kg", param::left_open(0, 1e12),
                                        "Disc mass m (inertia m R^2 / 2)."),
    param::number_or_flag<&PhysicsConfig::kn, &PhysicsConfig::kn_is_max>(
        "kn", "max", "N/m", param::left_open(0, 1e15),
        "Normal contact stiffness; max = the largest stiffness the fixed-point "
        "datapath allows (config.hpp max_stiffness)."),
    param::number<&PhysicsConfig::kt_ratio>("kt_ratio", "ratio", param::closed(0, 10),
                                            "Shear stiffness kt / normal stiffness kn."),
    param::number<&PhysicsConfig::friction>("friction", "ratio", param::closed(0, 10),
                                            "Coulomb friction coefficient mu."),
    param::number<&PhysicsConfig::local_damping>(
        "local_damping", "fraction", param::right_open(0, 1),
        "Cundall local damping alpha (as in PFC); 0 for energy-conservation runs."),
    param::number<&PhysicsConfig::gamma_n>("gamma_n", "N s/m", param::closed(0, 1e15),
                                           "Viscous normal contact damping."),
    param::number<&PhysicsConfig::gamma_t_ratio>("gamma_t_ratio", "ratio", param::closed(0, 10),
                                                 "Viscous tangential damping / gamma_n."),
    param::number<&PhysicsConfig::dt_fraction>(
        "dt_fraction", "fraction", param::left_open(0, 0.5),
        "Time step dt = dt_fraction * sqrt(m / kn); at most 0.5 for stability of the "
        "central-difference scheme."),
    param::number_or_flag<&PhysicsConfig::gravity, &PhysicsConfig::gravity_is_auto>(
        "gravity", "auto", "m/s^2", param::closed(0, 1000),
        "Gravity, acting in -y; auto = 9.81 for deposit, 0 otherwise."),
    param::word<&PhysicsConfig::walls>(
        "walls", "spring reflect",
        "Domain walls: spring = linear spring contact with the wall, reflect = "
        "velocity reversal."),
};

}  // namespace demvp
