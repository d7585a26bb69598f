// The SRAM record (sc_models/engine/sram_record.hpp, config/record_layout.hpp,
// docs/record-layout.md), both layouts: the paper layout's 17 16-bit items at the default
// word and slot count, bit by bit; every field of the table owns exactly its bits; every field
// round-trips at its extremes for every word length and slot count, what the paper layout does
// not carry comes back as it says (zero, a tag, a derived slot state); values outside a field
// and unsupported configurations are refused; the column forms and the engine's in-place load
// agree with the record forms; and real engine states go through the bytes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/column_engine.hpp"
#include "engine/sram_record.hpp"
#include "engine_test_config.hpp"

using namespace demvp;
using namespace demvp::hw;

namespace {

// The formats make_constants gives a word of w bits (datapath/formats.cpp).
Formats formats(int w, int pos_f = -1, int vel_f = -1) {
  Formats f;
  f.w = w;
  f.pos = {w, pos_f >= 0 ? pos_f : std::min(10, w - 2)};
  f.vel = {w, vel_f >= 0 ? vel_f : w + 2};
  f.nrm = {w, w - 2};
  return f;
}

const RecordLayout kLayouts[] = {RecordLayout::paper, RecordLayout::full};
bool is_paper(const SramRecord& L) { return L.layout() == RecordLayout::paper; }

std::string shape_name(const SramRecord& L) {
  return std::string(to_string(L.layout())) + " w " + std::to_string(L.word_bits()) + " slots " +
         std::to_string(L.slots()) + " max id " + std::to_string(L.max_id());
}

// The ranges the datapath produces, written down from datapath/units.hpp and the engine
// (independently of the layout's own field table). R is at most 2^(w-2) (pos_frac_bits < w).
struct Ranges {
  int64_t word_max, x_max;
  explicit Ranges(int w)
      : word_max((int64_t{1} << (w - 1)) - 1),
        x_max(word_max + (int64_t{1} << (w - 2))) {}  // saturated x, re-based by up to R
};

decltype(Record::live) live_of(const Record& r) {
  unsigned live = 0;
  for (int s = 0; s < kMaxSlots; ++s)
    live |= static_cast<unsigned>(r.slots[static_cast<size_t>(s)].state != SlotState::empty) << s;
  return static_cast<decltype(Record::live)>(live);
}

// Every member, slots and live included (not the distance fields and touch bits).
::testing::AssertionResult same_record(const Record& a, const Record& b) {
  auto fail = [&](const std::string& what, int64_t x, int64_t y) {
    return ::testing::AssertionFailure() << "particle " << a.id << ": " << what << " " << x << " != " << y;
  };
  if (a.id != b.id) return fail("id", a.id, b.id);
  if (a.type != b.type) return fail("type", a.type, b.type);
  if (a.live != b.live) return fail("live", a.live, b.live);
  const std::pair<const char*, int32_t Record::*> m[] = {
      {"x", &Record::x},   {"y", &Record::y},   {"theta", &Record::theta},
      {"vx", &Record::vx}, {"vy", &Record::vy}, {"w", &Record::w},
      {"fx", &Record::fx}, {"fy", &Record::fy}, {"m", &Record::m}};
  for (const auto& [name, p] : m)
    if (a.*p != b.*p) return fail(name, a.*p, b.*p);
  for (int s = 0; s < kMaxSlots; ++s) {
    const Slot& p = a.slots[static_cast<size_t>(s)];
    const Slot& q = b.slots[static_cast<size_t>(s)];
    const std::string n = "slot" + std::to_string(s);
    if (p.id != q.id) return fail(n + ".id", p.id, q.id);
    if (p.state != q.state) return fail(n + ".state", static_cast<int>(p.state), static_cast<int>(q.state));
    if (p.fn != q.fn) return fail(n + ".fn", p.fn, q.fn);
    if (p.fs != q.fs) return fail(n + ".fs", p.fs, q.fs);
  }
  return ::testing::AssertionSuccess();
}

// A field name of the table: "x", "slot3.fs", ... (slot < 0 for a particle field).
struct Name {
  int slot = -1;
  std::string member;  // "x", "ref", "tag", "state", "fn", "fs"
};
Name parse(const std::string& name) {
  Name n;
  const size_t dot = name.find('.');
  if (dot == std::string::npos) {
    n.member = name;
    return n;
  }
  EXPECT_EQ(name.rfind("slot", 0), 0u) << name;
  n.slot = std::stoi(name.substr(4, dot - 4));
  n.member = name.substr(dot + 1);
  return n;
}

// Sets the Record member a field of fields() names (a tag: the slot's id).
void set_member(Record& r, const std::string& name, int64_t v) {
  const Name n = parse(name);
  if (n.slot >= 0) {
    Slot& s = r.slots[static_cast<size_t>(n.slot)];
    if (n.member == "ref" || n.member == "tag") s.id = static_cast<uint32_t>(v);
    else if (n.member == "state") s.state = static_cast<SlotState>(v);
    else if (n.member == "fn") s.fn = static_cast<int32_t>(v);
    else if (n.member == "fs") s.fs = static_cast<int32_t>(v);
    else ADD_FAILURE() << "unknown slot field " << name;
    r.live = live_of(r);
    return;
  }
  if (name == "id") r.id = static_cast<uint32_t>(v);
  else if (name == "type") r.type = static_cast<uint16_t>(v);
  else if (name == "x") r.x = static_cast<int32_t>(v);
  else if (name == "y") r.y = static_cast<int32_t>(v);
  else if (name == "theta") r.theta = static_cast<int32_t>(v);
  else if (name == "vx") r.vx = static_cast<int32_t>(v);
  else if (name == "vy") r.vy = static_cast<int32_t>(v);
  else if (name == "w") r.w = static_cast<int32_t>(v);
  else if (name == "fx") r.fx = static_cast<int32_t>(v);
  else if (name == "fy") r.fy = static_cast<int32_t>(v);
  else if (name == "m") r.m = static_cast<int32_t>(v);
  else ADD_FAILURE() << "unknown field " << name;
}

int64_t get_member(const Record& r, const std::string& name) {
  const Name n = parse(name);
  if (n.slot >= 0) {
    const Slot& s = r.slots[static_cast<size_t>(n.slot)];
    if (n.member == "ref" || n.member == "tag") return s.id;
    if (n.member == "state") return static_cast<int64_t>(s.state);
    if (n.member == "fn") return s.fn;
    if (n.member == "fs") return s.fs;
  }
  if (name == "id") return r.id;
  if (name == "type") return r.type;
  const std::pair<const char*, int32_t Record::*> m[] = {
      {"x", &Record::x},   {"y", &Record::y},   {"theta", &Record::theta},
      {"vx", &Record::vx}, {"vy", &Record::vy}, {"w", &Record::w},
      {"fx", &Record::fx}, {"fy", &Record::fy}, {"m", &Record::m}};
  for (const auto& [nm, p] : m)
    if (name == nm) return r.*p;
  ADD_FAILURE() << "unknown field " << name;
  return 0;
}

// What the Record member behind a field can hold at all.
std::pair<int64_t, int64_t> member_range(const std::string& name) {
  const Name n = parse(name);
  if (n.member == "id" || n.member == "ref" || n.member == "tag") return {0, 0xffffffffLL};
  if (n.member == "type") return {0, 0xffff};
  if (n.member == "state") return {0, 0xff};
  if (n.member == "fn") return {-(int64_t{1} << 23), (int64_t{1} << 23) - 1};  // a 24-bit member
  return {INT32_MIN, INT32_MAX};
}

// The range a field carries, from its width and signedness (a slot state: 0..2), within what
// its member can hold. A tag (low bits) has none: any id.
struct Range {
  int64_t lo, hi;
};
Range field_range(const RecordField& f) {
  const auto [mlo, mhi] = member_range(f.name);
  if (f.low_bits) return {mlo, mhi};
  int64_t lo = f.is_signed ? -(int64_t{1} << (f.bits - 1)) : 0;
  int64_t hi = f.is_signed ? (int64_t{1} << (f.bits - 1)) - 1 : (int64_t{1} << f.bits) - 1;
  if (parse(f.name).member == "state") hi = 2;
  return {std::max(lo, mlo), std::min(hi, mhi)};
}

// Sets bits [bit, bit + bits) of b to the low bits of v.
void place(std::vector<uint8_t>& b, int bit, int bits, uint64_t v) {
  for (int i = 0; i < bits; ++i) {
    const int at = bit + i;
    b[static_cast<size_t>(at / 8)] |= static_cast<uint8_t>(((v >> i) & 1) << (at % 8));
  }
}

// The bytes the table describes, written bit by bit from the Record: an implementation of the
// documented layout that shares nothing with SramRecord's pack. The paper layout writes an
// empty slot as zeros.
std::vector<uint8_t> by_table(const SramRecord& L, const Record& r) {
  std::vector<uint8_t> b(L.bytes(), 0);
  for (const RecordField& f : L.table().fields) {
    if (f.slot >= 0 && is_paper(L) && r.slots[static_cast<size_t>(f.slot)].state == SlotState::empty) continue;
    place(b, f.bit, f.bits, static_cast<uint64_t>(get_member(r, f.name)));
  }
  return b;
}

// What unpack must give for r (the specification of docs/record-layout.md, written down
// independently): full every member of the layout's slots; paper no fx, fy, m or fn, a slot's
// id as its low 8 bits (the tag), a slot that is empty or has a zero tag and fs as empty and
// any other as old. Slots past the layout's empty, live from the states, no distances.
Record expected_back(const SramRecord& L, const Record& r) {
  Record e;
  e.id = r.id;
  e.type = r.type;
  e.x = r.x;
  e.y = r.y;
  e.theta = r.theta;
  e.vx = r.vx;
  e.vy = r.vy;
  e.w = r.w;
  if (!is_paper(L)) {
    e.fx = r.fx;
    e.fy = r.fy;
    e.m = r.m;
  }
  for (int s = 0; s < L.slots(); ++s) {
    const Slot& sl = r.slots[static_cast<size_t>(s)];
    Slot& o = e.slots[static_cast<size_t>(s)];
    if (!is_paper(L)) {
      o = sl;
    } else if (sl.state != SlotState::empty) {
      const uint32_t tag = sl.id & 0xffu;
      if (tag != 0 || sl.fs != 0) o = Slot(tag, SlotState::old, 0, sl.fs);
    }
  }
  e.live = live_of(e);
  return e;
}

std::vector<uint8_t> packed(const SramRecord& L, const Record& r) {
  std::vector<uint8_t> b(L.bytes() + 8, 0xa5);  // guard bytes past the record
  L.pack(r, b.data());
  for (size_t i = L.bytes(); i < b.size(); ++i) EXPECT_EQ(b[i], 0xa5) << "pack wrote past bytes()";
  b.resize(L.bytes());
  return b;
}

Record unpacked(const SramRecord& L, const std::vector<uint8_t>& b) {
  Record back;  // stale contents, all to be overwritten
  back.id = 99;
  back.fx = 5;
  back.slots[0] = Slot(5, SlotState::old, 1, 2);
  back.slots[kMaxSlots - 1] = Slot(6, SlotState::current, 3, 4);
  back.live = 0xffff;
  back.dist.fill(3);
  back.touch = 7;
  L.unpack(b.data(), back);
  return back;
}

// A random record the layout can pack: every field of the table within its range (a quarter
// of the values at each end of it), the members the layout does not carry anything the engine
// could hold, `slots` slots in use or empty; with `junk`, the empty slots keep their random
// fields, else they are zero (as the engine leaves them).
Record random_record(const SramRecord& L, std::mt19937_64& rng, bool junk) {
  auto in = [&](int64_t lo, int64_t hi) {
    const uint64_t k = rng() % 8;
    if (k < 2) return lo;
    if (k < 4) return hi;
    return std::uniform_int_distribution<int64_t>(lo, hi)(rng);
  };
  Record r;
  const int64_t word = Ranges(L.word_bits()).word_max;
  r.fx = static_cast<int32_t>(in(-word, word));
  r.fy = static_cast<int32_t>(in(-word, word));
  r.m = static_cast<int32_t>(in(-word, word));
  for (int s = 0; s < L.slots(); ++s) {
    Slot& sl = r.slots[static_cast<size_t>(s)];
    sl.state = static_cast<SlotState>(rng() % 4 == 0 ? 0 : 1 + rng() % 2);
    sl.fn = static_cast<int32_t>(in(0, word));
    sl.id = static_cast<uint32_t>(rng());
  }
  for (const RecordField& f : L.table().fields) {
    const Range g = field_range(f);
    set_member(r, f.name, in(g.lo, g.hi));
  }
  if (!junk)
    for (Slot& sl : r.slots)
      if (sl.state == SlotState::empty) sl = Slot{};
  r.live = live_of(r);
  return r;
}

// Every layout at every word length and slot count it supports (full: for 1- to 4-byte ids).
std::vector<SramRecord> all_shapes() {
  std::vector<SramRecord> out;
  for (RecordLayout lay : kLayouts)
    for (int w = 8; w <= 24; ++w)
      for (int s = 1; s <= kMaxSlots; ++s) {
        if (lay == RecordLayout::paper) {
          out.emplace_back(lay, formats(w), s);
        } else {
          for (uint64_t id : {uint64_t{0xff}, uint64_t{0xffff}, uint64_t{0xffffff}, SramRecord::kLargestId})
            out.emplace_back(lay, formats(w), s, id);
        }
      }
  return out;
}

const std::vector<SramRecord>& shapes() {
  static const std::vector<SramRecord> s = all_shapes();
  return s;
}

// The shapes the slower tests take: each layout at the defaults, and at a narrow and a wide word.
std::vector<SramRecord> some_shapes() {
  return {SramRecord(RecordLayout::paper, formats(16), 6),
          SramRecord(RecordLayout::paper, formats(12), 3),
          SramRecord(RecordLayout::paper, formats(24), kMaxSlots),
          SramRecord(RecordLayout::full, formats(16), 6, 0xffff),
          SramRecord(RecordLayout::full, formats(16), 6, 0xffffff),
          SramRecord(RecordLayout::full, formats(16), 6),
          SramRecord(RecordLayout::full, formats(8), 1, 0xff),
          SramRecord(RecordLayout::full, formats(24), kMaxSlots)};
}

const RecordField& field(const SramRecord& L, const std::string& name) {
  for (const RecordField& f : L.table().fields)
    if (f.name == name) return f;
  ADD_FAILURE() << "no field " << name << " in " << shape_name(L);
  static const RecordField none;
  return none;
}

}  // namespace

