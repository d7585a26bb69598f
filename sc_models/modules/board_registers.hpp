// The register map of one RC1000-PP board as the host sees it behind the PCI bridge (section
// 4.1, Fig. 1: the board's control and status registers, the SRAM banks' arbitration and the DMA
// controller; section 4.3.9: the control unit's start, status and per-column counts), declared
// once: every register is one row of kMap (name, offset, access, reset value, the block that
// serves it, read mask, what it means). The models bind each row to a register object with its
// storage and callbacks (sc_models/modules/reg.hpp: ControlUnit for its block, RegisterFile for
// the rest); the host driver (sc_models/modules/host_cpu.cpp) addresses the rows by the names
// below; docs/architecture.md's table, "How the host reaches a board", is printed from kMap
// (sc_models/tools/gen_register_table.cpp). All registers are 32 bits, little-endian, at offsets
// from the register window's base (PciBridge::regs_offset).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string_view>

namespace demvp::sc::regs {

// How a register answers the host: a read returns its value (computed from the module's state,
// or stored); a write either stores the value and does nothing else, or acts (starts the FSM,
// changes an interrupt cause or the interrupt line, requests or releases a bank, queues a DMA
// job), which is what a debug write never does (sc_models/modules/reg.hpp).
enum class Access : uint8_t {
  r,       // read only
  w,       // write only; a write acts
  rw,      // read and write; a write stores the value and does nothing else
  rw_act,  // read and write; a write stores the value (if the register keeps one) and acts
  w1c,     // read; a write clears the bits written as 1 (the others stay) and acts
};
constexpr bool readable(Access a) { return a != Access::w; }
constexpr bool writable(Access a) { return a != Access::r; }
constexpr bool write_acts(Access a) { return a == Access::w || a == Access::rw_act || a == Access::w1c; }

// Who serves a row: the control unit (its block is forwarded by the register file unchanged) or
// the register file itself.
enum class Block : uint8_t { control_unit, register_file };

struct RegSpec {
  const char* name;
  uint64_t offset;
  Access access;
  // What a read returns after reset (a stored register: the value reset puts there). When it
  // depends on the board, reset_note says what it is and `reset` is not used.
  uint32_t reset;
  const char* reset_note;
  Block block;
  const char* meaning;
  uint32_t read_mask = ~0u;  // bits a read returns; the others read 0
  // An array, one register per local column of the board, `stride` bytes apart (0: a single
  // register). Its element k is at offset + stride k.
  uint64_t stride = 0;

