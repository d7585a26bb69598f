#include "engine/sram_record.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace demvp::hw {

namespace {

// The largest record (every field at most 32 bits, the state layout's shared group at most
// 1 + 2 kMaxSlots + 25 bits) in 64-bit words, and one more that pack and unpack may touch.
constexpr size_t kMaxFields = SramRecord::kValues;
constexpr size_t kBufWords = (4 * kMaxFields + 8) / 8 + 2;

// The host's 64-bit words as little-endian bytes and back.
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

std::string qformat(const fx::Format& f) {
  return "Q" + std::to_string(f.w - f.f - 1) + "." + std::to_string(f.f);
}

std::string layout_name(RecordLayout l, int w, int slots) {
  return std::string("SRAM record (") + to_string(l) + " layout, " + std::to_string(w) +
         "-bit words, " + std::to_string(slots) + " slots)";
}

}  // namespace

const char* to_string(RecordLayout l) {
  switch (l) {
    case RecordLayout::state: return "state";
    case RecordLayout::paper34: return "paper34";
  }
  return "?";
}

void SramRecord::add(int value, const std::string& name, int bit, int bits, bool is_signed,
                     bool clamp, const std::string& what) {
  Put p{};
  p.value = static_cast<uint16_t>(value);
  p.word = static_cast<uint16_t>(bit / 64);
  p.shift = static_cast<uint32_t>(bit % 64);
  p.mask = bits >= 64 ? ~uint64_t{0} : (uint64_t{1} << bits) - 1;
  p.sign = is_signed ? uint64_t{1} << (bits - 1) : 0;
  p.lo = is_signed ? -static_cast<int64_t>(p.sign) : 0;
  p.hi = is_signed ? static_cast<int64_t>(p.sign) - 1 : static_cast<int64_t>(p.mask);
  if (clamp) p.lo = -p.hi;  // symmetric saturation, as the datapath's registers
  p.clamp = clamp;
  m_puts.push_back(p);
  m_fields.push_back({name, bit / 8, bits, what, bit % 8, is_signed});
}

SramRecord::SramRecord(RecordLayout layout, const Formats& fmt, int slots, uint64_t max_id)
    : m_layout(layout), m_w(fmt.w), m_slots(slots) {
  const int w = fmt.w;
  if (layout == RecordLayout::paper34) {
    if (w != 16 || slots != 6 || fmt.pos.w != 16 || fmt.vel.w != 16)
      throw std::invalid_argument(
          "the paper34 SRAM record (section 6.1: 17 16-bit items) is defined for "
          "fpga.word_bits = 16 and fpga.slots = 6 only, not fpga.word_bits = " +
          std::to_string(w) + " and fpga.slots = " + std::to_string(slots));
    // Items 0-3: x, y, vx, vy; 4-15: fn and fs of slots 0-5; 16: the fixed flag and the id.
    const std::string pos = qformat(fmt.pos) + " d", vel = qformat(fmt.vel) + " d/step";
    add(v_x, "x", 0, 16, true, true,
        "x relative to the column's left boundary, " + pos + " (saturated at the word)");
    add(v_y, "y", 16, 16, true, false, "y relative to mid-height, " + pos);
    add(v_vx, "vx", 32, 16, true, false, "velocity, " + vel);
    add(v_vy, "vy", 48, 16, true, false, "velocity, " + vel);
    for (int s = 0; s < 6; ++s) {
      const std::string n = "slot" + std::to_string(s);
      const int b = 64 + 32 * s, v = v_slot0 + kSlotValues * s;
      add(v + 2, n + ".fn", b, 16, false, false, "normal force of contact " + std::to_string(s) +
                                                     " (>= 0), " + vel + " (not restored)");
      add(v + 3, n + ".fs", b + 16, 16, true, false,
          "shear spring force of contact " + std::to_string(s) + ", " + vel + " (not restored)");
    }
    add(v_type, "type", 256, 1, false, false, "bit 0 of Record::type: fixed particle");
    add(v_id, "id", 257, 15, false, false, "particle reference: the id's low 15 bits (id <= 32767)");
    m_bytes = 34;
    m_max_id = 32767;
    m_max_x = 32767;
  } else {
    if (w < 8 || w > kSlotForceBits || fmt.pos.w != w || fmt.vel.w != w)
      throw std::invalid_argument(
          "the state SRAM record needs fpga.word_bits in 8.." + std::to_string(kSlotForceBits) +
          " (positions and velocities in that word), not " + std::to_string(w));
    if (slots < 1 || slots > kMaxSlots)
      throw std::invalid_argument("the state SRAM record needs fpga.slots in 1.." +
                                  std::to_string(kMaxSlots) + ", not " + std::to_string(slots));
    const std::string pos = qformat(fmt.pos) + " d", vel = qformat(fmt.vel) + " d/step";
    const std::string ws = std::to_string(w);
    int byte = 0;  // next free byte
    // One value in the smallest whole number of bytes that holds it.
    auto value = [&](int v, const std::string& name, int bits, bool is_signed,
                     const std::string& what) {
      add(v, name, 8 * byte, bits, is_signed, false, what);
      byte += (bits + 7) / 8;
    };
    // The identity and the neighbour references: the bytes the largest id needs.
    m_id_bytes = 1;
    while (m_id_bytes < 4 && (max_id >> (8 * m_id_bytes)) != 0) ++m_id_bytes;
    const int idb = 8 * m_id_bytes;
    value(v_id, "id", idb, false, "particle id (Record::id), the bytes the largest id needs");
    // The shared group: the fixed flag, the slot states, then x.
    int bit = 8 * byte;
    add(v_type, "type", bit++, 1, false, false, "bit 0 of Record::type: fixed particle");
    for (int s = 0; s < slots; ++s, bit += 2)
      add(v_slot0 + kSlotValues * s + 1, "slot" + std::to_string(s) + ".state", bit, 2, false,
          false, "contact slot " + std::to_string(s) + ": 0 empty, 1 old, 2 current");
    for (int s = 0; s < slots; ++s) m_puts[m_puts.size() - 1 - static_cast<size_t>(s)].hi = 2;
    // x takes the rest of the group's bytes: at least w + 1 bits (docs/record-layout.md).
    const int x_bits = 8 * ((bit + w + 1 + 7) / 8) - bit;
    add(v_x, "x", bit, x_bits, true, false,
        "x relative to the column's left boundary, " + pos + " with " + std::to_string(x_bits - w) +
            " more integer bits (a stored x can lie beyond the word: docs/record-layout.md)");
    bit += x_bits;
    m_x_bits = x_bits;
    byte = (bit + 7) / 8;
    value(v_y, "y", w, true, "y relative to mid-height, " + pos);
    value(v_theta, "theta", w, true, "angle, binary (2^" + ws + " = one turn)");
    value(v_vx, "vx", w, true, "velocity, " + vel);
    value(v_vy, "vy", w, true, "velocity, " + vel);
    value(v_w, "w", w, true, "angular velocity (omega), " + qformat(fmt.vel) + " rad/step");
    value(v_fx, "fx", w, true, "force sum Fx (velocity increment), " + vel);
    value(v_fy, "fy", w, true, "force sum Fy (velocity increment), " + vel);
    value(v_m, "m", w, true, "moment sum M / R, " + vel);
    for (int s = 0; s < slots; ++s) {
      const std::string n = "slot" + std::to_string(s);
      const int v = v_slot0 + kSlotValues * s;
      value(v, n + ".ref", idb, false, "neighbour's id (the hardware's reference: low 16 bits)");
      value(v + 2, n + ".fn", w - 1, false, "stored normal force (>= 0), " + vel);
      value(v + 3, n + ".fs", w, true, "stored shear spring force, " + vel);
    }
    m_bytes = static_cast<size_t>((byte + 3) / 4 * 4);
    m_max_id = (uint64_t{1} << idb) - 1;
    m_max_x = (int64_t{1} << (m_x_bits - 1)) - 1;
    m_head_bytes = (1 + 2 * slots + m_x_bits) / 8;
    m_word_bytes = (w + 7) / 8;
    m_fn_bytes = (w - 1 + 7) / 8;
  }
  m_words64 = (m_bytes + 7) / 8;
  if (m_words64 + 1 > kBufWords) throw std::logic_error("SramRecord: record larger than its buffer");
  m_shape = shape_of();
}

