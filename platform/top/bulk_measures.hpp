// Bulk measures of an assembly for the debugger (section 4.3.10) and the word-length study
// (docs/results.md, "Word length"): quantities that round-off of single particles cannot scramble.
// Computed the same way for the platform's engine and the float reference, over the particles
// both still hold.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "engine/column_engine.hpp"

namespace demvp {

// Sums over a set of discs of equal mass m: translational kinetic energy sum(m v^2 / 2), the
// centroid and the radius of gyration sqrt(mean |r - centroid|^2).
struct BulkSums {
  double n = 0, ke = 0, sx = 0, sy = 0, sxx = 0;
  void add(double m, double x, double y, double vx, double vy) {
    n += 1;
    ke += 0.5 * m * (vx * vx + vy * vy);
    sx += x;
    sy += y;
    sxx += x * x + y * y;
  }
  double centroid_y() const { return n > 0 ? sy / n : 0; }
  double gyration_radius() const {
    if (n <= 0) return 0;
    const double cx = sx / n, cy = sy / n;
    return std::sqrt(std::max(0.0, sxx / n - cx * cx - cy * cy));
  }
};

// The distinct contacts the engine's slots hold (a contact is normally held by both discs; after a
// slot overflow by one of them only): the number of distinct (lower id, higher id) pairs among the
// non-empty slots.
inline size_t engine_contacts(const hw::EngineView& e) {
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  for (int c = 0; c < e.columns(); ++c)
    for (const hw::Record& r : e.column(c))
      for (const hw::Slot& s : r.slots)
        if (s.state != hw::SlotState::empty) pairs.emplace_back(std::min(r.id, s.id), std::max(r.id, s.id));
  std::sort(pairs.begin(), pairs.end());
  return static_cast<size_t>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
}

}  // namespace demvp
