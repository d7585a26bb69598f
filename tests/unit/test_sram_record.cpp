// The SRAM record (sc_models/engine/sram_record.hpp, docs/record-layout.md): every field of the
// state layout round-trips at its extreme values for every word length and slot count, the
// fields are where fields() says and cover the record, the column forms agree with the record
// forms, the paper's 34-byte record keeps exactly what it says, and a real engine state goes
// through the bytes bit for bit.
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

// The ranges the datapath produces, written down from datapath/units.hpp and the engine
// (independently of the layout's own field table). R is at most 2^(w-2) (pos_frac_bits < w).
struct Ranges {
  int64_t word_max, x_max, theta_min, theta_max;
  explicit Ranges(int w)
      : word_max((int64_t{1} << (w - 1)) - 1),
        x_max(word_max + (int64_t{1} << (w - 2))),  // saturated x, re-based by up to R
        theta_min(-(int64_t{1} << (w - 1))),         // fx::wrap
        theta_max((int64_t{1} << (w - 1)) - 1) {}
};

decltype(Record::live) live_of(const Record& r) {
  unsigned live = 0;
  for (int s = 0; s < kMaxSlots; ++s)
    live |= static_cast<unsigned>(r.slots[static_cast<size_t>(s)].state != SlotState::empty) << s;
  return static_cast<decltype(Record::live)>(live);
}

// Every member, slots and live included.
::testing::AssertionResult same_record(const Record& a, const Record& b) {
  auto fail = [&](const std::string& what, int64_t x, int64_t y) {
    return ::testing::AssertionFailure()
           << "particle " << a.id << ": " << what << " " << x << " != " << y;
  };
  if (a.id != b.id) return fail("id", a.id, b.id);
  if (a.type != b.type) return fail("type", a.type, b.type);
  if (a.live != b.live) return fail("live", a.live, b.live);
  const std::pair<const char*, int32_t Record::*> m[] = {
      {"x", &Record::x},     {"y", &Record::y},   {"theta", &Record::theta},
      {"vx", &Record::vx},   {"vy", &Record::vy}, {"w", &Record::w},
      {"fx", &Record::fx},   {"fy", &Record::fy}, {"m", &Record::m}};
  for (const auto& [name, p] : m)
    if (a.*p != b.*p) return fail(name, a.*p, b.*p);
  for (int s = 0; s < kMaxSlots; ++s) {
    const Slot& p = a.slots[static_cast<size_t>(s)];
    const Slot& q = b.slots[static_cast<size_t>(s)];
    const std::string n = "slot" + std::to_string(s);
    if (p.id != q.id) return fail(n + ".id", p.id, q.id);
    if (p.state != q.state)
      return fail(n + ".state", static_cast<int>(p.state), static_cast<int>(q.state));
    if (p.fn != q.fn) return fail(n + ".fn", p.fn, q.fn);
    if (p.fs != q.fs) return fail(n + ".fs", p.fs, q.fs);
  }
  return ::testing::AssertionSuccess();
}

// Sets the Record member a field of fields() (or of lost_fields()) names.
void set_member(Record& r, const std::string& name, int64_t v) {
  const size_t dot = name.find('.');
  if (dot != std::string::npos) {
    const std::string head = name.substr(0, dot), tail = name.substr(dot + 1);
    auto one = [&](Slot& s) {
      if (tail == "ref" || tail == "id") s.id = static_cast<uint32_t>(v);
      else if (tail == "state") s.state = static_cast<SlotState>(v);
      else if (tail == "fn") s.fn = static_cast<int32_t>(v);
      else if (tail == "fs") s.fs = static_cast<int32_t>(v);
      else FAIL() << "unknown slot field " << name;
    };
    if (head == "slots") {
      for (Slot& s : r.slots) one(s);
    } else {
      ASSERT_EQ(head.rfind("slot", 0), 0u) << name;
      one(r.slots[static_cast<size_t>(std::stoi(head.substr(4)))]);
    }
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
  else FAIL() << "unknown field " << name;
}

int64_t get_member(const Record& r, const std::string& name) {
  const size_t dot = name.find('.');
  if (dot != std::string::npos) {
    const Slot& s = r.slots[static_cast<size_t>(std::stoi(name.substr(4, dot - 4)))];
    const std::string tail = name.substr(dot + 1);
    if (tail == "ref") return s.id;
    if (tail == "state") return static_cast<int64_t>(s.state);
    if (tail == "fn") return s.fn;
    if (tail == "fs") return s.fs;
  }
  if (name == "id") return r.id;
  if (name == "type") return r.type;
  const std::pair<const char*, int32_t Record::*> m[] = {
      {"x", &Record::x},   {"y", &Record::y},   {"theta", &Record::theta},
      {"vx", &Record::vx}, {"vy", &Record::vy}, {"w", &Record::w},
      {"fx", &Record::fx}, {"fy", &Record::fy}, {"m", &Record::m}};
  for (const auto& [n, p] : m)
    if (name == n) return r.*p;
  ADD_FAILURE() << "unknown field " << name;
  return 0;
}

// The bytes fields() describes, written bit by bit from the Record: an implementation of the
// documented table that shares nothing with SramRecord's pack.
std::vector<uint8_t> by_table(const SramRecord& L, const Record& r) {
  std::vector<uint8_t> b(L.bytes(), 0);
  for (const SramRecord::Field& f : L.fields()) {
    const uint64_t v = static_cast<uint64_t>(get_member(r, f.name));
    for (int i = 0; i < f.bits; ++i) {
      const int64_t bit = 8 * int64_t{f.byte_offset} + f.bit + i;
      b[static_cast<size_t>(bit / 8)] |= static_cast<uint8_t>(((v >> i) & 1) << (bit % 8));
    }
  }
  return b;
}

// Extreme and random values of every field the datapath can produce, `slots` slots in use.
std::vector<Record> extreme_records(int w, int slots, uint64_t seed, int random_count) {
  const Ranges g(w);
  const std::vector<int64_t> word = {-g.word_max, -1, 0, 1, g.word_max};
  const std::vector<int64_t> xs = {-g.x_max, -g.word_max, -1, 0, g.word_max, g.x_max};
  const std::vector<int64_t> thetas = {g.theta_min, -1, 0, g.theta_max};
  const std::vector<int64_t> fns = {0, 1, g.word_max};
  const std::vector<int64_t> ids = {0, 1, 0xffff, 0x10000, 0x7fffffff, 0xffffffff};
  std::vector<Record> out;
  // Column i of the extremes table: the i-th extreme of each field (cycled), so that every
  // extreme of every field appears with different neighbours.
  for (int i = 0; i < 6; ++i) {
    auto pick = [&](const std::vector<int64_t>& v, int k) { return v[static_cast<size_t>(k) % v.size()]; };
    Record r;
    r.id = static_cast<uint32_t>(pick(ids, i));
    r.type = static_cast<uint16_t>(i & 1);
    r.x = static_cast<int32_t>(pick(xs, i));
    r.y = static_cast<int32_t>(pick(word, i));
    r.theta = static_cast<int32_t>(pick(thetas, i));
    r.vx = static_cast<int32_t>(pick(word, i + 1));
    r.vy = static_cast<int32_t>(pick(word, i + 2));
    r.w = static_cast<int32_t>(pick(word, i + 3));
    r.fx = static_cast<int32_t>(pick(word, i + 4));
    r.fy = static_cast<int32_t>(pick(word, i));
    r.m = static_cast<int32_t>(pick(word, i + 1));
    for (int s = 0; s < slots; ++s)
      r.slots[static_cast<size_t>(s)] =
          Slot(static_cast<uint32_t>(pick(ids, i + s)), static_cast<SlotState>((i + s) % 3),
               static_cast<int32_t>(pick(fns, i + s)), static_cast<int32_t>(pick(word, i + s)));
    r.live = live_of(r);
    out.push_back(r);
  }
  std::mt19937_64 rng(seed);
  auto in = [&](int64_t lo, int64_t hi) {
    return std::uniform_int_distribution<int64_t>(lo, hi)(rng);
  };
  for (int i = 0; i < random_count; ++i) {
    Record r;
    r.id = static_cast<uint32_t>(rng());
    r.type = static_cast<uint16_t>(in(0, 1));
    r.x = static_cast<int32_t>(in(-g.x_max, g.x_max));
    r.y = static_cast<int32_t>(in(-g.word_max, g.word_max));
    r.theta = static_cast<int32_t>(in(g.theta_min, g.theta_max));
    for (int32_t Record::*p : {&Record::vx, &Record::vy, &Record::w, &Record::fx, &Record::fy, &Record::m})
      r.*p = static_cast<int32_t>(in(-g.word_max, g.word_max));
    for (int s = 0; s < slots; ++s)
      r.slots[static_cast<size_t>(s)] =
          Slot(static_cast<uint32_t>(rng()), static_cast<SlotState>(in(0, 2)),
               static_cast<int32_t>(in(0, g.word_max)),
               static_cast<int32_t>(in(-g.word_max, g.word_max)));
    r.live = live_of(r);
    out.push_back(r);
  }
  return out;
}

std::vector<uint8_t> packed(const SramRecord& L, const Record& r) {
  std::vector<uint8_t> b(L.bytes() + 8, 0xa5);  // guard bytes past the record
  L.pack(r, b.data());
  for (size_t i = L.bytes(); i < b.size(); ++i) EXPECT_EQ(b[i], 0xa5) << "pack wrote past bytes()";
  b.resize(L.bytes());
  return b;
}

int64_t field_bit(const SramRecord::Field& f) { return 8 * int64_t{f.byte_offset} + f.bit; }

const int kWords[] = {8, 12, 16, 17, 20, 24};
const int kSlotCounts[] = {1, 6, kMaxSlots};

}  // namespace

