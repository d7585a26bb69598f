#include "top/fault_injector.hpp"

#include <algorithm>
#include <stdexcept>

#include "engine/record.hpp"

namespace demvp {

FaultInjector::FaultInjector(sc_core::sc_module_name name, const Config& cfg, hw::EngineSet& engine,
                             std::vector<sc::Board*> boards, uint64_t record_bytes, uint64_t column_bytes)
    : sc_core::sc_module(name),
      m_cfg(cfg),
      m_engine(engine),
      m_boards(std::move(boards)),
      m_record_bytes(record_bytes),
      m_column_bytes(column_bytes) {}

bool FaultInjector::has_bram_fault() const {
  return std::any_of(m_faults.begin(), m_faults.end(), [](const Fault& f) { return f.bram >= 0; });
}

void FaultInjector::at_boundary(int64_t steps) {
  for (Fault& f : m_faults)
    if (!f.done && f.side < 0 && f.step == steps) inject(f);
}

// An edge column has landed in `board`'s halo area `which`: a fault due on that lane in this
// step flips its bit there, as if on the way.
void FaultInjector::in_flight(size_t board, int which, int64_t step) {
  for (Fault& f : m_faults) {
    if (f.done || f.side < 0 || f.step != step + 1) continue;
    const int dst = f.side == 0 ? f.board - 1 : f.board + 1;
    if (dst != static_cast<int>(board) || which != (f.side == 0 ? 1 : 0)) continue;
    const auto [bank, offset] = m_boards[board]->halo_location(which);
    flip_bit(m_boards[board]->bank(bank), offset + f.offset, f.bit);
    watch_fault(f, static_cast<int>(board), bank, offset + f.offset);
    const sc::Board& src = *m_boards[static_cast<size_t>(f.board)];
    const int k = f.side == 0 ? src.first_column() : src.first_column() + src.columns() - 1;
    note_hit(f, k, f.offset, m_engine.kept(k));  // the kept records are what the exchange carries
  }
}

void FaultInjector::watch_fault(Fault& f, int board, int bank, uint64_t offset) {
  f.watch_board = board;
  f.watch_bank = bank;
  f.watch = m_boards[static_cast<size_t>(board)]->bank(bank).watch(offset);
}

int FaultInjector::read(const Fault& f) const {
  if (!f.done || f.watch < 0) return -1;
  return m_boards[static_cast<size_t>(f.watch_board)]->bank(f.watch_bank).watch_state(f.watch) ==
                 sc::SramBank::kRead
             ? 1
             : 0;
}

void FaultInjector::flip_bit(sc::SramBank& bank, uint64_t offset, int bit) {
  uint8_t byte = 0;
  bank.dbg_read(offset, &byte, 1);
  byte = static_cast<uint8_t>(byte ^ (1u << bit));
  bank.dbg_write(offset, &byte, 1);
}

// A fault landed at byte `in_area` of column k's records, of which the first `records` are
// real: the record and particle it hit, if any.
void FaultInjector::note_hit(Fault& f, int k, uint64_t in_area, int records) {
  f.done = true;
  f.column = k;
  if (k < 0) return;
  const uint64_t r = in_area / m_record_bytes;
  if (r < static_cast<uint64_t>(records)) {
    f.record = static_cast<int64_t>(r);
    f.id = m_engine.part(m_engine.owner(k)).column_ids(k)[r];
  }
}

void FaultInjector::add(const Fault& f) {
  if (m_bram_closed && f.bram >= 0) throw std::logic_error("FaultInjector::add: a block-RAM fault after the work went ahead");
  if (f.side >= 0 && (f.board + (f.side == 0 ? -1 : 1) < 0 || f.board + (f.side == 0 ? -1 : 1) >= static_cast<int>(m_boards.size())))
    throw ConfigError("--inject-fault exchange=" + std::to_string(f.board) + (f.side == 0 ? ".left" : ".right") +
                      ": board " + std::to_string(f.board) + " has no neighbour on that side; allowed: " +
                      (static_cast<int>(m_boards.size()) < 2 ? std::string("none (one board exchanges nothing)")
                                    : "0.right .. " + std::to_string(static_cast<int>(m_boards.size()) - 2) + ".right, 1.left .. " +
                                          std::to_string(static_cast<int>(m_boards.size()) - 1) + ".left"));
  if (f.bram >= 0) {
    if (m_engine.constants().fmt.w != 16 || m_cfg.fpga.slot_policy == SlotPolicy::nearest)
      throw ConfigError("--inject-fault bram=: the block RAM's word layout is modelled for fpga.word_bits = 16 and "
                        "fpga.slot_policy = sector or first only; allowed: those settings");
    const uint64_t slot_bytes = static_cast<uint64_t>(m_cfg.fpga.bram_capacity) * bram_record_bytes();
    if (f.offset >= slot_bytes)
      throw ConfigError("--inject-fault offset=" + std::to_string(f.offset) + " in a block RAM: allowed: 0 .. " +
                        std::to_string(slot_bytes - 1) + " (fpga.bram_capacity records of " +
                        std::to_string(bram_record_bytes()) + " bytes)");
  }
  if (f.side >= 0 && f.offset >= m_column_bytes)
    throw ConfigError("--inject-fault offset=" + std::to_string(f.offset) + " in an edge column: allowed: 0 .. " +
                      std::to_string(m_column_bytes - 1) + " (fpga.bram_capacity records of " +
                      std::to_string(m_record_bytes) + " bytes)");
  m_faults.push_back(f);
}

uint64_t FaultInjector::bram_record_bytes() const {
  const hw::Constants& k = m_engine.constants();
  return 2ull * static_cast<uint64_t>(k.fmt.w) *
         static_cast<uint64_t>(hw::bram_entries_per_particle(std::min(m_cfg.fpga.slots, hw::kMaxSlots), k.fmt.w, 0));
}

namespace {
// Bit `bit` of a 16-bit two's-complement word held sign-extended in v.
void flip16(int32_t& v, int bit) { v = static_cast<int16_t>(static_cast<uint16_t>(v) ^ (1u << bit)); }
}  // namespace

// A column has just been loaded into a block-RAM slot of `board`: a block-RAM fault due there
// in this step flips its bit in the record the slot holds (the engine's copy is what the slot
// holds), in the paper's word order (sc_models/engine/record.hpp): x, y, theta, vx, vy, omega,
// Fx, Fy, M, the type flag, the 32-bit identity, then per slot its reference, normal and shear
// force. A reference that then names no particle empties its slot (counted, as from SRAM).
void FaultInjector::bram_loaded(int board, int k) {
  for (Fault& f : m_faults) {
    if (f.done || f.bram < 0 || f.board != board) continue;
    const hw::ColumnEngine& e = m_engine.part(board);
    if (f.step != e.step() + 1 || m_boards[static_cast<size_t>(board)]->bram(f.bram).column() != k) continue;
    f.done = true;
    f.column = k;
    const uint64_t rb = bram_record_bytes();
    const uint64_t r = f.offset / rb;
    if (r >= static_cast<uint64_t>(e.population(k))) continue;
    std::vector<hw::Record> recs = e.column(k);
    hw::Record& rec = recs[r];
    f.record = static_cast<int64_t>(r);
    f.id = rec.id;
    const int word = static_cast<int>(f.offset % rb) / 2, bit = static_cast<int>(f.offset % 2) * 8 + f.bit;
    static const char* const kWords[] = {"x", "y", "theta", "vx", "vy", "omega", "fx", "fy", "m"};
    int32_t* const fields[] = {&rec.x, &rec.y, &rec.theta, &rec.vx, &rec.vy, &rec.w, &rec.fx, &rec.fy, &rec.m};
    const int slots = std::min(m_cfg.fpga.slots, hw::kMaxSlots);
    const std::string at = " bit " + std::to_string(bit);
    if (word < 9) {
      flip16(*fields[word], bit);
      f.field = kWords[word] + at;
    } else if (word == 9) {
      rec.type = static_cast<uint16_t>(rec.type ^ (1u << bit));
      f.field = "type" + at;
    } else if (word < 12) {
      f.field = "identity" + at + " (the simulator keeps identities: no effect)";
    } else if (word < 12 + 3 * slots) {
      const int sl = (word - 12) / 3, part = (word - 12) % 3;
      hw::Slot& slot = rec.slots[static_cast<size_t>(sl)];
      const std::string name = "slot " + std::to_string(sl) + (part == 0 ? " reference" : part == 1 ? " fn" : " fs");
      if (slot.state == hw::SlotState::empty) {
        f.field = name + at + " (an empty slot: no effect)";
      } else if (part == 0) {
        slot.id = (slot.id & ~0xffffu) | ((slot.id ^ (1u << bit)) & 0xffffu);
        f.field = name + at;
      } else {
        int32_t v = part == 1 ? slot.fn : slot.fs;
        flip16(v, bit);
        if (part == 1) slot.fn = v;
        else slot.fs = v;
        f.field = name + at;
      }
    } else {
      f.field = "unused bits (no effect)";
    }
    m_engine.part(board).put_column(k, recs);
  }
}

void FaultInjector::inject(Fault& f) {
  sc::Board& b = *m_boards[static_cast<size_t>(f.board)];
  flip_bit(b.bank(f.bank), f.offset, f.bit);
  watch_fault(f, f.board, f.bank, f.offset);
  uint64_t in_area = 0;
  const int k = b.column_at(f.bank, f.offset, in_area);
  note_hit(f, k, in_area, k < 0 ? 0 : m_engine.population(k));
}

}  // namespace demvp
