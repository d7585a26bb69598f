// Shared parts of the RTL equivalence harnesses (rtl/harness/test_*.cpp): the operand source
// (a fixed-seed generator, deterministic), the clocking of a Verilated unit, and the report.
// Each harness feeds operand sets as fast as the unit takes them, keeps the model's results in a
// queue and compares every output word and saturation count of the RTL with them when the
// unit's out_valid rises; the first difference ends the run with the operands printed (exit 1).
#pragma once

#include <algorithm>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

namespace demvp::rtl {

class Operands {
 public:
  explicit Operands(uint64_t seed) : m_rng(seed) {}
  uint64_t bits() { return m_rng(); }
  // A uniform signed value of w bits (two's complement, -2^(w-1) included).
  int64_t any(int w) {
    const uint64_t u = m_rng() & ((w >= 64) ? ~uint64_t{0} : ((uint64_t{1} << w) - 1));
    return w >= 64 ? static_cast<int64_t>(u) : sign_extend(u, w);
  }
  // Uniform in [lo, hi].
  int64_t in(int64_t lo, int64_t hi) {
    return lo + static_cast<int64_t>(m_rng() % static_cast<uint64_t>(hi - lo + 1));
  }
  // A w-bit value that is often an extreme: 0, +-1, the symmetric limits, -2^(w-1), or a
  // uniform one otherwise (one in four).
  int64_t edgy(int w) {
    const int64_t hi = (int64_t{1} << (w - 1)) - 1;
    switch (m_rng() % 12) {
      case 0: return 0;
      case 1: return 1;
      case 2: return -1;
      case 3: return hi;
      case 4: return -hi;
      case 5: return -hi - 1;
      case 6: return hi - 1;
      case 7: return in(-8, 8);
      case 8: return (m_rng() & 1) ? (hi >> 1) : -(hi >> 1);
      default: return any(w);
    }
  }
  static int64_t sign_extend(uint64_t u, int w) {
    const uint64_t m = uint64_t{1} << (w - 1);
    u &= (m << 1) - 1;
    return static_cast<int64_t>((u ^ m) - m);
  }

 private:
  std::mt19937_64 m_rng;
};

// Drives one clock of a Verilated module with a `clk` input.
template <class V>
inline void clock(V& top) {
  top.clk = 0;
  top.eval();
  top.clk = 1;
  top.eval();
}

// Reads a signed value of w bits from a Verilated port (an unsigned word).
inline int64_t port_signed(uint64_t u, int w) { return Operands::sign_extend(u, w); }

// A signed value as a Verilated port of w <= 32 bits takes it: its low w bits.
inline uint32_t word(int64_t v, int w) {
  return static_cast<uint32_t>(static_cast<uint64_t>(v) & ((uint64_t{1} << w) - 1));
}

// The range of a measured count of clocks (a latency, an initiation interval): "6" when every
// sample was 6, "6..7" otherwise, "none" without samples.
struct Span {
  uint64_t lo = 0, hi = 0, n = 0;
  void add(uint64_t v) {
    lo = n ? std::min(lo, v) : v;
    hi = n ? std::max(hi, v) : v;
    ++n;
  }
  bool fixed() const { return n > 0 && lo == hi; }
  std::string str() const {
    if (n == 0) return "none";
    return lo == hi ? std::to_string(lo) : std::to_string(lo) + ".." + std::to_string(hi);
  }
};

// The iterations to run: argv[2] if given, else n.
inline uint64_t count_arg(int argc, char** argv, uint64_t n) {
  return argc > 2 ? std::strtoull(argv[2], nullptr, 10) : n;
}

}  // namespace demvp::rtl
