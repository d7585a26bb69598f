// Bit-exactness of demvp::fx (sc_models/datapath/fixed.hpp) against SystemC's fixed-point types.
//
// For every operation and every rounding mode, random operands (fixed-seed std::mt19937_64) in
// run-time formats are built as sc_fix values of the operand's format, the exact result is formed
// by sc_fxval arithmetic (exact for +, -, *: max_wl 1024 bits; see DivIsExactEnough for /), cast
// into sc_fix(w, w - f, q_mode, SC_SAT_SYM) and its raw integer compared with ours. The
// saturation counter must step exactly when SystemC's saturated value differs from the same
// quantisation into a format with the same LSB and 160 integer bits (never overflows), which
// must in turn agree with SystemC's own overflow_flag(). Uses data types only: no elaboration.
// See docs/fixed-point-verification.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <systemc>
#include <vector>

#include "datapath/fixed.hpp"

// libsystemc provides main() calling sc_main(); gtest_main provides the main() actually used.
// Defined only so that the link succeeds whichever way the linker resolves it.
int sc_main(int, char*[]) { return 0; }

namespace {

using demvp::fx::Format;
using demvp::fx::Kcm;
using demvp::fx::Round;
namespace fx = demvp::fx;
using sc_dt::sc_fix;
using sc_dt::sc_fxval;

constexpr Round kModes[] = {Round::trn, Round::trn_zero, Round::rnd, Round::rnd_inf,
                            Round::rnd_conv};
constexpr int kNumModes = 5;
constexpr uint64_t kPerOperation = 1'000'000;  // operand sets per operation (all modes together)
constexpr int kWideIwl = 160;                  // integer bits of the "never overflows" reference
constexpr uint64_t kSeed = 0x5eed'f1ed'0001'2025ULL;

const char* name(Round r) {
  switch (r) {
    case Round::trn:
      return "trn";
    case Round::trn_zero:
      return "trn_zero";
    case Round::rnd:
      return "rnd";
    case Round::rnd_inf:
      return "rnd_inf";
    case Round::rnd_conv:
      return "rnd_conv";
  }
  return "?";
}

sc_dt::sc_q_mode to_sc(Round r) {
  switch (r) {
    case Round::trn:
      return sc_dt::SC_TRN;
    case Round::trn_zero:
      return sc_dt::SC_TRN_ZERO;
    case Round::rnd:
      return sc_dt::SC_RND;
    case Round::rnd_inf:
      return sc_dt::SC_RND_INF;
    case Round::rnd_conv:
      return sc_dt::SC_RND_CONV;
  }
  return sc_dt::SC_TRN;
}

const sc_dt::sc_fxcast_switch kCastOn(sc_dt::SC_ON);

// raw * 2^-f, exactly.
sc_fxval exact(int64_t raw, int f) {
  const sc_fxval v(raw);
  return f >= 0 ? (v >> f) : (v << -f);
}

// The raw integer of x: its low 64 bits (bit 0 = LSB of its format), sign-extended from the word
// length when that is shorter. Exact whenever the raw value fits an int64. (Not via
// (x << f).to_int64(): in the installed SystemC that returns 0 once |value| >= 2^32.)
int64_t raw_of(const sc_dt::sc_fxnum& x) {
  const int hi = x.wl() < 64 ? x.wl() - 1 : 63;
  const uint64_t bits = static_cast<uint64_t>(x.range(hi, 0).to_int64());
  const int s = 63 - hi;
  return static_cast<int64_t>(bits << s) >> s;
}

// raw as an sc_fix of format fmt (raw must fit fmt.w bits, two's complement).
sc_fix operand(int64_t raw, const Format& fmt) {
  sc_fix x(fmt.w, fmt.w - fmt.f, sc_dt::SC_TRN, sc_dt::SC_WRAP, kCastOn);
  x = exact(raw, fmt.f);
  return x;
}

struct Ref {
  int64_t raw;
  bool sat;            // SystemC's SC_SAT_SYM value differs from the unsaturated quantisation
  bool overflow_flag;  // SystemC's own flag, must agree with sat
};

// SystemC's result of casting the exact value v into fmt with mode and SC_SAT_SYM.
Ref reference(const sc_fxval& v, const Format& to, Round mode, int wide_iwl = kWideIwl) {
  sc_fix t(to.w, to.w - to.f, to_sc(mode), sc_dt::SC_SAT_SYM, kCastOn);
  t = v;
  sc_fix u(wide_iwl + to.f, wide_iwl, to_sc(mode), sc_dt::SC_WRAP, kCastOn);
  u = v;
  return Ref{raw_of(t), t != u, t.overflow_flag()};
}

// Collects mismatches; reports the first few with their operands, and the totals.
class Checker {
 public:
  explicit Checker(const char* op) : op_(op) {}
  template <class Ctx>
  void check(int64_t ours, uint64_t sat_delta, const Ref& ref, Ctx&& ctx, Round mode) {
    ++count_;
    ++per_mode_[static_cast<int>(mode)];
    if (ref.sat) ++saturated_;
    const bool ok =
        ours == ref.raw && sat_delta == (ref.sat ? 1u : 0u) && ref.sat == ref.overflow_flag;
    if (!ok)
      fail(ctx() + " ours=" + std::to_string(ours) + " sc=" + std::to_string(ref.raw) +
           " sat_delta=" + std::to_string(sat_delta) + " sc_sat=" + std::to_string(ref.sat) +
           " sc_oflag=" + std::to_string(ref.overflow_flag));
  }
  void fail(const std::string& msg) {
    if (failures_++ < 20) ADD_FAILURE() << op_ << ": " << msg;
  }
  void tie(Round mode, bool negative) {
    ++ties_[static_cast<int>(mode)];
    if (negative) ++neg_ties_[static_cast<int>(mode)];
  }
  uint64_t count() const { return count_; }
  void finish(uint64_t min_count, bool modes = true, bool saturates = true) {
    EXPECT_EQ(failures_, 0u) << op_ << ": mismatches out of " << count_;
    EXPECT_GE(count_, min_count) << op_;
    if (saturates) {
      EXPECT_GT(saturated_, count_ / 1000) << op_ << ": too few saturating cases";
    }
    std::ostringstream os;
    os << op_ << ": " << count_ << " compared, " << saturated_ << " saturated";
    if (modes) {
      os << "; per mode (cases/exact ties):";
      for (int m = 0; m < kNumModes; ++m) {
        os << ' ' << name(kModes[m]) << '=' << per_mode_[m] << '/' << ties_[m] << '('
           << neg_ties_[m] << " neg)";
        EXPECT_GE(per_mode_[m], min_count / kNumModes) << op_ << ' ' << name(kModes[m]);
        EXPECT_GT(ties_[m], per_mode_[m] / 100)
            << op_ << ' ' << name(kModes[m]) << ": too few exact ties";
        EXPECT_GT(neg_ties_[m], ties_[m] / 4)
            << op_ << ' ' << name(kModes[m]) << ": too few negative ties";
      }
    }
    std::printf("[   INFO   ] %s\n", os.str().c_str());
  }

