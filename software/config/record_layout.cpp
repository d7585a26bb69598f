#include "config/record_layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace demvp {

namespace {

std::string qformat(int w, int f) { return "Q" + std::to_string(w - f - 1) + "." + std::to_string(f); }

struct Builder {
  RecordLayoutTable& t;
  void add(RecordValue v, int slot, int bit, int bits, bool is_signed, const std::string& name,
           const std::string& what, bool low_bits = false) {
    RecordField f;
    f.value = v;
    f.slot = slot;
    f.bit = bit;
    f.bits = bits;
    f.is_signed = is_signed;
    f.low_bits = low_bits;
    f.name = name;
    f.what = what;
    t.fields.push_back(f);
  }
};

// Every field of the engine's record, each value in the smallest whole number of bytes
// (docs/record-layout.md, "Why each field has the width it has").
void full_layout(RecordLayoutTable& t, int w, const std::string& pos, const std::string& vel,
                 const std::string& ang, uint64_t max_id) {
  Builder b{t};
  int byte = 0;  // next free byte
  auto value = [&](RecordValue v, int slot, const std::string& name, int bits, bool is_signed,
                   const std::string& what) {
    b.add(v, slot, 8 * byte, bits, is_signed, name, what);
    byte += (bits + 7) / 8;
  };
  int id_bytes = 1;
  while (id_bytes < 4 && (max_id >> (8 * id_bytes)) != 0) ++id_bytes;
  const int idb = 8 * id_bytes;
  value(RecordValue::id, -1, "id", idb, false, "particle id (Record::id), the bytes the largest id needs");
  // The shared group: the fixed flag, the slot states, then x in the rest of its bytes.
  int bit = 8 * byte;
  b.add(RecordValue::type, -1, bit++, 1, false, "type", "bit 0 of Record::type: fixed particle");
  for (int s = 0; s < t.slots; ++s, bit += 2)
    b.add(RecordValue::slot_state, s, bit, 2, false, "slot" + std::to_string(s) + ".state",
          "contact slot " + std::to_string(s) + ": 0 empty, 1 old, 2 current");
  t.x_bits = 8 * ((bit + w + 1 + 7) / 8) - bit;  // at least w + 1 bits
  b.add(RecordValue::x, -1, bit, t.x_bits, true, "x",
        "x relative to the column's left boundary, " + pos + " with " + std::to_string(t.x_bits - w) +
            " more integer bits (a stored x can lie beyond the word: docs/record-layout.md)");
  bit += t.x_bits;
  byte = (bit + 7) / 8;
  value(RecordValue::y, -1, "y", w, true, "y relative to mid-height, " + pos);
  value(RecordValue::theta, -1, "theta", w, true, ang);
  value(RecordValue::vx, -1, "vx", w, true, "velocity, " + vel);
  value(RecordValue::vy, -1, "vy", w, true, "velocity, " + vel);
  value(RecordValue::w, -1, "w", w, true, "angular velocity (omega), " + vel.substr(0, vel.find(' ')) + " rad/step");
  value(RecordValue::fx, -1, "fx", w, true, "force sum Fx (velocity increment), " + vel);
  value(RecordValue::fy, -1, "fy", w, true, "force sum Fy (velocity increment), " + vel);
  value(RecordValue::m, -1, "m", w, true, "moment sum M / R, " + vel);
  for (int s = 0; s < t.slots; ++s) {
    const std::string n = "slot" + std::to_string(s);
    value(RecordValue::slot_ref, s, n + ".ref", idb, false, "neighbour's id (the hardware's reference: low 16 bits)");
    value(RecordValue::slot_fn, s, n + ".fn", w - 1, false, "stored normal force (>= 0), " + vel);
    value(RecordValue::slot_fs, s, n + ".fs", w, true, "stored shear spring force, " + vel);
  }
  t.bytes = (byte + 3) / 4 * 4;
  t.max_id = (uint64_t{1} << idb) - 1;
  t.slot_states = true;
}

// The paper's 17 16-bit items at the default word and slot count (see the header).
void paper_layout(RecordLayoutTable& t, int w, const std::string& pos, const std::string& vel,
                  const std::string& ang, uint64_t max_id) {
  if (max_id != UINT64_MAX && max_id >= uint64_t{1} << kPaperIdBits)
    throw std::invalid_argument("the paper SRAM record's particle id has " + std::to_string(kPaperIdBits) +
                                " bits: at most " + std::to_string(uint64_t{1} << kPaperIdBits) +
                                " particles, not " + std::to_string(max_id + 1));
  Builder b{t};
  const int s = t.slots;
  // Whole 16-bit items; x takes what the other fields leave, at least w + 3 bits.
  const int others = 1 + kPaperIdBits + 5 * w + s * (w + kPaperTagBits);
  const int items = (others + w + 3 + 15) / 16;
  t.x_bits = std::min(16 * items - others, 32);  // Record::x is 32 bits; the rest is padding
  int bit = 0;
  b.add(RecordValue::type, -1, bit, 1, false, "type", "bit 0 of Record::type: fixed particle");
  bit += 1;
  b.add(RecordValue::id, -1, bit, kPaperIdBits, false, "id", "particle id (Record::id)");
  bit += kPaperIdBits;
  b.add(RecordValue::x, -1, bit, t.x_bits, true, "x",
        "x relative to the column's left boundary, " + pos + " with " + std::to_string(t.x_bits - w) +
            " more integer bits (a stored x can lie beyond the word: docs/record-layout.md)");
  bit += t.x_bits;
  auto word = [&](RecordValue v, int slot, const std::string& name, const std::string& what) {
    b.add(v, slot, bit, w, true, name, what);
    bit += w;
  };
  word(RecordValue::y, -1, "y", "y relative to mid-height, " + pos);
  word(RecordValue::theta, -1, "theta", ang);
  word(RecordValue::vx, -1, "vx", "velocity, " + vel);
  word(RecordValue::vy, -1, "vy", "velocity, " + vel);
  word(RecordValue::w, -1, "w", "angular velocity (omega), " + vel.substr(0, vel.find(' ')) + " rad/step");
  for (int k = 0; k < s; ++k)
    word(RecordValue::slot_fs, k, "slot" + std::to_string(k) + ".fs",
         "shear spring force of the contact in direction sector " + std::to_string(k) + ", " + vel);
  for (int k = 0; k < s; ++k) {
    b.add(RecordValue::slot_ref, k, bit, kPaperTagBits, false, "slot" + std::to_string(k) + ".tag",
          "that contact's neighbour: the low " + std::to_string(kPaperTagBits) + " bits of its id",
          true);
    bit += kPaperTagBits;
  }
  if (bit > 16 * items) throw std::logic_error("record_layout_table: the paper layout's fields exceed its items");
  t.bytes = 2 * items;
  t.max_id = (uint64_t{1} << kPaperIdBits) - 1;
  t.slot_states = false;
  t.not_carried = {"fx", "fy", "m", "slots.fn", "slots.state", "slots.id (beyond its tag)"};
}

}  // namespace

