// Where a board's columns live in its SRAM (Eq. 9; docs/architecture.md, "SRAM layout"): a pure
// function of the [fpga] and [sram] parameters and the board's column range. The board's interface
// unit addresses its column areas with it, and the host driver, which computes it from the same
// configuration when it downloads the particles (section 4.2), programs its DMA jobs with it.
#pragma once

#include <cstdint>
#include <utility>

#include "config/params/fpga.hpp"
#include "config/params/sram.hpp"

namespace demvp::sc {

struct ColumnLayout {
  int first_column = 0;   // global index of the board's first column
  int columns = 0;        // the board's columns
  int banks = 1;
  uint64_t bank_bytes = 0;
  uint64_t column_bytes = 0;  // one column area: fpga.bram_capacity records
  int columns_per_bank = 1;
  bool paired = false;        // banks in pairs, areas alternating (the paper schedule)

  ColumnLayout() = default;
  ColumnLayout(const FpgaConfig& fpga, const SramConfig& sram, uint64_t record_bytes,
               int first_column, int columns);

  // Bank and byte offset of column area `area`: areas 0 and 1 hold the neighbours' edge
  // columns, the board's columns follow.
  std::pair<int, uint64_t> area(int area) const;
  // Global column k.
  std::pair<int, uint64_t> column(int k) const { return area(k - first_column + 2); }
  // A neighbour's edge column (which: 0 left, 1 right).
  std::pair<int, uint64_t> halo(int which) const { return area(which); }
  // The register window follows the banks in the board's PCI window (PciBridge).
  uint64_t regs_offset() const { return static_cast<uint64_t>(banks) * bank_bytes; }
};

}  // namespace demvp::sc
