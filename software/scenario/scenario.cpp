// Particle generation (paper section 4.2). Deterministic from scenario.seed: std::mt19937_64 is
// fully specified by the standard, and the conversion of its bits to doubles is our own, so the
// assembly does not depend on the standard library's distributions. Only +, -, *, / and sqrt
// (all correctly rounded in IEEE 754) are used on the random numbers.
#include "scenario/scenario.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "io/numbers.hpp"

namespace demvp {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Random sequential addition jams near an area fraction of 0.547; up to this packing it completes
// quickly, above it the lattice + Monte Carlo method is used.
constexpr double kRsaMaxPacking = 0.45;

class Rng {
 public:
  explicit Rng(uint64_t seed) : g_(seed) {}
  // Uniform in [0, 1): the top 53 bits of one draw.
  double unit() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }
  double uniform(double a, double b) { return a + (b - a) * unit(); }
  uint64_t below(uint64_t n) {  // uniform integer in [0, n), n > 0, without modulo bias
    const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    uint64_t v;
    do v = g_(); while (v >= limit);
    return v % n;
  }
  // A uniformly distributed unit vector, by rejection from the square (no sin/cos).
  void direction(double& ux, double& uy) {
    for (;;) {
      double a = uniform(-1, 1), b = uniform(-1, 1);
      double r2 = a * a + b * b;
      if (r2 > 1e-6 && r2 <= 1) {
        double r = std::sqrt(r2);
        ux = a / r;
        uy = b / r;
        return;
      }
    }
  }

 private:
  std::mt19937_64 g_;
};

// Uniform cell grid over the box with cells at least one diameter wide, so overlaps are found in
// the 3 x 3 neighbourhood. Doubly linked lists per cell allow moves in O(1).
class Grid {
 public:
  Grid(double width, double height, double diameter, size_t n_expected) : d_(diameter) {
    // Cells of side >= d, and not many more cells than particles (bounded allocation).
    double side = std::max(diameter, std::sqrt(width * height / std::max<double>(1, n_expected)));
    nx_ = std::max<int64_t>(1, static_cast<int64_t>(std::floor(width / side)));
    ny_ = std::max<int64_t>(1, static_cast<int64_t>(std::floor(height / side)));
    // Stretch the cells to cover the box exactly (floor above keeps them >= side >= d).
    sx_ = width / static_cast<double>(nx_);
    sy_ = height / static_cast<double>(ny_);
    head_.assign(static_cast<size_t>(nx_ * ny_), -1);
  }
  void reserve(size_t n) {
    next_.reserve(n), prev_.reserve(n), cell_.reserve(n), x_.reserve(n), y_.reserve(n);
  }
  size_t size() const { return x_.size(); }
  double x(size_t i) const { return x_[i]; }
  double y(size_t i) const { return y_[i]; }

  // True when a disc at (x, y) would overlap no disc except `self`.
  bool free(double x, double y, int64_t self = -1) const {
    const int64_t cx = cx_of(x), cy = cy_of(y);
    const double d2 = d_ * d_;
    for (int64_t j = std::max<int64_t>(0, cy - 1); j <= std::min(ny_ - 1, cy + 1); ++j)
      for (int64_t i = std::max<int64_t>(0, cx - 1); i <= std::min(nx_ - 1, cx + 1); ++i)
        for (int32_t p = head_[static_cast<size_t>(j * nx_ + i)]; p >= 0; p = next_[p]) {
          if (p == self) continue;
          const double dx = x_[p] - x, dy = y_[p] - y;
          if (dx * dx + dy * dy < d2) return false;
        }
    return true;
  }
  void add(double x, double y) {
    const int32_t p = static_cast<int32_t>(x_.size());
    x_.push_back(x), y_.push_back(y);
    next_.push_back(-1), prev_.push_back(-1), cell_.push_back(0);
    link(p, cell_of(x, y));
  }
  void move(int32_t p, double x, double y) {
    const int64_t c = cell_of(x, y);
    x_[p] = x, y_[p] = y;
    if (c != cell_[p]) {
      unlink(p);
      link(p, c);
    }
  }

