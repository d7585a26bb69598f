#include "engine/sram_record.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace demvp::hw {

static_assert(kPaperTagBits == kSectorTagBits, "the paper record's tags are the sector policy's");

namespace {

// The largest record (full layout, 24-bit words, ten slots: 4 + 8 + 8 x 3 + 10 x 10 bytes) in
// 64-bit words, and one more that a field crossing the last word may touch.
constexpr size_t kBufWords = 20;

inline uint64_t to_le(uint64_t w) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  return __builtin_bswap64(w);
#else
  return w;
#endif
}

const char* state_name(int64_t s) {
  switch (s) {
    case 0: return "empty";
    case 1: return "old";
    case 2: return "current";
  }
  return "invalid";
}

std::string layout_name(const RecordLayoutTable& t) {
  return std::string("SRAM record (") + to_string(t.layout) + " layout, " + std::to_string(t.word_bits) +
         "-bit words, " + std::to_string(t.slots) + " slots)";
}

int value_index(const RecordField& f) {
  const int v = static_cast<int>(f.value);
  if (f.slot < 0) return v;
  return kRecordParticleValues + SramRecord::kSlotValues * f.slot + (v - static_cast<int>(RecordValue::slot_ref));
}

// The paper layout at 16-bit words and six slots, field by field as record_layout_table declares
// it (value, slot, first bit, bits, signed, tag): pack_paper16 and unpack_paper16 have these
// positions as constants, and the constructor uses them only if the table has exactly these.
struct FixedField {
  RecordValue value;
  int slot, bit, bits;
  bool is_signed, low_bits;
};
constexpr FixedField kPaper16[] = {
    {RecordValue::type, -1, 0, 1, false, false},    {RecordValue::id, -1, 1, 24, false, false},
    {RecordValue::x, -1, 25, 23, true, false},      {RecordValue::y, -1, 48, 16, true, false},
    {RecordValue::theta, -1, 64, 16, true, false},  {RecordValue::vx, -1, 80, 16, true, false},
    {RecordValue::vy, -1, 96, 16, true, false},     {RecordValue::w, -1, 112, 16, true, false},
    {RecordValue::slot_fs, 0, 128, 16, true, false}, {RecordValue::slot_fs, 1, 144, 16, true, false},
    {RecordValue::slot_fs, 2, 160, 16, true, false}, {RecordValue::slot_fs, 3, 176, 16, true, false},
    {RecordValue::slot_fs, 4, 192, 16, true, false}, {RecordValue::slot_fs, 5, 208, 16, true, false},
    {RecordValue::slot_ref, 0, 224, 8, false, true}, {RecordValue::slot_ref, 1, 232, 8, false, true},
    {RecordValue::slot_ref, 2, 240, 8, false, true}, {RecordValue::slot_ref, 3, 248, 8, false, true},
    {RecordValue::slot_ref, 4, 256, 8, false, true}, {RecordValue::slot_ref, 5, 264, 8, false, true},
};
constexpr size_t kPaper16Bytes = 34;

// Slot{id, old, fn = 0, fs} as three 32-bit words: id, then fn (24 bits) and the state above it,
// then fs, if the compiler lays the bit fields out so (slot_layout_is_words checks it).
constexpr uint32_t kOldWord = uint32_t{static_cast<uint8_t>(SlotState::old)} << 24;
static_assert(sizeof(Slot) == 12, "a slot is three 32-bit words");
bool slot_layout_is_words() {
  const Slot s(0x01020304u, SlotState::old, 0x00abcdef, -7);
  uint32_t w[3];
  std::memcpy(w, static_cast<const void*>(&s), sizeof w);
  return w[0] == 0x01020304u && w[1] == (0x00abcdefu | kOldWord) && w[2] == static_cast<uint32_t>(-7);
}

bool is_paper16(const RecordLayoutTable& t) {
  if (t.layout != RecordLayout::paper || t.slots != 6 || t.word_bits != 16 || t.bytes != kPaper16Bytes ||
      t.slot_states || t.fields.size() != std::size(kPaper16))
    return false;
  for (size_t i = 0; i < t.fields.size(); ++i) {
    const RecordField& f = t.fields[i];
    const FixedField& e = kPaper16[i];
    if (f.value != e.value || f.slot != e.slot || f.bit != e.bit || f.bits != e.bits ||
        f.is_signed != e.is_signed || f.low_bits != e.low_bits)
      return false;
  }
  return true;
}