void SramRecord::gather(const Record& r, int64_t* v) const {
  v[v_id] = r.id;
  v[v_type] = r.type;
  v[v_x] = r.x;
  v[v_y] = r.y;
  v[v_theta] = r.theta;
  v[v_vx] = r.vx;
  v[v_vy] = r.vy;
  v[v_w] = r.w;
  v[v_fx] = r.fx;
  v[v_fy] = r.fy;
  v[v_m] = r.m;
  int64_t* q = v + v_slot0;
  for (int s = 0; s < m_slots; ++s, q += kSlotValues) {
    const Slot& sl = r.slots[static_cast<size_t>(s)];
    q[0] = sl.id;
    q[1] = static_cast<int64_t>(sl.state);
    q[2] = sl.fn;
    q[3] = sl.fs;
  }
}

namespace {
inline void store64(uint8_t* p, uint64_t v) {
  v = to_le(v);
  std::memcpy(p, &v, 8);
}
inline uint64_t load64(const uint8_t* p) {
  uint64_t v;
  std::memcpy(&v, p, 8);
  return to_le(v);
}
inline int64_t sext(uint64_t u, uint64_t sign) {
  return static_cast<int64_t>(u ^ sign) - static_cast<int64_t>(sign);
}
}  // namespace

void SramRecord::pack_state(const Record& r, uint8_t* dst) const {
  const int w = m_w, slots = m_slots;
  const uint64_t wmask = (uint64_t{1} << w) - 1;
  const uint64_t half = uint64_t{1} << (w - 1);  // v + half <= 2 half - 1 for a w-bit value
  uint64_t bad = 0;
  auto word = [&](int32_t v) {
    const uint64_t u = static_cast<uint64_t>(static_cast<int64_t>(v));
    bad |= (u + half) & ~wmask;  // non-zero iff v is outside [-half, half - 1]
    return u & wmask;
  };
  const uint64_t idmask = m_max_id;
  bad |= static_cast<uint64_t>(r.id) & ~idmask;
  store64(dst, static_cast<uint64_t>(r.id));
  // The shared group: the fixed flag, the slot states, x (m_x_bits bits).
  uint64_t h = r.type;
  bad |= h & ~uint64_t{1};
  int b = 1;
  for (int s = 0; s < slots; ++s, b += 2) {
    const uint64_t st = static_cast<uint64_t>(r.slots[static_cast<size_t>(s)].state);
    bad |= st & ~uint64_t{3};
    bad |= (st + 1) & 4;  // 3 is not a state
    h |= st << b;
  }
  {
    const uint64_t u = static_cast<uint64_t>(static_cast<int64_t>(r.x));
    const uint64_t xmask = (uint64_t{1} << m_x_bits) - 1;
    bad |= (u + (xmask >> 1) + 1) & ~xmask;
    h |= (u & xmask) << b;
  }
  store64(dst + m_id_bytes, h);
  uint8_t* o = dst + m_id_bytes + m_head_bytes;
  const int wb = m_word_bytes, fb = m_fn_bytes;
  for (int32_t v : {r.y, r.theta, r.vx, r.vy, r.w, r.fx, r.fy, r.m}) {
    store64(o, word(v));
    o += wb;
  }
  const uint64_t fn_max = half - 1;
  for (int s = 0; s < slots; ++s) {
    const Slot& sl = r.slots[static_cast<size_t>(s)];
    bad |= static_cast<uint64_t>(sl.id) & ~idmask;
    store64(o, sl.id);
    o += m_id_bytes;
    const uint64_t fn = static_cast<uint64_t>(static_cast<int64_t>(sl.fn));
    bad |= static_cast<uint64_t>(fn > fn_max);
    store64(o, fn & fn_max);
    o += fb;
    store64(o, word(sl.fs));
    o += wb;
  }
  if (__builtin_expect(bad != 0, 0)) out_of_range(r);
  // The padding to the 32-bit word: zero (the last store's upper bytes).
}