 private:
  int64_t cx_of(double x) const {
    return std::min(nx_ - 1, std::max<int64_t>(0, static_cast<int64_t>(x / sx_)));
  }
  int64_t cy_of(double y) const {
    return std::min(ny_ - 1, std::max<int64_t>(0, static_cast<int64_t>(y / sy_)));
  }
  int64_t cell_of(double x, double y) const { return cy_of(y) * nx_ + cx_of(x); }
  void link(int32_t p, int64_t c) {
    cell_[p] = c;
    prev_[p] = -1;
    next_[p] = head_[static_cast<size_t>(c)];
    if (next_[p] >= 0) prev_[next_[p]] = p;
    head_[static_cast<size_t>(c)] = p;
  }
  void unlink(int32_t p) {
    if (prev_[p] >= 0)
      next_[prev_[p]] = next_[p];
    else
      head_[static_cast<size_t>(cell_[p])] = next_[p];
    if (next_[p] >= 0) prev_[next_[p]] = prev_[p];
  }

  double d_, sx_ = 1, sy_ = 1;
  int64_t nx_ = 1, ny_ = 1;
  std::vector<int32_t> head_, next_, prev_;
  std::vector<int64_t> cell_;
  std::vector<double> x_, y_;
};

[[noreturn]] void cannot_place(const Config& cfg, const std::string& why) {
  throw ConfigError(cfg.source + ": scenario.particles = " +
                    std::to_string(cfg.scenario.particles) + " cannot be placed at scenario." +
                    "packing = " + io::format_number(cfg.scenario.packing) + " in a domain of scenario.height = " +
                    io::format_number(cfg.scenario.height) + " diameters: " + why +
                    "; lower scenario.packing or raise scenario.particles / scenario.height");
}

// Random sequential addition. Returns false if the attempt budget runs out.
bool place_rsa(Grid& g, size_t n, double w, double h, double r, Rng& rng) {
  // Budget: generous for packings <= kRsaMaxPacking (the last discs need a few hundred tries).
  const uint64_t budget = 2000 * static_cast<uint64_t>(n) + 100000;
  uint64_t tries = 0, misses = 0;
  while (g.size() < n) {
    if (++tries > budget || ++misses > 200000) return false;
    const double x = rng.uniform(r, w - r), y = rng.uniform(r, h - r);
    if (g.free(x, y)) {
      g.add(x, y);
      misses = 0;
    }
  }
  return true;
}

// Sites of a triangular lattice of spacing a in the box, centres r from the walls, centred.
struct Lattice {
  int64_t rows = 0, even = 0, odd = 0;  // discs in even / odd rows
  double a = 0, x0 = 0, y0 = 0;
  int64_t sites() const { return (rows + 1) / 2 * even + rows / 2 * odd; }
};

Lattice lattice(double a, double w, double h, double d) {
  Lattice l;
  l.a = a;
  const double rh = a * std::sqrt(3.0) / 2;
  if (w < d || h < d) return l;
  l.rows = static_cast<int64_t>(std::floor((h - d) / rh)) + 1;
  l.even = static_cast<int64_t>(std::floor((w - d) / a)) + 1;
  l.odd = w - d >= a / 2 ? static_cast<int64_t>(std::floor((w - d - a / 2) / a)) + 1 : 0;
  if (l.rows == 1) l.odd = 0;
  const double used_x = (l.odd >= l.even ? a / 2 : 0) + static_cast<double>(l.even - 1) * a;
  l.x0 = d / 2 + (w - d - used_x) / 2;
  l.y0 = d / 2 + (h - d - static_cast<double>(l.rows - 1) * rh) / 2;
  return l;
}