 private:
  const char* op_;
  uint64_t count_ = 0, saturated_ = 0, failures_ = 0;
  uint64_t per_mode_[kNumModes] = {}, ties_[kNumModes] = {}, neg_ties_[kNumModes] = {};
};

// Random source of formats and operands, biased to the corners.
class Gen {
 public:
  explicit Gen(uint64_t salt) : rng_(kSeed ^ salt) {}
  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  int64_t uniform64(int64_t lo, int64_t hi) {
    return std::uniform_int_distribution<int64_t>(lo, hi)(rng_);
  }
  bool chance(int percent) { return uniform(0, 99) < percent; }
  uint64_t bits() { return rng_(); }

  int width() {
    static constexpr int kWidths[] = {12, 16, 20, 24, 12, 16, 20, 24, 2, 8, 10, 18};
    return kWidths[uniform(0, 11)];
  }
  // Fraction bits below (including negative), equal to and above the word length.
  int frac(int w) {
    const int k = uniform(0, 9);
    if (k == 0) return w;
    if (k == 1) return uniform(w + 1, w + 8);
    if (k == 2) return uniform(-4, -1);
    return uniform(0, w - 1);
  }
  Format format() {
    Format f;
    f.w = width();
    f.f = frac(f.w);
    return f;
  }
  Format format_with_f(int f) {
    Format r;
    r.w = width();
    r.f = f;
    return r;
  }
  // A raw value of fmt (any two's complement pattern of w bits), corners often.
  int64_t raw(const Format& fmt) {
    const int64_t max = fmt.max_raw();
    switch (uniform(0, 19)) {
      case 0:
        return max;
      case 1:
        return -max;
      case 2:
        return -max - 1;  // the two's complement minimum, outside the symmetric range
      case 3:
        return uniform64(std::max<int64_t>(-3, -max - 1), std::min<int64_t>(3, max));
      case 4:
        return max - uniform64(0, std::min<int64_t>(3, 2 * max));
      case 5:
        return -max + uniform64(0, std::min<int64_t>(3, 2 * max));
      case 6:
        return (chance(50) ? 1 : -1) * (int64_t{1} << uniform(0, fmt.w - 2));
      default:
        return uniform64(-max - 1, max);
    }
  }
  // A signed value of 1 to 62 significant bits.
  int64_t wide_raw() {
    const int b = uniform(1, 62);
    const int64_t m = (int64_t{1} << (b - 1)) - 1;
    return uniform64(-m - 1, m);
  }
  Round mode(uint64_t i) { return kModes[i % kNumModes]; }
  std::mt19937_64& rng() { return rng_; }