// The paper's record (section 6.1, Eqs. 6, 8, 9): 17 16-bit items at 16-bit words and six slots,
// every bit a field, field by field as docs/record-layout.md shows it.
TEST(SramRecord, PaperRecordAtTheDefaults) {
  const SramRecord L(RecordLayout::paper, formats(16), 6);
  EXPECT_EQ(L.bytes(), 34u);
  EXPECT_EQ(L.bytes() % 2, 0u);
  EXPECT_EQ(L.bytes() / 2, 17u) << "17 16-bit items";
  EXPECT_EQ(L.column_words(128), 1088u);  // Eq. (8): 17 M / 2 words
  EXPECT_EQ(L.column_words(3), 26u);      // 102 bytes: the last word half used
  EXPECT_EQ(L.max_id(), (uint64_t{1} << 24) - 1);
  EXPECT_EQ(L.max_x(), (int64_t{1} << 22) - 1);
  EXPECT_STREQ(to_string(L.layout()), "paper");
  EXPECT_FALSE(L.table().slot_states);
  EXPECT_EQ(L.table().x_bits, 23);
  struct Want {
    const char* name;
    int bit, bits;
    bool is_signed;
  };
  std::vector<Want> want = {{"type", 0, 1, false}, {"id", 1, 24, false},   {"x", 25, 23, true},
                            {"y", 48, 16, true},   {"theta", 64, 16, true}, {"vx", 80, 16, true},
                            {"vy", 96, 16, true},  {"w", 112, 16, true}};
  static const char* const fs[] = {"slot0.fs", "slot1.fs", "slot2.fs", "slot3.fs", "slot4.fs", "slot5.fs"};
  static const char* const tag[] = {"slot0.tag", "slot1.tag", "slot2.tag", "slot3.tag", "slot4.tag", "slot5.tag"};
  for (int s = 0; s < 6; ++s) want.push_back({fs[s], 128 + 16 * s, 16, true});
  for (int s = 0; s < 6; ++s) want.push_back({tag[s], 224 + 8 * s, 8, false});
  ASSERT_EQ(L.table().fields.size(), want.size());
  ASSERT_EQ(L.fields().size(), want.size());
  for (size_t i = 0; i < want.size(); ++i) {
    const RecordField& f = L.table().fields[i];
    const SramRecord::Field& g = L.fields()[i];
    EXPECT_EQ(f.name, want[i].name);
    EXPECT_EQ(f.bit, want[i].bit) << f.name;
    EXPECT_EQ(f.bits, want[i].bits) << f.name;
    EXPECT_EQ(f.is_signed, want[i].is_signed) << f.name;
    EXPECT_EQ(f.low_bits, std::string(want[i].name).find(".tag") != std::string::npos) << f.name;
    EXPECT_EQ(f.slot, i < 8 ? -1 : static_cast<int>((i - 8) % 6)) << f.name;
    EXPECT_EQ(g.name, f.name);
    EXPECT_EQ(8 * g.byte_offset + g.bit, want[i].bit) << g.name;
    EXPECT_EQ(g.bits, want[i].bits) << g.name;
    EXPECT_EQ(g.is_signed, want[i].is_signed) << g.name;
  }
  // Every one of the 272 bits carries a field, and field_at says which.
  for (int bit = 0; bit < 272; ++bit) {
    int k = -1;
    for (size_t i = 0; i < want.size(); ++i)
      if (bit >= want[i].bit && bit < want[i].bit + want[i].bits) k = static_cast<int>(i);
    ASSERT_NE(k, -1) << "bit " << bit;
    EXPECT_EQ(L.field_at(bit), k) << "bit " << bit;
  }
  EXPECT_EQ(L.field_at(272), -1);
  // A column packs records back to back: the record at index 1 starts in the middle of the
  // 32-bit word holding bytes 32 to 35.
  std::mt19937_64 rng(3);
  std::vector<Record> rs;
  for (int i = 0; i < 3; ++i) rs.push_back(random_record(L, rng, false));
  std::vector<uint8_t> col(4 * L.column_words(3), 0x5a);
  ASSERT_EQ(col.size(), 104u);
  L.pack_column(rs.data(), rs.size(), col.data());
  EXPECT_EQ(L.bytes() % 4, 2u);
  for (size_t i = 0; i < rs.size(); ++i)
    EXPECT_EQ(std::vector<uint8_t>(col.begin() + static_cast<ptrdiff_t>(34 * i), col.begin() + static_cast<ptrdiff_t>(34 * i + 34)),
              packed(L, rs[i]))
        << "record " << i;
  EXPECT_EQ(col[102], 0x5a);
  EXPECT_EQ(col[103], 0x5a);
  std::vector<std::string> lost = L.lost_fields();
  EXPECT_FALSE(lost.empty());
}

