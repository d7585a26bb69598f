// The SRAM record: one particle's Record (engine/record.hpp) as bytes, the form it takes in the
// board's 32-bit SRAM banks (paper section 2: the RC1000-PP's four 32-bit banks; section 4.3.8:
// columns are swapped between the SRAM and the block RAM), in host memory and in the edge
// columns the boards exchange over PCI (section 6.1). The only place the byte layout is written
// down; docs/record-layout.md shows it as tables (software/tools/sram_record_table prints them).
//
// Two layouts:
//   state    every field the simulation keeps, so that a record that goes through the SRAM comes
//            back bit for bit (physics and outputs unchanged). Each value takes the smallest whole
//            number of bytes that holds every value the datapath can produce for it; the fixed
//            flag, the slot states and x share one group, x taking all its remaining bits (a
//            stored x can lie beyond the position word: max_x()); the record is padded with zero
//            bytes to whole 32-bit SRAM words. The identity and the neighbour references take
//            the bytes the run's largest id needs: 60 bytes at 16-bit words and 6 slots with up
//            to 65,536 particles, 68 up to 2^24, 72 beyond.
//   paper34  the paper's 34-byte record (section 6.1: x, y, vx, vy, twelve contact forces and one
//            more 16-bit item, here the fixed flag and a 15-bit particle reference). 16-bit words
//            and 6 slots only. It cannot carry theta, omega, Fx, Fy, M or the neighbour references
//            (lost_fields()): unpack returns those as zero and the slots empty. 34 bytes, so
//            records straddle 32-bit SRAM words: a column of M records takes 17 M / 2 words, the
//            figure of Eq. (8).
// Byte order little-endian; a signed field is two's complement, sign-extended on unpack.
// No SystemC: the interface unit, the host driver and the edge exchange share this code.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "config/config.hpp"
#include "datapath/formats.hpp"
#include "engine/record.hpp"

namespace demvp::hw {

using RecordLayout = demvp::RecordLayout;  // fpga.record_layout (config/config.hpp)
const char* to_string(RecordLayout);

class SramRecord {
 public:
  // The layout at the configuration's word formats (make_constants(cfg, phys).fmt) and
  // fpga.slots. Throws std::invalid_argument for formats or slots the layout does not support
  // (state: 8 <= fmt.w <= kSlotForceBits, pos and vel words of fmt.w bits, 1 <= slots <=
  // kMaxSlots; paper34: 16-bit words and 6 slots).
  // max_id: the largest particle id the run has (state: the identity and the neighbour
  // references take the bytes it needs, 1 to 4; paper34 ignores it).
  SramRecord(RecordLayout layout, const Formats& fmt, int slots, uint64_t max_id = 0xffffffffu);

  RecordLayout layout() const { return m_layout; }
  int slots() const { return m_slots; }
  int word_bits() const { return m_w; }
  // Bytes per particle: state a whole number of 32-bit SRAM words; paper34 34 (see above).
  size_t bytes() const { return m_bytes; }
  // 32-bit SRAM words a column of n records occupies (records packed back to back).
  size_t column_words(size_t n) const { return (n * m_bytes + 3) / 4; }

  // Writes exactly bytes() bytes. Throws std::out_of_range (naming the particle, the field, the
  // value and the field's range) when a value the layout carries does not fit its field: for
  // the engine's records only an x beyond max_x() (state), or an id above max_id() (paper34,
  // whose x saturates at the 16-bit word instead, as the hardware's register would). dst's
  // contents are unspecified after a throw.
  void pack(const Record& r, uint8_t* dst) const;
  // Reads bytes() bytes; r is fully overwritten, Record::live derived from the slot states.
  // A slot state of 3 (not a state: corrupted bytes) comes back as SlotState value 3; the
  // engine empties such a slot and counts it (ColumnEngine::put_column).
  void unpack(const uint8_t* src, Record& r) const;
  // n records back to back: n * bytes() bytes. No allocation (unpack_column resizes `out` to n,
  // reusing its capacity).
  void pack_column(const Record* r, size_t n, uint8_t* dst) const;
  void unpack_column(const uint8_t* src, size_t n, std::vector<Record>& out) const;

