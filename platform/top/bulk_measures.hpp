// Bulk measures of an assembly for the debugger (section 4.3.10) and the word-length study
// (docs/results.md, "Word length"): quantities that round-off of single particles cannot scramble.
// Computed the same way for the platform's engine and the float reference, over the particles
// both still hold.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "datapath/units.hpp"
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

// The neighbour each non-empty slot of the engine's records names, by full id (-1: none found),
// for the records of column 0, 1, ... in order. Under fpga.record_layout = full a slot holds the
// neighbour's whole id. Under the paper layout a slot read back from SRAM holds only the
// neighbour's 8-bit tag (docs/record-layout.md); its neighbour is then the disc with that tag
// within 2R cells around it, in the slot's direction sector where the contact check placed it
// (or, when the step's movement carried it out, the nearest), the nearer by |dx| + |dy|, then the
// lower id.
inline std::vector<std::array<int64_t, hw::kMaxSlots>> slot_neighbours(const hw::EngineView& e) {
  std::vector<std::array<int64_t, hw::kMaxSlots>> out;
  const bool tags = e.config().fpga.record_layout == RecordLayout::paper;
  const int64_t D = e.constants().diameter;
  struct At { int64_t x, y; uint32_t id; };
  std::vector<At> at;
  for (int c = 0; c < e.columns(); ++c)
    for (const hw::Record& r : e.column(c)) at.push_back({e.boundary(c) + r.x, r.y, r.id});
  // Cells of 2R: a bounding-box neighbour lies in the 3 x 3 cells around a disc.
  auto cell = [&](int64_t v) { return D > 0 ? (v >= 0 ? v / D : -((-v + D - 1) / D)) : 0; };
  std::vector<std::pair<std::pair<int64_t, int64_t>, uint32_t>> grid;
  if (tags) {
    for (uint32_t i = 0; i < at.size(); ++i) grid.push_back({{cell(at[i].x), cell(at[i].y)}, i});
    std::sort(grid.begin(), grid.end());
  }
  size_t i = 0;
  for (int c = 0; c < e.columns(); ++c)
    for (const hw::Record& r : e.column(c)) {
      std::array<int64_t, hw::kMaxSlots> ids;
      ids.fill(-1);
      for (int s = 0; s < hw::kMaxSlots; ++s) {
        const hw::Slot& sl = r.slots[static_cast<size_t>(s)];
        if (sl.state == hw::SlotState::empty) continue;
        if (!tags) {
          ids[static_cast<size_t>(s)] = sl.id;
          continue;
        }
        int64_t best = -1, best_d = 0;
        const int64_t cx = cell(at[i].x), cy = cell(at[i].y);
        for (int64_t gx = cx - 1; gx <= cx + 1; ++gx)
          for (int64_t gy = cy - 1; gy <= cy + 1; ++gy) {
            auto it = std::lower_bound(grid.begin(), grid.end(), std::make_pair(std::make_pair(gx, gy), 0u));
            for (; it != grid.end() && it->first == std::make_pair(gx, gy); ++it) {
              const At& j = at[it->second];
              const int64_t dx = j.x - at[i].x, dy = j.y - at[i].y;
              if (j.id == r.id || ((j.id ^ sl.id) & hw::kTagMask) != 0) continue;
              // The movement since the contact check may have carried the pair a little: the
              // slot's sector first, then the nearer, then the lower id.
              const int64_t d = (hw::contact_sector(dx, dy) != s) * (int64_t{1} << 40) + std::abs(dx) + std::abs(dy);
              if (best < 0 || d < best_d || (d == best_d && j.id < best)) best = j.id, best_d = d;
            }
          }
        ids[static_cast<size_t>(s)] = best;
      }
      out.push_back(ids);
      ++i;
    }
  return out;
}

// The distinct contacts the engine's slots hold (a contact is normally held by both discs; after a
// slot overflow by one of them only): the number of distinct (lower id, higher id) pairs among the
// non-empty slots, their neighbours as slot_neighbours finds them.
inline size_t engine_contacts(const hw::EngineView& e) {
  std::vector<std::pair<uint32_t, uint32_t>> pairs;
  const std::vector<std::array<int64_t, hw::kMaxSlots>> nb = slot_neighbours(e);
  size_t i = 0;
  for (int c = 0; c < e.columns(); ++c)
    for (const hw::Record& r : e.column(c)) {
      for (int64_t j : nb[i++])
        if (j >= 0) pairs.emplace_back(std::min<uint32_t>(r.id, static_cast<uint32_t>(j)),
                                       std::max<uint32_t>(r.id, static_cast<uint32_t>(j)));
    }
  std::sort(pairs.begin(), pairs.end());
  return static_cast<size_t>(std::unique(pairs.begin(), pairs.end()) - pairs.begin());
}

}  // namespace demvp