TEST(SramRecord, FullSizeAtTheDefaultFormats) {
  const SramRecord L(RecordLayout::full, formats(16), 6);
  // 4 (id) + 4 (type, six slot states and a 19-bit x) + 8 x 2 (y .. m) + 6 x (4 + 2 + 2).
  EXPECT_EQ(L.bytes(), 72u);
  EXPECT_EQ(L.column_words(128), 72u * 128 / 4);
  EXPECT_TRUE(L.lost_fields().empty());
  EXPECT_TRUE(L.table().slot_states);
  EXPECT_EQ(L.max_id(), 0xffffffffu);
  EXPECT_EQ(L.max_x(), (1 << 18) - 1);
  EXPECT_STREQ(to_string(L.layout()), "full");
}

// The full layout's bytes() is the documented sum: each value in its smallest whole number of
// bytes, the fixed flag, the slot states and x (at least w + 1 bits) sharing one group, the id and
// the references in the bytes the largest id needs, padded to 32-bit words.
TEST(SramRecord, FullSizeFormula) {
  for (const auto& [max_id, idb] : {std::pair{uint64_t{200}, 1}, std::pair{uint64_t{0xffff}, 2},
                                    std::pair{uint64_t{0x10000}, 3}, std::pair{SramRecord::kLargestId, 4}})
    for (int w = 8; w <= 24; ++w)
      for (int s = 1; s <= kMaxSlots; ++s) {
        const SramRecord L(RecordLayout::full, formats(w), s, max_id);
        auto B = [](int bits) { return (bits + 7) / 8; };
        const int sum = idb + B(1 + 2 * s + w + 1) + 8 * B(w) + s * (idb + B(w - 1) + B(w));
        EXPECT_EQ(L.bytes(), static_cast<size_t>((sum + 3) / 4 * 4)) << "w " << w << " slots " << s << " id bytes " << idb;
        EXPECT_EQ(L.bytes() % 4, 0u);
      }
}

// For every layout, word length and slot count: fields() and the table agree; the fields are
// disjoint and within the record; the full layout leaves no whole byte unused between fields
// and pads only to a 32-bit word; the paper layout's fields fill its 16-bit items, x taking at
// least w + 3 bits (at most 32, Record::x) and no more items than that needs. Each layout names exactly the fields it
// says it carries.
TEST(SramRecord, FieldsDisjointTightAndComplete) {
  for (const SramRecord& L : shapes()) {
    SCOPED_TRACE(shape_name(L));
    const int w = L.word_bits(), s = L.slots();
    ASSERT_EQ(L.fields().size(), L.table().fields.size());
    for (size_t i = 0; i < L.fields().size(); ++i) {
      const SramRecord::Field& a = L.fields()[i];
      const RecordField& b = L.table().fields[i];
      ASSERT_EQ(a.name, b.name);
      ASSERT_EQ(8 * a.byte_offset + a.bit, b.bit) << a.name;
      ASSERT_EQ(a.bits, b.bits) << a.name;
      ASSERT_EQ(a.is_signed, b.is_signed) << a.name;
      ASSERT_EQ(a.what, b.what) << a.name;
      ASSERT_GE(a.bit, 0);
      ASSERT_LT(a.bit, 8);
    }
    std::vector<RecordField> f = L.table().fields;
    for (size_t i = 1; i < f.size(); ++i) ASSERT_GT(f[i].bit, f[i - 1].bit) << "fields() is by position";
    int end = 0, used = 0;
    for (const RecordField& x : f) {
      ASSERT_GT(x.bits, 0) << x.name;
      ASSERT_GE(x.bit, end) << x.name << " overlaps the field before it";
      if (is_paper(L)) ASSERT_EQ(x.bit, end) << x.name << ": a gap before it";
      else ASSERT_LT(x.bit - end, 8) << x.name << ": a whole byte unused before it";
      end = x.bit + x.bits;
      used += x.bits;
      ASSERT_FALSE(x.what.empty()) << x.name;
      ASSERT_EQ(L.field_at(x.bit), &x - f.data()) << x.name;
      ASSERT_EQ(L.field_at(end - 1), &x - f.data()) << x.name;
    }
    const int bits = 8 * static_cast<int>(L.bytes());
    ASSERT_LE(end, bits);
    for (int b = end; b < bits; ++b) ASSERT_EQ(L.field_at(b), -1) << "padding bit " << b;
    const RecordField& x = field(L, "x");
    EXPECT_EQ(L.table().x_bits, x.bits);
    EXPECT_EQ(L.max_x(), (int64_t{1} << (x.bits - 1)) - 1);
    EXPECT_GE(L.max_x(), Ranges(w).x_max) << "a stored x beyond the word by R";
    std::multiset<std::string> names, want;
    for (const RecordField& y : f) names.insert(y.name);
    if (is_paper(L)) {
      // Every bit a field, but x at most Record::x's 32 bits (the rest of the last item padding).
      if (x.bits < 32) EXPECT_EQ(used, bits) << "every bit a field";
      else EXPECT_LT(bits - used, 16) << "less than an item of padding";
      EXPECT_EQ(L.bytes() % 2, 0u) << "whole 16-bit items";
      EXPECT_GE(x.bits, w + 3);
      EXPECT_LT(x.bits - 16, w + 3) << "an item more than x needs";
      EXPECT_EQ(field(L, "id").bits, 24);
      EXPECT_EQ(L.max_id(), (uint64_t{1} << 24) - 1);
      want = {"type", "id", "x", "y", "theta", "vx", "vy", "w"};
      for (int k = 0; k < s; ++k) {
        want.insert("slot" + std::to_string(k) + ".fs");
        want.insert("slot" + std::to_string(k) + ".tag");
        EXPECT_EQ(field(L, "slot" + std::to_string(k) + ".tag").bits, 8);
        EXPECT_TRUE(field(L, "slot" + std::to_string(k) + ".tag").low_bits);
        EXPECT_EQ(field(L, "slot" + std::to_string(k) + ".fs").bits, w);
      }
      for (const char* v : {"y", "theta", "vx", "vy", "w"}) EXPECT_EQ(field(L, v).bits, w) << v;
    } else {
      EXPECT_EQ(static_cast<int>(L.bytes()), ((end + 7) / 8 + 3) / 4 * 4) << "padding beyond the last 32-bit word";
      EXPECT_GE(x.bits, w + 1);
      want = {"id", "type", "x", "y", "theta", "vx", "vy", "w", "fx", "fy", "m"};
      for (int k = 0; k < s; ++k)
        for (const char* t : {".ref", ".state", ".fn", ".fs"}) want.insert("slot" + std::to_string(k) + t);
      EXPECT_EQ(field(L, "id").bits, field(L, "slot0.ref").bits);
      EXPECT_EQ(L.max_id(), (uint64_t{1} << field(L, "id").bits) - 1);
      EXPECT_EQ(field(L, "slot0.fn").bits, w - 1);
      for (const RecordField& y : f) EXPECT_FALSE(y.low_bits) << y.name;
    }
    EXPECT_EQ(names, want);
    // Positions, angles, velocities and forces are signed; the flag, ids, tags, states and the
    // normal force (never negative) are not.
    const std::set<std::string> is_signed = {"x", "y", "theta", "vx", "vy", "w", "fx", "fy", "m", "fs"};
    for (const RecordField& y : f) EXPECT_EQ(y.is_signed, is_signed.count(parse(y.name).member) == 1) << y.name;
  }
}

// Each field owns exactly its bits: a record holding only that field's value, at all ones, at 1,
// and (signed) at its lowest and highest value, packs to exactly that value's bits at
// [bit, bit + bits) of the table (little-endian, two's complement), and unpacks to what the
// layout gives back for it. A paper slot field is written in a slot in use (an empty slot is
// zeros); a tag takes the low 8 bits of any id.
TEST(SramRecord, EachFieldOwnsItsBits) {
  for (const SramRecord& L : shapes()) {
    SCOPED_TRACE(shape_name(L));
    ASSERT_EQ(packed(L, Record{}), std::vector<uint8_t>(L.bytes(), 0));
    for (const RecordField& f : L.table().fields) {
      const Range g = field_range(f);
      std::vector<int64_t> values = {1};
      if (f.low_bits) values.push_back(0xffffffffLL);
      else if (parse(f.name).member == "state") values.push_back(2);
      else if (f.is_signed) values.insert(values.end(), {-1, g.lo, g.hi});
      else values.push_back(g.hi);
      for (int64_t v : values) {
        Record r;
        if (is_paper(L) && f.slot >= 0) r.slots[static_cast<size_t>(f.slot)].state = SlotState::old;
        set_member(r, f.name, v);
        ASSERT_EQ(get_member(r, f.name), v) << f.name << " cannot hold " << v;
        std::vector<uint8_t> want(L.bytes(), 0);
        place(want, f.bit, f.bits, static_cast<uint64_t>(v));
        ASSERT_EQ(packed(L, r), want) << f.name << " = " << v;
        ASSERT_TRUE(same_record(unpacked(L, want), expected_back(L, r))) << f.name << " = " << v;
      }
    }
  }
}