TEST(SramRecord, StateSizeAtTheDefaultFormats) {
  const SramRecord L(RecordLayout::state, formats(16), 6);
  // 4 (id) + 4 (type, six slot states and a 17-bit x) + 8 x 2 (y .. m) + 6 x (4 + 2 + 2).
  EXPECT_EQ(L.bytes(), 72u);
  EXPECT_EQ(L.column_words(128), 72u * 128 / 4);
  EXPECT_TRUE(L.lost_fields().empty());
  EXPECT_EQ(L.max_id(), 0xffffffffu);
  EXPECT_STREQ(to_string(L.layout()), "state");
}

// bytes() is the documented sum: each value in its smallest whole number of bytes, the fixed
// flag, the slot states and x sharing one group, padded to 32-bit words.
TEST(SramRecord, StateSizeFormula) {
  for (int w = 8; w <= 24; ++w)
    for (int s = 1; s <= kMaxSlots; ++s) {
      const SramRecord L(RecordLayout::state, formats(w), s);
      auto B = [](int bits) { return (bits + 7) / 8; };
      const int sum = 4 + B(1 + 2 * s + w + 1) + 8 * B(w) + s * (4 + B(w - 1) + B(w));
      EXPECT_EQ(L.bytes(), static_cast<size_t>((sum + 3) / 4 * 4)) << "w " << w << " slots " << s;
      EXPECT_EQ(L.bytes() % 4, 0u);
    }
}

TEST(SramRecord, FieldsDisjointTightAndComplete) {
  for (int w : kWords)
    for (int s : kSlotCounts) {
      SCOPED_TRACE("w " + std::to_string(w) + " slots " + std::to_string(s));
      const SramRecord L(RecordLayout::state, formats(w), s);
      std::vector<SramRecord::Field> f = L.fields();
      std::sort(f.begin(), f.end(),
                [](const auto& a, const auto& b) { return field_bit(a) < field_bit(b); });
      int64_t end = 0;
      for (const auto& x : f) {
        EXPECT_GE(x.bit, 0);
        EXPECT_LT(x.bit, 8);
        EXPECT_GT(x.bits, 0);
        EXPECT_GE(field_bit(x), end) << x.name << " overlaps the field before it";
        // No whole byte left unused between fields (each field in the smallest whole number
        // of bytes).
        EXPECT_LT(field_bit(x) - end, 8) << x.name;
        end = field_bit(x) + x.bits;
        EXPECT_FALSE(x.what.empty()) << x.name;
      }
      EXPECT_LE(end, 8 * static_cast<int64_t>(L.bytes()));
      EXPECT_EQ(static_cast<int64_t>(L.bytes()), ((end + 7) / 8 + 3) / 4 * 4)
          << "padding beyond the last 32-bit word the fields use";
      // Every field of Record but live, each slot in use once.
      std::multiset<std::string> names;
      for (const auto& x : f) names.insert(x.name);
      std::multiset<std::string> want = {"id", "type", "x", "y", "theta", "vx", "vy",
                                         "w", "fx", "fy", "m"};
      for (int k = 0; k < s; ++k)
        for (const char* t : {".ref", ".state", ".fn", ".fs"})
          want.insert("slot" + std::to_string(k) + t);
      EXPECT_EQ(names, want);
    }
}