 private:
  std::mt19937_64 rng_;
};

std::mt19937_64& g_rng(Gen& g) { return g.rng(); }

// Shift of the exact result's LSB to the target's: chosen small often so that ties (.5 LSB)
// and every remainder are frequent, sometimes wide.
int pick_shift(Gen& g) {
  const int k = g.uniform(0, 9);
  if (k < 5) return g.uniform(1, 3);
  if (k < 7) return g.uniform(-3, 0);
  return g.uniform(4, 24);
}

// Whether the exact raw value v (with `shift` more fraction bits than the target) is a tie.
bool is_tie(__int128 v, int shift) {
  if (shift <= 0 || shift > 120) return false;
  const __int128 m = (__int128{1} << shift) - 1;
  return (v & m) == (__int128{1} << (shift - 1));
}

std::string fmt_str(const Format& f) {
  return "{" + std::to_string(f.w) + "," + std::to_string(f.f) + "}";
}

// ------------------------------------------------------------------------------------------------

TEST(FixedVsScFixed, QuantiseAndRequantise) {
  Gen g(1);
  Checker chk("quantise");
  Checker chk_rq("requantise");
  for (uint64_t i = 0; chk.count() < kPerOperation; ++i) {
    const Round mode = g.mode(i);
    int64_t v;
    int from_f;
    Format to;
    if (g.chance(40)) {
      // Directed: k * 2^s + r with r at the tie, next to it, zero or all ones, and k at the
      // boundary of the target format (so that rounding up crosses the saturation limit).
      to = g.format();
      const int s = g.uniform(1, 12);
      from_f = to.f + s;
      const int64_t max = to.max_raw();
      const int64_t ks[] = {
          0,       1,        -1,      2,        -2,       max,     -max,
          max - 1, -max + 1, max + 1, -max - 1, -max - 2, max + 2, g.uniform64(-max, max)};
      const int64_t k = ks[g.uniform(0, 13)];
      const int64_t half = int64_t{1} << (s - 1), one = int64_t{1} << s;
      const int64_t rs[] = {0, half, half - 1, half + 1, one - 1, 1, g.uniform64(0, one - 1)};
      v = k * one + rs[g.uniform(0, 6)];
    } else {
      v = g.wide_raw();
      from_f = g.uniform(-8, 70);
      to = g.chance(50) ? g.format() : g.format_with_f(from_f - pick_shift(g));
    }
    const int shift = from_f - to.f;
    uint64_t sat = 0;
    const int64_t ours = fx::quantise(v, from_f, to, mode, sat);
    const sc_fxval x = exact(v, from_f);
    const Ref ref = reference(x, to, mode);
    const auto ctx = [&] {
      return "v=" + std::to_string(v) + " from_f=" + std::to_string(from_f) + " to=" + fmt_str(to) +
             " mode=" + name(mode);
    };
    chk.check(ours, sat, ref, ctx, mode);
    if (is_tie(v, shift)) chk.tie(mode, v < 0);
    // requantise alone (no saturation) against the never-overflowing wide format; only where
    // its result is an int64 (shift >= 0, or zeros appended without overflow).
    if (shift >= 0 || (shift > -62 && std::abs(v) < (int64_t{1} << (62 + shift)))) {
      sc_fix u(kWideIwl + to.f, kWideIwl, to_sc(mode), sc_dt::SC_WRAP, kCastOn);
      u = x;
      const int64_t rq = fx::requantise(v, shift, mode);
      chk_rq.check(rq, 0, Ref{raw_of(u), false, false}, ctx, mode);
      if (is_tie(v, shift)) chk_rq.tie(mode, v < 0);
    }
    // saturate() alone, on the unsaturated value.
    uint64_t sat2 = 0;
    const int64_t rq = shift >= 0 ? fx::requantise(v, shift, mode) : 0;
    if (shift >= 0 && fx::saturate(rq, to, sat2) != ours) chk.fail("saturate: " + ctx());
  }
  chk.finish(kPerOperation);
  chk_rq.finish(kPerOperation / 2, true, false);
}

// Bit length of |v| (0 for 0).
int bitlen(__int128 v) {
  if (v < 0) v = -v;
  int n = 0;
  while (v != 0) {
    ++n;
    v >>= 1;
  }
  return n;
}

// A target value at the saturation boundary: R * 2^s + r, R in {±max, ±(max+1), ...}, r at or
// next to the tie; returned as a raw value with to.f + s fraction bits.
int64_t boundary_target(Gen& g, const Format& to, int s) {
  const int64_t max = to.max_raw();
  const int64_t rs[] = {max, max + 1, max - 1, -max, -max - 1, -max + 1, -max - 2, 0, 1, -1};
  const int64_t R = rs[g.uniform(0, 9)];
  if (s == 0) return R;
  const int64_t half = int64_t{1} << (s - 1), one = int64_t{1} << s;
  const int64_t offs[] = {0, half, half - 1, half + 1, one - 1, 1};
  return R * one + offs[g.uniform(0, 5)];
}

enum class Bin { add, sub, mul, div };

const char* name(Bin op) {
  switch (op) {
    case Bin::add:
      return "add";
    case Bin::sub:
      return "sub";
    case Bin::mul:
      return "mul";
    case Bin::div:
      return "div";
  }
  return "?";
}

bool fits(int64_t v, int w) {
  const int64_t lim = int64_t{1} << (w - 1);
  return v >= -lim && v < lim;
}

// Whether a / b, as a raw value with s = fb - fa + to_f fraction bits... is exactly .5 LSB off
// an integer (the same rational arithmetic as a reference, in __int128).
bool div_is_tie(int64_t a, int fa, int64_t b, int fb, int to_f) {
  const int s = fb - fa + to_f;
  __int128 n = a, den = b;
  if (s >= 0)
    n *= __int128{1} << s;
  else
    den *= __int128{1} << -s;  // not <<: n, den may be < 0
  if (den < 0) {
    n = -n;
    den = -den;
  }
  __int128 rem = n % den;
  if (rem < 0) rem += den;
  return 2 * rem == den;
}

void run_binary(Bin op, uint64_t salt) {
  Gen g(salt);
  Checker chk(name(op));
  uint64_t directed = 0;
  for (uint64_t i = 0; chk.count() < kPerOperation; ++i) {
    const Round mode = g.mode(i);
    Format fa, fb, to;
    int64_t a, b;
    if (g.chance(15)) {
      // Directed: a result exactly at (or .5 LSB / 1 LSB next to) the saturation boundary.
      ++directed;
      to = g.format();
      const int s = g.uniform(0, 4);
      const int64_t T = boundary_target(g, to, s);  // raw with to.f + s fraction bits
      fa.w = to.w + s + 3;
      if (op == Bin::add || op == Bin::sub) {
        fa.f = to.f + s;
        fb = g.format();
        if (fb.f > fa.f) fb.f = fa.f;
        b = g.uniform64(std::max<int64_t>(-3, -fb.max_raw() - 1),
                        std::min<int64_t>(3, fb.max_raw()));
        const int d = fa.f - fb.f;
        a = d < 40 ? (op == Bin::add ? T - b * (int64_t{1} << d) : T + b * (int64_t{1} << d)) : T;
        if (d >= 40 || !fits(a, fa.w)) {
          b = 0;
          a = T;
        }
      } else {
        fb.w = g.width();
        fb.f = g.uniform(-4, 12);
        b = g.chance(50) ? 1 : -1;
        a = b * T;  // a * b = T, and a / b = T
        fa.f = op == Bin::mul ? to.f + s - fb.f : fb.f + to.f + s;
      }
    } else {
      fa = g.format();
      fb = g.format();
      a = g.raw(fa);
      b = g.raw(fb);
      if (op == Bin::div) {
        if (g.chance(30)) b = (g.chance(50) ? 1 : -1) * (int64_t{1} << g.uniform(0, fb.w - 2));
        while (b == 0) b = g.raw(fb);
      }
      to.w = g.width();
      const int exact_f = op == Bin::mul ? fa.f + fb.f : std::max(fa.f, fb.f);
      const int k = g.uniform(0, 3);
      if (k == 0) {
        to.f = g.frac(to.w);
      } else if (op != Bin::div && k < 3) {
        to.f = exact_f - pick_shift(g);
      } else {
        // Result magnitude near the top of the target word: saturating about half the time.
        const int mag = op == Bin::add || op == Bin::sub ? std::max(fa.w - fa.f, fb.w - fb.f)
                        : op == Bin::mul                 ? fa.w + fb.w - 1 - fa.f - fb.f
                                                         : bitlen(a) - bitlen(b) - fa.f + fb.f;
        to.f = to.w - 1 - mag + g.uniform(-3, 3);
      }
    }
    uint64_t sat = 0;
    int64_t ours = 0;
    switch (op) {
      case Bin::add:
        ours = fx::add(a, fa.f, b, fb.f, to, mode, sat);
        break;
      case Bin::sub:
        ours = fx::sub(a, fa.f, b, fb.f, to, mode, sat);
        break;
      case Bin::mul:
        ours = fx::mul(a, fa.f, b, fb.f, to, mode, sat);
        break;
      case Bin::div:
        ours = fx::div(a, fa.f, b, fb.f, to, mode, sat);
        break;
    }
    const sc_fix A = operand(a, fa), B = operand(b, fb);
    const auto ctx = [&] {
      return "a=" + std::to_string(a) + fmt_str(fa) + " b=" + std::to_string(b) + fmt_str(fb) +
             " to=" + fmt_str(to) + " mode=" + name(mode);
    };
    if (raw_of(A) != a || raw_of(B) != b) chk.fail("operand round trip: " + ctx());
    sc_fxval x;
    switch (op) {
      case Bin::add:
        x = A + B;
        break;
      case Bin::sub:
        x = A - B;
        break;
      case Bin::mul:
        x = A * B;
        break;
      case Bin::div:
        // sc_fxval division keeps SC_DEFAULT_DIV_WL_ (64) significant quotient bits; exact
        // rounding needs the target's w + 1 bits plus the divisor's length (see the doc).
        if (to.w + bitlen(b) + 2 > sc_dt::SC_DEFAULT_DIV_WL_)
          chk.fail("div_wl too short: " + ctx());
        x = A / B;
        break;
    }
    chk.check(ours, sat, reference(x, to, mode), ctx, mode);
    if (op == Bin::div) {
      if (div_is_tie(a, fa.f, b, fb.f, to.f)) chk.tie(mode, (a < 0) != (b < 0));
    } else {
      const int ef = op == Bin::mul ? fa.f + fb.f : std::max(fa.f, fb.f);
      const __int128 v = op == Bin::mul   ? __int128{a} * b
                         : op == Bin::add ? __int128{a} * (__int128{1} << (ef - fa.f)) +
                                                __int128{b} * (__int128{1} << (ef - fb.f))
                                          : __int128{a} * (__int128{1} << (ef - fa.f)) -
                                                __int128{b} * (__int128{1} << (ef - fb.f));
      if (is_tie(v, ef - to.f)) chk.tie(mode, v < 0);
    }
  }
  chk.finish(kPerOperation);
  EXPECT_GT(directed, kPerOperation / 10);
}

TEST(FixedVsScFixed, Add) { run_binary(Bin::add, 2); }
TEST(FixedVsScFixed, Sub) { run_binary(Bin::sub, 3); }
TEST(FixedVsScFixed, Mul) { run_binary(Bin::mul, 4); }
TEST(FixedVsScFixed, Div) { run_binary(Bin::div, 5); }

// Shifts far beyond the int64 range (|shift| up to 130) against SystemC.
TEST(FixedVsScFixed, QuantiseExtremeShifts) {
  Gen g(6);
  Checker chk("quantise(extreme shifts)");
  const int64_t kMin = std::numeric_limits<int64_t>::min(),
                kMax = std::numeric_limits<int64_t>::max();
  for (uint64_t i = 0; i < 200'000; ++i) {
    const Round mode = g.mode(i);
    const int64_t vs[] = {0,
                          1,
                          -1,
                          kMin,
                          kMax,
                          kMin + 1,
                          int64_t{1} << 62,
                          -(int64_t{1} << 62),
                          g.wide_raw(),
                          g.wide_raw()};
    const int64_t v = vs[g.uniform(0, 9)];
    const int from_f = g.uniform(-8, 8);
    Format to;
    to.w = g.width();
    to.f = from_f - g.uniform(-130, 130);
    uint64_t sat = 0;
    const int64_t ours = fx::quantise(v, from_f, to, mode, sat);
    const auto ctx = [&] {
      return "v=" + std::to_string(v) + " from_f=" + std::to_string(from_f) + " to=" + fmt_str(to) +
             " mode=" + name(mode);
    };
    chk.check(ours, sat, reference(exact(v, from_f), to, mode, 200), ctx, mode);
    if (is_tie(v, from_f - to.f)) chk.tie(mode, v < 0);
  }
  chk.finish(200'000, false);
}

// Modular reduction (SC_WRAP, binary angles): any int64 into w = 1..63 bits.
TEST(FixedVsScFixed, Wrap) {
  Gen g(7);
  Checker chk("wrap");
  const int64_t kMin = std::numeric_limits<int64_t>::min(),
                kMax = std::numeric_limits<int64_t>::max();
  for (uint64_t i = 0; i < kPerOperation; ++i) {
    const int w = g.chance(50) ? g.width() : g.uniform(1, 63);
    const int f = g.uniform(-8, 70);
    int64_t v;
    switch (g.uniform(0, 7)) {
      case 0:
        v = static_cast<int64_t>(g.bits());
        break;
      case 1: {
        const int64_t vs[] = {0, 1, -1, kMin, kMax, kMin + 1, kMax - 1};
        v = vs[g.uniform(0, 6)];
        break;
      }
      case 2: {  // at the wrap boundaries: k 2^w + {2^(w-1) - 1, 2^(w-1), -2^(w-1), ...}
        const int64_t k = g.uniform64(-4, 4), h = int64_t{1} << (w - 1);
        const int64_t offs[] = {h - 1, h, -h, -h - 1, 0, -1};
        v = static_cast<int64_t>(static_cast<uint64_t>(k) * (uint64_t{2} << (w - 1)) +
                                 static_cast<uint64_t>(offs[g.uniform(0, 5)]));
        break;
      }
      default:
        v = g.wide_raw();
    }
    const int64_t ours = fx::wrap(v, w);
    sc_fix t(w, w - f, sc_dt::SC_TRN, sc_dt::SC_WRAP, kCastOn);
    t = exact(v, f);
    const auto ctx = [&] {
      return "v=" + std::to_string(v) + " w=" + std::to_string(w) + " f=" + std::to_string(f);
    };
    chk.check(ours, 0, Ref{raw_of(t), false, false}, ctx, Round::trn);
  }
  chk.finish(kPerOperation, false, false);
}

// from_double: round to nearest, ties to even (std::nearbyint in the default FE_TONEAREST mode),
// i.e. SC_RND_CONV, with SC_SAT_SYM.
TEST(FixedVsScFixed, FromDouble) {
  Gen g(8);
  Checker chk("from_double");
  uint64_t ties = 0, neg_ties = 0;
  for (uint64_t i = 0; i < kPerOperation; ++i) {
    const Format fmt = g.format();
    const double lsb = std::ldexp(1.0, -fmt.f);
    const int64_t max = fmt.max_raw();
    double x;
    switch (g.uniform(0, 9)) {
      case 0:
      case 1:
      case 2:  // exact ties k + .5 LSB, k up to beyond the saturation limit
        x = (static_cast<double>(g.uniform64(-max - 3, max + 2)) + 0.5) * lsb;
        break;
      case 3: {  // representable values and their neighbours
        const double r = static_cast<double>(g.uniform64(-max - 2, max + 2)) * lsb;
        const int d = g.uniform(-1, 1);
        x = d == 0 ? r : std::nextafter(r, d * std::numeric_limits<double>::infinity());
        break;
      }
      case 4: {  // next to the ties
        const double t = (static_cast<double>(g.uniform64(-max - 3, max + 2)) + 0.5) * lsb;
        x = std::nextafter(t, g.chance(50) ? 1e300 : -1e300);
        break;
      }
      case 5: {  // any magnitude, including huge and subnormal
        x = std::ldexp(std::uniform_real_distribution<double>(-1.0, 1.0)(g_rng(g)),
                       g.uniform(-1070, 1020));
        break;
      }
      case 6: {
        const double vs[] = {0.0,
                             -0.0,
                             fmt.max_value(),
                             -fmt.max_value(),
                             (static_cast<double>(max) + 0.5) * lsb,
                             -(static_cast<double>(max) + 0.5) * lsb,
                             (static_cast<double>(max) + 1) * lsb,
                             -(static_cast<double>(max) + 1) * lsb,
                             std::numeric_limits<double>::max(),
                             -std::numeric_limits<double>::max(),
                             std::numeric_limits<double>::denorm_min(),
                             0.5 * lsb,
                             -0.5 * lsb,
                             1.5 * lsb,
                             -1.5 * lsb};
        x = vs[g.uniform(0, 14)];
        break;
      }
      default:
        x = std::uniform_real_distribution<double>(-1.25, 1.25)(g_rng(g)) * fmt.max_value();
    }
    uint64_t sat = 0;
    const int64_t ours = fx::from_double(x, fmt, sat);
    const auto ctx = [&] {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%a", x);
      return std::string("x=") + buf + " fmt=" + fmt_str(fmt);
    };
    chk.check(ours, sat, reference(sc_fxval(x), fmt, Round::rnd_conv, 1100), ctx, Round::rnd_conv);
    const double scaled = std::ldexp(x, fmt.f);
    if (std::isfinite(scaled) && scaled - std::floor(scaled) == 0.5) {
      ++ties;
      if (x < 0) ++neg_ties;
    }
  }
  chk.finish(kPerOperation, false);
  EXPECT_GT(ties, kPerOperation / 10);
  EXPECT_GT(neg_ties, ties / 4);
}

// Our behaviour where SystemC has nothing comparable: non-finite inputs.
TEST(FixedVsScFixed, FromDoubleNonFinite) {
  for (const int w : {12, 16, 20, 24}) {
    for (const int f : {-4, 0, w - 1, w, w + 8}) {
      const Format fmt{w, f};
      uint64_t sat = 0;
      EXPECT_EQ(fx::from_double(std::numeric_limits<double>::quiet_NaN(), fmt, sat), 0);
      EXPECT_EQ(sat, 1u);
      EXPECT_EQ(fx::from_double(std::numeric_limits<double>::infinity(), fmt, sat), fmt.max_raw());
      EXPECT_EQ(sat, 2u);
      EXPECT_EQ(fx::from_double(-std::numeric_limits<double>::infinity(), fmt, sat), fmt.min_raw());
      EXPECT_EQ(sat, 3u);
    }
  }
}

// Kcm::make quantises the constant (ties to even) with the largest f that fits w bits;
// Kcm::apply is a product with it, in every mode.
TEST(FixedVsScFixed, Kcm) {
  Gen g(9);
  Checker chk("Kcm::apply");
  uint64_t make_failures = 0;
  for (uint64_t i = 0; chk.count() < kPerOperation; ++i) {
    const Round mode = g.mode(i);
    const int w = 12 + 4 * g.uniform(0, 3);  // 12, 16, 20, 24
    const double sign = g.chance(50) ? 1.0 : -1.0;
    double c;
    const int e = g.uniform(-40, 12);
    if (g.chance(20)) {
      // Ties and the rounding-overflow corner: (2^(w-1) - k/2) 2^e, k = 1..4.
      c = sign * std::ldexp(std::ldexp(1.0, w - 1) - 0.5 * g.uniform(1, 4), e - (w - 1));
    } else {
      c = sign * std::ldexp(std::uniform_real_distribution<double>(0.5, 1.0)(g_rng(g)), e);
    }
    const Kcm k = Kcm::make(c, w);
    const Format kf{w, k.f};
    // make: same raw as SystemC's SC_RND_CONV cast, not saturated, and one more fraction bit
    // would overflow.
    {
      const Ref r = reference(sc_fxval(c), kf, Round::rnd_conv, 200);
      const Ref r1 = reference(sc_fxval(c), Format{w, k.f + 1}, Round::rnd_conv, 200);
      if (r.raw != k.raw || r.sat || !r1.sat) {
        if (make_failures++ < 20) {
          ADD_FAILURE() << "Kcm::make c=" << c << " w=" << w << " raw=" << k.raw << " f=" << k.f
                        << " sc=" << r.raw << " sat=" << r.sat << " next_sat=" << r1.sat;
        }
      }
    }
    const Format fv = g.format();
    const int64_t v = g.raw(fv);
    Format to;
    to.w = g.width();
    to.f = g.chance(50) ? fv.f + k.f - pick_shift(g)
                        : to.w - 1 - (fv.w + w - 1 - fv.f - k.f) + g.uniform(-3, 3);
    uint64_t sat = 0;
    const int64_t ours = k.apply(v, fv.f, to, mode, sat);
    const sc_fix V = operand(v, fv), K = operand(k.raw, kf);
    const auto ctx = [&] {
      return "c=" + std::to_string(c) + " K=" + std::to_string(k.raw) + fmt_str(kf) +
             " v=" + std::to_string(v) + fmt_str(fv) + " to=" + fmt_str(to) + " mode=" + name(mode);
    };
    chk.check(ours, sat, reference(V * K, to, mode), ctx, mode);
    const __int128 p = __int128{v} * k.raw;
    if (is_tie(p, fv.f + k.f - to.f)) chk.tie(mode, p < 0);
  }
  EXPECT_EQ(make_failures, 0u);
  chk.finish(kPerOperation);
}

// Division by zero: not comparable with SystemC (its quotient is ±infinity or NaN). Ours
// saturates towards the sign of the dividend (0 / 0 gives +max) and counts one saturation.
TEST(FixedVsScFixed, DivByZero) {
  Gen g(10);
  for (uint64_t i = 0; i < 100'000; ++i) {
    const Round mode = g.mode(i);
    const Format fa = g.format(), fb = g.format(), to = g.format();
    const int64_t a = i % 7 == 0 ? 0 : g.raw(fa);
    uint64_t sat = 5;
    const int64_t q = fx::div(a, fa.f, 0, fb.f, to, mode, sat);
    ASSERT_EQ(q, a >= 0 ? to.max_raw() : to.min_raw()) << a << fmt_str(fa) << fmt_str(to);
    ASSERT_EQ(sat, 6u);
  }
}

}  // namespace