// pack writes what the table says, and unpack gives back what the layout carries, for every
// layout, word length and slot count: at each end of every field's range (each field in turn
// in an otherwise random record) and on random records with junk in their empty slots.
TEST(SramRecord, RoundTripAtExtremes) {
  for (const SramRecord& L : shapes()) {
    SCOPED_TRACE(shape_name(L));
    std::mt19937_64 rng(L.bytes() * 1000 + static_cast<uint64_t>(L.word_bits() * 11 + L.slots()));
    std::vector<Record> rs;
    for (const RecordField& f : L.table().fields) {
      const Range g = field_range(f);
      for (int64_t v : {g.lo, g.hi}) {
        Record r = random_record(L, rng, true);
        set_member(r, f.name, v);
        rs.push_back(r);
      }
    }
    for (int i = 0; i < 20; ++i) rs.push_back(random_record(L, rng, true));
    for (const Record& r : rs) {
      const std::vector<uint8_t> b = packed(L, r);
      ASSERT_EQ(b, by_table(L, r)) << "pack differs from the table";
      const Record back = unpacked(L, b);
      ASSERT_TRUE(same_record(back, expected_back(L, r)));
      ASSERT_TRUE(back.no_distances()) << "unpack leaves distance fields";
      if (!is_paper(L)) {
        ASSERT_TRUE(same_record(back, r)) << "full: every member";
      }
    }
    // x over the whole field (a record arriving in a wide column), within Record::x.
    const int64_t xmax = std::min<int64_t>(L.max_x(), INT32_MAX);
    for (int64_t x : {-xmax - 1, -xmax, xmax, Ranges(L.word_bits()).x_max}) {
      Record r;
      r.x = static_cast<int32_t>(x);
      ASSERT_EQ(unpacked(L, packed(L, r)).x, x);
    }
  }
}

// The paper layout keeps what it carries and gives back the rest as it says: no force sums and
// normal forces, a slot's id as its tag, a slot state derived from the slot's fields (old when
// its fs or tag is non-zero, else empty), Record::live from the states; an empty slot is written
// as zeros whatever its fields hold, and a tag never throws.
TEST(SramRecord, PaperKeepsWhatItCarries) {
  const SramRecord L(RecordLayout::paper, formats(16), 6);
  Record r;
  r.id = 0xabcdef;
  r.type = 1;
  r.x = -4194304;
  r.y = 32767;
  r.theta = -32768;
  r.vx = -32767;
  r.vy = 1;
  r.w = -1;
  r.fx = 100;
  r.fy = -100;
  r.m = 7;
  r.slots[0] = Slot(0x12345678u, SlotState::current, 300, -5);  // tag 0x78, fs -5: old
  r.slots[1] = Slot(0x100u, SlotState::old, 20, 0);             // tag 0, fs 0: empty
  r.slots[2] = Slot(0x100u, SlotState::old, 0, 9);              // tag 0, fs 9: old
  r.slots[3] = Slot(0xffffffffu, SlotState::current, 0, 0);     // tag 0xff: old
  r.slots[4] = Slot(0xdeadbeefu, SlotState::empty, 77, -32768); // empty with junk: zeros
  r.slots[5] = Slot(0, SlotState::empty, 0, 0);
  r.slots[7] = Slot(3, SlotState::old, 4, 5);                   // past the layout
  r.live = live_of(r);
  const std::vector<uint8_t> b = packed(L, r);
  EXPECT_EQ(b, by_table(L, r));
  // The bytes of slot 4 (fs at bits 192..207, tag at 256..263) are zero.
  EXPECT_EQ(b[24], 0);
  EXPECT_EQ(b[25], 0);
  EXPECT_EQ(b[32], 0);
  const Record back = unpacked(L, b);
  EXPECT_EQ(back.id, 0xabcdefu);
  EXPECT_EQ(back.type, 1);
  EXPECT_EQ(back.x, -4194304);
  EXPECT_EQ(back.y, 32767);
  EXPECT_EQ(back.theta, -32768);
  EXPECT_EQ(back.vx, -32767);
  EXPECT_EQ(back.vy, 1);
  EXPECT_EQ(back.w, -1);
  EXPECT_EQ(back.fx, 0);
  EXPECT_EQ(back.fy, 0);
  EXPECT_EQ(back.m, 0);
  const Slot want[kMaxSlots] = {Slot(0x78, SlotState::old, 0, -5), Slot{}, Slot(0, SlotState::old, 0, 9),
                                Slot(0xff, SlotState::old, 0, 0),  Slot{}, Slot{}};
  for (int s = 0; s < kMaxSlots; ++s) {
    const Slot& g = back.slots[static_cast<size_t>(s)];
    const Slot& e = want[s];
    EXPECT_EQ(g.id, e.id) << "slot " << s;
    EXPECT_EQ(g.state, e.state) << "slot " << s;
    EXPECT_EQ(g.fn, 0) << "slot " << s;
    EXPECT_EQ(g.fs, e.fs) << "slot " << s;
  }
  EXPECT_EQ(back.live, 0b1101);
  EXPECT_TRUE(same_record(back, expected_back(L, r)));
  // An empty slot is zeros whatever it holds, even values no field could take.
  Record junk;
  junk.slots[2] = Slot(0xffffffffu, SlotState::empty, -1, INT32_MIN);
  EXPECT_EQ(packed(L, junk), std::vector<uint8_t>(L.bytes(), 0));
  // A tag takes the low 8 bits of any id.
  for (uint32_t id : {0xffu, 0x100u, 0x1ffu, 0xffffff00u, 0xffffffffu}) {
    Record t;
    t.slots[5] = Slot(id, SlotState::current, 0, 0);
    std::vector<uint8_t> tb(L.bytes());
    ASSERT_NO_THROW(L.pack(t, tb.data())) << id;
    EXPECT_EQ(tb[33], id & 0xff) << id;
    EXPECT_EQ(unpacked(L, tb).slots[5].id, id & 0xff) << id;
  }
}

// Slots past fpga.slots are not stored: they come back empty.
TEST(SramRecord, SlotsPastTheLayoutComeBackEmpty) {
  for (RecordLayout lay : kLayouts) {
    SCOPED_TRACE(to_string(lay));
    const SramRecord L(lay, formats(16), 2);
    Record r;
    for (int s = 0; s < kMaxSlots; ++s) r.slots[static_cast<size_t>(s)] = Slot(7 + s, SlotState::old, 3, -4);
    r.live = live_of(r);
    const Record back = unpacked(L, packed(L, r));
    EXPECT_EQ(back.slots[1].id, 8u);
    EXPECT_EQ(back.slots[1].fs, -4);
    EXPECT_EQ(back.live, 3u);
    for (int s = 2; s < kMaxSlots; ++s) EXPECT_TRUE(back.slots[static_cast<size_t>(s)].zero()) << "slot " << s;
  }
}

TEST(SramRecord, LittleEndianTwosComplement) {
  {
    const SramRecord L(RecordLayout::full, formats(16), 6);
    std::map<std::string, SramRecord::Field> f;
    for (const auto& x : L.fields()) f[x.name] = x;
    Record r;
    r.id = 0x04030201u;
    r.y = -2;
    r.slots[0] = Slot(0xa1b2c3d4u, SlotState::current, 0x1234, -0x1234);
    r.live = 1;
    const std::vector<uint8_t> b = packed(L, r);
    EXPECT_EQ(f["id"].byte_offset, 0);
    EXPECT_EQ(std::vector<uint8_t>(b.begin(), b.begin() + 4), (std::vector<uint8_t>{1, 2, 3, 4}));
    const size_t y = static_cast<size_t>(f["y"].byte_offset);
    EXPECT_EQ(f["y"].bit, 0);
    EXPECT_EQ(b[y], 0xfe);
    EXPECT_EQ(b[y + 1], 0xff);
    const size_t ref = static_cast<size_t>(f["slot0.ref"].byte_offset);
    EXPECT_EQ(b[ref], 0xd4);
    EXPECT_EQ(b[ref + 3], 0xa1);
    const size_t fn = static_cast<size_t>(f["slot0.fn"].byte_offset);
    EXPECT_EQ(b[fn], 0x34);
    EXPECT_EQ(b[fn + 1], 0x12);
    const size_t fs = static_cast<size_t>(f["slot0.fs"].byte_offset);
    EXPECT_EQ(b[fs], 0xcc);  // -0x1234 = 0xedcc
    EXPECT_EQ(b[fs + 1], 0xed);
  }
  {
    // Paper: type bit 0, id bits 1..24, x 25..47, y from byte 6, slot0.fs from byte 16, slot0.tag
    // byte 28.
    const SramRecord L(RecordLayout::paper, formats(16), 6);
    Record r;
    r.type = 1;
    r.id = 0x030201u;  // << 1: 0x060403
    r.x = -2;          // 23 bits of ones but bit 0, from bit 25
    r.y = -2;
    r.slots[0] = Slot(0xa1b2c3d4u, SlotState::current, 0x1234, -0x1234);
    r.live = 1;
    std::vector<uint8_t> want(34, 0);
    want[0] = 0x03;  // type 1, id bit 0 = 1
    want[1] = 0x04;
    want[2] = 0x06;
    want[3] = 0xfc;  // id bit 23 = 0, x bit 0 = 0 (bit 25), x bits 1.. ones
    want[4] = 0xff;
    want[5] = 0xff;
    want[6] = 0xfe;
    want[7] = 0xff;
    want[16] = 0xcc;
    want[17] = 0xed;
    want[28] = 0xd4;
    EXPECT_EQ(packed(L, r), want);
  }
}

