// The particle's SRAM record (paper section 6.1; docs/record-layout.md): the one declaration of
// each layout's fields. sc_models/engine/sram_record.cpp packs and unpacks records by this table,
// the configuration's capacity check and the boards' column areas take its size, and
// docs/record-layout.md's tables are printed from it (sc_models/tools/sram_record_table).
//
//   paper  the default: 17 16-bit items at 16-bit words and six slots, the 34 bytes of the paper's
//          transfer arithmetic (section 6.1, Eqs. 6, 8, 9). It holds everything the next step
//          reads: the fixed flag, a 24-bit particle id, x (with spare integer bits), y, theta,
//          vx, vy, omega, and per slot the shear spring force and an 8-bit tag of the
//          neighbour (the low bits of its id). The slot index is the contact's direction sector
//          (fpga.slot_policy = sector), so no reference is needed to find a contact's history;
//          the tag only checks that the sector still holds the same neighbour. Not carried: the
//          force sums Fx, Fy, M (the movement update consumes them in the step that writes
//          them), each contact's normal force (recomputed from the overlap), the slot states
//          (a slot with a non-zero field is a contact of the previous step) and the neighbour id
//          beyond its tag.
//   full   every field of the engine's record: the fixed flag, the slot states and x in one group,
//          eight values, and per slot the neighbour's id, the normal and the shear force, each
//          value in the smallest whole number of bytes, the id and references in the bytes the
//          run's largest id needs, padded to 32-bit SRAM words (60 to 72 bytes at the defaults).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.hpp"

namespace demvp {

// What a field holds: a member of the engine's record (sc_models/engine/record.hpp).
enum class RecordValue : uint8_t {
  id, type, x, y, theta, vx, vy, w, fx, fy, m,  // the particle
  slot_ref, slot_state, slot_fn, slot_fs,       // one contact slot (RecordField::slot)
};
constexpr int kRecordParticleValues = 11;  // id .. m
constexpr int kRecordSlotValues = 4;       // slot_ref .. slot_fs

struct RecordField {
  RecordValue value = RecordValue::id;
  int slot = -1;           // a slot field's slot, else -1
  int bit = 0;             // first bit of the record (bit 0 = least significant bit of byte 0)
  int bits = 0;
  bool is_signed = false;
  bool low_bits = false;   // holds the value's low `bits` bits (a tag), no range to check
  std::string name;        // "x", "slot3.fs", ...
  std::string what;        // meaning and number format
};

struct RecordLayoutTable {
  RecordLayout layout = RecordLayout::paper;
  int word_bits = 16, slots = 6;
  std::vector<RecordField> fields;  // by position
  int bytes = 0;                    // per record
  uint64_t max_id = 0;              // the largest particle id the layout carries
  int x_bits = 0;                   // x's field (a stored x can lie beyond the position word)
  bool slot_states = false;         // the slot states are stored (else: derived on read)
  std::vector<std::string> not_carried;  // engine record members the bytes do not hold
};

constexpr int kPaperIdBits = 24;   // paper layout: the particle id
constexpr int kPaperTagBits = 8;   // paper layout: a slot's neighbour tag

// The layout at word length w, the position and velocity fraction bits, `slots` slots and the
// run's largest particle id (full: the id and reference bytes follow it; paper: it must fit 24
// bits; UINT64_MAX: the layout's own largest). Throws std::invalid_argument naming what the layout does not support.
RecordLayoutTable record_layout_table(RecordLayout layout, int w, int pos_frac_bits,
                                      int vel_frac_bits, int slots, uint64_t max_id);
// At c's fpga.record_layout, formats and slots, with the largest id scenario.particles - 1.
RecordLayoutTable record_layout_table(const Config& c);
const char* to_string(RecordLayout l);

}  // namespace demvp