// Each field of fields() sits exactly where it says: setting it to all ones (-1 for a signed
// field) sets exactly its bits, and no other; setting it to 1 changes the bytes. A field that
// pack dropped or misplaced fails here.
TEST(SramRecord, EachFieldOwnsItsBits) {
  for (RecordLayout lay : {RecordLayout::state, RecordLayout::paper34})
    for (int w : kWords)
      for (int s : kSlotCounts) {
        if (lay == RecordLayout::paper34 && (w != 16 || s != 6)) continue;
        SCOPED_TRACE(std::string(to_string(lay)) + " w " + std::to_string(w) + " slots " +
                     std::to_string(s));
        const SramRecord L(lay, formats(w), s);
        const std::vector<uint8_t> zero = packed(L, Record{});
        for (uint8_t b : zero) ASSERT_EQ(b, 0);
        for (const auto& f : L.fields()) {
          int64_t ones = f.is_signed ? -1 : (int64_t{1} << f.bits) - 1;
          if (f.name.find(".state") != std::string::npos) ones = 2;  // 3 is not a state
          if (lay == RecordLayout::paper34 && f.name == "x") ones = 0x7fff;  // saturates
          Record r;
          set_member(r, f.name, ones);
          const std::vector<uint8_t> b = packed(L, r);
          for (int64_t bit = 0; bit < 8 * static_cast<int64_t>(L.bytes()); ++bit) {
            const bool set = (b[static_cast<size_t>(bit / 8)] >> (bit % 8)) & 1;
            const int64_t rel = bit - field_bit(f);
            const bool inside = rel >= 0 && rel < f.bits;
            bool want = inside;
            if (ones == 2) want = rel == 1;
            if (ones == 0x7fff) want = inside && rel < 15;
            ASSERT_EQ(set, want) << f.name << " bit " << bit;
          }
          Record one;
          set_member(one, f.name, 1);
          EXPECT_NE(packed(L, one), zero) << f.name;
        }
      }
}

TEST(SramRecord, StateRoundTripAtExtremes) {
  for (int w : kWords)
    for (int s : kSlotCounts) {
      SCOPED_TRACE("w " + std::to_string(w) + " slots " + std::to_string(s));
      const SramRecord L(RecordLayout::state, formats(w), s);
      for (const Record& r : extreme_records(w, s, 1234 + static_cast<uint64_t>(w * 100 + s), 300)) {
        ASSERT_EQ(packed(L, r), by_table(L, r)) << "pack differs from fields()";
        Record back;
        back.id = 99;  // overwritten
        back.slots[0] = Slot(5, SlotState::old, 1, 2);
        back.live = 0xff;
        L.unpack(packed(L, r).data(), back);
        ASSERT_TRUE(same_record(r, back));
      }
      // x over the whole field (a record arriving in a wide column).
      EXPECT_GE(L.max_x(), Ranges(w).x_max);
      for (int64_t x : {-L.max_x() - 1, -L.max_x(), L.max_x()}) {
        Record r;
        r.x = static_cast<int32_t>(x);
        Record back;
        L.unpack(packed(L, r).data(), back);
        ASSERT_EQ(back.x, x);
      }
    }
}

// Slots past fpga.slots are not stored: they come back empty.
TEST(SramRecord, SlotsPastTheLayoutComeBackEmpty) {
  const SramRecord L(RecordLayout::state, formats(16), 2);
  Record r;
  for (int s = 0; s < kMaxSlots; ++s) r.slots[static_cast<size_t>(s)] = Slot(7 + s, SlotState::old, 3, -4);
  r.live = live_of(r);
  Record back;
  L.unpack(packed(L, r).data(), back);
  EXPECT_EQ(back.slots[1].id, 8u);
  EXPECT_EQ(back.live, 3u);
  for (int s = 2; s < kMaxSlots; ++s) {
    EXPECT_EQ(back.slots[static_cast<size_t>(s)].state, SlotState::empty);
    EXPECT_EQ(back.slots[static_cast<size_t>(s)].id, 0u);
    EXPECT_EQ(back.slots[static_cast<size_t>(s)].fs, 0);
  }
}

TEST(SramRecord, LittleEndianTwosComplement) {
  const SramRecord L(RecordLayout::state, formats(16), 6);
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
  const size_t fs = static_cast<size_t>(f["slot0.fs"].byte_offset);
  EXPECT_EQ(b[fs], 0xcc);  // -0x1234 = 0xedcc
  EXPECT_EQ(b[fs + 1], 0xed);
}

TEST(SramRecord, ValuesOutsideTheFieldsThrow) {
  const SramRecord L(RecordLayout::state, formats(16), 6);
  std::vector<uint8_t> b(L.bytes());
  Record r;
  EXPECT_EQ(L.max_x(), (1 << 18) - 1);  // 19 bits: the 4-byte group's rest after 13 bits
  r.x = static_cast<int32_t>(L.max_x() + 1);
  EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
  r.x = static_cast<int32_t>(-L.max_x() - 1);  // the field's lowest value
  EXPECT_NO_THROW(L.pack(r, b.data()));
  r = Record{};
  r.type = 2;  // only the fixed flag is a type bit
  EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
  r = Record{};
  r.slots[1].state = static_cast<SlotState>(3);  // not a state
  EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
  r = Record{};
  r.slots[3].fn = -1;  // the normal force is never negative
  try {
    L.pack(r, b.data());
    ADD_FAILURE() << "no exception";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("slot3.fn = -1"), std::string::npos) << e.what();
  }
  // A slot state of 3 in the bytes is corruption: it comes back as it is (the slot in use), for
  // the engine to empty and count (ColumnEngine::put_column).
  const SramRecord::Field st = L.fields()[2];
  ASSERT_EQ(st.name, "slot0.state");
  std::vector<uint8_t> z(L.bytes(), 0);
  z[static_cast<size_t>(st.byte_offset)] = static_cast<uint8_t>(3u << st.bit);
  Record back;
  L.unpack(z.data(), back);
  EXPECT_EQ(static_cast<int>(back.slots[0].state), 3);
  EXPECT_EQ(back.live & 1u, 1u);
}

TEST(SramRecord, IdentityBytesFollowTheLargestId) {
  // 16-bit words, six slots: 2-byte ids up to 65,535, 3 up to 2^24 - 1, else 4.
  const struct { uint64_t max_id; size_t bytes; } cases[] = {
      {4999, 60}, {65535, 60}, {65536, 68}, {99999, 68}, {(1u << 24) - 1, 68}, {1u << 24, 72}, {0xffffffffu, 72}};
  for (const auto& c : cases) {
    const SramRecord L(RecordLayout::state, formats(16), 6, c.max_id);
    EXPECT_EQ(L.bytes(), c.bytes) << "max id " << c.max_id;
    EXPECT_GE(L.max_id(), c.max_id);
    Config cfg;
    cfg.scenario.particles = static_cast<int64_t>(c.max_id) + 1;
    EXPECT_EQ(sram_record_bytes(cfg), static_cast<int>(c.bytes)) << "config's rule, max id " << c.max_id;
    Record r;
    r.id = static_cast<uint32_t>(c.max_id);
    r.slots[0] = Slot(static_cast<uint32_t>(c.max_id), SlotState::old, 5, -7);
    r.live = 1;
    std::vector<uint8_t> b(L.bytes());
    L.pack(r, b.data());
    Record back;
    L.unpack(b.data(), back);
    EXPECT_EQ(back.id, r.id);
    EXPECT_EQ(back.slots[0].id, r.slots[0].id);
    if (L.max_id() < 0xffffffffu) {  // one past the largest id does not fit
      r.id = static_cast<uint32_t>(L.max_id() + 1);
      EXPECT_THROW(L.pack(r, b.data()), std::out_of_range);
    }
  }
  // The configuration's rule at every word length and slot count (2-byte ids).
  for (int w = 12; w <= 24; ++w)
    for (int s = 1; s <= kMaxSlots; ++s) {
      Config cfg;
      cfg.scenario.particles = 5000;
      cfg.fpga.word_bits = w;
      cfg.fpga.slots = s;
      EXPECT_EQ(static_cast<size_t>(sram_record_bytes(cfg)), SramRecord(RecordLayout::state, formats(w), s, 4999).bytes())
          << w << " bits, " << s << " slots";
    }
}