// A value outside its field throws std::out_of_range naming the particle, the field, the value
// and the field's range (checked for each end of each field, and for a field that cannot take
// it the exception names that field); a value at the field's ends does not throw.
TEST(SramRecord, ValuesOutsideTheFieldsThrow) {
  for (const SramRecord& L : some_shapes()) {
    SCOPED_TRACE(shape_name(L));
    std::vector<uint8_t> b(L.bytes());
    int thrown = 0;
    for (const RecordField& f : L.table().fields) {
      if (f.low_bits) continue;
      const Range g = field_range(f);
      const int64_t lo = f.is_signed ? -(int64_t{1} << (f.bits - 1)) : 0;
      const int64_t hi = parse(f.name).member == "state" ? 2
                         : f.is_signed ? (int64_t{1} << (f.bits - 1)) - 1 : (int64_t{1} << f.bits) - 1;
      const auto [mlo, mhi] = member_range(f.name);
      for (int64_t v : {lo - 1, hi + 1}) {
        if (v < mlo || v > mhi) continue;  // the member cannot hold it
        Record r;
        r.id = f.name == "id" ? static_cast<uint32_t>(v) : 7u;
        if (f.slot >= 0) r.slots[static_cast<size_t>(f.slot)].state = SlotState::old;
        set_member(r, f.name, v);
        try {
          L.pack(r, b.data());
          ADD_FAILURE() << f.name << " = " << v << ": no exception";
        } catch (const std::out_of_range& e) {
          const std::string m = e.what();
          EXPECT_NE(m.find("particle " + std::to_string(r.id)), std::string::npos) << m;
          EXPECT_NE(m.find(f.name + " = " + std::to_string(v)), std::string::npos) << m;
          EXPECT_NE(m.find("[" + std::to_string(lo) + ", " + std::to_string(hi) + "]"), std::string::npos) << m;
          ++thrown;
        }
      }
      for (int64_t v : {g.lo, g.hi}) {
        Record r;
        if (f.slot >= 0) r.slots[static_cast<size_t>(f.slot)].state = SlotState::old;
        set_member(r, f.name, v);
        EXPECT_NO_THROW(L.pack(r, b.data())) << f.name << " = " << v;
      }
    }
    EXPECT_GE(thrown, static_cast<int>(L.table().fields.size())) << "too few fields tested";
    // The engine's records: an x beyond max_x(), an id beyond max_id().
    Record r;
    if (L.max_x() < INT32_MAX) {
      r.x = static_cast<int32_t>(L.max_x() + 1);
      EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
      r.x = static_cast<int32_t>(-L.max_x() - 2);
      EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
    }
    r = Record{};
    if (L.max_id() < 0xffffffffu) {
      r.id = static_cast<uint32_t>(L.max_id() + 1);
      EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
    }
  }
  // The paper record's x and id, spelled out.
  const SramRecord P(RecordLayout::paper, formats(16), 6);
  std::vector<uint8_t> b(P.bytes());
  Record r;
  r.id = 12;
  r.x = 4194304;
  try {
    P.pack(r, b.data());
    ADD_FAILURE() << "x = 2^22: no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("particle 12: x = 4194304 does not fit the 23-bit field [-4194304, 4194303]"),
              std::string::npos)
        << e.what();
  }
  r.x = 0;
  r.id = 1u << 24;
  EXPECT_THROW(P.pack(r, b.data()), std::out_of_range);
  r.id = (1u << 24) - 1;
  EXPECT_NO_THROW(P.pack(r, b.data()));
  // The full layout's normal force is never negative; its slot state is 0..2.
  const SramRecord F(RecordLayout::full, formats(16), 6);
  std::vector<uint8_t> fb(F.bytes());
  r = Record{};
  r.id = 5;
  r.slots[3].fn = -1;
  try {
    F.pack(r, fb.data());
    ADD_FAILURE() << "fn = -1: no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("particle 5: slot3.fn = -1 does not fit the 15-bit field [0, 32767]"),
              std::string::npos)
        << e.what();
  }
  r.slots[3].fn = 0;
  r.slots[1].state = static_cast<SlotState>(3);
  EXPECT_THROW(F.pack(r, fb.data()), std::out_of_range);
  // A full-layout slot state of 3 in the bytes is corruption: it comes back as it is (the slot
  // in use), for the engine to empty and count (ColumnEngine::put_column).
  const RecordField& st = field(F, "slot0.state");
  std::vector<uint8_t> z(F.bytes(), 0);
  place(z, st.bit, st.bits, 3);
  const Record back = unpacked(F, z);
  EXPECT_EQ(static_cast<int>(back.slots[0].state), 3);
  EXPECT_EQ(back.live, 1u);
  EXPECT_NE(F.decode(z.data()).find("slot0=ref:0,state:invalid,fn:0,fs:0"), std::string::npos) << F.decode(z.data());
}

// The full layout's identity and references take the bytes the run's largest id needs; the
// paper layout's id has 24 bits whatever the run.
TEST(SramRecord, IdentityBytesFollowTheLargestId) {
  // 16-bit words, six slots: 2-byte ids up to 65,535, 3 up to 2^24 - 1, else 4.
  const struct { uint64_t max_id; size_t bytes; } cases[] = {
      {4999, 60}, {65535, 60}, {65536, 68}, {99999, 68}, {(1u << 24) - 1, 68}, {1u << 24, 72}, {0xffffffffu, 72}};
  for (const auto& c : cases) {
    const SramRecord L(RecordLayout::full, formats(16), 6, c.max_id);
    EXPECT_EQ(L.bytes(), c.bytes) << "max id " << c.max_id;
    EXPECT_GE(L.max_id(), c.max_id);
    EXPECT_LT(L.max_id(), std::max<uint64_t>(c.max_id * 256, 0xff)) << "more id bytes than needed";
    Config cfg;
    cfg.fpga.record_layout = RecordLayout::full;
    cfg.scenario.particles = static_cast<int64_t>(c.max_id) + 1;
    EXPECT_EQ(sram_record_bytes(cfg), static_cast<int>(c.bytes)) << "config's rule, max id " << c.max_id;
    Record r;
    r.id = static_cast<uint32_t>(c.max_id);
    r.slots[0] = Slot(static_cast<uint32_t>(c.max_id), SlotState::old, 5, -7);
    r.live = 1;
    const Record back = unpacked(L, packed(L, r));
    EXPECT_EQ(back.id, r.id);
    EXPECT_EQ(back.slots[0].id, r.slots[0].id);
    std::vector<uint8_t> b(L.bytes());
    if (L.max_id() < 0xffffffffu) {  // one past the largest id does not fit, as identity or reference
      r.id = static_cast<uint32_t>(L.max_id() + 1);
      EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
      r.id = 0;
      r.slots[0].id = static_cast<uint32_t>(L.max_id() + 1);
      EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
    }
  }
  for (uint64_t max_id : {uint64_t{0}, uint64_t{99999}, (uint64_t{1} << 24) - 1, SramRecord::kLargestId}) {
    const SramRecord L(RecordLayout::paper, formats(16), 6, max_id);
    EXPECT_EQ(L.bytes(), 34u) << max_id;
    EXPECT_EQ(L.max_id(), (uint64_t{1} << 24) - 1) << max_id;
  }
}

// sram_record_bytes(cfg), which the configuration's capacity check uses, is the codec's size for
// both layouts at every word length, slot count and particle count (one table).
TEST(SramRecord, ConfigRecordBytesAreTheCodecs) {
  for (RecordLayout lay : kLayouts)
    for (int w = 8; w <= 24; ++w)
      for (int s = 1; s <= kMaxSlots; ++s)
        for (int64_t n : {int64_t{1}, int64_t{256}, int64_t{5000}, int64_t{100000}, int64_t{1} << 24,
                          (int64_t{1} << 24) + 1}) {
          if (lay == RecordLayout::paper && n > (int64_t{1} << 24)) continue;
          Config cfg;
          cfg.fpga.record_layout = lay;
          cfg.fpga.word_bits = w;
          cfg.fpga.slots = s;
          cfg.scenario.particles = n;
          EXPECT_EQ(static_cast<size_t>(sram_record_bytes(cfg)),
                    SramRecord(lay, formats(w), s, static_cast<uint64_t>(n - 1)).bytes())
              << to_string(lay) << " " << w << " bits, " << s << " slots, " << n << " particles";
        }
}

TEST(SramRecord, UnsupportedFormatsAreRefused) {
  for (RecordLayout lay : kLayouts) {
    SCOPED_TRACE(to_string(lay));
    EXPECT_THROW(SramRecord(lay, formats(16), 0), std::invalid_argument);
    EXPECT_THROW(SramRecord(lay, formats(16), kMaxSlots + 1), std::invalid_argument);
    EXPECT_THROW(SramRecord(lay, formats(7), 6), std::invalid_argument);
    EXPECT_THROW(SramRecord(lay, formats(25), 6), std::invalid_argument);
    EXPECT_NO_THROW(SramRecord(lay, formats(8), 1));
    EXPECT_NO_THROW(SramRecord(lay, formats(24), kMaxSlots));
    Formats odd = formats(16);
    odd.vel.w = 17;  // velocities in another word than positions
    EXPECT_THROW(SramRecord(lay, odd, 6), std::invalid_argument);
    try {
      SramRecord(lay, formats(25), 6);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("fpga.word_bits in 8..24, not 25"), std::string::npos) << e.what();
    }
    try {
      SramRecord(lay, formats(16), 11);
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("fpga.slots in 1..10, not 11"), std::string::npos) << e.what();
    }
  }
  // Paper: at most 2^24 particles (ids 0 .. 2^24 - 1).
  EXPECT_NO_THROW(SramRecord(RecordLayout::paper, formats(16), 6, (uint64_t{1} << 24) - 1));
  EXPECT_THROW(SramRecord(RecordLayout::paper, formats(16), 6, uint64_t{1} << 24), std::invalid_argument);
  Config cfg;
  cfg.fpga.record_layout = RecordLayout::paper;
  cfg.scenario.particles = (int64_t{1} << 24) + 1;
  EXPECT_THROW(sram_record_bytes(cfg), std::invalid_argument);
}

