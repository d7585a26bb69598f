// The register map of one RC1000-PP board as the host sees it behind the PCI bridge (section
// 4.1, Fig. 1: the board's control and status registers, the SRAM banks' arbitration and the DMA
// controller; section 4.3.9: the control unit's start, status and per-column counts). These
// offsets are the interface between the host driver (sc_models/modules/host_cpu.cpp) and the
// board's register file (sc_models/modules/register_file.cpp); docs/architecture.md, "How the
// host reaches a board", has the table. All registers are 32 bits, little-endian, at offsets
// from the register window's base (PciBridge::regs_offset).
#pragma once

#include <cstdint>

namespace demvp::sc::regs {

// The control unit's own registers, forwarded unchanged (sc_models/modules/control_unit.hpp).
constexpr uint64_t kCtrl = 0x000;    // W: bit 0 start, bit 1 acknowledge the done interrupt
constexpr uint64_t kSteps = 0x004;   // R/W: steps the next start runs
constexpr uint64_t kStatus = 0x008;  // R: bit 0 done, bit 1 running
constexpr uint64_t kStep = 0x00C;    // R: steps completed
constexpr uint64_t kControlEnd = 0x010;  // end of the forwarded block

// The register file's own registers.
constexpr uint64_t kIrqStatus = 0x010;     // R, write 1 to clear: the interrupt causes below
constexpr uint64_t kIrqEnable = 0x014;     // R/W: the causes that drive the interrupt line
constexpr uint64_t kDoneCyclesLo = 0x018;  // R: fast-clock cycle counter at the last done
constexpr uint64_t kDoneCyclesHi = 0x01C;
constexpr uint64_t kColumns = 0x020;       // R: the board's columns
constexpr uint64_t kBankRequest = 0x024;   // W: bit i, the host requests bank i
constexpr uint64_t kBankRelease = 0x028;   // W: bit i, the host gives bank i back
constexpr uint64_t kBankGrant = 0x02C;     // R: bit i, the host owns bank i
constexpr uint64_t kDmaPciLo = 0x030;      // R/W: the job's PCI address
constexpr uint64_t kDmaPciHi = 0x034;
constexpr uint64_t kDmaLocalLo = 0x038;    // R/W: the job's local address, bank x bank bytes + offset
constexpr uint64_t kDmaLocalHi = 0x03C;
constexpr uint64_t kDmaLength = 0x040;     // R/W: the job's bytes
constexpr uint64_t kDmaCtrl = 0x044;       // W: bits below; reads the last value written
constexpr uint64_t kDmaStatus = 0x048;     // R: bit 0 busy, bit 1 the last finished job failed
constexpr uint64_t kDmaDone = 0x04C;       // R: jobs finished since reset (modulo 2^32)
constexpr uint64_t kOwnEnd = 0x050;        // [kOwnEnd, kColumnBase): reserved
// Per local column k: records in its SRAM area and the step (counted from 1) in which it was last
// written back (0: never), at kColumnBase + kColumnStride k and + 4.
constexpr uint64_t kColumnBase = 0x100;
constexpr uint64_t kColumnStride = 8;

// kIrqStatus / kIrqEnable bits.
constexpr uint32_t kIrqDone = 1u << 0;         // the control unit's done interrupt (level)
constexpr uint32_t kIrqFirstStored = 1u << 1;  // the board's first column was written back
constexpr uint32_t kIrqLastStored = 1u << 2;   // the board's last column was written back
constexpr uint32_t kIrqDma = 1u << 3;          // a DMA job queued with kDmaIrq has finished
constexpr int kIrqBankShift = 8;               // bit 8 + i: a queued host request got bank i
constexpr uint32_t irq_bank(int bank) { return 1u << (kIrqBankShift + bank); }
constexpr int kMaxBanks = 16;  // sram.banks' range

// kDmaCtrl bits.
constexpr uint32_t kDmaStart = 1u << 0;      // queue the job the registers describe
constexpr uint32_t kDmaToPci = 1u << 1;      // direction: board -> PCI (0: PCI -> board)
constexpr uint32_t kDmaIrq = 1u << 2;        // raise kIrqDma when this job has finished

// Bytes of the register window for a board of `columns` columns: the fixed registers and the
// column table, rounded up to a power of two of at least 4 KB.
constexpr uint64_t window_bytes(int columns) {
  const uint64_t need = kColumnBase + kColumnStride * static_cast<uint64_t>(columns < 0 ? 0 : columns);
  uint64_t w = 0x1000;
  while (w < need) w *= 2;
  return w;
}

}  // namespace demvp::sc::regs
