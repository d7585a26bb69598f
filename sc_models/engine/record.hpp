// The particle record: what one block-RAM entry pair holds (paper section 4.3.8: "two 256 bit
// entries for each particle"), as the engine keeps it. Its SRAM form (the bytes a record takes
// in the board's SRAM banks, in host memory and in the boards' edge exchange) is
// engine/sram_record.hpp; docs/record-layout.md shows both.
#pragma once

#include <array>
#include <cstdint>

namespace demvp::hw {

constexpr int kMaxSlots = 10;  // fpga.slots <= kMaxSlots (the paper's design has 6)
constexpr int kBramSlots = 6;  // section 4.3.8: six dual-port block RAMs, a column each

enum class SlotState : uint8_t {
  empty,    // free
  old,      // a contact of the previous step, not yet confirmed by this step's contact check
  current,  // found by this step's contact check; the force update evaluates it
};

// One neighbour slot. In the hardware a slot holds a 16-bit neighbour reference (the low 16
// bits of the neighbour's id, `tag`) and the stored normal and shear force of that contact.
// `id` is the simulator's full id of the neighbour, kept to find its record and to count
// reference aliases (two neighbours with the same tag), which the hardware could not detect.
//
// Packed into 12 bytes (speed: the engine streams every record each step): fn and state share
// one 32-bit word. fn and fs are saturated to the datapath word (fpga.word_bits <= 24), so a
// 24-bit signed field holds every value they can take; state needs 2 bits.
struct Slot {
  uint32_t id;
  int32_t fn : 24;
  SlotState state : 8;
  int32_t fs;
  Slot() : id(0), fn(0), state(SlotState::empty), fs(0) {}
  Slot(uint32_t id_, SlotState state_, int32_t fn_, int32_t fs_)
      : id(id_), fn(fn_), state(state_), fs(fs_) {}
  uint16_t tag() const { return static_cast<uint16_t>(id & 0xffffu); }
  bool zero() const { return id == 0 && fn == 0 && state == SlotState::empty && fs == 0; }  // Slot{}
};
static_assert(sizeof(Slot) == 12, "Slot is packed into three 32-bit words");
// fpga.slot_policy = sector: a neighbour's tag is the low kSectorTagBits bits of its id (the paper
// record keeps only these), and from the contact check to the force update a slot's fn holds
// kSectorHistory | the tag of the neighbour its fs belongs to (0: no history; ColumnEngine::
// insert_sector).
constexpr int kSectorTagBits = 8;
constexpr uint32_t kTagMask = (1u << kSectorTagBits) - 1;
constexpr int32_t kSectorHistory = 1 << kSectorTagBits;
constexpr int kSlotForceBits = 24;  // fn: the widest datapath word (fpga.word_bits <= 24)

// The block-RAM record of one particle: 16-bit x, y, theta, vx, vy, omega, Fx, Fy, M, a type
// flag, the particle's 32-bit id, and `slots` neighbour references with their normal and shear
// forces: 9 + 1 + 2 + 3 x slots 16-bit words; with the paper's six slots 9 + 1 + 2 + 6 + 12 = 30
// words = 480 of the 512 bits of two 256-bit entries. Seven to ten slots (33 .. 42 words) need a
// third entry (bram_words_per_particle, bram_entries_per_particle below; the resource model
// charges its block RAM, sc_models/resources/resources.hpp). fpga.slot_policy = nearest adds a
// distance field per slot (slot_distance_bits). Held here in int32 for speed; every value stays
// within the datapath's word length.
//
// Aligned to a 64-byte cache line (192 bytes, three lines; speed only): the fields every unit
// reads each step (id to m, 48 bytes) then lie in one line, the first, and a record without
// contacts costs the engine's passes one line of memory traffic instead of one or two of the
// unaligned 188-byte record.
struct alignas(64) Record {
  uint32_t id = 0;
  uint16_t type = 0;  // bit 0: fixed (never moves)
  // Bit s: slots[s] is not empty. Derived from the slots (the engine keeps it with them; not a
  // hardware field): the force update skips a record without contacts without reading its
  // slots, which lie in other cache lines (speed only).
  uint16_t live = 0;
  // Bit s: slots[s]'s pair was a true contact (d < 2R) when the contact check last wrote the slot.
  // Not a hardware field: the simulator's, to count the true contacts that fpga.slot_policy =
  // nearest displaces (EngineStats::slot_replaced_touching). Written only under that policy.
  uint16_t touch = 0;
  // Not a hardware field: the domain flags of the position the record started the step from
  // (bit 0 outside the domain, bit 1 at the position word's edge), which the movement update
  // forms from the loaded record before it moves it and the store reads to count each domain exit
  // and position clamp once (ColumnEngine::store). Derived from the record's bytes each step.
  uint8_t was = 0;
  int32_t x = 0, y = 0, theta = 0, vx = 0, vy = 0, w = 0;  // x relative to the column
  int32_t fx = 0, fy = 0, m = 0;                           // sums written by the force unit
  std::array<Slot, kMaxSlots> slots{};
  // fpga.slot_policy = nearest: each slot's distance field, the bounding-box measure
  // |dx| + |dy| of its pair in pos raw (below 2 x 2R = 2^(pos_frac_bits + 1)) as the contact check
  // last wrote it, shifted right to its slot_distance_bits bits. Zero under `first`.
  std::array<uint16_t, kMaxSlots> dist{};
  bool fixed() const { return type & 1u; }
  // No distance field and no touch bit set (what fpga.slot_policy = first leaves).
  bool no_distances() const {
    for (uint16_t d : dist)
      if (d != 0) return false;
    return touch == 0;
  }
};
static_assert(sizeof(Record) == 192 && alignof(Record) == 64, "a record takes three cache lines");

constexpr int kBramWordsPerParticle = 30;   // 16-bit words used of the 32 in two entries (6 slots)
constexpr int kBramEntriesPerParticle = 2;  // 256-bit entries (6 slots)
constexpr int kSlotDistanceMaxBits = 16;    // the widest distance field (fpga.slot_policy = nearest)

// The distance field of one slot under fpga.slot_policy = nearest: |dx| + |dy| < 2^(pos_frac_bits
// + 1) needs pos_frac_bits + 1 bits (11 at the 16-bit word's Q5.10); wider positions keep their
// top kSlotDistanceMaxBits bits (only the order of the distances matters).
constexpr int slot_distance_bits(int pos_frac_bits) {
  return pos_frac_bits + 1 < kSlotDistanceMaxBits ? pos_frac_bits + 1 : kSlotDistanceMaxBits;
}
// Words of the record with `slots` slots at word length w (16-bit words at w = 16; the entries
// are w x 16 bits wide), distance fields (bits each, 0 without them) included, and the 256-bit
// (at 16 bits) entries they take.
constexpr int bram_record_bits(int slots, int w, int distance_bits) {
  return (12 + 3 * slots) * w + slots * distance_bits;
}
constexpr int bram_entries_per_particle(int slots, int w, int distance_bits) {
  return (bram_record_bits(slots, w, distance_bits) + 16 * w - 1) / (16 * w);
}
static_assert(bram_entries_per_particle(6, 16, 0) == kBramEntriesPerParticle, "the paper's record: two entries");
static_assert(bram_record_bits(6, 16, 0) == 16 * kBramWordsPerParticle, "the paper's record: 480 bits");

}  // namespace demvp::hw