TEST(SramRecord, UnsupportedFormatsAreRefused) {
  EXPECT_THROW(SramRecord(RecordLayout::state, formats(16), 0), std::invalid_argument);
  EXPECT_THROW(SramRecord(RecordLayout::state, formats(16), kMaxSlots + 1), std::invalid_argument);
  EXPECT_THROW(SramRecord(RecordLayout::state, formats(25), 6), std::invalid_argument);
  EXPECT_THROW(SramRecord(RecordLayout::paper34, formats(12), 6), std::invalid_argument);
  EXPECT_THROW(SramRecord(RecordLayout::paper34, formats(16), 8), std::invalid_argument);
  try {
    SramRecord(RecordLayout::paper34, formats(20), 6);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("fpga.word_bits = 20"), std::string::npos) << e.what();
  }
}

TEST(SramRecord, ColumnFormsEqualRecordForms) {
  struct Case { RecordLayout lay; int w, slots; };
  const Case cases[] = {{RecordLayout::state, 16, 6},  {RecordLayout::state, 8, 1},
                        {RecordLayout::state, 12, kMaxSlots}, {RecordLayout::state, 17, 3},
                        {RecordLayout::state, 24, kMaxSlots}, {RecordLayout::paper34, 16, 6}};
  for (const auto& [lay, w, slots] : cases) {
    SCOPED_TRACE(std::string(to_string(lay)) + " w " + std::to_string(w) + " slots " +
                 std::to_string(slots));
    const SramRecord L(lay, formats(w), slots);
    std::vector<Record> rs = extreme_records(w, slots, 77, 100);
    if (lay == RecordLayout::paper34)
      for (Record& r : rs) {
        r.id &= 0x7fff;  // within its reference
        r.x = std::clamp(r.x, -32767, 32767);
      }
    std::vector<uint8_t> col(rs.size() * L.bytes() + 4, 0x5a);
    L.pack_column(rs.data(), rs.size(), col.data());
    for (size_t i = 0; i < 4; ++i) EXPECT_EQ(col[rs.size() * L.bytes() + i], 0x5a);
    for (size_t i = 0; i < rs.size(); ++i) {
      const std::vector<uint8_t> one = packed(L, rs[i]);
      ASSERT_TRUE(std::equal(one.begin(), one.end(), col.begin() + static_cast<ptrdiff_t>(i * L.bytes())));
    }
    std::vector<Record> out;
    out.reserve(rs.size() + 10);
    const Record* data = out.data();
    L.unpack_column(col.data(), rs.size(), out);
    ASSERT_EQ(out.size(), rs.size());
    EXPECT_EQ(out.data(), data) << "unpack_column reallocated";
    for (size_t i = 0; i < rs.size(); ++i) {
      Record one;
      L.unpack(col.data() + i * L.bytes(), one);
      ASSERT_TRUE(same_record(one, out[i]));
      if (lay == RecordLayout::state) {
        ASSERT_TRUE(same_record(rs[i], out[i]));
      }
    }
    L.unpack_column(col.data(), 3, out);  // shrinks
    EXPECT_EQ(out.size(), 3u);
  }
}

TEST(SramRecord, Paper34KeepsWhatItCarries) {
  const SramRecord L(RecordLayout::paper34, formats(16), 6);
  EXPECT_EQ(L.bytes(), 34u);  // section 6.1
  EXPECT_EQ(L.column_words(128), 17u * 128 / 2);  // Eq. (8): 17 M / 2 words
  EXPECT_EQ(L.column_words(3), 26u);               // 102 bytes: the last word half used
  EXPECT_EQ(L.max_id(), 32767u);
  EXPECT_STREQ(to_string(L.layout()), "paper34");
  int bits = 0;
  for (const auto& f : L.fields()) bits += f.bits;
  EXPECT_EQ(bits, 34 * 8);  // every bit used
  std::vector<uint8_t> b(L.bytes());
  for (const Record& r0 : extreme_records(16, 6, 99, 200)) {
    Record r = r0;
    r.id &= 0x7fff;
    r.x = std::clamp(r.x, -32767, 32767);
    L.pack(r, b.data());
    ASSERT_EQ(b, by_table(L, r)) << "pack differs from fields()";
    Record back;
    back.theta = 5;
    back.slots[7] = Slot(1, SlotState::old, 1, 1);
    L.unpack(b.data(), back);
    EXPECT_EQ(back.id, r.id);
    EXPECT_EQ(back.type, r.type);
    EXPECT_EQ(back.x, r.x);
    EXPECT_EQ(back.y, r.y);
    EXPECT_EQ(back.vx, r.vx);
    EXPECT_EQ(back.vy, r.vy);
    Record zero;  // everything lost: as a default record
    zero.id = r.id;
    zero.type = r.type;
    zero.x = r.x;
    zero.y = r.y;
    zero.vx = r.vx;
    zero.vy = r.vy;
    ASSERT_TRUE(same_record(zero, back));
    // The forces are in the bytes (decode shows them), though unpack cannot place them.
    const std::string line = L.decode(b.data());
    EXPECT_NE(line.find("slot5=fn:" + std::to_string(r.slots[5].fn) + ",fs:" +
                        std::to_string(r.slots[5].fs)),
              std::string::npos)
        << line;
  }
  Record far;
  far.x = 40000;  // beyond the 16-bit word: saturates as the hardware's register
  L.pack(far, b.data());
  Record back;
  L.unpack(b.data(), back);
  EXPECT_EQ(back.x, 32767);
  Record big;
  big.id = 32768;
  EXPECT_THROW(L.pack(big, b.data()), std::out_of_range);
}