// The column forms are the record forms back to back: pack_column writes n * bytes() bytes and
// no more, each record as pack does; unpack_column gives unpack's records into a vector it
// resizes (without reallocating when it has the room); column_words covers the bytes.
TEST(SramRecord, ColumnFormsEqualRecordForms) {
  for (const SramRecord& L : some_shapes()) {
    SCOPED_TRACE(shape_name(L));
    std::mt19937_64 rng(L.bytes());
    std::vector<Record> rs;
    for (int i = 0; i < 129; ++i) rs.push_back(random_record(L, rng, i % 2 == 0));
    const size_t B = L.bytes();
    for (size_t n : {size_t{0}, size_t{1}, size_t{2}, size_t{3}, size_t{128}, size_t{129}})
      EXPECT_EQ(L.column_words(n), (n * B + 3) / 4) << n;
    std::vector<uint8_t> col(rs.size() * B + 4, 0x5a);
    L.pack_column(rs.data(), rs.size(), col.data());
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(col[rs.size() * B + i], 0x5a);
    for (size_t i = 0; i < rs.size(); ++i)
      ASSERT_EQ(std::vector<uint8_t>(col.begin() + static_cast<ptrdiff_t>(i * B), col.begin() + static_cast<ptrdiff_t>((i + 1) * B)),
                packed(L, rs[i]))
          << "record " << i;
    std::vector<Record> out(5);
    out[2].slots[9] = Slot(1, SlotState::old, 2, 3);
    out.reserve(rs.size() + 10);
    const Record* data = out.data();
    L.unpack_column(col.data(), rs.size(), out);
    ASSERT_EQ(out.size(), rs.size());
    EXPECT_EQ(out.data(), data) << "unpack_column reallocated";
    for (size_t i = 0; i < rs.size(); ++i) {
      ASSERT_TRUE(same_record(unpacked(L, packed(L, rs[i])), out[i])) << "record " << i;
      ASSERT_TRUE(same_record(expected_back(L, rs[i]), out[i])) << "record " << i;
    }
    L.unpack_column(col.data(), 3, out);  // shrinks
    EXPECT_EQ(out.size(), 3u);
  }
}

// lost_fields() names exactly the Record members that do not survive a round trip: random
// records (their empty slots zero, as the engine leaves them) through the bytes, and the
// members that changed, by name.
TEST(SramRecord, LostFieldsAreExactlyTheOnesThatDoNotSurvive) {
  for (const SramRecord& L : some_shapes()) {
    SCOPED_TRACE(shape_name(L));
    std::mt19937_64 rng(17 + L.bytes());
    std::set<std::string> lost;
    for (int i = 0; i < 300; ++i) {
      const Record r = random_record(L, rng, false);
      const Record back = unpacked(L, packed(L, r));
      ASSERT_EQ(back.live, live_of(back)) << "live is not the slot states'";
      for (const char* m : {"id", "type", "x", "y", "theta", "vx", "vy", "w", "fx", "fy", "m"})
        if (get_member(r, m) != get_member(back, m)) lost.insert(m);
      for (int s = 0; s < kMaxSlots; ++s) {
        const Slot& a = r.slots[static_cast<size_t>(s)];
        const Slot& b = back.slots[static_cast<size_t>(s)];
        if ((a.id & 0xffu) != (b.id & 0xffu)) lost.insert("slots.id");
        else if (a.id != b.id) lost.insert("slots.id (beyond its tag)");
        if (a.state != b.state) lost.insert("slots.state");
        if (a.fn != b.fn) lost.insert("slots.fn");
        if (a.fs != b.fs) lost.insert("slots.fs");
      }
    }
    const std::vector<std::string>& lf = L.lost_fields();
    EXPECT_EQ(lost, std::set<std::string>(lf.begin(), lf.end()));
    EXPECT_EQ(lf.size(), std::set<std::string>(lf.begin(), lf.end()).size()) << "a name twice";
    if (is_paper(L)) EXPECT_EQ(lost.size(), 6u);
    else EXPECT_TRUE(lost.empty());
  }
}

TEST(SramRecord, DecodeLine) {
  Record r;
  r.id = 12;
  r.x = -300;
  r.theta = -32768;
  r.fx = 3;
  r.slots[0] = Slot(0x10d, SlotState::old, 40, -7);
  r.slots[2] = Slot(5, SlotState::current, 1, 0);
  r.live = live_of(r);
  const SramRecord F(RecordLayout::full, formats(16), 6);
  EXPECT_EQ(F.decode(packed(F, r).data()),
            "id=12 type=0 x=-300 y=0 theta=-32768 vx=0 vy=0 w=0 fx=3 fy=0 m=0 "
            "slot0=ref:269,state:old,fn:40,fs:-7 slot1=empty slot2=ref:5,state:current,fn:1,fs:0 "
            "slot3=empty slot4=empty slot5=empty");
  const SramRecord P(RecordLayout::paper, formats(16), 6);
  EXPECT_EQ(P.decode(packed(P, r).data()),
            "id=12 type=0 x=-300 y=0 theta=-32768 vx=0 vy=0 w=0 "
            "slot0=tag:13,fs:-7 slot1=empty slot2=tag:5,fs:0 slot3=empty slot4=empty slot5=empty");
}

// 96 discs on a slightly disturbed 12 x 8 lattice with random velocities, which collide within a
// few steps; `fixed_first`: the first one fixed.
namespace {
Assembly colliding_cluster(uint64_t seed, bool fixed_first) {
  Assembly a;
  a.domain = {30, 20};
  std::mt19937_64 rng(seed);
  auto u = [&] { return (rng() >> 11) * 0x1.0p-53; };
  uint32_t id = 0;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 8; ++j) {
      ParticleInit p{};
      p.id = id++;
      p.x = 8.4 + i * 1.02 + 0.02 * u();
      p.y = 6 + j * 1.02 + 0.02 * u();
      p.vx = u() - 0.5;
      p.vy = u() - 0.5;
      p.omega = u() - 0.5;
      p.fixed = fixed_first && i == 0 && j == 0;
      a.particles.push_back(p);
    }
  return a;
}

// The layouts and slot policies the engine tests run: the paper layout with the sector policy it
// needs (fpga.slots = 6), the full layout under every policy, and with ten slots.
struct EngineCase {
  RecordLayout layout;
  SlotPolicy policy;
  int slots;
};
const EngineCase kEngineCases[] = {{RecordLayout::paper, SlotPolicy::sector, 6},
                                   {RecordLayout::full, SlotPolicy::sector, 6},
                                   {RecordLayout::full, SlotPolicy::first, 6},
                                   {RecordLayout::full, SlotPolicy::nearest, 6},
                                   {RecordLayout::full, SlotPolicy::first, kMaxSlots}};
std::string case_name(const EngineCase& c) {
  const char* p = c.policy == SlotPolicy::first ? "first" : c.policy == SlotPolicy::nearest ? "nearest" : "sector";
  return std::string(to_string(c.layout)) + ", " + p + ", " + std::to_string(c.slots) + " slots";
}
}  // namespace

// A real engine state: every column's records after 50 steps of a colliding cluster go through
// the bytes as the layout says (full: bit for bit, their contact slots included).
TEST(SramRecord, EngineStateRoundTrip) {
  for (const EngineCase& ec : kEngineCases) {
    SCOPED_TRACE(case_name(ec));
    Config c = test::engine_config();
    c.fpga.col_target = 20;
    c.fpga.slots = ec.slots;
    c.fpga.slot_policy = ec.policy;
    c.fpga.record_layout = ec.layout;
    const Assembly a = colliding_cluster(5, true);
    ColumnEngine e(c, a);
    e.run(50);
    const SramRecord L(ec.layout, e.constants().fmt, ec.slots, e.max_id());
    std::vector<uint8_t> bytes;
    std::vector<Record> back;
    size_t in_use = 0, records = 0, kept = 0;
    for (int k = 0; k < e.columns(); ++k) {
      const std::vector<Record>& col = e.column(k);
      bytes.assign(col.size() * L.bytes(), 0);
      L.pack_column(col.data(), col.size(), bytes.data());
      L.unpack_column(bytes.data(), col.size(), back);
      ASSERT_EQ(back.size(), col.size());
      for (size_t i = 0; i < col.size(); ++i) {
        ASSERT_TRUE(same_record(expected_back(L, col[i]), back[i])) << "column " << k;
        if (ec.layout == RecordLayout::full) {
          ASSERT_TRUE(same_record(col[i], back[i])) << "column " << k;
        }
        for (int s = 0; s < kMaxSlots; ++s) {
          in_use += col[i].slots[static_cast<size_t>(s)].state != SlotState::empty;
          kept += back[i].slots[static_cast<size_t>(s)].fs != 0;
        }
      }
      records += col.size();
    }
    EXPECT_EQ(records, a.particles.size());
    EXPECT_GT(e.columns(), 1);
    EXPECT_GT(in_use, 50u) << "too few contacts to test the slots";
    EXPECT_GT(kept, 20u) << "too few shear forces to test the slots";
  }
}