// Triangular lattice at the largest spacing that still holds n sites, a random n of them,
// then hard-disc Monte Carlo sweeps to forget the lattice.
void place_lattice_mc(Grid& g, size_t n, double w, double h, double r, Rng& rng,
                      const Config& cfg) {
  const double d = 2 * r;
  if (lattice(d, w, h, d).sites() < static_cast<int64_t>(n))
    cannot_place(cfg, "even a close-packed triangular lattice in the " + io::format_number(w / d) + " x " +
                          io::format_number(h / d) + " diameter box holds only " +
                          std::to_string(lattice(d, w, h, d).sites()) + " discs");
  double lo = d, hi = std::max(w, h) + d;  // sites(lo) >= n; sites(hi) = 1
  if (lattice(hi, w, h, d).sites() >= static_cast<int64_t>(n)) lo = hi;
  for (int it = 0; it < 100 && hi - lo > 1e-12 * d; ++it) {
    const double mid = (lo + hi) / 2;
    (lattice(mid, w, h, d).sites() >= static_cast<int64_t>(n) ? lo : hi) = mid;
  }
  const Lattice l = lattice(lo, w, h, d);
  const double rh = l.a * std::sqrt(3.0) / 2;
  std::vector<std::pair<double, double>> sites;
  sites.reserve(static_cast<size_t>(l.sites()));
  for (int64_t j = 0; j < l.rows; ++j) {
    const bool odd = j % 2 == 1;
    const int64_t cnt = odd ? l.odd : l.even;
    const double xs = l.x0 + (odd ? l.a / 2 : 0);
    for (int64_t i = 0; i < cnt; ++i)
      sites.emplace_back(xs + static_cast<double>(i) * l.a, l.y0 + static_cast<double>(j) * rh);
  }
  // A random subset of n sites (partial Fisher-Yates), kept in lattice order.
  std::vector<char> take(sites.size(), 0);
  {
    std::vector<uint32_t> idx(sites.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<uint32_t>(i);
    for (size_t i = 0; i < n; ++i) {
      size_t j = i + static_cast<size_t>(rng.below(idx.size() - i));
      std::swap(idx[i], idx[j]);
      take[idx[i]] = 1;
    }
  }
  for (size_t i = 0; i < sites.size(); ++i)
    if (take[i]) {
      // Clamp guards the last ulp: the lattice was laid out inside [r, w - r] x [r, h - r].
      g.add(std::min(std::max(sites[i].first, r), w - r),
            std::min(std::max(sites[i].second, r), h - r));
    }
  // Monte Carlo: each sweep tries one displacement per disc; at most ~4e7 trial moves in all.
  const double step = std::max(l.a - d, 0.02 * d);
  const int sweeps = static_cast<int>(std::max<double>(1, std::min<double>(20, 4e7 / n)));
  for (int s = 0; s < sweeps; ++s)
    for (size_t p = 0; p < n; ++p) {
      const double x = g.x(p) + rng.uniform(-step, step);
      const double y = g.y(p) + rng.uniform(-step, step);
      if (x < r || x > w - r || y < r || y > h - r) continue;
      if (g.free(x, y, static_cast<int64_t>(p))) g.move(static_cast<int32_t>(p), x, y);
    }
}

void generate_implosion(const Config& cfg, Assembly& a) {
  const double d = 2 * cfg.physics.radius;
  const double s = cfg.scenario.spacing * d;
  const double h = cfg.scenario.height * d;
  const int64_t n = cfg.scenario.particles;
  const double rows_d = std::floor(cfg.scenario.height / cfg.scenario.spacing);
  if (!(rows_d >= 1))
    throw ConfigError(cfg.source + ": scenario.height = " + io::format_number(cfg.scenario.height) +
                      " diameters is less than one lattice row of scenario.spacing = " +
                      io::format_number(cfg.scenario.spacing));
  const int64_t rows = std::min<int64_t>(static_cast<int64_t>(rows_d), n);
  const int64_t cols = (n + rows - 1) / rows;
  a.domain.width = static_cast<double>(cols) * s;
  a.domain.height = h;
  const double cx = a.domain.width / 2, cy = h / 2, v = cfg.scenario.speed;
  a.particles.reserve(static_cast<size_t>(n));
  for (int64_t k = 0; k < n; ++k) {
    ParticleInit p{};
    p.id = static_cast<uint32_t>(k);
    p.x = s / 2 + static_cast<double>(k / rows) * s;
    p.y = s / 2 + static_cast<double>(k % rows) * s;
    const double dx = cx - p.x, dy = cy - p.y, len = std::sqrt(dx * dx + dy * dy);
    p.vx = len > 0 ? v * dx / len : 0;
    p.vy = len > 0 ? v * dy / len : 0;
    p.omega = 0;
    p.fixed = false;
    a.particles.push_back(p);
  }
}

void generate_random(const Config& cfg, Assembly& a, bool moving) {
  const double r = cfg.physics.radius, d = 2 * r;
  const double h = cfg.scenario.height * d;
  const double phi = cfg.scenario.packing;
  const int64_t n64 = cfg.scenario.particles;
  if (!(phi > 0 && phi < 0.8))
    cannot_place(cfg, "scenario.packing must be in (0, 0.8)");
  const double w = static_cast<double>(n64) * kPi * r * r / (phi * h);
  // !(w >= d) also catches a width that overflowed to infinity or is NaN (a packing so small,
  // e.g. 1e-320, that N pi R^2 / (packing H) is not finite): the grid below would cast it.
  if (!(w >= d) || !(h >= d) || !std::isfinite(w))
    cannot_place(cfg, "the box would be " + io::format_number(w / d) + " x " + io::format_number(h / d) +
                          " diameters, narrower than one disc");
  const size_t n = static_cast<size_t>(n64);
  a.domain.width = w;
  a.domain.height = h;
  Rng rng(cfg.scenario.seed);
  bool done = false;
  if (phi <= kRsaMaxPacking) {
    Grid g(w, h, d, n);
    g.reserve(n);
    if (place_rsa(g, n, w, h, r, rng)) {
      done = true;
      a.particles.reserve(n);
      for (size_t i = 0; i < n; ++i)
        a.particles.push_back(ParticleInit{static_cast<uint32_t>(i), g.x(i), g.y(i), 0, 0, 0,
                                           false});
    }
  }
  if (!done) {
    Grid g(w, h, d, n);
    g.reserve(n);
    place_lattice_mc(g, n, w, h, r, rng, cfg);
    a.particles.reserve(n);
    for (size_t i = 0; i < n; ++i)
      a.particles.push_back(ParticleInit{static_cast<uint32_t>(i), g.x(i), g.y(i), 0, 0, 0,
                                         false});
  }
  if (moving && cfg.scenario.speed > 0)
    for (ParticleInit& p : a.particles) {
      double ux, uy;
      rng.direction(ux, uy);
      p.vx = cfg.scenario.speed * ux;
      p.vy = cfg.scenario.speed * uy;
    }
}

}  // namespace