// lost_fields() names exactly the Record members that do not survive a round trip.
TEST(SramRecord, LostFieldsAreExactlyTheOnesThatDoNotSurvive) {
  const std::vector<std::string> members = {"id", "type", "x", "y", "theta", "vx", "vy", "w",
                                            "fx", "fy", "m", "slots.id", "slots.state",
                                            "slots.fn", "slots.fs"};
  for (RecordLayout lay : {RecordLayout::state, RecordLayout::paper34}) {
    const SramRecord L(lay, formats(16), 6);
    std::set<std::string> lost;
    for (const std::string& m : members) {
      Record r;  // only m set (in every slot of the layout, for a slot member)
      set_member(r, m, m == "slots.state" || m == "type" ? 1 : 3);
      for (int s = 6; s < kMaxSlots; ++s) r.slots[static_cast<size_t>(s)] = Slot{};
      r.live = live_of(r);
      Record back;
      L.unpack(packed(L, r).data(), back);
      if (same_record(r, back)) continue;
      lost.insert(m);
      EXPECT_TRUE(same_record(Record{}, back)) << m << " does not come back zero";
    }
    const std::vector<std::string> lf = L.lost_fields();
    EXPECT_EQ(lost, std::set<std::string>(lf.begin(), lf.end())) << to_string(lay);
    EXPECT_EQ(lf.size(), lost.size());
  }
}

TEST(SramRecord, DecodeLine) {
  const SramRecord L(RecordLayout::state, formats(16), 6);
  Record r;
  r.id = 12;
  r.x = -300;
  r.theta = -32768;
  r.slots[0] = Slot(13, SlotState::old, 40, -7);
  r.live = 1;
  const std::vector<uint8_t> b = packed(L, r);
  EXPECT_EQ(L.decode(b.data()),
            "id=12 type=0 x=-300 y=0 theta=-32768 vx=0 vy=0 w=0 fx=0 fy=0 m=0 "
            "slot0=ref:13,state:old,fn:40,fs:-7 slot1=empty slot2=empty slot3=empty "
            "slot4=empty slot5=empty");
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
}  // namespace

// A real engine state: every column's records after 50 steps of a colliding cluster go through
// the bytes bit for bit, their contact slots included.
TEST(SramRecord, EngineStateRoundTrip) {
  for (int slots : {6, kMaxSlots}) {
    Config c = test::engine_config();
    c.fpga.col_target = 20;
    c.fpga.slots = slots;
    const Assembly a = colliding_cluster(5, true);
    ColumnEngine e(c, a);
    e.run(50);
    const SramRecord L(RecordLayout::state, e.constants().fmt, slots);
    std::vector<uint8_t> bytes;
    std::vector<Record> back;
    size_t in_use = 0, records = 0;
    for (int k = 0; k < e.columns(); ++k) {
      const std::vector<Record>& col = e.column(k);
      bytes.assign(col.size() * L.bytes(), 0);
      L.pack_column(col.data(), col.size(), bytes.data());
      L.unpack_column(bytes.data(), col.size(), back);
      ASSERT_EQ(back.size(), col.size());
      for (size_t i = 0; i < col.size(); ++i) {
        ASSERT_TRUE(same_record(col[i], back[i])) << "column " << k;
        for (const Slot& s : col[i].slots) in_use += s.state != SlotState::empty;
      }
      records += col.size();
    }
    EXPECT_EQ(records, a.particles.size());
    EXPECT_GT(e.columns(), 1);
    EXPECT_GT(in_use, 50u) << "too few contacts to test the slots";
  }
}

// x after the interface unit's store lies relative to the next step's boundaries: with a
// particle clamped at the position word's edge and its column's left boundary moving left by R,
// the stored x exceeds the word by R. The state layout's (w+1)-bit x carries it.
TEST(SramRecord, StoredXBeyondThePositionWord) {
  Config c = test::engine_config();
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
  const SramRecord L(RecordLayout::state, e.constants().fmt, c.fpga.slots);
  Record back;
  L.unpack(packed(L, r).data(), back);
  EXPECT_TRUE(same_record(r, back));
}

// docs/record-layout.md's tables are sram_record_table's output at the default configuration.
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
  const Config c;
  const Formats fmt = make_constants(c, resolve_physics(c, 100, 20)).fmt;
  EXPECT_TRUE(doc.substr(a + open.size(), b - a - open.size()) == markdown_tables(fmt, c.fpga.slots))
      << "docs/record-layout.md's tables are stale: replace them by the output of "
         "`build/<dir>/software/sram_record_table`";
}

// A record that moves into a column wider than the position word: its x, relative to that
// column's left boundary, is the column's width, here 65.5 d = 67072 LSB, beyond even 17 bits
// (the next movement update clamps it, and the engine counts a position clamp). The adaptive
// logic grows column 0 (2 particles, below fpga.col_low) by R a step until its boundary passes
// the line of particles 31.25 d into column 1.
TEST(SramRecord, StoredXOfARecordMovingIntoAWideColumn) {
  Config c = test::engine_config();
  c.fpga.col_target = 5;
  c.fpga.col_low = 3;
  c.fpga.col_min_width = 2.0;
  Assembly a;
  a.domain = {120, 20};
  a.particles.push_back({0, 3.0, 8.0, 0, 0, 0, false});
  a.particles.push_back({1, 3.0, 12.0, 0, 0, 0, false});
  for (uint32_t j = 0; j < 10; ++j)
    a.particles.push_back({2 + j, 65.5, 1.5 + 1.7 * j, 0, 0, 0, false});
  ColumnEngine e(c, a);
  ASSERT_EQ(e.columns(), 2);
  ASSERT_EQ(e.column(1).size(), 10u);
  const SramRecord L(RecordLayout::state, e.constants().fmt, c.fpga.slots);
  int64_t widest = 0;
  for (int step = 0; step < 80; ++step) {
    e.run_step();
    for (int k = 0; k < e.columns(); ++k)
      for (const Record& r : e.column(k)) {
        widest = std::max<int64_t>(widest, r.x);
        Record back;
        L.unpack(packed(L, r).data(), back);
        ASSERT_TRUE(same_record(r, back)) << "step " << step;
      }
  }
  EXPECT_EQ(widest, 67072);
  EXPECT_GT(widest, (1 << 16) - 1) << "within w + 1 bits: the case is not built";
}

