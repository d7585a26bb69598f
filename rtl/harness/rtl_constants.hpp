// The datapath constants of a configuration (hw::make_constants, as the engines build them),
// for the RTL's parameters (rtl_params.cpp) and the equivalence harnesses (test_*.cpp).
#pragma once

#include <stdexcept>
#include <string>

#include "common/physics.hpp"
#include "config/config.hpp"
#include "datapath/formats.hpp"
#include "scenario/scenario.hpp"

namespace demvp::rtl {

inline hw::Constants constants_of(const std::string& config_path) {
  Config cfg = load_config_file(config_path);
  validate(cfg);
  const Assembly a = generate(cfg);
  return hw::make_constants(cfg, resolve_physics(cfg, a.domain.width, a.domain.height));
}

// The rounding modes as the RTL numbers them (rtl/dp_lib.v, the order of fx::Round).
inline int mode_number(fx::Round r) { return static_cast<int>(r); }

}  // namespace demvp::rtl