inline uint64_t u16(int32_t v) { return static_cast<uint16_t>(v); }
inline int32_t s16(uint64_t w, int shift) { return static_cast<int16_t>(static_cast<uint16_t>(w >> shift)); }
inline bool fits16(int32_t v) { return v >= INT16_MIN && v <= INT16_MAX; }

}  // namespace

SramRecord::SramRecord(RecordLayout layout, const Formats& fmt, int slots, uint64_t max_id)
    : m_table(record_layout_table(layout, fmt.w, fmt.pos.f, fmt.vel.f, slots, max_id)) {
  if (fmt.pos.w != fmt.w || fmt.vel.w != fmt.w)
    throw std::invalid_argument(layout_name(m_table) + ": positions and velocities must be words of fpga.word_bits bits");
  if (slots > kMaxSlots) throw std::invalid_argument(layout_name(m_table) + ": more slots than a Record holds");
  m_bytes = static_cast<size_t>(m_table.bytes);
  m_words64 = (m_bytes + 7) / 8;
  if (m_words64 + 1 > kBufWords) throw std::logic_error("SramRecord: record larger than its buffer");
  for (const RecordField& f : m_table.fields) {
    Put p{};
    p.value = static_cast<uint16_t>(value_index(f));
    p.word = static_cast<uint16_t>(f.bit / 64);
    p.shift = static_cast<uint32_t>(f.bit % 64);
    p.bits = static_cast<uint32_t>(f.bits);
    p.mask = f.bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << f.bits) - 1;
    p.sign = f.is_signed ? uint64_t{1} << (f.bits - 1) : 0;
    p.lo = f.is_signed ? -static_cast<int64_t>(p.sign) : 0;
    p.hi = f.is_signed ? static_cast<int64_t>(p.sign) - 1 : static_cast<int64_t>(p.mask);
    if (f.value == RecordValue::slot_state) p.hi = 2;  // 3 is not a state
    p.low_bits = f.low_bits;
    m_puts.push_back(p);
    m_fields.push_back({f.name, f.bit / 8, f.bits, f.what, f.bit % 8, f.is_signed});
    if (f.value == RecordValue::x) m_max_x = p.hi;
  }
  m_paper16 = m_paper16_ok = is_paper16(m_table) && slot_layout_is_words();
}

void SramRecord::pack_paper16(const Record& r, uint8_t* dst) const {
  constexpr int32_t kXLo = -(1 << 22), kXHi = (1 << 22) - 1;
  bool bad = r.type > 1 || r.id > 0xffffffu || r.x < kXLo || r.x > kXHi || !fits16(r.y) ||
             !fits16(r.theta) || !fits16(r.vx) || !fits16(r.vy) || !fits16(r.w);
  // A slot read whole as its 32-bit words (slot_layout_is_words): an empty one is written as
  // zeros, a tag is the low bits of the neighbour's id.
  auto slot = [&](int s, uint64_t& fs, uint64_t& tag) {
    uint32_t w[3];
    std::memcpy(w, static_cast<const void*>(&r.slots[static_cast<size_t>(s)]), sizeof w);
    const bool used = (w[1] >> 24) != static_cast<uint8_t>(SlotState::empty);
    const auto f = static_cast<int32_t>(used ? w[2] : 0u);
    bad |= !fits16(f);
    fs = u16(f);
    tag = used ? w[0] & 0xffu : 0;
  };
  uint64_t f0, f1, f2, f3, f4, f5, t0, t1, t2, t3, t4, t5;
  slot(0, f0, t0);
  slot(1, f1, t1);
  slot(2, f2, t2);
  slot(3, f3, t3);
  slot(4, f4, t4);
  slot(5, f5, t5);
  if (__builtin_expect(bad, 0)) out_of_range(r);
  // Word by word into dst (a record in a local buffer copied out whole would be read back with
  // wider loads than it was written with: a store-forwarding stall per record).
  const uint64_t w0 = to_le(uint64_t{r.type} | uint64_t{r.id} << 1 | (static_cast<uint64_t>(r.x) & 0x7fffffu) << 25 | u16(r.y) << 48);
  const uint64_t w1 = to_le(u16(r.theta) | u16(r.vx) << 16 | u16(r.vy) << 32 | u16(r.w) << 48);
  const uint64_t w2 = to_le(f0 | f1 << 16 | f2 << 32 | f3 << 48);
  const uint64_t w3 = to_le(f4 | f5 << 16 | t0 << 32 | t1 << 40 | t2 << 48 | t3 << 56);
  std::memcpy(dst, &w0, 8);
  std::memcpy(dst + 8, &w1, 8);
  std::memcpy(dst + 16, &w2, 8);
  std::memcpy(dst + 24, &w3, 8);
  dst[32] = static_cast<uint8_t>(t4);
  dst[33] = static_cast<uint8_t>(t5);
}

