#include "modules/column_layout.hpp"

#include <algorithm>

namespace demvp::sc {

ColumnLayout::ColumnLayout(const FpgaConfig& fpga, const SramConfig& sram, uint64_t record_bytes,
                           int first, int n)
    : first_column(first),
      columns(n),
      banks(sram.banks),
      bank_bytes(static_cast<uint64_t>(sram.bank_bytes)),
      column_bytes(static_cast<uint64_t>(fpga.bram_capacity) * record_bytes) {
  columns_per_bank = column_bytes == 0 ? 0 : static_cast<int>(bank_bytes / column_bytes);
  paired = fpga.schedule == Schedule::paper && banks >= 2;
}

// Column areas in bank order. Paired: the banks form pairs (0, 1), (2, 3), ... and a pair's areas
// alternate between its two banks, so that the column the interface unit writes back and the
// one it reads next (five areas on, in the paper schedule) are always in different banks. The
// board's areas are spread evenly over the pairs, so that the FPGA leaves the first pair, which
// holds the neighbours' edge columns and the board's first column, part-way through the step
// and the host can transfer them meanwhile (section 6.1, Fig. 12). A bank without a partner
// takes the areas the pairs cannot hold, in order.
std::pair<int, uint64_t> ColumnLayout::area(int a) const {
  const int per_bank = columns_per_bank;
  if (!paired) return {a / per_bank, static_cast<uint64_t>(a % per_bank) * column_bytes};
  const int pairs = banks / 2, areas = columns + 2;
  const int per_pair = std::min(2 * per_bank, (areas + pairs - 1) / pairs);
  const int pair = a / per_pair, in = a % per_pair;
  if (pair >= pairs) return {2 * pairs, static_cast<uint64_t>(a - pairs * per_pair) * column_bytes};
  return {2 * pair + in % 2, static_cast<uint64_t>(in / 2) * column_bytes};
}

}  // namespace demvp::sc