// x after the interface unit's store lies relative to the next step's boundaries: with a
// particle clamped at the position word's edge and its column's left boundary moving left by R,
// the stored x exceeds the word by R. Both layouts' x fields carry it.
TEST(SramRecord, StoredXBeyondThePositionWord) {
  for (RecordLayout lay : kLayouts) {
    SCOPED_TRACE(to_string(lay));
    Config c = test::engine_config();
    c.fpga.record_layout = lay;
    c.fpga.col_target = 10;
    c.fpga.col_high = 8;  // column 0 (10 particles) is above it: boundary 1 moves left
    c.fpga.col_low = 1;
    c.fpga.col_min_width = 2.0;
    Assembly a;
    a.domain = {100, 20};
    for (uint32_t i = 0; i < 10; ++i) a.particles.push_back({i, 5.0 + 1.5 * i, 10.0, 0, 0, 0, false});
    // Column 1 starts half-way between 18.5 and 90, at 54.25: this one is 35.75 d beyond it,
    // clamped to the 16-bit word's 32 d at load.
    a.particles.push_back({10, 90.0, 10.0, 0, 0, 0, false});
    ColumnEngine e(c, a);
    e.run_step();
    ASSERT_EQ(e.columns(), 2);
    ASSERT_EQ(e.column(1).size(), 1u);
    const Record& r = e.column(1)[0];
    const int64_t word = e.constants().fmt.pos.max_raw();
    EXPECT_EQ(r.x, word + e.constants().radius);
    const SramRecord L(lay, e.constants().fmt, c.fpga.slots, e.max_id());
    const Record back = unpacked(L, packed(L, r));
    EXPECT_EQ(back.x, r.x);
    EXPECT_TRUE(same_record(back, expected_back(L, r)));
  }
}

// A record that moves into a column wider than the position word: its x, relative to that
// column's left boundary, is the column's width, here 65.5 d = 67072 LSB, beyond even 17 bits
// (the next movement update clamps it, and the engine counts a position clamp). The adaptive
// logic grows column 0 (2 particles, below fpga.col_low) by R a step until its boundary passes
// the line of particles 31.25 d into column 1.
TEST(SramRecord, StoredXOfARecordMovingIntoAWideColumn) {
  for (RecordLayout lay : kLayouts) {
    SCOPED_TRACE(to_string(lay));
    Config c = test::engine_config();
    c.fpga.record_layout = lay;
    c.fpga.col_target = 5;
    c.fpga.col_low = 3;
    c.fpga.col_min_width = 2.0;
    Assembly a;
    a.domain = {120, 20};
    a.particles.push_back({0, 3.0, 8.0, 0, 0, 0, false});
    a.particles.push_back({1, 3.0, 12.0, 0, 0, 0, false});
    for (uint32_t j = 0; j < 10; ++j) a.particles.push_back({2 + j, 65.5, 1.5 + 1.7 * j, 0, 0, 0, false});
    ColumnEngine e(c, a);
    ASSERT_EQ(e.columns(), 2);
    ASSERT_EQ(e.column(1).size(), 10u);
    const SramRecord L(lay, e.constants().fmt, c.fpga.slots, e.max_id());
    int64_t widest = 0;
    for (int step = 0; step < 80; ++step) {
      e.run_step();
      for (int k = 0; k < e.columns(); ++k)
        for (const Record& r : e.column(k)) {
          widest = std::max<int64_t>(widest, r.x);
          const Record back = unpacked(L, packed(L, r));
          ASSERT_EQ(back.x, r.x) << "step " << step;
          ASSERT_TRUE(same_record(back, expected_back(L, r))) << "step " << step;
        }
    }
    EXPECT_EQ(widest, 67072);
    EXPECT_GT(widest, (1 << 16) - 1) << "within w + 1 bits: the case is not built";
  }
}

// docs/record-layout.md's tables are sram_record_table's output at the default configuration
// with 100,000 particles (`build/release/sc_models/sram_record_table --set scenario.particles=100000`).
TEST(SramRecord, DocTablesAreTheToolsOutput) {
  std::ifstream in(DEMVP_SOURCE_DIR "/docs/record-layout.md", std::ios::binary);
  ASSERT_TRUE(in) << "docs/record-layout.md is missing";
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const std::string open = "<!-- sram_record_table -->\n", close = "<!-- end sram_record_table -->";
  const size_t a = doc.find(open), b = doc.find(close);
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  Config c;
  c.scenario.particles = 100000;
  EXPECT_EQ(c.fpga.record_layout, RecordLayout::paper) << "the default layout";
  const Formats fmt = make_constants(c, resolve_physics(c, 100, 20)).fmt;
  const std::string tables = markdown_tables(fmt, c.fpga.slots, 99999);
  EXPECT_NE(tables.find("### paper (16-bit words, 6 slots)"), std::string::npos) << tables;
  EXPECT_NE(tables.find("34 bytes (272 of the 272 bits carry a field)"), std::string::npos) << tables;
  EXPECT_NE(tables.find("### full (16-bit words, 6 slots, 100000 particles)"), std::string::npos) << tables;
  EXPECT_TRUE(doc.substr(a + open.size(), b - a - open.size()) == tables)
      << "docs/record-layout.md's tables are stale: replace them by the output of "
         "`build/<dir>/sc_models/sram_record_table --set scenario.particles=100000`";
}

// The engine's in-place load (ColumnEngine::load_column) against put_column, on twin engines
// whose every column goes through its bytes before every step, 60 steps of a colliding
// cluster, for each layout and slot policy: the same bytes, records and counts at every step,
// with bits flipped in the bytes at two steps (the top bit of an identity; the top bit of a
// live slot's reference or tag, naming no particle), each counted once.
TEST(SramRecord, LoadColumnIsPutColumn) {
  for (const EngineCase& ec : kEngineCases) {
    SCOPED_TRACE(case_name(ec));
    Config c = test::engine_config();
    c.fpga.col_target = 20;
    c.fpga.slots = ec.slots;
    c.fpga.slot_policy = ec.policy;
    c.fpga.record_layout = ec.layout;
    const Assembly as = colliding_cluster(11, false);
    ColumnEngine in_place(c, as), swapped(c, as);
    // Full: identities of two bytes (more than the run needs) and of one (the run's largest id).
    const SramRecord L(ec.layout, in_place.constants().fmt, ec.slots,
                       ec.policy == SlotPolicy::first && ec.slots == 6 ? 0xffff : in_place.max_id());
    const size_t B = L.bytes();
    int flips = 0;
    for (int step = 0; step < 60; ++step) {
      for (int k = 0; k < in_place.columns(); ++k) {
        const std::vector<Record>& col = in_place.column(k);
        std::vector<uint8_t> bytes(col.size() * B + 8), twin(col.size() * B + 8);
        L.pack_column(col.data(), col.size(), bytes.data());
        L.pack_column(swapped.column(k).data(), col.size(), twin.data());
        ASSERT_EQ(bytes, twin) << "step " << step << ", column " << k;
        if (k == 1) {
          for (size_t i = 0; i < col.size(); ++i) {
            const Record& r = col[i];
            std::string name;
            if (step == 30) name = "id";
            if (step == 40 && r.live != 0)
              name = "slot" + std::to_string(__builtin_ctz(r.live)) + (ec.layout == RecordLayout::paper ? ".tag" : ".ref");
            if (name.empty()) continue;
            const RecordField& f = field(L, name);
            const int top = f.bit + f.bits - 1;
            bytes[i * B + static_cast<size_t>(top / 8)] ^= static_cast<uint8_t>(1u << (top % 8));
            ++flips;
            break;
          }
        }
        const uint64_t bad_ids = in_place.stats().sram_bad_ids;
        in_place.load_column(k, bytes.data(), L);
        std::vector<Record> recs;
        L.unpack_column(bytes.data(), col.size(), recs);
        swapped.put_column(k, recs);
        ASSERT_EQ(in_place.stats().sram_bad_ids - bad_ids, step == 30 && k == 1 ? 1u : 0u) << "step " << step;
      }
      in_place.run_step();
      swapped.run_step();
      ASSERT_EQ(in_place.columns(), swapped.columns());
      for (int k = 0; k < in_place.columns(); ++k) {
        ASSERT_EQ(in_place.population(k), swapped.population(k));
        for (int i = 0; i < in_place.population(k); ++i) {
          const Record& x = in_place.column(k)[static_cast<size_t>(i)];
          const Record& y = swapped.column(k)[static_cast<size_t>(i)];
          ASSERT_TRUE(same_record(x, y)) << "step " << step << ", column " << k;
          ASSERT_EQ(x.dist, y.dist);
          ASSERT_EQ(x.touch, y.touch);
        }
      }
      ASSERT_EQ(in_place.stats().sram_bad_ids, swapped.stats().sram_bad_ids);
      ASSERT_EQ(in_place.stats().sram_bad_refs, swapped.stats().sram_bad_refs);
      ASSERT_EQ(in_place.stats().touching, swapped.stats().touching);
    }
    EXPECT_EQ(flips, 2);
    EXPECT_EQ(in_place.stats().sram_bad_ids, 1u);
    EXPECT_EQ(in_place.stats().sram_bad_refs, 1u);
  }
}