void SramRecord::unpack_paper16(const uint8_t* src, Record& r) const {
  uint64_t w0, w1, w2, w3;
  std::memcpy(&w0, src, 8);
  std::memcpy(&w1, src + 8, 8);
  std::memcpy(&w2, src + 16, 8);
  std::memcpy(&w3, src + 24, 8);
  w0 = to_le(w0);
  w1 = to_le(w1);
  w2 = to_le(w2);
  w3 = to_le(w3);
  r.id = static_cast<uint32_t>((w0 >> 1) & 0xffffffu);
  r.type = static_cast<uint16_t>(w0 & 1u);
  r.touch = 0;
  r.was = 0;
  const uint64_t x = (w0 >> 25) & 0x7fffffu;
  r.x = static_cast<int32_t>(x ^ 0x400000u) - 0x400000;
  r.y = s16(w0, 48);
  r.theta = s16(w1, 0);
  r.vx = s16(w1, 16);
  r.vy = s16(w1, 32);
  r.w = s16(w1, 48);
  r.fx = r.fy = r.m = 0;
  // Each slot written whole, as two stores of its 32-bit words (the constructor checked Slot's
  // layout: slot_layout_is_words): id, fn (zero) with the state above it, fs.
  unsigned live = 0;
  auto put = [&](int s, uint64_t fs_bits, uint64_t tag_bits) {
    const auto fs16 = static_cast<uint16_t>(fs_bits);
    const auto tag = static_cast<uint32_t>(tag_bits & 0xffu);
    const bool old = (tag | fs16) != 0;
    const uint64_t lo = uint64_t{tag} | uint64_t{old ? kOldWord : 0u} << 32;
    const auto fs = static_cast<uint32_t>(static_cast<int32_t>(static_cast<int16_t>(fs16)));
    char* const at = reinterpret_cast<char*>(&r.slots[static_cast<size_t>(s)]);
    std::memcpy(at, &lo, 8);
    std::memcpy(at + 8, &fs, 4);
    live |= static_cast<unsigned>(old) << s;
  };
  put(0, w2, w3 >> 32);
  put(1, w2 >> 16, w3 >> 40);
  put(2, w2 >> 32, w3 >> 48);
  put(3, w2 >> 48, w3 >> 56);
  put(4, w3, src[32]);
  put(5, w3 >> 16, src[33]);
  std::memset(static_cast<void*>(&r.slots[6]), 0, (kMaxSlots - 6) * sizeof(Slot));
  r.dist = {};
  r.live = static_cast<uint16_t>(live);
}

int SramRecord::field_at(int bit) const {
  for (size_t i = 0; i < m_table.fields.size(); ++i) {
    const RecordField& f = m_table.fields[i];
    if (bit >= f.bit && bit < f.bit + f.bits) return static_cast<int>(i);
  }
  return -1;
}

void SramRecord::gather(const Record& r, int64_t* v) const {
  v[0] = r.id;
  v[1] = r.type;
  v[2] = r.x;
  v[3] = r.y;
  v[4] = r.theta;
  v[5] = r.vx;
  v[6] = r.vy;
  v[7] = r.w;
  v[8] = r.fx;
  v[9] = r.fy;
  v[10] = r.m;
  int64_t* q = v + kRecordParticleValues;
  const bool derive = !m_table.slot_states;
  for (int s = 0; s < m_table.slots; ++s, q += kSlotValues) {
    const Slot& sl = r.slots[static_cast<size_t>(s)];
    const bool empty = derive && sl.state == SlotState::empty;  // written as zeros
    q[0] = empty ? 0 : sl.id;
    q[1] = static_cast<int64_t>(sl.state);
    q[2] = empty ? 0 : sl.fn;
    q[3] = empty ? 0 : sl.fs;
  }
}

