// The [host] section: the host CPU (section 4.2), its software cost model (Tables 1-3) and its
// driver.
// The struct: the parameters and their defaults; kHostParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

struct HostConfig {
  double cpu_hz = 1e9;
  double cycles_add = 1, cycles_mul = 1, cycles_div = 20, cycles_sqrt = 20;
  double software_scale = 0;  // 0 = fit: fitted at start-up (docs/host-cost-model.md)
  double interrupt_latency = 10e-6;
};

inline constexpr Param<HostConfig> kHostParams[] = {
    param::number<&HostConfig::cpu_hz>("cpu_hz", "Hz", param::closed(1e3, 1e10),
                                       "Host CPU clock (Pentium III, 1 GHz)."),
    param::number<&HostConfig::cycles_add>(
        "cycles_add", "cycles", param::closed(0, 1e6),
        "Software cost model: cycles per addition (Tables 1-3)."),
    param::number<&HostConfig::cycles_mul>("cycles_mul", "cycles", param::closed(0, 1e6),
                                           "Software cost model: cycles per multiplication."),
    param::number<&HostConfig::cycles_div>("cycles_div", "cycles", param::closed(0, 1e6),
                                           "Software cost model: cycles per division."),
    param::number<&HostConfig::cycles_sqrt>("cycles_sqrt", "cycles", param::closed(0, 1e6),
                                            "Software cost model: cycles per square root."),
    param::number_or_zero<&HostConfig::software_scale>(
        "software_scale", "fit", "ratio", param::left_open(0, 1e6),
        "Scale of the software cost model; fit = fitted at start-up to the paper's "
        "single software figure (3120 s, 100,000 particles, 1000 steps)."),
    param::number<&HostConfig::interrupt_latency>(
        "interrupt_latency", "s", param::closed(0, 1),
        "Driver wake-up after the board's done interrupt."),
};

}  // namespace demvp