  // A record is clean (clean_record) when each slot whose Record::live bit is clear is all zero
  // bytes (Slot{}), and, unless keep_distances, its distance fields and touch bits are zero:
  // what the engine's own writes leave (it empties a slot as Slot{}), and what a record read
  // from bytes whose empty slots hold zeros is. The two calls below read and write less of a
  // clean record (speed only: the bytes and records are the same).
  static bool clean_record(const Record& r, bool keep_distances);
  // pack_column, with `clean`: every r[i] is clean, so a slot whose live bit is clear is taken
  // as zero without being read.
  void pack_column(const Record* r, size_t n, uint8_t* dst, bool clean) const;
  // The engine's side of a load (ColumnEngine::load_column): n records decoded over `out`, the
  // engine's copy of the column, without a second copy. Each out[i] ends as unpack gives it,
  // except its identity, distance fields and touch bits, which keep out[i]'s values (the
  // identity is the simulator's, kept by the count and order; the others are not in the
  // record). `clean`: every out[i] is clean, and a slot that decodes as all zero is then not
  // written where out[i]'s is zero already; the slots past slots() are then left as they are
  // (zero in a clean record; without `clean` they are zeroed, as unpack does). The engine keeps
  // the distance fields and touch bits zero under fpga.slot_policy = first (a checkpoint with
  // others is refused), so that this is put_column's result under either policy.
  struct OverResult {
    uint64_t other_ids = 0;  // records whose bytes name another identity than out[i].id
    bool unclean = false;    // some decoded record is not clean (an empty slot with non-zero
                             // fields: changed bits), so out is no longer all clean
  };
  OverResult unpack_over(const uint8_t* src, size_t n, Record* out, bool clean) const;

  // The state layout's common shapes, 16-bit words with 6 slots and 2, 3 or 4 id bytes (the
  // paper's word and slot count, section 4.3.2), are packed and unpacked by code compiled for
  // their field positions; every other shape by the run-time path. Both give the same bytes
  // and records, bit for bit (tests/unit/test_sram_record.cpp compares them); false makes
  // every call take the run-time path (for those tests).
  void set_compiled_shapes(bool on);
  // This layout is one of those shapes and takes its compiled code.
  bool compiled_shape() const { return m_shape != Shape::none; }

  // The fields, by position. A field occupies bits [bit, bit + bits) counted from the least
  // significant bit of the byte at byte_offset (fields narrower than a byte share bytes); slot
  // fields are named slot0.ref, slot0.state, slot0.fn, slot0.fs, ...
  struct Field {
    std::string name;
    int byte_offset;
    int bits;
    std::string what;  // meaning and number format
    int bit = 0;       // first bit within the byte at byte_offset (0 = least significant)
    bool is_signed = false;
  };
  const std::vector<Field>& fields() const { return m_fields; }

  // One line for a dump: "id=12 type=0 x=... slot0=ref:13,state:old,fn:..,fs:.. slot1=empty"
  // (raw datapath values; a slot with nothing in it prints as "empty").
  std::string decode(const uint8_t* src) const;

  // Record fields this layout cannot carry (unpack returns them as zero / empty slots), by
  // their Record member names: empty for state; paper34: theta, w, fx, fy, m and the slots'
  // id, state, fn and fs (the forces are in the bytes, but without their neighbour references
  // they cannot be matched to a contact).
  std::vector<std::string> lost_fields() const;

  // The largest particle id (and neighbour id) the layout carries: state 2^(8 x its id bytes) - 1, paper34 32767
  // for paper34 (a 15-bit reference).
  uint64_t max_id() const { return m_max_id; }
  // The largest |x| (pos LSB) the layout carries. A stored x lies within the position word plus
  // R, or, for a record that has just moved into a column wider than the word, within that
  // column's width (docs/record-layout.md), so a domain width up to max_x() LSB always fits.
  int64_t max_x() const { return m_max_x; }