  constexpr bool is_array() const { return stride != 0; }
  constexpr uint64_t at(uint64_t k) const { return offset + stride * k; }
};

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

// kCtrl bits.
constexpr uint32_t kCtrlStart = 1u << 0;  // start a run of STEPS steps (ignored while one runs)
constexpr uint32_t kCtrlAck = 1u << 1;    // acknowledge the done interrupt

// kStatus bits.
constexpr uint32_t kStatusDone = 1u << 0;     // the last run has ended
constexpr uint32_t kStatusRunning = 1u << 1;  // a run is in progress

// The map, in offset order.
inline constexpr RegSpec kMap[] = {
    {"CTRL", 0x000, Access::rw_act, 0, nullptr, Block::control_unit,
     "bit 0 start the run, bit 1 acknowledge the done interrupt", /*read_mask=*/0},
    {"STEPS", 0x004, Access::rw, 1, nullptr, Block::control_unit, "steps the next start runs"},
    {"STATUS", 0x008, Access::r, 0, nullptr, Block::control_unit, "bit 0 done, bit 1 running"},
    {"STEP", 0x00C, Access::r, 0, nullptr, Block::control_unit, "steps completed"},
    {"IRQ_STATUS", 0x010, Access::w1c, 0, nullptr, Block::register_file,
     "causes: bit 0 done (the control unit's interrupt; clearing it writes CTRL bit 1), bit 1 the "
     "board's first column written back, bit 2 its last column written back, bit 3 a DMA job "
     "queued with DMA_CTRL bit 2 ended, bit 8+i a queued host request got bank i"},
    {"IRQ_ENABLE", 0x014, Access::rw_act, kIrqDone, nullptr, Block::register_file,
     "causes that drive the interrupt line; causes latch whether enabled or not"},
    {"DONE_CYCLES_LO", 0x018, Access::r, 0, nullptr, Block::register_file,
     "the fast-clock cycle counter (from time 0) when the last run ended, bits 0-31"},
    {"DONE_CYCLES_HI", 0x01C, Access::r, 0, nullptr, Block::register_file, "the same, bits 32-63"},
    {"COLUMNS", 0x020, Access::r, 0, "n", Block::register_file, "the board's columns n"},
    {"BANK_REQUEST", 0x024, Access::w, 0, nullptr, Block::register_file,
     "bit i: the host requests bank i: granted at once if free, else queued behind the FPGA in "
     "request order"},
    {"BANK_RELEASE", 0x028, Access::w, 0, nullptr, Block::register_file,
     "bit i: the host gives bank i back (ignored for a bank it does not hold)"},
    {"BANK_GRANT", 0x02C, Access::r, 0, "2^banks - 1", Block::register_file,
     "bit i: the host owns bank i"},
    {"DMA_PCI_LO", 0x030, Access::rw, 0, nullptr, Block::register_file,
     "the DMA job's PCI address (host memory or another board's window), bits 0-31"},
    {"DMA_PCI_HI", 0x034, Access::rw, 0, nullptr, Block::register_file, "the same, bits 32-63"},
    {"DMA_LOCAL_LO", 0x038, Access::rw, 0, nullptr, Block::register_file,
     "the job's local address, bank x `sram.bank_bytes` + offset, bits 0-31"},
    {"DMA_LOCAL_HI", 0x03C, Access::rw, 0, nullptr, Block::register_file, "the same, bits 32-63"},
    {"DMA_LENGTH", 0x040, Access::rw, 0, nullptr, Block::register_file, "the job's bytes"},
    {"DMA_CTRL", 0x044, Access::rw_act, 0, nullptr, Block::register_file,
     "bit 0 queue the job the registers describe, bit 1 direction (1: board to PCI), bit 2 raise "
     "the DMA cause at its end; reads the last value written"},
    {"DMA_STATUS", 0x048, Access::r, 0, nullptr, Block::register_file,
     "bit 0 a job queued or running, bit 1 the last finished job failed"},
    {"DMA_DONE", 0x04C, Access::r, 0, nullptr, Block::register_file,
     "jobs finished since reset, modulo 2^32"},
    {"COLUMN_RECORDS", 0x100, Access::r, 0, "the column's records", Block::register_file,
     "records of the board's local column k in its SRAM area", ~0u, /*stride=*/8},
    {"COLUMN_STORED", 0x104, Access::r, 0, nullptr, Block::register_file,
     "the step (from 1) in which column k was last written back, 0 never", ~0u, /*stride=*/8},
};

// The row of that name; naming none fails the build where a constant is asked for.
constexpr const RegSpec& spec(std::string_view name) {
  for (const RegSpec& r : kMap)
    if (name == r.name) return r;
  throw std::logic_error("no such register");
}

// The rows by name, for the models and the host driver.
inline constexpr const RegSpec& kCtrl = spec("CTRL");
inline constexpr const RegSpec& kSteps = spec("STEPS");
inline constexpr const RegSpec& kStatus = spec("STATUS");
inline constexpr const RegSpec& kStep = spec("STEP");
inline constexpr const RegSpec& kIrqStatus = spec("IRQ_STATUS");
inline constexpr const RegSpec& kIrqEnable = spec("IRQ_ENABLE");
inline constexpr const RegSpec& kDoneCyclesLo = spec("DONE_CYCLES_LO");
inline constexpr const RegSpec& kDoneCyclesHi = spec("DONE_CYCLES_HI");
inline constexpr const RegSpec& kColumns = spec("COLUMNS");
inline constexpr const RegSpec& kBankRequest = spec("BANK_REQUEST");
inline constexpr const RegSpec& kBankRelease = spec("BANK_RELEASE");
inline constexpr const RegSpec& kBankGrant = spec("BANK_GRANT");
inline constexpr const RegSpec& kDmaPciLo = spec("DMA_PCI_LO");
inline constexpr const RegSpec& kDmaPciHi = spec("DMA_PCI_HI");
inline constexpr const RegSpec& kDmaLocalLo = spec("DMA_LOCAL_LO");
inline constexpr const RegSpec& kDmaLocalHi = spec("DMA_LOCAL_HI");
inline constexpr const RegSpec& kDmaLength = spec("DMA_LENGTH");
inline constexpr const RegSpec& kDmaCtrl = spec("DMA_CTRL");
inline constexpr const RegSpec& kDmaStatus = spec("DMA_STATUS");
inline constexpr const RegSpec& kDmaDone = spec("DMA_DONE");
inline constexpr const RegSpec& kColumnRecords = spec("COLUMN_RECORDS");
inline constexpr const RegSpec& kColumnStored = spec("COLUMN_STORED");

// One past the last byte of a row (an array of `columns` elements).
constexpr uint64_t end_of(const RegSpec& r, int columns) {
  if (!r.is_array()) return r.offset + 4;
  return columns <= 0 ? r.offset : r.at(static_cast<uint64_t>(columns) - 1) + 4;
}

// [begin, end) of a block's rows (the control unit's: the range the register file forwards).
constexpr uint64_t block_begin(Block b) {
  uint64_t lo = ~uint64_t{0};
  for (const RegSpec& r : kMap)
    if (r.block == b && r.offset < lo) lo = r.offset;
  return lo;
}
constexpr uint64_t block_end(Block b, int columns = 0) {
  uint64_t hi = 0;
  for (const RegSpec& r : kMap)
    if (r.block == b && end_of(r, columns) > hi) hi = end_of(r, columns);
  return hi;
}

// The map's rules, checked when it is compiled: offsets in order and word-aligned, no two rows
// on one word, no two of one name, the arrays last (interleaved: one stride, their offsets
// within it), every block one contiguous range, reset values within the read mask.
constexpr bool map_is_valid() {
  const size_t n = sizeof kMap / sizeof kMap[0];
  for (size_t i = 0; i < n; ++i) {
    const RegSpec& r = kMap[i];
    if (r.offset % 4 != 0 || r.stride % 4 != 0) return false;
    if ((r.reset & ~r.read_mask) != 0) return false;
    if (i > 0 && kMap[i - 1].offset >= r.offset) return false;
    for (size_t j = 0; j < i; ++j) {
      const RegSpec& q = kMap[j];
      if (std::string_view(q.name) == r.name) return false;
      if (q.is_array() && !r.is_array()) return false;  // the arrays come last
      if (q.is_array() && (q.stride != r.stride || r.offset - q.offset >= q.stride)) return false;
      if (!q.is_array() && q.offset + 4 > r.offset) return false;
    }
  }
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = i + 1; k < j; ++k)
        if (kMap[i].block == kMap[j].block && kMap[k].block != kMap[i].block) return false;
  return true;
}
static_assert(map_is_valid(), "board_registers.hpp: the register map breaks its rules");

// Bytes of the register window for a board of `columns` columns: the registers and the column
// table, rounded up to a power of two of at least 4 KB.
constexpr uint64_t window_bytes(int columns) {
  uint64_t need = 0;
  for (const RegSpec& r : kMap)
    if (end_of(r, columns) > need) need = end_of(r, columns);
  uint64_t w = 0x1000;
  while (w < need) w *= 2;
  return w;
}

}  // namespace demvp::sc::regs