namespace {

// The state layout's positions at W-bit words, ID-byte ids and S slots, the constructor's
// rules as compile-time constants (shape_of() checks them against the constructor's layout).
template <int W, int ID, int S>
struct StateShape {
  static constexpr int kWordBytes = (W + 7) / 8;
  static constexpr int kFnBytes = (W - 1 + 7) / 8;
  static constexpr int kXBit = 1 + 2 * S;  // x's first bit in the shared group
  static constexpr int kXBits = 8 * ((kXBit + W + 1 + 7) / 8) - kXBit;
  static constexpr int kGroupBytes = (kXBit + kXBits) / 8;
  static constexpr int kWords = ID + kGroupBytes;         // y, the first of the eight words
  static constexpr int kSlots = kWords + 8 * kWordBytes;  // slot 0's reference
  static constexpr int kSlotBytes = ID + kFnBytes + kWordBytes;
  static constexpr int kEnd = kSlots + S * kSlotBytes;    // the padding from here
  static constexpr int kBytes = (kEnd + 3) / 4 * 4;
  static_assert(kGroupBytes <= 8 && kXBits < 32 && ID >= 1 && ID <= 4 && W <= kSlotForceBits,
                "a shape the state layout does not have");
};

// An unsigned integer of 2, 4 or 8 bytes as little-endian bytes and back.
template <class U>
inline U le(U v) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
  if constexpr (sizeof(U) == 2) return __builtin_bswap16(v);
  if constexpr (sizeof(U) == 4) return __builtin_bswap32(v);
  if constexpr (sizeof(U) == 8) return __builtin_bswap64(v);
#endif
  return v;
}
template <int N>
using Uint = std::conditional_t<N == 2, uint16_t, std::conditional_t<N == 4, uint32_t, uint64_t>>;

// N (1..8) little-endian bytes at p, and back, as loads and stores of 1, 2, 4 or 8 bytes (a
// load of a value stored in smaller pieces would wait for them).
template <int N>
inline uint64_t load_le(const uint8_t* p) {
  static_assert(N >= 1 && N <= 8, "1 to 8 bytes");
  if constexpr (N == 1) {
    return p[0];
  } else if constexpr (N == 2 || N == 4 || N == 8) {
    Uint<N> v;
    std::memcpy(&v, p, N);
    return le(v);
  } else {
    constexpr int lo = N > 4 ? 4 : 2;
    return load_le<lo>(p) | load_le<N - lo>(p + lo) << (8 * lo);
  }
}
template <int N>
inline void store_le(uint8_t* p, uint64_t v) {
  static_assert(N >= 1 && N <= 8, "1 to 8 bytes");
  if constexpr (N == 1) {
    p[0] = static_cast<uint8_t>(v);
  } else if constexpr (N == 2 || N == 4 || N == 8) {
    const Uint<N> u = le(static_cast<Uint<N>>(v));
    std::memcpy(p, &u, N);
  } else {
    constexpr int lo = N > 4 ? 4 : 2;
    store_le<lo>(p, v);
    store_le<N - lo>(p + lo, v >> (8 * lo));
  }
}

// The B-bit two's complement value in the low bits of u (the rest zero).
template <int B>
inline int32_t sext_bits(uint64_t u) {
  if constexpr (B == 16) return static_cast<int16_t>(static_cast<uint16_t>(u));
  constexpr int64_t sign = int64_t{1} << (B - 1);
  return static_cast<int32_t>(static_cast<int64_t>(u ^ static_cast<uint64_t>(sign)) - sign);
}

}  // namespace