void SramRecord::pack(const Record& r, uint8_t* dst) const {
  if (m_paper16) return pack_paper16(r, dst);
  int64_t v[kValues];
  gather(r, v);
  uint64_t buf[kBufWords] = {};
  bool bad = false;
  for (const Put& p : m_puts) {
    const int64_t x = v[p.value];
    bad |= !p.low_bits && (x < p.lo || x > p.hi);
    const uint64_t u = static_cast<uint64_t>(x) & p.mask;
    buf[p.word] |= u << p.shift;
    if (p.shift + p.bits > 64) buf[p.word + 1] |= u >> (64 - p.shift);
  }
  if (__builtin_expect(bad, 0)) out_of_range(r);
  for (size_t i = 0; i < m_words64; ++i) buf[i] = to_le(buf[i]);
  std::memcpy(dst, buf, m_bytes);
}

void SramRecord::read_values(const uint8_t* src, int64_t* v) const {
  uint64_t buf[kBufWords];
  buf[m_words64 - 1] = 0;  // the bytes past bytes() in the last word
  buf[m_words64] = 0;
  std::memcpy(buf, src, m_bytes);
  for (size_t i = 0; i < m_words64; ++i) buf[i] = to_le(buf[i]);
  for (int i = 0; i < kValues; ++i) v[i] = 0;
  for (const Put& p : m_puts) {
    uint64_t u = buf[p.word] >> p.shift;
    if (p.shift + p.bits > 64) u |= buf[p.word + 1] << (64 - p.shift);
    u &= p.mask;
    v[p.value] = static_cast<int64_t>(u ^ p.sign) - static_cast<int64_t>(p.sign);
  }
}

void SramRecord::unpack(const uint8_t* src, Record& r) const {
  if (m_paper16) return unpack_paper16(src, r);
  int64_t v[kValues];
  read_values(src, v);
  r = Record{};
  r.id = static_cast<uint32_t>(v[0]);
  r.type = static_cast<uint16_t>(v[1]);
  r.x = static_cast<int32_t>(v[2]);
  r.y = static_cast<int32_t>(v[3]);
  r.theta = static_cast<int32_t>(v[4]);
  r.vx = static_cast<int32_t>(v[5]);
  r.vy = static_cast<int32_t>(v[6]);
  r.w = static_cast<int32_t>(v[7]);
  r.fx = static_cast<int32_t>(v[8]);
  r.fy = static_cast<int32_t>(v[9]);
  r.m = static_cast<int32_t>(v[10]);
  const int64_t* q = v + kRecordParticleValues;
  unsigned live = 0;
  for (int s = 0; s < m_table.slots; ++s, q += kSlotValues) {
    const int64_t st = m_table.slot_states ? q[1] : (q[0] | q[2] | q[3]) != 0 ? 1 : 0;
    r.slots[static_cast<size_t>(s)] =
        Slot(static_cast<uint32_t>(q[0]), static_cast<SlotState>(st), static_cast<int32_t>(q[2]),
             static_cast<int32_t>(q[3]));
    live |= static_cast<unsigned>(st != 0) << s;
  }
  r.live = static_cast<uint16_t>(live);
}

void SramRecord::pack_column(const Record* r, size_t n, uint8_t* dst) const {
  for (size_t i = 0; i < n; ++i, dst += m_bytes) pack(r[i], dst);
}

void SramRecord::unpack_column(const uint8_t* src, size_t n, std::vector<Record>& out) const {
  out.resize(n);
  for (size_t i = 0; i < n; ++i, src += m_bytes) unpack(src, out[i]);
}

void SramRecord::out_of_range(const Record& r) const {
  int64_t v[kValues];
  gather(r, v);
  for (size_t i = 0; i < m_puts.size(); ++i) {
    const Put& p = m_puts[i];
    const int64_t x = v[p.value];
    if (!p.low_bits && (x < p.lo || x > p.hi))
      throw std::out_of_range(layout_name(m_table) + ": particle " + std::to_string(r.id) + ": " +
                              m_fields[i].name + " = " + std::to_string(x) + " does not fit the " +
                              std::to_string(m_fields[i].bits) + "-bit field [" + std::to_string(p.lo) +
                              ", " + std::to_string(p.hi) + "]");
  }
  throw std::logic_error("SramRecord::out_of_range: no field out of range");
}