// A checkpoint holding what the engine never writes (a slot past fpga.slots, slot distances
// under fpga.slot_policy = first) is refused as corrupted; one the engine wrote under any policy
// loads. The engine keeps its columns as SRAM-record bytes, which hold neither, so the
// corrupted checkpoints come from engines of another configuration: eight slots (the full
// record), and the nearest policy's distance fields.
TEST(SramRecord, CheckpointRefusesWhatTheEngineNeverWrites) {
  Config c = test::engine_config();
  c.fpga.col_target = 20;
  c.fpga.record_layout = RecordLayout::full;
  const Assembly as = colliding_cluster(3, false);
  auto saved = [](ColumnEngine& e) {
    Archive out = Archive::saving();
    e.checkpoint(out);
    return out.data();
  };
  auto load = [&](const Config& cfg, const std::string& data) {
    auto e = std::make_unique<ColumnEngine>(cfg, as);
    Archive in = Archive::loading(data);
    e->checkpoint(in);
    return e;
  };
  for (SlotPolicy p : {SlotPolicy::first, SlotPolicy::nearest}) {
    Config pc = c;
    pc.fpga.slot_policy = p;
    ColumnEngine e(pc, as);
    e.run(10);
    EXPECT_NO_THROW(load(pc, saved(e))) << "policy " << static_cast<int>(p);
  }
  {
    Config pc = test::engine_config();
    pc.fpga.col_target = 20;
    pc.fpga.slot_policy = SlotPolicy::sector;
    ColumnEngine e(pc, as);
    e.run(10);
    EXPECT_NO_THROW(load(pc, saved(e))) << "policy sector, paper record";
  }
  c.fpga.slot_policy = SlotPolicy::first;
  Config eight = c;
  eight.fpga.slots = 8;
  ColumnEngine past(eight, as);
  past.run(10);
  std::vector<Record> recs = past.column(0);
  ASSERT_FALSE(recs.empty());
  recs[0].slots[7] = Slot(1, SlotState::old, 2, 3);
  recs[0].live = static_cast<uint16_t>(recs[0].live | 1u << 7);
  past.put_column(0, recs);
  ASSERT_EQ(past.column(0)[0].slots[7].fs, 3) << "the full record at eight slots keeps slot 7";
  try {
    load(c, saved(past));
    ADD_FAILURE() << "a slot past fpga.slots was loaded";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("is past fpga.slots = 6"), std::string::npos) << e.what();
  }
  Config nearest = c;
  nearest.fpga.slot_policy = SlotPolicy::nearest;
  ColumnEngine dist(nearest, as);
  dist.run(10);
  bool any = false;
  for (int k = 0; k < dist.columns(); ++k)
    for (const Record& r : dist.column(k)) any = any || !r.no_distances();
  ASSERT_TRUE(any) << "the nearest policy wrote no distance field in 10 steps";
  try {
    load(c, saved(dist));
    ADD_FAILURE() << "slot distances under `first` were loaded";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("slot distances under fpga.slot_policy = first"), std::string::npos) << e.what();
  }
}

// A bad reference emptied at fpga.slots = 10 keeps the other slots' live bits, 8 and 9
// included, on both load paths, for both layouts (the paper layout's tag 0xf0 names no particle
// of 96).
TEST(SramRecord, BadReferenceKeepsTheHighLiveBits) {
  for (RecordLayout lay : kLayouts) {
    SCOPED_TRACE(to_string(lay));
    Config c = test::engine_config();
    c.fpga.col_target = 20;
    c.fpga.slots = kMaxSlots;
    c.fpga.slot_policy = SlotPolicy::first;
    const Assembly as = colliding_cluster(4, false);
    ColumnEngine in_place(c, as), swapped(c, as);
    const SramRecord L(lay, in_place.constants().fmt, c.fpga.slots, 0xffff);
    std::vector<Record> recs = in_place.column(0);
    ASSERT_FALSE(recs.empty());
    Record& r = recs[0];
    r.slots[0] = Slot(0xfff0, SlotState::current, 1, 1);  // no such particle
    r.slots[8] = Slot(1, SlotState::old, 2, 3);
    r.slots[9] = Slot(2, SlotState::current, 4, 5);
    r.live = live_of(r);
    std::vector<uint8_t> bytes(recs.size() * L.bytes() + 8);
    L.pack_column(recs.data(), recs.size(), bytes.data());
    in_place.load_column(0, bytes.data(), L);
    std::vector<Record> back;
    L.unpack_column(bytes.data(), recs.size(), back);
    swapped.put_column(0, back);
    for (const ColumnEngine* e : {&in_place, &swapped}) {
      const Record& got = e->column(0)[0];
      EXPECT_EQ(got.slots[0].state, SlotState::empty);
      EXPECT_EQ(got.slots[9].id, 2u);
      EXPECT_EQ(got.slots[9].fs, 5);
      EXPECT_EQ(got.live & (1u << 8 | 1u << 9), 1u << 8 | 1u << 9) << "live " << got.live;
      EXPECT_EQ(got.live & 1u, 0u);
      EXPECT_EQ(e->stats().sram_bad_refs, 1u);
    }
  }
}

// The default layout's straight-line codec (SramRecord::specialised) is the table's: on random
// records (every field over and past its range, slots of every state, ids and tags of every
// width) and on random bytes, pack writes the same bytes and unpack gives the same records, the
// distance fields and touch bits included, as the table-driven loop; what one refuses the other
// refuses, naming the same field. Any other layout or shape takes the table-driven loop.
TEST(SramRecord, SpecialisedCodecIsTheTables) {
  const Config cfg;
  const Formats fmt = make_constants(cfg, resolve_physics(cfg, 100, 20)).fmt;
  SramRecord fast(RecordLayout::paper, fmt, 6);
  SramRecord table(RecordLayout::paper, fmt, 6);
  table.set_specialised(false);
  ASSERT_TRUE(fast.specialised()) << "the default layout is not on its straight-line path";
  ASSERT_FALSE(table.specialised());
  EXPECT_FALSE(SramRecord(RecordLayout::paper, fmt, 5).specialised());
  EXPECT_FALSE(SramRecord(RecordLayout::full, fmt, 6, 199999).specialised());
  EXPECT_FALSE(SramRecord(RecordLayout::paper, formats(18), 6).specialised());
  ASSERT_EQ(fast.bytes(), 34u);

  std::mt19937_64 rng(20261225);
  auto pick = [&](int64_t lo, int64_t hi) {
    // Mostly inside the field; one in 64 values a little outside it.
    const uint64_t r = rng();
    if ((r & 63) == 0) return (r & 64) ? hi + 1 + static_cast<int64_t>((r >> 8) % 4) : lo - 1 - static_cast<int64_t>((r >> 8) % 4);
    return lo + static_cast<int64_t>((r >> 8) % static_cast<uint64_t>(hi - lo + 1));
  };
  std::vector<uint8_t> a(34), b(34);
  int refused = 0, packed = 0;
  for (int n = 0; n < 200000; ++n) {
    Record r;
    r.id = static_cast<uint32_t>(pick(0, (1 << 24) - 1));
    r.type = static_cast<uint16_t>(pick(0, 1));
    r.x = static_cast<int32_t>(pick(-(1 << 22), (1 << 22) - 1));
    for (int32_t Record::*m : {&Record::y, &Record::theta, &Record::vx, &Record::vy, &Record::w})
      r.*m = static_cast<int32_t>(pick(-32768, 32767));
    r.fx = static_cast<int32_t>(rng());
    r.fy = static_cast<int32_t>(rng());
    r.m = static_cast<int32_t>(rng());
    for (int s = 0; s < kMaxSlots; ++s) {
      Slot& sl = r.slots[static_cast<size_t>(s)];
      sl.state = static_cast<SlotState>(rng() % 3);
      sl.id = static_cast<uint32_t>(rng());
      sl.fn = static_cast<int32_t>(pick(0, (1 << 23) - 1));
      sl.fs = static_cast<int32_t>(pick(-32768, 32767));
      r.dist[static_cast<size_t>(s)] = static_cast<uint16_t>(rng());
    }
    r.live = live_of(r);
    r.touch = static_cast<uint16_t>(rng());
    std::string ea, eb;
    try { fast.pack(r, a.data()); } catch (const std::out_of_range& e) { ea = e.what(); }
    try { table.pack(r, b.data()); } catch (const std::out_of_range& e) { eb = e.what(); }
    ASSERT_EQ(ea, eb) << "record " << n;
    if (!ea.empty()) {
      ++refused;
      continue;
    }
    ++packed;
    ASSERT_EQ(a, b) << "record " << n << ": the two paths pack different bytes";
    Record ua, ub;
    fast.unpack(a.data(), ua);
    table.unpack(a.data(), ub);
    ASSERT_TRUE(same_record(ua, ub)) << "record " << n;
    ASSERT_EQ(ua.dist, ub.dist);
    ASSERT_EQ(ua.touch, ub.touch);
    ASSERT_EQ(ua.was, ub.was);
  }
  EXPECT_GT(refused, 1000);
  EXPECT_GT(packed, 100000);
  // Random bytes (every bit pattern the SRAM can hold, a flipped bit's included), decoded over
  // records that hold something else (unpack overwrites every member).
  for (int n = 0; n < 200000; ++n) {
    for (uint8_t& c : a) c = static_cast<uint8_t>(rng());
    Record ua, ub;
    ua.id = ub.id = static_cast<uint32_t>(rng());
    for (size_t s = 0; s < kMaxSlots; ++s) ua.slots[s] = ub.slots[s] = Slot(7, SlotState::current, 5, 3);
    ua.dist[3] = ub.dist[3] = 9;
    ua.touch = ub.touch = 5;
    fast.unpack(a.data(), ua);
    table.unpack(a.data(), ub);
    ASSERT_TRUE(same_record(ua, ub)) << "bytes " << n;
    ASSERT_EQ(ua.dist, ub.dist);
    ASSERT_EQ(ua.touch, ub.touch);
  }
}