namespace {
// Slot keeps fn in the low 24 bits of its second 32-bit word and the state in the high 8 (the
// bit-field layout of the x86-64 and AArch64 ABIs; unpack_shape writes that word whole).
bool slot_word_is_fn_then_state() {
  static_assert(sizeof(Slot) == 12 && offsetof(Slot, id) == 0 && offsetof(Slot, fs) == 8,
                "Slot: id, the fn and state word, fs");
  static_assert(offsetof(Record, dist) == offsetof(Record, slots) + kMaxSlots * sizeof(Slot),
                "Record: the distance fields follow the slots");
  const Slot probe(0, SlotState::current, 0x654321, 0);
  uint32_t word[3];
  std::memcpy(word, &probe, sizeof word);
  const Slot none{};
  uint32_t zero[3];
  std::memcpy(zero, &none, sizeof zero);
  return word[1] == (0x654321u | uint32_t{2} << 24) && zero[0] == 0 && zero[1] == 0 && zero[2] == 0;
}
}  // namespace

SramRecord::Shape SramRecord::shape_of() const {
  if (m_layout != RecordLayout::state || m_w != 16 || m_slots != 6) return Shape::none;
  static const bool slot_word = slot_word_is_fn_then_state();
  if (!slot_word) return Shape::none;
  auto same = [&](auto shape) {
    using L = decltype(shape);
    return m_bytes == static_cast<size_t>(L::kBytes) && m_x_bits == L::kXBits &&
           m_head_bytes == L::kGroupBytes && m_word_bytes == L::kWordBytes &&
           m_fn_bytes == L::kFnBytes;
  };
  Shape s = Shape::none;
  bool ok = true;
  switch (m_id_bytes) {
    case 2: s = Shape::w16_id2_s6, ok = same(StateShape<16, 2, 6>{}); break;
    case 3: s = Shape::w16_id3_s6, ok = same(StateShape<16, 3, 6>{}); break;
    case 4: s = Shape::w16_id4_s6, ok = same(StateShape<16, 4, 6>{}); break;
  }
  if (!ok) throw std::logic_error("SramRecord: a compiled shape disagrees with the layout");
  return s;
}

void SramRecord::set_compiled_shapes(bool on) { m_shape = on ? shape_of() : Shape::none; }

// The checks and stores of pack_state, at compile-time positions: exactly bytes() bytes.
template <int W, int ID, int S, bool kClean>
void SramRecord::pack_shape(const Record* rs, size_t n, uint8_t* dst) const {
  using L = StateShape<W, ID, S>;
  constexpr uint32_t wmask = (uint32_t{1} << W) - 1;
  constexpr uint32_t half = uint32_t{1} << (W - 1);
  constexpr uint32_t fn_max = half - 1;
  // A slot's fn and state word (slot_word_is_fn_then_state): fn is in [0, fn_max] iff none
  // of these bits (fn's 24-bit field above fn_max) is set.
  constexpr uint32_t fn_bad = 0x00ffffffu & ~fn_max;
  constexpr uint64_t idmask = (uint64_t{1} << (8 * ID)) - 1;
  constexpr uint32_t xmask = (uint32_t{1} << L::kXBits) - 1;
  // (v + half) & ~wmask, modulo 2^32, is non-zero iff v is outside [-half, half - 1]: the
  // map v -> v + half takes that range, and only it, onto [0, 2 half).
  for (size_t i = 0; i < n; ++i, dst += L::kBytes) {
    const Record& r = rs[i];
    uint64_t bad = r.id & ~idmask;
    uint64_t h = r.type;
    bad |= h & ~uint64_t{1};
    {
      const uint32_t u = static_cast<uint32_t>(r.x);
      bad |= (u + (xmask >> 1) + 1) & ~xmask;
      h |= static_cast<uint64_t>(u & xmask) << L::kXBit;
    }
    uint32_t sw[S][3];  // each slot's id, fn and state, fs
    if constexpr (kClean) {
      // Slot 0 lies in the record's first cache line; the others are read only if one of them
      // is live (a clean record's other slots are zero).
      std::memcpy(sw[0], &r.slots[0], sizeof sw[0]);
      if (r.live >> 1) std::memcpy(sw[1], &r.slots[1], sizeof sw - sizeof sw[0]);
      else std::memset(sw[1], 0, sizeof sw - sizeof sw[0]);
    } else {
      std::memcpy(sw, r.slots.data(), sizeof sw);
    }
    uint32_t sbad = 0;
#pragma GCC unroll 16
    for (int s = 0; s < S; ++s) {
      const uint32_t st = sw[s][1] >> 24;
      sbad |= (st + 1) & ~uint32_t{3};  // 0, 1, 2 are the states
      h |= static_cast<uint64_t>(st) << (1 + 2 * s);
      bad |= sw[s][0] & ~idmask;
      sbad |= sw[s][1] & fn_bad;
      sbad |= (sw[s][2] + half) & ~wmask;
    }
    // The stores in ascending order, each 8-byte store's bytes past its fields overwritten by
    // the next; the last slot's are zero and, by kSlotWord, inside the record (its padding).
    if constexpr (L::kWords <= 8) {
      store_le<8>(dst, (r.id & idmask) | h << (8 * ID));
    } else {
      store_le<ID>(dst, r.id);
      store_le<L::kGroupBytes>(dst + ID, h);
    }
    {
      const uint32_t v[8] = {static_cast<uint32_t>(r.y),  static_cast<uint32_t>(r.theta),
                             static_cast<uint32_t>(r.vx), static_cast<uint32_t>(r.vy),
                             static_cast<uint32_t>(r.w),  static_cast<uint32_t>(r.fx),
                             static_cast<uint32_t>(r.fy), static_cast<uint32_t>(r.m)};
      uint32_t b = 0;
      for (int k = 0; k < 8; ++k) b |= (v[k] + half) & ~wmask;
      bad |= b;
      for (int k = 0; k < 8; ++k)
        store_le<L::kWordBytes>(dst + L::kWords + k * L::kWordBytes, v[k] & wmask);
    }
    constexpr bool kSlotWord = L::kSlotBytes <= 8 && L::kEnd - L::kSlotBytes + 8 <= L::kBytes;
#pragma GCC unroll 16
    for (int s = 0; s < S; ++s) {
      uint8_t* q = dst + L::kSlots + s * L::kSlotBytes;
      if constexpr (kSlotWord) {
        store_le<8>(q, (sw[s][0] & idmask) | static_cast<uint64_t>(sw[s][1] & fn_max) << (8 * ID) |
                           static_cast<uint64_t>(sw[s][2] & wmask) << (8 * (ID + L::kFnBytes)));
      } else {
        store_le<ID>(q, sw[s][0]);
        store_le<L::kFnBytes>(q + ID, sw[s][1] & fn_max);
        store_le<L::kWordBytes>(q + ID + L::kFnBytes, sw[s][2] & wmask);
      }
    }
    if constexpr (L::kBytes > L::kEnd) std::memset(dst + L::kEnd, 0, L::kBytes - L::kEnd);
    if (__builtin_expect((bad | sbad) != 0, 0)) out_of_range(r);
  }
}

