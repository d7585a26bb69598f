// The [pci] section: the PCI bus, the boards' DMA engines and PCI-PCI bridges (section 4.1), the
// parameters of PciBus, DmaEngine and PciBridge (sc_models/modules/).
// The struct: the parameters and their defaults; kPciParams: each one's key, unit, range and
// description (config/params/param.hpp).
#pragma once

#include <cstdint>

#include "config/params/param.hpp"

namespace demvp {

struct PciConfig {
  double bus_bandwidth = 12e6;
  double dma_bandwidth = 12e6;
  double transaction_overhead = 2e-6;
  int burst_bytes = 4096;
  double bridge_latency_ns = 250;
};

inline constexpr Param<PciConfig> kPciParams[] = {
    param::number<&PciConfig::bus_bandwidth>(
        "bus_bandwidth", "B/s", param::closed(1e3, 1e12),
        "Sustained payload throughput of the shared PCI bus (12 MB/s)."),
    param::number<&PciConfig::dma_bandwidth>("dma_bandwidth", "B/s", param::closed(1e3, 1e12),
                                             "Throughput cap of one board's DMA engine."),
    param::number<&PciConfig::transaction_overhead>("transaction_overhead", "s",
                                                    param::closed(0, 1),
                                                    "Per-transaction cost (arbitration, set-up)."),
    param::integer<&PciConfig::burst_bytes>("burst_bytes", "bytes", 4, 1 << 24,
                                            "Largest transaction; longer transfers are split."),
    param::number<&PciConfig::bridge_latency_ns>(
        "bridge_latency_ns", "ns", param::closed(0, 1e6),
        "Latency of one transaction through a board's PCI-PCI bridge and local-bus decode "
        "(section 4.1, Fig. 1), to an SRAM bank window or to the FPGA's registers alike, "
        "added to the bus time. The paper gives no figure: 250 ns is the model's "
        "assumption (docs/hardware-rules.md)."),
};

}  // namespace demvp