// The state layout's compiled shapes (16-bit words, 6 slots, 2, 3 and 4 id bytes) against the
// run-time path (set_compiled_shapes(false)): the same bytes from pack and pack_column, the same
// records from unpack and unpack_column (of packed records, and of random bytes: slot states of
// 3, every bit pattern), the same exceptions, on records at every field's extremes and random
// ones.
TEST(SramRecord, CompiledShapesEqualTheRunTimePath) {
  const uint64_t max_ids[] = {0xffff, 0xffffff, 0xffffffff};
  for (uint64_t max_id : max_ids) {
    SCOPED_TRACE("max id " + std::to_string(max_id));
    const SramRecord fast(RecordLayout::state, formats(16), 6, max_id);
    SramRecord slow(RecordLayout::state, formats(16), 6, max_id);
    slow.set_compiled_shapes(false);
    ASSERT_TRUE(fast.compiled_shape());
    ASSERT_FALSE(slow.compiled_shape());
    ASSERT_EQ(fast.bytes(), slow.bytes());
    ASSERT_EQ(fast.max_id(), max_id);
    const size_t B = fast.bytes();
    std::vector<Record> rs = extreme_records(16, 6, 4321 + max_id % 97, 2000);
    for (Record& r : rs) {  // ids within the layout's bytes, the largest among them
      r.id = static_cast<uint32_t>(r.id & max_id);
      for (Slot& s : r.slots) s.id = static_cast<uint32_t>(s.id & max_id);
    }
    for (int64_t x : {-fast.max_x() - 1, -fast.max_x(), fast.max_x()}) {
      Record r = rs[rs.size() % 7];
      r.x = static_cast<int32_t>(x);
      r.id = static_cast<uint32_t>(max_id);
      r.slots[5] = Slot(static_cast<uint32_t>(max_id), SlotState::current, 32767, -32767);
      r.live = live_of(r);
      rs.push_back(r);
    }
    std::vector<uint8_t> a(rs.size() * B, 0x11), b(rs.size() * B, 0xee);
    fast.pack_column(rs.data(), rs.size(), a.data());
    slow.pack_column(rs.data(), rs.size(), b.data());
    ASSERT_EQ(a, b) << "pack_column";
    for (size_t i = 0; i < rs.size(); ++i) {
      ASSERT_EQ(packed(fast, rs[i]), packed(slow, rs[i])) << "pack, record " << i;
      ASSERT_EQ(packed(fast, rs[i]), by_table(fast, rs[i])) << "pack differs from fields()";
    }
    // Random bytes: whatever an SRAM holds comes back the same from both.
    std::mt19937_64 rng(max_id);
    std::vector<uint8_t> noise(300 * B);
    for (uint8_t& c : noise) c = static_cast<uint8_t>(rng());
    for (const std::vector<uint8_t>* src : {&a, &noise}) {
      const size_t n = src->size() / B;
      std::vector<Record> ra(n), rb(n);
      for (size_t i = 0; i < n; ++i) {  // different stale contents for each to overwrite
        ra[i].dist.fill(7);
        ra[i].touch = 3;
        ra[i].slots[8] = Slot(1, SlotState::old, 2, 3);
        rb[i].theta = 12345;
        rb[i].slots[9] = Slot(4, SlotState::current, 5, 6);
      }
      fast.unpack_column(src->data(), n, ra);
      slow.unpack_column(src->data(), n, rb);
      for (size_t i = 0; i < n; ++i) {
        ASSERT_TRUE(same_record(ra[i], rb[i])) << "unpack_column, record " << i;
        ASSERT_EQ(ra[i].dist, rb[i].dist);
        ASSERT_EQ(ra[i].touch, rb[i].touch);
        if (src == &a) {
          ASSERT_TRUE(same_record(ra[i], rs[i])) << "round trip, record " << i;
        }
        Record one_fast, one_slow;
        one_fast.fx = 9;
        one_slow.slots[7] = Slot(8, SlotState::old, 9, 10);
        fast.unpack(src->data() + i * B, one_fast);
        slow.unpack(src->data() + i * B, one_slow);
        ASSERT_TRUE(same_record(one_fast, one_slow)) << "unpack, record " << i;
        ASSERT_TRUE(same_record(one_fast, ra[i]));
      }
    }
    // A value outside its field: the same exception from both, naming the same field.
    auto message = [&](const SramRecord& L, const Record& r) -> std::string {
      std::vector<uint8_t> buf(2 * B);
      try {
        L.pack_column(&r, 1, buf.data());
      } catch (const std::out_of_range& e) {
        return e.what();
      }
      return "no exception";
    };
    std::vector<Record> bad;
    auto with = [&](auto change) {
      Record r = rs[bad.size() % rs.size()];
      change(r);
      r.live = live_of(r);
      bad.push_back(r);
    };
    with([](Record& r) { r.x = static_cast<int32_t>((1 << 18)); });
    with([](Record& r) { r.x = -(1 << 18) - 1; });
    with([](Record& r) { r.y = 32768; });
    with([](Record& r) { r.m = -32769; });
    with([](Record& r) { r.theta = INT32_MIN; });
    with([](Record& r) { r.type = 2; });
    with([](Record& r) { r.slots[2].state = static_cast<SlotState>(3); });
    with([](Record& r) { r.slots[4].state = static_cast<SlotState>(200); });
    with([](Record& r) { r.slots[0].fn = -1; });
    with([](Record& r) { r.slots[5].fn = 32768; });
    with([](Record& r) { r.slots[3].fs = -32769; });
    if (max_id < 0xffffffff) {
      with([&](Record& r) { r.id = static_cast<uint32_t>(max_id + 1); });
      with([&](Record& r) { r.slots[1].id = static_cast<uint32_t>(max_id + 1); });
    }
    for (const Record& r : bad) {
      const std::string m = message(fast, r);
      EXPECT_NE(m, "no exception");
      EXPECT_EQ(m, message(slow, r));
    }
  }
}

namespace {

// r with what a clean record (SramRecord::clean_record) may not hold cleared: the empty slots
// and the slots past the layout's all zero, no distance fields or touch bits.
Record cleaned(const Record& in, int slots) {
  Record r = in;
  for (int s = 0; s < kMaxSlots; ++s) {
    Slot& sl = r.slots[static_cast<size_t>(s)];
    if (s >= slots || sl.state == SlotState::empty) sl = Slot{};
  }
  r.live = live_of(r);
  r.dist.fill(0);
  r.touch = 0;
  return r;
}

// What ColumnEngine::put_column makes of unpack_column's records over the engine's copy `old`
// under fpga.slot_policy = nearest: the identity, the distance fields and the touch bits kept
// (under `first` the engine's are zero, and unpack's too).
std::vector<Record> put_column_result(const SramRecord& L, const std::vector<uint8_t>& src,
                                      const std::vector<Record>& old, uint64_t& other_ids) {
  std::vector<Record> out;
  L.unpack_column(src.data(), old.size(), out);
  other_ids = 0;
  for (size_t i = 0; i < old.size(); ++i) {
    other_ids += out[i].id != old[i].id;
    out[i].id = old[i].id;
    out[i].dist = old[i].dist;
    out[i].touch = old[i].touch;
  }
  return out;
}

}  // namespace

