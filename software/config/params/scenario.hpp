// The [scenario] section: the initial assembly the host generates (the benchmark of section 5.1).
// The struct: the parameters and their defaults; kScenarioParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

enum class ScenarioKind { implosion, random, deposit };

struct ScenarioConfig {
  ScenarioKind kind = ScenarioKind::implosion;
  int64_t particles = 5000;
  uint64_t seed = 1;
  double height = 40;
  double spacing = 1.01;
  double speed = 1.0;
  double packing = 0.6;
};

inline constexpr Param<ScenarioConfig> kScenarioParams[] = {
    param::word<&ScenarioConfig::kind>(
        "kind", "implosion random deposit",
        "Initial assembly: implosion = the paper's section-5 benchmark (square lattice, "
        "velocities towards the domain centre); random = non-overlapping random packing, "
        "random directions; deposit = random packing at rest, falling under gravity."),
    param::integer<&ScenarioConfig::particles>("particles", "", 2, 20000000,
                                               "Number of discs generated."),
    param::any_uint64<&ScenarioConfig::seed>(
        "seed", "",
        "Seed of the generator (std::mt19937_64); the assembly is a pure function of the "
        "configuration and this seed."),
    param::number<&ScenarioConfig::height>(
        "height", "diameters", param::closed(1, 1e6),
        "Domain height Y/d. Also bounded by the signed position word (see validate: "
        "height/2 < 2^(fpga.word_bits-1-fpga.pos_frac_bits))."),
    param::number<&ScenarioConfig::spacing>(
        "spacing", "diameters", param::closed(1, 100),
        "implosion: lattice spacing; rows = floor(height/spacing), filled column by "
        "column; domain width = columns * spacing."),
    param::number<&ScenarioConfig::speed>(
        "speed", "m/s", param::closed(0, 1e4),
        "Initial speed: implosion towards the domain centre, random in random directions, "
        "unused by deposit (at rest)."),
    param::number<&ScenarioConfig::packing>(
        "packing", "fraction", param::open(0, 1),
        "random / deposit: area fraction of the discs in the box; the box width follows "
        "from particles, height and packing. Must be < 0.8 (validate)."),
};

}  // namespace demvp