std::string SramRecord::decode(const uint8_t* src) const {
  int64_t v[kValues];
  read_values(src, v);
  std::vector<bool> has(kValues, false);
  for (const Put& p : m_puts) has[p.value] = true;
  std::ostringstream o;
  static const char* const kNames[] = {"id", "type", "x", "y", "theta", "vx", "vy", "w", "fx", "fy", "m"};
  bool first = true;
  for (int i = 0; i < kRecordParticleValues; ++i) {
    if (!has[static_cast<size_t>(i)]) continue;
    o << (first ? "" : " ") << kNames[i] << "=" << v[i];
    first = false;
  }
  const char* ref = m_table.slot_states ? "ref" : "tag";
  const char* const slot_names[] = {ref, "state", "fn", "fs"};
  for (int s = 0; s < m_table.slots; ++s) {
    const int b = kRecordParticleValues + kSlotValues * s;
    o << " slot" << s << "=";
    if (v[b] == 0 && v[b + 1] == 0 && v[b + 2] == 0 && v[b + 3] == 0) {
      o << "empty";
      continue;
    }
    bool f = true;
    for (int j = 0; j < kSlotValues; ++j) {
      if (!has[static_cast<size_t>(b + j)]) continue;
      o << (f ? "" : ",") << slot_names[j] << ":";
      if (j == 1) o << state_name(v[b + j]);
      else o << v[b + j];
      f = false;
    }
  }
  return o.str();
}

std::string markdown_table(const SramRecord& L) {
  std::ostringstream o;
  o << "| byte | bit | bits | field | meaning, format |\n|---:|---:|---:|---|---|\n";
  size_t used = 0;
  for (const SramRecord::Field& f : L.fields()) {
    o << "| " << f.byte_offset << " | " << f.bit << " | " << f.bits << " | `" << f.name << "` | "
      << f.what << (f.is_signed ? ", signed" : "") << " |\n";
    used += static_cast<size_t>(f.bits);
  }
  o << "\n" << L.bytes() << " bytes (" << used << " of the " << L.bytes() * 8
    << " bits carry a field); a column of 128 particles takes " << L.column_words(128)
    << " 32-bit SRAM words; particle ids up to " << L.max_id() << ".";
  const std::vector<std::string>& lost = L.lost_fields();
  if (!lost.empty()) {
    o << " Not carried:";
    for (size_t i = 0; i < lost.size(); ++i) o << (i ? ", `" : " `") << lost[i] << "`";
    o << " (unpack returns the values as zero, a slot's id as its tag, a slot's state as old when "
         "any of its fields is non-zero, else empty).";
  }
  o << "\n";
  return o.str();
}

std::string markdown_tables(const Formats& fmt, int slots, uint64_t max_id) {
  std::ostringstream o;
  o << "### paper (" << fmt.w << "-bit words, " << slots << " slots)\n\n"
    << markdown_table(SramRecord(RecordLayout::paper, fmt, slots));
  o << "\n### full (" << fmt.w << "-bit words, " << slots << " slots, " << max_id + 1
    << " particles)\n\n"
    << markdown_table(SramRecord(RecordLayout::full, fmt, slots, max_id));
  o << "\n### Bytes per particle\n\nThe paper layout at " << slots
    << " slots, and the full layout for a run of " << max_id + 1 << " particles.\n\n| fpga.word_bits | paper |";
  for (int s = 1; s <= kMaxSlots; ++s) o << " full, " << s << (s > 1 ? " slots" : " slot") << " |";
  o << "\n|---:|---:|";
  for (int s = 1; s <= kMaxSlots; ++s) o << "---:|";
  o << "\n";
  for (int w = 8; w <= kSlotForceBits; ++w) {
    Formats f = fmt;
    f.w = w;
    f.pos = {w, std::min(fmt.pos.f, w - 1)};
    f.vel = {w, std::min(fmt.vel.f, w + 8)};
    f.nrm = {w, w - 2};
    o << "| " << w << " | " << SramRecord(RecordLayout::paper, f, slots).bytes() << " |";
    for (int s = 1; s <= kMaxSlots; ++s) o << " " << SramRecord(RecordLayout::full, f, s, max_id).bytes() << " |";
    o << "\n";
  }
  return o.str();
}

}  // namespace demvp::hw
