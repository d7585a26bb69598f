// The [platform] section: the boards on the bus and their edge-column exchange (section 6).
// The struct: the parameters and their defaults; kPlatformParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

// Path of the edge columns between boards (section 6.1, Eq. 6): through host memory, or
// board to board.
enum class ExchangePath { host, peer };

struct PlatformConfig {
  int boards = 1;
  ExchangePath exchange = ExchangePath::host;
};

inline constexpr Param<PlatformConfig> kPlatformParams[] = {
    param::integer<&PlatformConfig::boards>("boards", "boards", 1, 1024,
                                            "RC1000-PP boards on the PCI bus (section 6)."),
    param::word<&PlatformConfig::exchange>(
        "exchange", "host peer",
        "Edge-column exchange between boards (section 6.1, Eq. 6): host = each board's "
        "edge columns are read into host memory by its DMA and written into the "
        "neighbours' SRAM by theirs (four column transfers per board and step); peer = "
        "the source board's DMA writes into the neighbour's SRAM window directly "
        "(docs/multiboard.md)."),
};

}  // namespace demvp
