#include "datapath/fixed.hpp"

#include <cmath>

namespace demvp::fx {

double Format::lsb() const { return std::ldexp(1.0, -f); }
double Format::max_value() const { return std::ldexp(static_cast<double>(max_raw()), -f); }

namespace detail {
int64_t div_general(int64_t a, int fa, int64_t b, int fb, const Format& to, Round mode,
                    uint64_t& sat) {
  if (b == 0) {
    ++sat;
    return a >= 0 ? to.max_raw() : to.min_raw();
  }
  // raw result = (a / b) * 2^s, s = fb - fa + to.f, as the exact rational n / den.
  const int s = fb - fa + to.f;
  // Fast paths (speed only, same result): the scaled operands stay below 2^61 in magnitude, so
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
}  // namespace detail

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