  // The values a record is gathered into for the field table (internal).
  enum Value : int { v_id, v_type, v_x, v_y, v_theta, v_vx, v_vy, v_w, v_fx, v_fy, v_m, v_slot0 };
  static constexpr int kSlotValues = 4;  // ref, state, fn, fs
  static constexpr int kValues = v_slot0 + kSlotValues * kMaxSlots;

 private:
  // One field of the table (decode, error messages): value index, the 64-bit word and bit it
  // starts at, its range.
  struct Put {
    uint16_t value;
    uint16_t word;
    uint32_t shift;
    uint64_t mask;   // 2^bits - 1
    uint64_t sign;   // 2^(bits-1) for a signed field, else 0
    int64_t lo, hi;  // the range the field carries
    bool clamp;      // saturate into [lo, hi] instead of failing
  };
  void add(int value, const std::string& name, int bit, int bits, bool is_signed, bool clamp,
           const std::string& what);
  void gather(const Record& r, int64_t* v) const;
  void read_values(const uint8_t* src, int64_t* v) const;
  [[noreturn]] void out_of_range(const Record& r) const;
  // The state layout without the field table (speed: the same bytes, tests/unit/
  // test_sram_record.cpp checks them against fields()). pack_state writes 8-byte stores in
  // ascending order: dst must have bytes() + 7 writable bytes (the 7 past the record are
  // clobbered; a column's next record overwrites them).
  void pack_state(const Record& r, uint8_t* dst) const;
  void pack_paper34(const Record& r, uint8_t* dst) const;
  void unpack_paper34(const uint8_t* src, Record& r) const;
  // kInside: the 7 bytes past the record are readable too (a column's next record).
  template <bool kInside>
  void unpack_state(const uint8_t* src, Record& r) const;
  // The compiled shapes (W-bit words, ID id bytes, S slots): n records, exactly n * bytes()
  // bytes written or read.
  // kClean: pack_column's `clean`. kOver: unpack_over (its `clean` in `clean`, the result in *res).
  template <int W, int ID, int S, bool kClean>
  void pack_shape(const Record* r, size_t n, uint8_t* dst) const;
  template <int W, int ID, int S, bool kOver>
  void unpack_shape(const uint8_t* src, size_t n, Record* out, bool clean = false, OverResult* res = nullptr) const;
  enum class Shape : uint8_t { none, w16_id2_s6, w16_id3_s6, w16_id4_s6 };
  Shape shape_of() const;  // the compiled shape this layout is, or none
  // This layout's compiled shape on n records; false (nothing done) if it takes none.
  bool pack_compiled(const Record* r, size_t n, uint8_t* dst, bool clean = false) const;
  bool unpack_compiled(const uint8_t* src, size_t n, Record* out) const;
  bool unpack_over_compiled(const uint8_t* src, size_t n, Record* out, bool clean, OverResult& res) const;

  RecordLayout m_layout;
  int m_w;
  int m_slots;
  size_t m_bytes = 0;
  size_t m_words64 = 0;  // 64-bit words the record spans
  uint64_t m_max_id = 0;
  // The state layout's widths, in bytes: the shared group, a w-bit value, a slot's fn.
  int m_head_bytes = 0, m_word_bytes = 0, m_fn_bytes = 0, m_x_bits = 0;
  int m_id_bytes = 4;  // state: the identity's and each reference's bytes
  int64_t m_max_x = 0;
  Shape m_shape = Shape::none;
  std::vector<Put> m_puts;       // by position
  std::vector<Field> m_fields;   // by position
};

// Markdown: the layout's byte table (byte, bit, bits, field, meaning).
std::string markdown_table(const SramRecord& layout);
// The tables of docs/record-layout.md (software/tools/sram_record_table prints them): the state
// layout at fmt and `slots`, the paper34 layout when fmt has 16-bit words and slots is 6, and
// the state layout's bytes per particle for every word length 8..kSlotForceBits and slot count
// 1..kMaxSlots (the other word lengths with fmt's fraction bits, capped to the word: they name
// the formats and change no size).
std::string markdown_tables(const Formats& fmt, int slots);

}  // namespace demvp::hw
