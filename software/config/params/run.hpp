// The [run] section: how long the run is.
// The struct: the parameters and their defaults; kRunParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

struct RunConfig {
  int64_t steps = 100;
};

inline constexpr Param<RunConfig> kRunParams[] = {
    param::integer<&RunConfig::steps>("steps", "steps", 0, 100000000, "Time steps simulated."),
};

}  // namespace demvp
