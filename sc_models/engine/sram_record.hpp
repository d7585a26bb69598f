// The SRAM record: one particle's Record (engine/record.hpp) as bytes, the form it takes in the
// board's 32-bit SRAM banks (paper section 2: the RC1000-PP's four 32-bit banks; section 4.3.8:
// columns are swapped between the SRAM and the block RAM), in host memory and in the edge
// columns the boards exchange over PCI (section 6.1). The fields are declared once, in
// config/record_layout.hpp (the paper and full layouts); this codec packs and unpacks by that
// table, and docs/record-layout.md shows it (sc_models/tools/sram_record_table prints it).
// Byte order little-endian; a signed field is two's complement, sign-extended on unpack.
// No SystemC: the interface unit, the host driver and the edge exchange share this code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "config/record_layout.hpp"
#include "datapath/formats.hpp"
#include "engine/record.hpp"

namespace demvp::hw {

using RecordLayout = demvp::RecordLayout;  // fpga.record_layout (config/params/fpga.hpp)
using demvp::to_string;

class SramRecord {
 public:
  static constexpr uint64_t kLargestId = UINT64_MAX;  // max_id: the layout's own largest
  // The layout at the configuration's word formats (make_constants(cfg, phys).fmt) and
  // fpga.slots, for a run whose largest particle id is max_id (full: the identity and the
  // neighbour references take the bytes it needs, 1 to 4; paper: it must fit 24 bits). Throws
  // std::invalid_argument for formats, slots or ids the layout does not support.
  SramRecord(RecordLayout layout, const Formats& fmt, int slots, uint64_t max_id = kLargestId);

  RecordLayout layout() const { return m_table.layout; }
  const RecordLayoutTable& table() const { return m_table; }
  int slots() const { return m_table.slots; }
  int word_bits() const { return m_table.word_bits; }
  // Bytes per particle: paper whole 16-bit items, full whole 32-bit words.
  size_t bytes() const { return m_bytes; }
  // 32-bit SRAM words a column of n records occupies (records packed back to back, so a paper
  // record of 17 items straddles words: 17 n / 2, Eq. 8).
  size_t column_words(size_t n) const { return (n * m_bytes + 3) / 4; }

  // Writes exactly bytes() bytes. Throws std::out_of_range (naming the particle, the field, the
  // value and the field's range) when a value the layout carries does not fit its field: for
  // the engine's records only an x beyond max_x() or an id beyond max_id(). A slot whose state
  // is empty is written as zeros; a tag field takes the low bits of the neighbour's id. dst's
  // contents are unspecified after a throw.
  void pack(const Record& r, uint8_t* dst) const;
  // Reads bytes() bytes; r is fully overwritten: what the layout does not carry is zero, a slot
  // state the paper layout derives (old when any of the slot's fields is non-zero, else empty),
  // Record::live from the slot states. A full-layout slot state of 3 (not a state: corrupted
  // bytes) comes back as SlotState value 3; the engine empties such a slot and counts it.
  void unpack(const uint8_t* src, Record& r) const;
  // n records back to back: n * bytes() bytes (unpack_column resizes `out` to n).
  void pack_column(const Record* r, size_t n, uint8_t* dst) const;
  void unpack_column(const uint8_t* src, size_t n, std::vector<Record>& out) const;

  // The fields, by position, as the table declares them. A field occupies bits
  // [bit, bit + bits) counted from the least significant bit of the byte at byte_offset.
  struct Field {
    std::string name;
    int byte_offset;
    int bits;
    std::string what;  // meaning and number format
    int bit = 0;       // first bit within the byte at byte_offset (0 = least significant)
    bool is_signed = false;
  };
  const std::vector<Field>& fields() const { return m_fields; }
  // The field that bit `bit` (0 = bit 0 of byte 0) of a record falls in, or -1 (padding).
  int field_at(int bit) const;

  // One line for a dump: "id=12 type=0 x=... slot0=tag:13,fs:-7 slot1=empty ..." (raw values).
  std::string decode(const uint8_t* src) const;

  // Record members this layout does not carry (table().not_carried): empty for full.
  const std::vector<std::string>& lost_fields() const { return m_table.not_carried; }
  // The largest particle id the layout carries, and the largest |x| (pos LSB). A stored x lies
  // within the position word plus R, or, for a record that has just moved into a column wider
  // than the word, within that column's width (docs/record-layout.md).
  uint64_t max_id() const { return m_table.max_id; }
  int64_t max_x() const { return m_max_x; }

  // The paper layout at 16-bit words and six slots (the default) is packed and unpacked by
  // straight-line code with its fields' positions as constants (kPaper16 in sram_record.cpp); the
  // constructor takes that path only when the table's fields are exactly those positions, so
  // both paths give the same bytes and records (tests/unit/test_sram_record.cpp compares them).
  // false: every layout through the table-driven loop (the tests; the benchmark's comparison).
  bool specialised() const { return m_paper16; }
  void set_specialised(bool on) { m_paper16 = on && m_paper16_ok; }

  // Index of a value in the gathered array: the particle's RecordValue, then per slot 4.
  static constexpr int kSlotValues = kRecordSlotValues;
  static constexpr int kValues = kRecordParticleValues + kSlotValues * kMaxSlots;

 private:
  struct Put {
    uint16_t value;   // index into the gathered values
    uint16_t word;    // 64-bit word of the record
    uint32_t shift;   // first bit in that word
    uint32_t bits;
    uint64_t mask;    // 2^bits - 1
    uint64_t sign;    // 2^(bits-1) for a signed field, else 0
    int64_t lo, hi;   // the range the field carries
    bool low_bits;    // a tag: the value's low bits, no range
  };
  void gather(const Record& r, int64_t* v) const;
  void pack_paper16(const Record& r, uint8_t* dst) const;
  void unpack_paper16(const uint8_t* src, Record& r) const;
  void read_values(const uint8_t* src, int64_t* v) const;
  [[noreturn]] void out_of_range(const Record& r) const;

  RecordLayoutTable m_table;
  size_t m_bytes = 0;
  size_t m_words64 = 0;  // 64-bit words the record spans
  int64_t m_max_x = 0;
  bool m_paper16_ok = false, m_paper16 = false;
  std::vector<Put> m_puts;      // by position
  std::vector<Field> m_fields;  // by position
};

// Markdown: the layout's byte table (byte, bit, bits, field, meaning).
std::string markdown_table(const SramRecord& layout);
// The tables of docs/record-layout.md (sc_models/tools/sram_record_table prints them): the paper
// layout at fmt and `slots`, the full layout at fmt and `slots` for a run of max_id + 1
// particles, and both layouts' bytes per particle for every word length 8..kSlotForceBits (the
// paper layout at `slots`, the full layout for every slot count 1..kMaxSlots).
std::string markdown_tables(const Formats& fmt, int slots, uint64_t max_id);

}  // namespace demvp::hw