template <int W, int ID, int S, bool kOver>
void SramRecord::unpack_shape(const uint8_t* src, size_t n, Record* out, bool clean, OverResult* res) const {
  using L = StateShape<W, ID, S>;
  constexpr uint64_t wmask = (uint64_t{1} << W) - 1;
  constexpr uint64_t fn_max = (uint64_t{1} << (W - 1)) - 1;
  constexpr uint64_t idmask = (uint64_t{1} << (8 * ID)) - 1;
  constexpr uint64_t xmask = (uint64_t{1} << L::kXBits) - 1;
  constexpr bool kSlotWord = L::kSlotBytes <= 8 && L::kEnd - L::kSlotBytes + 8 <= L::kBytes;
  constexpr size_t kAhead = 8;  // records: the cache misses of the engine's copy overlap
  for (size_t i = 0; i < n; ++i, src += L::kBytes) {
    Record& r = out[i];
    if constexpr (kOver) {
      if (i + kAhead < n) {
        __builtin_prefetch(&out[i + kAhead], 1);
        __builtin_prefetch(src + kAhead * L::kBytes);
      }
    }
    uint64_t h;
    uint32_t id;
    if constexpr (L::kWords <= 8) {  // one 8-byte load inside the record
      const uint64_t v = load_le<8>(src);
      id = static_cast<uint32_t>(v & idmask);
      h = v >> (8 * ID);
    } else {
      id = static_cast<uint32_t>(load_le<ID>(src));
      h = load_le<L::kGroupBytes>(src + ID);
    }
    const unsigned old_live = r.live;
    if constexpr (kOver) {
      res->other_ids += id != r.id;
    } else {
      r.id = id;
      r.touch = 0;
    }
    r.type = static_cast<uint16_t>(h & 1);
    r.x = sext_bits<L::kXBits>((h >> L::kXBit) & xmask);
    const uint8_t* o = src + L::kWords;
    auto word = [](const uint8_t* p) { return sext_bits<W>(load_le<L::kWordBytes>(p)); };
    r.y = word(o + 0 * L::kWordBytes);
    r.theta = word(o + 1 * L::kWordBytes);
    r.vx = word(o + 2 * L::kWordBytes);
    r.vy = word(o + 3 * L::kWordBytes);
    r.w = word(o + 4 * L::kWordBytes);
    r.fx = word(o + 5 * L::kWordBytes);
    r.fy = word(o + 6 * L::kWordBytes);
    r.m = word(o + 7 * L::kWordBytes);
    unsigned live = 0;
    // Each slot's three words as Slot holds them: the reference, the fn and state bit-fields as
    // the one word they share (fn in its low 24 bits; shape_of() checks that this is Slot's
    // layout), fs.
    uint32_t sw[S][3];
    uint32_t others = 0;   // any bit of slots 1..S-1
    bool unclean = false;  // an empty slot with a non-zero field
#pragma GCC unroll 16
    for (int s = 0; s < S; ++s) {
      const uint8_t* q = src + L::kSlots + s * L::kSlotBytes;
      const uint64_t st = (h >> (1 + 2 * s)) & 3;
      live |= static_cast<unsigned>(st != 0) << s;
      uint64_t ref, fn, fs;
      if constexpr (kSlotWord) {  // one 8-byte load inside the record
        const uint64_t v = load_le<8>(q);
        ref = v & idmask;
        fn = (v >> (8 * ID)) & fn_max;
        fs = (v >> (8 * (ID + L::kFnBytes))) & wmask;
      } else {
        ref = load_le<ID>(q);
        fn = load_le<L::kFnBytes>(q + ID) & fn_max;
        fs = load_le<L::kWordBytes>(q + ID + L::kFnBytes);
      }
      sw[s][0] = static_cast<uint32_t>(ref);
      sw[s][1] = static_cast<uint32_t>(fn) | static_cast<uint32_t>(st) << 24;
      sw[s][2] = static_cast<uint32_t>(sext_bits<W>(fs));
      if (s > 0) others |= sw[s][0] | sw[s][1] | sw[s][2];
      if constexpr (kOver) unclean |= st == 0 && (ref | fn | fs) != 0;
    }
    std::memcpy(&r.slots[0], sw[0], sizeof sw[0]);
    // Slots 1..S-1 reach into the record's second cache line: over a clean record whose
    // slots there are zero (no live bit), zero slots are not written.
    if (!kOver || !clean || others != 0 || (old_live >> 1) != 0)
      std::memcpy(&r.slots[1], sw[1], sizeof sw - sizeof sw[0]);
    r.live = static_cast<decltype(r.live)>(live);
    if constexpr (kOver) {
      res->unclean |= unclean;
      if (!clean) std::memset(static_cast<void*>(&r.slots[S]), 0, (kMaxSlots - S) * sizeof(Slot));
    } else {
      // The slots past S (Slot{} is all zero bytes: shape_of() checks the layout) and the
      // distance fields, not in the record (fpga.slot_policy = nearest keeps them with the
      // engine's copy), zero, to the record's end. unpack_over keeps them: a clean record's
      // slots past S are zero, and its distance fields are out's.
      std::memset(reinterpret_cast<uint8_t*>(&r.slots[S]), 0,
                  sizeof(Record) - offsetof(Record, slots) - S * sizeof(Slot));
    }
  }
}

