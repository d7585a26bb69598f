// Fixed-point arithmetic of the hardware datapath (paper section 4.3.10: "the 16 bit
// fixed point data format of the hardware design"), over plain integers so that no SystemC type sits in the hot path. Formats are
// run-time values (word length and fraction bits are configuration parameters). Every operation
// rounds explicitly and saturates symmetrically; each saturation increments a caller's counter.
// The semantics are those of SystemC's sc_fixed<W, W-F, Q, SC_SAT_SYM> with Q one of the
// quantisation modes below; tests/fixed/ checks that bit for bit.
#pragma once

#include <cstdint>

// The hot operations are always inlined (speed only): a caller with compile-time formats or
// modes (datapath/units.hpp, detail::FixedFormats) then has their shifts and switches folded.
#define DEMVP_FX_INLINE __attribute__((always_inline)) inline

namespace demvp::fx {

// Quantisation modes, named after SystemC's sc_q_mode.
enum class Round : uint8_t {
  trn,       // SC_TRN: towards minus infinity (drop bits)
  trn_zero,  // SC_TRN_ZERO: towards zero
  rnd,       // SC_RND: to nearest, ties towards plus infinity
  rnd_inf,   // SC_RND_INF: to nearest, ties away from zero (symmetric)
  rnd_conv,  // SC_RND_CONV: to nearest, ties to even
};

// A signed two's-complement format: w bits in all, f of them after the binary point (f may
// exceed w or be negative). Symmetric saturation: raw values lie in [-(2^(w-1)-1), 2^(w-1)-1].
struct Format {
  int w = 16;
  int f = 0;
  constexpr int64_t max_raw() const { return (int64_t{1} << (w - 1)) - 1; }
  constexpr int64_t min_raw() const { return -max_raw(); }
  double lsb() const;
  double max_value() const;
};

namespace detail {
// floor(v / 2^shift) rounded per mode, for 1 <= shift and 2^shift representable in T.
template <class T>
DEMVP_FX_INLINE constexpr T requantise_right(T v, int shift, Round mode) {
  const T one = T{1} << shift;
  const T q = v >= 0 ? (v >> shift) : ~((~v) >> shift);  // floor, without shifting a negative
  const T rem = v - q * one;                               // 0 <= rem < 2^shift
  const T half = one >> 1;
  // The round-up decisions as 0/1 values combined with & and | (no branches: whether a value
  // rounds up is data-dependent and badly predicted).
  switch (mode) {
    case Round::trn: return q;
    case Round::trn_zero: return q + static_cast<T>((v < 0) & (rem != 0));
    case Round::rnd: return q + static_cast<T>(rem >= half);
    case Round::rnd_inf: return q + static_cast<T>((rem > half) | ((rem == half) & (v >= 0)));
    case Round::rnd_conv: return q + static_cast<T>((rem > half) | ((rem == half) & ((q & 1) != 0)));
  }
  return q;
}
}  // namespace detail

// Re-quantises a raw value that carries `from_f` fraction bits to `from_f - shift` fraction bits
// (shift > 0 drops bits, any amount; shift <= 0 appends zeros, without saturation: the caller
// must know that v * 2^-shift fits an int64, as quantise() checks).
DEMVP_FX_INLINE constexpr int64_t requantise(int64_t v, int shift, Round mode) {
  if (shift <= 0) return v * (int64_t{1} << -shift);
  if (shift <= 62) return detail::requantise_right<int64_t>(v, shift, mode);
  // 2^shift exceeds int64: the quotient is 0 or -1 before rounding. Since |v| <= 2^63, every
  // shift >= 65 rounds exactly as 65 does (no ties: rem > half for v < 0, rem < half for v >= 0).
  return static_cast<int64_t>(
      detail::requantise_right<__int128>(v, shift < 65 ? shift : 65, mode));
}

// Symmetric saturation into fmt; counts a saturation in `sat`.
DEMVP_FX_INLINE int64_t saturate(int64_t v, const Format& fmt, uint64_t& sat) {
  const int64_t hi = fmt.max_raw();
  // -hi <= v <= hi as one unsigned comparison (speed only): v + hi wraps for v < -hi.
  const uint64_t uhi = static_cast<uint64_t>(hi);
  if (__builtin_expect(static_cast<uint64_t>(v) + uhi <= 2 * uhi, 1)) return v;
  ++sat;
  return v > hi ? hi : -hi;
}

// Quantises raw value v (with from_f fraction bits) into fmt: round, then saturate.
DEMVP_FX_INLINE int64_t quantise(int64_t v, int from_f, const Format& fmt, Round mode, uint64_t& sat) {
  const int shift = from_f - fmt.f;
  if (shift < 0) {
    // Appending zeros: saturate on v itself, so that v * 2^-shift cannot overflow an int64.
    const int64_t lim = -shift < 63 ? (fmt.max_raw() >> -shift) : 0;
    if (v > lim || v < -lim) {
      ++sat;
      return v > 0 ? fmt.max_raw() : fmt.min_raw();
    }
    return lim == 0 ? 0 : v * (int64_t{1} << -shift);  // lim == 0: v == 0, and maybe -shift > 63
  }
  return saturate(requantise(v, shift, mode), fmt, sat);
}

DEMVP_FX_INLINE int64_t add(int64_t a, int fa, int64_t b, int fb, const Format& to, Round mode,
                   uint64_t& sat) {
  const int f = fa > fb ? fa : fb;
  const int64_t s = a * (int64_t{1} << (f - fa)) + b * (int64_t{1} << (f - fb));
  return quantise(s, f, to, mode, sat);
}

DEMVP_FX_INLINE int64_t sub(int64_t a, int fa, int64_t b, int fb, const Format& to, Round mode,
                   uint64_t& sat) {
  return add(a, fa, -b, fb, to, mode, sat);
}

DEMVP_FX_INLINE int64_t mul(int64_t a, int fa, int64_t b, int fb, const Format& to, Round mode,
                   uint64_t& sat) {
  return quantise(a * b, fa + fb, to, mode, sat);
}

namespace detail {
// The rounded, saturated quotient n / den (den != 0), exactly; T is wide enough for n, den and
// 2 |n|, 2 |den|. The same code in int64 and __int128 gives the same result whenever both fit.
template <class T>
DEMVP_FX_INLINE int64_t div_exact(T n, T den, const Format& to, Round mode, uint64_t& sat) {
  if (den < 0) { n = -n; den = -den; }
  T q = n / den, rem = n % den;
  if (rem < 0) { q -= 1; rem += den; }  // floor division: 0 <= rem < den
  const T twice = 2 * rem;
  bool up = false;  // combined with & and |: the outcome is badly predicted
  switch (mode) {
    case Round::trn: up = false; break;
    case Round::trn_zero: up = (n < 0) & (rem != 0); break;
    case Round::rnd: up = twice >= den; break;
    case Round::rnd_inf: up = (twice > den) | ((twice == den) & (n >= 0)); break;
    case Round::rnd_conv: up = (twice > den) | ((twice == den) & ((q & 1) != 0)); break;
  }
  q += static_cast<T>(up);
  const T hi = to.max_raw();
  if (q > hi) { ++sat; return to.max_raw(); }
  if (q < -hi) { ++sat; return to.min_raw(); }
  return static_cast<int64_t>(q);
}
// div() for the cases the inline fast path leaves: b == 0, a scaled divisor, or operands that
// need __int128.
int64_t div_general(int64_t a, int fa, int64_t b, int fb, const Format& to, Round mode,
                    uint64_t& sat);
}  // namespace detail

// a / b rounded to `to`; b == 0 saturates towards the sign of a (and counts).
DEMVP_FX_INLINE int64_t div(int64_t a, int fa, int64_t b, int fb, const Format& to, Round mode,
                            uint64_t& sat) {
  // raw result = (a / b) * 2^s, s = fb - fa + to.f, as the exact rational n / den.
  const int s = fb - fa + to.f;
  // Fast path (speed only, same result): b != 0, s >= 0 and the scaled operands below 2^61 in
  // magnitude, so that n, den, -n, -den and 2 rem all fit an int64.
  constexpr uint64_t kLim = uint64_t{1} << 61;
  // |a| and |b| without a branch: (u ^ m) - m with m all ones for a negative value.
  const uint64_t ma = static_cast<uint64_t>(a >> 63), mb = static_cast<uint64_t>(b >> 63);
  const uint64_t ua = (static_cast<uint64_t>(a) ^ ma) - ma;
  const uint64_t ub = (static_cast<uint64_t>(b) ^ mb) - mb;
  if (b != 0 && s >= 0 && s <= 60 && ua < (kLim >> s) && ub < kLim)
    return detail::div_exact<int64_t>(a * (int64_t{1} << s), b, to, mode, sat);
  return detail::div_general(a, fa, b, fb, to, mode, sat);
}

// Wrap-around (modular) reduction into w bits, for binary angles: SC_WRAP.
constexpr int64_t wrap(int64_t v, int w) {
  const uint64_t m = (uint64_t{1} << w) - 1;
  uint64_t u = static_cast<uint64_t>(v) & m;
  if (u >> (w - 1)) u |= ~m;
  return static_cast<int64_t>(u);
}

// The raw value of x (a real number) in fmt, rounded to nearest, saturated.
int64_t from_double(double x, const Format& fmt, uint64_t& sat);

// A constant-coefficient multiplier (KCM): the constant quantised once, with as many fraction
// bits as a w-bit word allows for its magnitude.
struct Kcm {
  int64_t raw = 0;
  int f = 0;
  double value() const;
  static Kcm make(double c, int w);
  DEMVP_FX_INLINE int64_t apply(int64_t v, int fv, const Format& to, Round mode, uint64_t& sat) const {
    return mul(v, fv, raw, f, to, mode, sat);
  }
};

}  // namespace demvp::fx