const char* to_string(RecordLayout l) {
  switch (l) {
    case RecordLayout::full: return "full";
    case RecordLayout::paper: return "paper";
  }
  return "?";
}

RecordLayoutTable record_layout_table(RecordLayout layout, int w, int pos_frac_bits, int vel_frac_bits,
                                      int slots, uint64_t max_id) {
  if (w < 8 || w > 24)
    throw std::invalid_argument(std::string("the ") + to_string(layout) +
                                " SRAM record needs fpga.word_bits in 8..24, not " + std::to_string(w));
  if (slots < 1 || slots > 10)
    throw std::invalid_argument(std::string("the ") + to_string(layout) +
                                " SRAM record needs fpga.slots in 1..10, not " + std::to_string(slots));
  RecordLayoutTable t;
  t.layout = layout;
  t.word_bits = w;
  t.slots = slots;
  const std::string pos = qformat(w, pos_frac_bits) + " d", vel = qformat(w, vel_frac_bits) + " d/step";
  const std::string ang = "angle, binary (2^" + std::to_string(w) + " = one turn)";
  if (layout == RecordLayout::paper) paper_layout(t, w, pos, vel, ang, max_id);
  else full_layout(t, w, pos, vel, ang, max_id);
  return t;
}

RecordLayoutTable record_layout_table(const Config& c) {
  const uint64_t max_id = c.scenario.particles > 0 ? static_cast<uint64_t>(c.scenario.particles - 1) : 0;
  return record_layout_table(c.fpga.record_layout, c.fpga.word_bits, c.fpga.pos_frac_bits,
                             c.fpga.vel_frac_bits, c.fpga.slots, max_id);
}

}  // namespace demvp