double expected_column_population(const Config& cfg, double column_width_diameters) {
  const ScenarioConfig& s = cfg.scenario;
  switch (s.kind) {
    case ScenarioKind::implosion: {
      // rows discs per lattice column of width spacing: rows * w / spacing in w diameters.
      const double rows = std::floor(s.height / s.spacing);
      return rows * column_width_diameters / s.spacing;
    }
    case ScenarioKind::random:
    case ScenarioKind::deposit:
      // number density packing / (pi R^2) times the column area w d x height d.
      return 4 * s.packing * column_width_diameters * s.height / kPi;
  }
  return 0;
}

Assembly generate(const Config& cfg) {
  if (cfg.scenario.particles < 1 || cfg.scenario.particles > 20000000)
    throw ConfigError(cfg.source + ": scenario.particles = " +
                      std::to_string(cfg.scenario.particles) +
                      " is out of range; allowed: integer 2..20000000");
  if (!(cfg.physics.radius > 0) || !std::isfinite(cfg.physics.radius))
    throw ConfigError(cfg.source + ": physics.radius must be a positive number");
  if (!(cfg.scenario.height >= 1) || !std::isfinite(cfg.scenario.height) ||
      !(cfg.scenario.spacing >= 1) || !std::isfinite(cfg.scenario.spacing))
    throw ConfigError(cfg.source +
                      ": scenario.height and scenario.spacing must be numbers >= 1 diameter");
  Assembly a;
  switch (cfg.scenario.kind) {
    case ScenarioKind::implosion: generate_implosion(cfg, a); break;
    case ScenarioKind::random: generate_random(cfg, a, true); break;
    case ScenarioKind::deposit: generate_random(cfg, a, false); break;
  }
  const double pop = expected_column_population(cfg, cfg.fpga.col_min_width);
  const std::string column = "a column of fpga.col_min_width = " + io::format_number(cfg.fpga.col_min_width) +
                             " diameters would hold about " + io::format_number(pop) + " particles";
  if (pop > cfg.fpga.bram_capacity)
    a.warnings.push_back(
        "column overflow likely: with scenario.height = " + io::format_number(cfg.scenario.height) +
        " diameters " + column + ", more than fpga.bram_capacity = " +
        std::to_string(cfg.fpga.bram_capacity) +
        "; the excess particles would be lost (lower scenario.height)");
  if (pop > cfg.fpga.col_high)
    a.warnings.push_back(
        "columns too full: with scenario.height = " + io::format_number(cfg.scenario.height) + " diameters " +
        column + ", more than fpga.col_high = " + std::to_string(cfg.fpga.col_high) +
        "; the adaptive boundaries cannot bring a column below its contraction threshold");
  return a;
}

}  // namespace demvp