template <bool kInside>
void SramRecord::unpack_state(const uint8_t* src, Record& r) const {
  const int w = m_w, slots = m_slots;
  const uint64_t wmask = (uint64_t{1} << w) - 1, half = uint64_t{1} << (w - 1);
  const uint8_t* const last = src + m_bytes - 8;  // the last 8-byte load inside the record
  // 8 bytes from p; past the record's end, the bytes that are inside it (the rest zero).
  auto at = [&](const uint8_t* p) {
    if (kInside) return load64(p);
    const uint8_t* q = p < last ? p : last;
    return load64(q) >> (8 * (p - q));
  };
  const uint64_t idmask = m_max_id;
  r.id = static_cast<uint32_t>(load64(src) & idmask);
  const uint64_t h = at(src + m_id_bytes);
  r.type = static_cast<uint16_t>(h & 1);
  const int xb = 1 + 2 * slots;  // x's first bit in the group
  const uint64_t xmask = (uint64_t{1} << m_x_bits) - 1;
  r.x = static_cast<int32_t>(sext((h >> xb) & xmask, (xmask >> 1) + 1));
  const uint8_t* o = src + m_id_bytes + m_head_bytes;
  const int wb = m_word_bytes, fb = m_fn_bytes;
  auto word = [&]() {
    const int32_t v = static_cast<int32_t>(sext(at(o) & wmask, half));
    o += wb;
    return v;
  };
  r.y = word();
  r.theta = word();
  r.vx = word();
  r.vy = word();
  r.w = word();
  r.fx = word();
  r.fy = word();
  r.m = word();
  unsigned live = 0;
  uint64_t states = h >> 1;
  for (int s = 0; s < slots; ++s, states >>= 2) {
    const uint64_t st = states & 3;
    live |= static_cast<unsigned>(st != 0) << s;
    const uint32_t id = static_cast<uint32_t>(at(o) & idmask);
    o += m_id_bytes;
    const int32_t fn = static_cast<int32_t>(at(o) & (half - 1));
    o += fb;
    const int32_t fs = word();
    r.slots[static_cast<size_t>(s)] = Slot(id, static_cast<SlotState>(st), fn, fs);
  }
  for (int s = slots; s < kMaxSlots; ++s) r.slots[static_cast<size_t>(s)] = Slot{};
  r.live = static_cast<decltype(r.live)>(live);
  r.dist = {};  // not in the record (fpga.slot_policy = nearest keeps them with the engine's copy)
  r.touch = 0;
}

// The 17 16-bit items of the paper34 table, in order.
void SramRecord::pack_paper34(const Record& r, uint8_t* dst) const {
  uint64_t bad = 0;
  auto put = [](uint8_t* p, uint64_t u) {
    p[0] = static_cast<uint8_t>(u);
    p[1] = static_cast<uint8_t>(u >> 8);
  };
  auto item = [&](uint8_t* p, int64_t v) {  // a signed 16-bit item
    const uint64_t u = static_cast<uint64_t>(v);
    bad |= (u + 0x8000) & ~uint64_t{0xffff};
    put(p, u);
  };
  item(dst, std::min<int64_t>(std::max<int64_t>(r.x, -32767), 32767));  // saturates
  item(dst + 2, r.y);
  item(dst + 4, r.vx);
  item(dst + 6, r.vy);
  for (int s = 0; s < 6; ++s) {
    const Slot& sl = r.slots[static_cast<size_t>(s)];
    const uint64_t fn = static_cast<uint64_t>(static_cast<int64_t>(sl.fn));
    bad |= fn & ~uint64_t{0xffff};  // 0..65535
    put(dst + 8 + 4 * s, fn);
    item(dst + 10 + 4 * s, sl.fs);
  }
  bad |= (r.type & ~1u) | (r.id & ~0x7fffu);
  put(dst + 32, (r.type & 1u) | (r.id & 0x7fffu) << 1);
  if (__builtin_expect(bad != 0, 0)) out_of_range(r);
}