// unpack_over, the engine's in-place load, gives exactly unpack_column's records with the
// engine's identities, distance fields and touch bits: over clean records (where it leaves
// zero slots unwritten) and over unclean ones, from packed records, from packed records with a
// flipped bit each, and from random bytes; `unclean` says whether a decoded record has an empty
// slot with non-zero fields. pack_column of clean records (which reads only their live slots)
// writes the same bytes as without `clean`. For the compiled shapes, the run-time path, another
// word length and the paper's 34-byte record.
TEST(SramRecord, UnpackOverIsPutColumnInPlace) {
  struct Case {
    const char* name;
    RecordLayout layout;
    int w, slots;
    uint64_t max_id;
    bool compiled;
  };
  const Case cases[] = {{"state w16 s6 id2", RecordLayout::state, 16, 6, 0xffff, true},
                        {"state w16 s6 id3", RecordLayout::state, 16, 6, 0xffffff, true},
                        {"state w16 s6 id4", RecordLayout::state, 16, 6, 0xffffffff, true},
                        {"state w16 s6 id3, run-time path", RecordLayout::state, 16, 6, 0xffffff, false},
                        {"state w12 s4, run-time path", RecordLayout::state, 12, 4, 0xffffff, false},
                        {"paper34", RecordLayout::paper34, 16, 6, 0x7fff, false}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    SramRecord L(c.layout, formats(c.w), c.slots, c.max_id);
    if (!c.compiled) L.set_compiled_shapes(false);
    ASSERT_EQ(L.compiled_shape(), c.compiled);
    const size_t B = L.bytes();
    std::vector<Record> rs;
    for (Record r : extreme_records(c.w, c.slots, 77 + static_cast<uint64_t>(c.w), 1500)) {
      r.id = static_cast<uint32_t>(r.id & c.max_id);
      for (Slot& s : r.slots) s.id = static_cast<uint32_t>(s.id & c.max_id);
      if (c.layout == RecordLayout::paper34) r.x = std::clamp(r.x, -32767, 32767);
      if (rs.size() % 3 == 0) r.slots.fill(Slot{});                  // no contacts
      if (rs.size() % 3 == 1) std::fill(r.slots.begin() + 1, r.slots.end(), Slot{});  // slot 0 only
      rs.push_back(cleaned(r, c.slots));
    }
    ASSERT_GT(std::count_if(rs.begin(), rs.end(), [](const Record& r) { return r.live == 0; }), 10);
    ASSERT_GT(std::count_if(rs.begin(), rs.end(), [](const Record& r) { return (r.live >> 1) != 0; }), 10);
    std::vector<uint8_t> a(rs.size() * B + 8, 0x5a), b(rs.size() * B + 8, 0xa5);
    L.pack_column(rs.data(), rs.size(), a.data());
    L.pack_column(rs.data(), rs.size(), b.data(), true);
    ASSERT_EQ(std::vector<uint8_t>(a.begin(), a.end() - 8), std::vector<uint8_t>(b.begin(), b.end() - 8))
        << "pack_column of clean records";
    a.resize(rs.size() * B);
    std::mt19937_64 rng(c.max_id + static_cast<uint64_t>(c.w));
    std::vector<uint8_t> flipped = a, noise(a.size());
    for (size_t i = 0; i < rs.size(); ++i) flipped[i * B + rng() % B] ^= static_cast<uint8_t>(1u << (rng() % 8));
    for (uint8_t& v : noise) v = static_cast<uint8_t>(rng());
    // The records with their contacts past slot 0 gone (bytes that differ from the engine's
    // copy only where it has contacts).
    std::vector<Record> fewer = rs;
    for (Record& r : fewer) {
      std::fill(r.slots.begin() + 1, r.slots.end(), Slot{});
      r.live = live_of(r);
    }
    std::vector<uint8_t> gone(a.size() + 8);
    L.pack_column(fewer.data(), fewer.size(), gone.data());
    gone.resize(a.size());
    for (const std::vector<uint8_t>* src : {&a, &gone, &flipped, &noise}) {
      SCOPED_TRACE(src == &a ? "packed" : src == &gone ? "contacts past slot 0 gone" : src == &flipped ? "a bit flipped in each" : "random bytes");
      // The engine's copy: the records themselves (clean), some with other identities, and
      // distance fields and touch bits of their own (kept, as under fpga.slot_policy = nearest).
      std::vector<Record> engine = rs;
      for (size_t i = 0; i < engine.size(); i += 5) engine[i].id ^= 1;
      for (size_t i = 0; i < engine.size(); i += 3) {
        engine[i].dist.fill(static_cast<uint16_t>(i));
        engine[i].touch = static_cast<uint16_t>(i & 0x3f);
      }
      uint64_t want_other = 0;
      const std::vector<Record> want = put_column_result(L, *src, engine, want_other);
      bool want_unclean = false;
      for (const Record& r : want) want_unclean |= !SramRecord::clean_record(r, true);
      EXPECT_EQ(want_unclean, src != &a && src != &gone && c.layout == RecordLayout::state);  // paper34: no slots
      // Over the clean copy, then over an unclean one (junk in empty slots and past the layout).
      for (bool clean : {true, false}) {
        std::vector<Record> got = engine;
        if (!clean)
          for (size_t i = 0; i < got.size(); ++i) {
            got[i].slots[static_cast<size_t>(kMaxSlots - 1)] = Slot(3, SlotState::empty, 4, 5);
            if (got[i].live == 0) got[i].slots[1] = Slot(6, SlotState::empty, 7, 8);
          }
        const SramRecord::OverResult res = L.unpack_over(src->data(), got.size(), got.data(), clean);
        EXPECT_EQ(res.other_ids, want_other) << (clean ? "clean" : "unclean");
        EXPECT_EQ(res.unclean, want_unclean) << (clean ? "clean" : "unclean");
        for (size_t i = 0; i < got.size(); ++i) {
          ASSERT_TRUE(same_record(got[i], want[i])) << "record " << i << (clean ? ", clean" : ", unclean");
          ASSERT_EQ(got[i].dist, want[i].dist) << "record " << i;
          ASSERT_EQ(got[i].touch, want[i].touch) << "record " << i;
        }
      }
    }
  }
}

