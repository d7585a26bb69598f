// The [sram] section: one board's SRAM banks (section 4.1), the parameters of SramBank
// (sc_models/modules/sram_bank.hpp) and of the bridge's bank windows.
// The struct: the parameters and their defaults; kSramParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

struct SramConfig {
  int banks = 4;
  int64_t bank_bytes = 2 * 1024 * 1024;
  int word_bits = 32;
  double access_ns = 33.3;
};

inline constexpr Param<SramConfig> kSramParams[] = {
    param::integer<&SramConfig::banks>("banks", "banks", 1, 16, "SRAM banks per board (4)."),
    param::integer<&SramConfig::bank_bytes>("bank_bytes", "bytes", 1024, int64_t{1} << 34,
                                            "Bytes per SRAM bank (2 MiB)."),
    param::integer<&SramConfig::word_bits>("word_bits", "bits", 8, 64,
                                           "Width of one SRAM bank (32); a multiple of 8."),
    param::number<&SramConfig::access_ns>("access_ns", "ns", param::left_open(0, 1e6),
                                          "Access time of one SRAM word, from either side."),
};

}  // namespace demvp