void SramRecord::unpack_paper34(const uint8_t* src, Record& r) const {
  auto item = [&](int i) {
    return static_cast<uint16_t>(src[2 * i] | static_cast<unsigned>(src[2 * i + 1]) << 8);
  };
  r = Record{};  // what the layout cannot carry: zero, the slots empty
  r.x = static_cast<int16_t>(item(0));
  r.y = static_cast<int16_t>(item(1));
  r.vx = static_cast<int16_t>(item(2));
  r.vy = static_cast<int16_t>(item(3));
  const uint16_t last = item(16);
  r.type = static_cast<uint16_t>(last & 1u);
  r.id = last >> 1;
}

// This layout's compiled shape on n records; false if it has none.
bool SramRecord::pack_compiled(const Record* r, size_t n, uint8_t* dst, bool clean) const {
  switch (m_shape) {
    case Shape::w16_id2_s6: clean ? pack_shape<16, 2, 6, true>(r, n, dst) : pack_shape<16, 2, 6, false>(r, n, dst); return true;
    case Shape::w16_id3_s6: clean ? pack_shape<16, 3, 6, true>(r, n, dst) : pack_shape<16, 3, 6, false>(r, n, dst); return true;
    case Shape::w16_id4_s6: clean ? pack_shape<16, 4, 6, true>(r, n, dst) : pack_shape<16, 4, 6, false>(r, n, dst); return true;
    case Shape::none: break;
  }
  return false;
}

bool SramRecord::unpack_compiled(const uint8_t* src, size_t n, Record* out) const {
  switch (m_shape) {
    case Shape::w16_id2_s6: unpack_shape<16, 2, 6, false>(src, n, out); return true;
    case Shape::w16_id3_s6: unpack_shape<16, 3, 6, false>(src, n, out); return true;
    case Shape::w16_id4_s6: unpack_shape<16, 4, 6, false>(src, n, out); return true;
    case Shape::none: break;
  }
  return false;
}

bool SramRecord::unpack_over_compiled(const uint8_t* src, size_t n, Record* out, bool clean, OverResult& res) const {
  switch (m_shape) {
    case Shape::w16_id2_s6: unpack_shape<16, 2, 6, true>(src, n, out, clean, &res); return true;
    case Shape::w16_id3_s6: unpack_shape<16, 3, 6, true>(src, n, out, clean, &res); return true;
    case Shape::w16_id4_s6: unpack_shape<16, 4, 6, true>(src, n, out, clean, &res); return true;
    case Shape::none: break;
  }
  return false;
}

void SramRecord::pack(const Record& r, uint8_t* dst) const {
  if (m_layout == RecordLayout::paper34) return pack_paper34(r, dst);
  if (pack_compiled(&r, 1, dst)) return;
  uint8_t buf[8 * kBufWords + 8];
  pack_state(r, buf);
  std::memcpy(dst, buf, m_bytes);
}

void SramRecord::read_values(const uint8_t* src, int64_t* v) const {
  uint64_t buf[kBufWords];
  buf[m_words64 - 1] = 0;  // the bytes past bytes() in the last word
  buf[m_words64] = 0;
  std::memcpy(buf, src, m_bytes);
  for (size_t i = 0; i < m_words64; ++i) buf[i] = to_le(buf[i]);
  for (int i = 0; i < v_slot0 + kSlotValues * m_slots; ++i) v[i] = 0;
  for (const Put& p : m_puts) {
    const uint64_t u =
        ((buf[p.word] >> p.shift) | ((buf[p.word + 1] << 1) << (63 - p.shift))) & p.mask;
    v[p.value] = static_cast<int64_t>(u ^ p.sign) - static_cast<int64_t>(p.sign);
  }
}

void SramRecord::unpack(const uint8_t* src, Record& r) const {
  if (unpack_compiled(src, 1, &r)) return;
  if (m_layout == RecordLayout::state) return unpack_state<false>(src, r);
  unpack_paper34(src, r);
}

void SramRecord::pack_column(const Record* r, size_t n, uint8_t* dst) const {
  if (n == 0 || pack_compiled(r, n, dst)) return;
  if (m_layout == RecordLayout::state) {
    // Straight into dst, each record's stores spilling into the next one's bytes (which it
    // then overwrites); the last through pack's buffer.
    for (size_t i = 0; i + 1 < n; ++i, dst += m_bytes) pack_state(r[i], dst);
    pack(r[n - 1], dst);
    return;
  }
  for (size_t i = 0; i < n; ++i, dst += m_bytes) pack(r[i], dst);
}

bool SramRecord::clean_record(const Record& r, bool keep_distances) {
  for (size_t s = 0; s < r.slots.size(); ++s)
    if (!(r.live >> s & 1u) && !r.slots[s].zero()) return false;
  return keep_distances || r.no_distances();
}