// The engine's in-place load (ColumnEngine::load_column) against put_column, on twin engines
// whose every column goes through its bytes before every step, 60 steps of a colliding
// cluster, under both slot policies: the same records and counts at every step, with bits
// flipped in the bytes at three steps (the reference of an empty slot 1 in a record with no
// contact past slot 0, which makes the records unclean and which the clean load must write; an
// identity; a live slot's reference). Until the first flip every record the
// engine's own writes leave is clean.
TEST(SramRecord, LoadColumnIsPutColumn) {
  // Identities of two bytes (a compiled shape) and of one (the run's largest id: the run-time path).
  for (const auto& [policy, id_bytes] : {std::pair{SlotPolicy::first, 2}, std::pair{SlotPolicy::nearest, 2},
                                         std::pair{SlotPolicy::first, 1}}) {
    SCOPED_TRACE(std::string(policy == SlotPolicy::first ? "first" : "nearest") + ", " +
                 std::to_string(id_bytes) + " id bytes");
    Config c = test::engine_config();
    c.fpga.col_target = 20;
    c.fpga.slot_policy = policy;
    const Assembly as = colliding_cluster(11, false);
    ColumnEngine in_place(c, as), swapped(c, as);
    const SramRecord L(RecordLayout::state, in_place.constants().fmt, c.fpga.slots,
                       id_bytes == 2 ? 0xffff : in_place.max_id());
    ASSERT_EQ(L.compiled_shape(), id_bytes == 2);
    const size_t B = L.bytes();
    int flips = 0;
    for (int step = 0; step < 60; ++step) {
      for (int k = 0; k < in_place.columns(); ++k) {
        const std::vector<Record>& col = in_place.column(k);
        if (in_place.records_clean()) {
          for (const Record& r : col)
            ASSERT_TRUE(SramRecord::clean_record(r, policy == SlotPolicy::nearest)) << "step " << step;
        }
        std::vector<uint8_t> bytes(col.size() * B + 8), twin(col.size() * B + 8);
        L.pack_column(col.data(), col.size(), bytes.data(), in_place.records_clean());
        L.pack_column(swapped.column(k).data(), col.size(), twin.data());
        ASSERT_EQ(bytes, twin) << "step " << step << ", column " << k;
        // Bit flips in the first record of column 1 that has what the flip needs.
        if (k == 1) {
          for (size_t i = 0; i < col.size(); ++i) {
            const Record& r = col[i];
            const int live = r.live ? __builtin_ctz(r.live) : -1;
            const auto& f = L.fields();
            // The byte of the field's most significant bit (the fields named are whole bytes).
            auto offset_of = [&](const std::string& name) {
              for (const auto& fl : f)
                if (fl.name == name) return static_cast<size_t>(fl.byte_offset + fl.bits / 8 - 1);
              ADD_FAILURE() << "no field " << name;
              return size_t{0};
            };
            size_t at = SIZE_MAX;
            if (step == 20 && (r.live >> 1) == 0) at = offset_of("slot1.ref");  // junk past slot 0
            if (step == 30) at = offset_of("id");
            if (step == 40 && live >= 0) at = offset_of("slot" + std::to_string(live) + ".ref");
            if (at == SIZE_MAX) continue;
            bytes[i * B + at] ^= 0x80;
            ++flips;
            break;
          }
        }
        in_place.load_column(k, bytes.data(), L);
        std::vector<Record> recs;
        L.unpack_column(bytes.data(), col.size(), recs);
        swapped.put_column(k, recs);
      }
      EXPECT_EQ(in_place.records_clean(), step < 20) << "step " << step;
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
    EXPECT_EQ(flips, 3);
    EXPECT_EQ(in_place.stats().sram_bad_ids, 1u);
    EXPECT_EQ(in_place.stats().sram_bad_refs, 1u);
  }
}

// The engine's clean flag follows what comes into its columns: a record with junk in an empty
// slot given by put_column or give_movers makes it false; a checkpoint load sets it from the
// records loaded (false from an unclean engine's checkpoint, true from a clean one's). A
// checkpoint holding what the engine never writes (a slot past fpga.slots, slot distances under
// fpga.slot_policy = first) is refused as corrupted.
TEST(SramRecord, EngineCleanFlagFollowsWhatComesIn) {
  Config c = test::engine_config();
  c.fpga.col_target = 20;
  const Assembly as = colliding_cluster(3, false);
  auto saved = [](ColumnEngine& e) {
    Archive out = Archive::saving();
    e.checkpoint(out);
    return out.data();
  };
  auto load = [&](const std::string& data) {
    auto e = std::make_unique<ColumnEngine>(c, as);
    Archive in = Archive::loading(data);
    e->checkpoint(in);
    return e;
  };
  // Column 0's records, the first changed by `change`, through put_column.
  auto put_changed = [](ColumnEngine& e, auto change) {
    std::vector<Record> recs = e.column(0);
    change(recs[0]);
    e.put_column(0, recs);
  };
  ColumnEngine clean(c, as);
  clean.run(10);
  EXPECT_TRUE(clean.records_clean());
  const std::string clean_data = saved(clean);

  ColumnEngine junk(c, as);
  junk.run(10);
  put_changed(junk, [](Record& r) {
    r.slots[1] = Slot{};
    r.slots[1].fn = 5;  // an empty slot with a non-zero field
    r.live = static_cast<uint16_t>(r.live & ~2u);
  });
  EXPECT_FALSE(junk.records_clean()) << "put_column";
  EXPECT_FALSE(load(saved(junk))->records_clean()) << "checkpoint of an unclean engine";
  {
    std::unique_ptr<ColumnEngine> e = load(saved(junk));
    Archive in = Archive::loading(clean_data);
    e->checkpoint(in);
    EXPECT_TRUE(e->records_clean()) << "a clean checkpoint over an unclean engine";
  }

  ColumnEngine movers(c, as);
  movers.run(10);
  Record mover = movers.column(1)[0];
  mover.slots[4].fs = -3;  // empty, non-zero
  movers.give_movers(0, 1, {mover}, {0});
  EXPECT_FALSE(movers.records_clean()) << "give_movers";

  ColumnEngine past(c, as);
  past.run(10);
  put_changed(past, [](Record& r) {
    r.slots[7] = Slot(1, SlotState::old, 2, 3);  // fpga.slots = 6
    r.live = static_cast<uint16_t>(r.live | 1u << 7);
  });
  EXPECT_THROW(load(saved(past)), ArchiveError) << "a slot past fpga.slots";
  ColumnEngine dist(c, as);
  dist.run(10);
  put_changed(dist, [](Record& r) { r.dist[0] = 9; });
  try {
    load(saved(dist));
    ADD_FAILURE() << "slot distances under `first` were loaded";
  } catch (const ArchiveError& e) {
    EXPECT_NE(std::string(e.what()).find("slot distances under fpga.slot_policy = first"), std::string::npos) << e.what();
  }
}

// A bad reference emptied at fpga.slots = 10 keeps the other slots' live bits, 8 and 9
// included, on both load paths.
TEST(SramRecord, BadReferenceKeepsTheHighLiveBits) {
  Config c = test::engine_config();
  c.fpga.col_target = 20;
  c.fpga.slots = kMaxSlots;
  const Assembly as = colliding_cluster(4, false);
  ColumnEngine in_place(c, as), swapped(c, as);
  const SramRecord L(RecordLayout::state, in_place.constants().fmt, c.fpga.slots, 0xffff);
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
    EXPECT_EQ(got.live & (1u << 8 | 1u << 9), 1u << 8 | 1u << 9) << "live " << got.live;
    EXPECT_EQ(got.live & 1u, 0u);
    EXPECT_EQ(e->stats().sram_bad_refs, 1u);
  }
}
