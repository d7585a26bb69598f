#include "datapath/fixed.hpp"

#include <cmath>

namespace demvp::fx {

double Format::lsb() const { return std::ldexp(1.0, -f); }
double Format::max_value() const { return std::ldexp(static_cast<double>(max_raw()), -f); }

namespace {
// The rounded, saturated quotient n / den (den != 0), exactly; T is wide enough for n, den and
// 2 |n|, 2 |den|. The same code in int64 and __int128 gives the same result whenever both fit.
template <class T>
int64_t div_exact(T n, T den, const Format& to, Round mode, uint64_t& sat) {
  if (den < 0) { n = -n; den = -den; }
  T q = n / den, rem = n % den;
  if (rem < 0) { q -= 1; rem += den; }  // floor division: 0 <= rem < den
  const T twice = 2 * rem;
  bool up = false;
  switch (mode) {
    case Round::trn: up = false; break;
    case Round::trn_zero: up = (n < 0 && rem != 0); break;
    case Round::rnd: up = twice >= den; break;
    case Round::rnd_inf: up = twice > den || (twice == den && n >= 0); break;
    case Round::rnd_conv: up = twice > den || (twice == den && (q & 1)); break;
  }
  if (up) q += 1;
  const T hi = to.max_raw();
  if (q > hi) { ++sat; return to.max_raw(); }
  if (q < -hi) { ++sat; return to.min_raw(); }
  return static_cast<int64_t>(q);
}
}  // namespace

int64_t div(int64_t a, int fa, int64_t b, int fb, const Format& to, Round mode, uint64_t& sat) {
  if (b == 0) {
    ++sat;
    return a >= 0 ? to.max_raw() : to.min_raw();
  }
  // raw result = (a / b) * 2^s, s = fb - fa + to.f, as the exact rational n / den.
  const int s = fb - fa + to.f;
  // Fast path (speed only, same result): the scaled operands stay below 2^61 in magnitude, so
  // n, den, -n, -den and 2 rem all fit an int64.
  constexpr int64_t kLim = int64_t{1} << 61;
  const uint64_t ua = a < 0 ? 0 - static_cast<uint64_t>(a) : static_cast<uint64_t>(a);
  const uint64_t ub = b < 0 ? 0 - static_cast<uint64_t>(b) : static_cast<uint64_t>(b);
  if (s >= 0 && s <= 60 && ua < (static_cast<uint64_t>(kLim) >> s) && ub < static_cast<uint64_t>(kLim))
    return div_exact<int64_t>(a * (int64_t{1} << s), b, to, mode, sat);
  if (s < 0 && s >= -60 && ub < (static_cast<uint64_t>(kLim) >> -s) && ua < static_cast<uint64_t>(kLim))
    return div_exact<int64_t>(a, b * (int64_t{1} << -s), to, mode, sat);
  __int128 n = a, den = b;
  if (s >= 0) n *= __int128{1} << s; else den *= __int128{1} << -s;  // not <<: n, den may be < 0
  return div_exact<__int128>(n, den, to, mode, sat);
}

int64_t from_double(double x, const Format& fmt, uint64_t& sat) {
  const double r = std::nearbyint(std::ldexp(x, fmt.f));
  const double hi = static_cast<double>(fmt.max_raw());
  if (!(r <= hi)) { ++sat; return r != r ? 0 : fmt.max_raw(); }
  if (r < -hi) { ++sat; return fmt.min_raw(); }
  return static_cast<int64_t>(r);
}

double Kcm::value() const { return std::ldexp(static_cast<double>(raw), -f); }

Kcm Kcm::make(double c, int w) {
  Kcm k;
  if (c == 0) return k;
  // Largest f with |c| 2^f <= 2^(w-1) - 1.
  int e = 0;
  std::frexp(std::fabs(c), &e);  // |c| = m 2^e, 0.5 <= m < 1
  k.f = w - 1 - e;
  double r = std::nearbyint(std::ldexp(c, k.f));
  const double hi = std::ldexp(1.0, w - 1) - 1;
  if (std::fabs(r) > hi) { k.f -= 1; r = std::nearbyint(std::ldexp(c, k.f)); }
  k.raw = static_cast<int64_t>(r);
  return k;
}

}  // namespace demvp::fx