void SramRecord::pack_column(const Record* r, size_t n, uint8_t* dst, bool clean) const {
  if (n == 0 || pack_compiled(r, n, dst, clean)) return;
  pack_column(r, n, dst);
}

SramRecord::OverResult SramRecord::unpack_over(const uint8_t* src, size_t n, Record* out, bool clean) const {
  OverResult res;
  if (n == 0 || unpack_over_compiled(src, n, out, clean, res)) return res;
  for (size_t i = 0; i < n; ++i, src += m_bytes) {
    Record t;
    unpack(src, t);
    Record& r = out[i];
    res.other_ids += t.id != r.id;
    t.id = r.id;
    t.dist = r.dist;
    t.touch = r.touch;
    res.unclean |= !clean_record(t, true);
    r = t;
  }
  return res;
}

void SramRecord::unpack_column(const uint8_t* src, size_t n, std::vector<Record>& out) const {
  out.resize(n);
  if (n == 0 || unpack_compiled(src, n, out.data())) return;
  if (m_layout == RecordLayout::state) {
    // Straight from src, each record's last loads reaching into the next one's bytes.
    for (size_t i = 0; i + 1 < n; ++i, src += m_bytes) unpack_state<true>(src, out[i]);
    unpack_state<false>(src, out[n - 1]);
    return;
  }
  for (size_t i = 0; i < n; ++i, src += m_bytes) unpack(src, out[i]);
}

void SramRecord::out_of_range(const Record& r) const {
  int64_t v[kValues];
  gather(r, v);
  for (size_t i = 0; i < m_puts.size(); ++i) {
    const Put& p = m_puts[i];
    const int64_t x = v[p.value];
    if (!p.clamp && (x < p.lo || x > p.hi))
      throw std::out_of_range(layout_name(m_layout, m_w, m_slots) + ": particle " +
                              std::to_string(r.id) + ": " + m_fields[i].name + " = " +
                              std::to_string(x) + " does not fit the " +
                              std::to_string(m_fields[i].bits) + "-bit field [" +
                              std::to_string(p.lo) + ", " + std::to_string(p.hi) + "]");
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
  for (int i = 0; i < v_slot0; ++i) {
    if (!has[static_cast<size_t>(i)]) continue;
    o << (first ? "" : " ") << kNames[i] << "=" << v[i];
    first = false;
  }
  static const char* const kSlotNames[] = {"ref", "state", "fn", "fs"};
  for (int s = 0; s < m_slots; ++s) {
    const int b = v_slot0 + kSlotValues * s;
    o << " slot" << s << "=";
    if (has[static_cast<size_t>(b + 1)] && v[b] == 0 && v[b + 1] == 0 && v[b + 2] == 0 &&
        v[b + 3] == 0) {
      o << "empty";
      continue;
    }
    bool f = true;
    for (int j = 0; j < kSlotValues; ++j) {
      if (!has[static_cast<size_t>(b + j)]) continue;
      o << (f ? "" : ",") << kSlotNames[j] << ":";
      if (j == 1) o << state_name(v[b + j]);
      else o << v[b + j];
      f = false;
    }
  }
  return o.str();
}

std::vector<std::string> SramRecord::lost_fields() const {
  if (m_layout == RecordLayout::state) return {};
  return {"theta", "w", "fx", "fy", "m", "slots.id", "slots.state", "slots.fn", "slots.fs"};
}

}  // namespace demvp::hw

namespace demvp::hw {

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
    << " 32-bit SRAM words.";
  const std::vector<std::string> lost = L.lost_fields();
  if (!lost.empty()) {
    o << " Not carried (unpack returns them as zero, the slots empty):";
    for (size_t i = 0; i < lost.size(); ++i) o << (i ? ", `" : " `") << lost[i] << "`";
    o << "; ids up to " << L.max_id() << ".";
  }
  o << "\n";
  return o.str();
}

std::string markdown_tables(const Formats& fmt, int slots) {
  std::ostringstream o;
  o << "### state (" << fmt.w << "-bit words, " << slots << " slots)\n\n"
    << markdown_table(SramRecord(RecordLayout::state, fmt, slots));
  if (fmt.w == 16 && slots == 6)
    o << "\n### paper34\n\n" << markdown_table(SramRecord(RecordLayout::paper34, fmt, slots));
  o << "\n### Bytes per particle of the state layout\n\n| fpga.word_bits |";
  for (int s = 1; s <= kMaxSlots; ++s) o << " " << s << (s > 1 ? " slots" : " slot") << " |";
  o << "\n|---:|";
  for (int s = 1; s <= kMaxSlots; ++s) o << "---:|";
  o << "\n";
  for (int w = 8; w <= kSlotForceBits; ++w) {
    Formats f = fmt;
    f.w = w;
    f.pos = {w, std::min(fmt.pos.f, w - 1)};
    f.vel = {w, std::min(fmt.vel.f, w + 8)};
    f.nrm = {w, w - 2};
    o << "| " << w << " |";
    for (int s = 1; s <= kMaxSlots; ++s) o << " " << SramRecord(RecordLayout::state, f, s).bytes() << " |";
    o << "\n";
  }
  return o.str();
}

}  // namespace demvp::hw
