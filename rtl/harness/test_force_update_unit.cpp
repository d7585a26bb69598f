// rtl/force_update_unit.v against the model, bit for bit: hw::force_contact
// (sc_models/datapath/units.hpp) with the configuration's constants, every output word, the
// touching flag and the six saturation counts (fu_dv, fu_normal, fu_fn, fu_fs, fu_ft, fu_fsum),
// for random contacts (the pair inside the bounding box, or anywhere; the velocities, spins and
// stored shear force uniform, small or at their extremes), zero distance, the pairs around
// d^2 = (2R)^2 (touching exactly at 2R), and both ends of every entry of the distance table.
// One pair per clock.
//   test_force_update_unit CONFIG [N]
#include <array>
#include <cmath>
#include <deque>

#include "Vforce_update_unit.h"
#include "datapath/units.hpp"
#include "harness.hpp"
#include "rtl_constants.hpp"
#include "verilated.h"

using namespace demvp;

namespace {

constexpr int kDW = 24;  // force_update_unit's DW
constexpr hw::Sat kSats[] = {hw::Sat::fu_dv, hw::Sat::fu_normal, hw::Sat::fu_fn,
                             hw::Sat::fu_fs, hw::Sat::fu_ft, hw::Sat::fu_fsum};

struct Out {
  hw::ContactOut c;
  std::array<uint64_t, 6> sat;
};

Out model(const hw::Constants& k, const hw::ContactIn& in) {
  hw::SatCounts s;
  Out o{hw::force_contact(k, in, s), {}};
  for (size_t i = 0; i < 6; ++i) o.sat[i] = s[kSats[i]];
  return o;
}

void print(const char* who, const Out& o) {
  std::printf("  %s: touching %d fn %" PRId64 " fs %" PRId64 " fx %" PRId64 " fy %" PRId64
              " m %" PRId64 "; saturations", who, o.c.touching, o.c.fn, o.c.fs, o.c.fx, o.c.fy, o.c.m);
  for (size_t i = 0; i < 6; ++i) std::printf(" %s %" PRIu64, hw::sat_name(kSats[i]), o.sat[i]);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: test_force_update_unit CONFIG [N]\n");
    return 2;
  }
  const hw::Constants k = rtl::constants_of(argv[1]);
  const uint64_t n_random = rtl::count_arg(argc, argv, 1000000);
  const int W = k.fmt.w;
  const int64_t D = k.diameter, M = (int64_t{1} << (W - 1)) - 1;
  rtl::Operands rng(0x46555f31);

  // The extremes. For each dx in [0, 2R) with both signs: dy = 0, 1, the largest dy still
  // touching and the next one (d^2 just under and at or over (2R)^2), with velocities small or at
  // their limits; zero distance; both ends of each table entry (d^2 = i 2^s and (i + 1) 2^s - 1,
  // or the nearest sums of two squares inside the bin).
  std::vector<hw::ContactIn> extremes;
  const int64_t vlim[] = {0, 1, -1, 2 * M, -2 * M, M, -M};
  auto add = [&](int64_t dx, int64_t dy) {
    const size_t i = extremes.size();
    const int64_t a = vlim[i % 7], b = vlim[(i / 7) % 7];
    const int64_t w = (i % 3 == 0) ? M : (i % 3 == 1 ? -M - 1 : 0);
    extremes.push_back({dx, dy, a, b, w, (i % 5 == 0) ? w : -M, (i % 2) ? M : -M});
  };
  for (int64_t dx = 0; dx < D; ++dx) {
    int64_t dy = static_cast<int64_t>(std::sqrt(static_cast<double>(D * D - 1 - dx * dx)));
    while (dx * dx + dy * dy >= D * D) --dy;
    while (dx * dx + (dy + 1) * (dy + 1) < D * D) ++dy;
    for (int64_t y : {int64_t{0}, int64_t{1}, dy, dy + 1}) {
      add(dx, y);
      add(-dx, -y);
      add(y, -dx);
    }
  }
  add(0, 0);
  add(D, 0);
  add(0, -D);
  for (size_t i = 0; i < k.lut.size(); ++i) {
    for (const int64_t target : {static_cast<int64_t>(i) << k.lut_shift,
                                 (static_cast<int64_t>(i + 1) << k.lut_shift) - 1}) {
      // dx = ceil(sqrt(target)) or floor, dy filling up to the target from below.
      const int64_t dx = static_cast<int64_t>(std::sqrt(static_cast<double>(target)) / std::sqrt(2.0));
      int64_t dy = static_cast<int64_t>(std::sqrt(static_cast<double>(std::max<int64_t>(0, target - dx * dx))));
      while (dx * dx + dy * dy > target && dy > 0) --dy;
      while (dx * dx + (dy + 1) * (dy + 1) <= target) ++dy;
      add(dx, dy);
      add(-dy, dx);
    }
  }

  auto next = [&](uint64_t i) -> hw::ContactIn {
    if (i < extremes.size()) return extremes[i];
    hw::ContactIn in{};
    const unsigned kind = static_cast<unsigned>(rng.bits() % 8);
    if (kind == 0) {  // anywhere
      in.dx = rng.any(kDW);
      in.dy = (rng.bits() & 1) ? rng.any(kDW) : rng.in(-D - 2, D + 2);
    } else {  // in or at the bounding box
      in.dx = rng.in(-D, D);
      in.dy = rng.in(-D, D);
    }
    if (kind <= 4) {  // realistic: velocities of a few hundred LSB, forces within the word
      in.dvx = rng.in(-2000, 2000);
      in.dvy = rng.in(-2000, 2000);
      in.wi = rng.in(-2000, 2000);
      in.wj = rng.in(-2000, 2000);
      in.fs_old = rng.in(-8000, 8000);
    } else {
      in.dvx = rng.edgy(W + 1);
      in.dvy = rng.edgy(W + 1);
      in.wi = rng.edgy(W);
      in.wj = rng.edgy(W);
      in.fs_old = rng.edgy(W);
    }
    return in;
  };

  VerilatedContext ctx;
  Vforce_update_unit top{&ctx};
  std::deque<std::pair<hw::ContactIn, Out>> pending;
  std::vector<bool> bin_hit(k.lut.size(), false);
  uint64_t fed = 0, checked = 0, cycle = 0, touching = 0;
  std::array<uint64_t, 6> sats{};  // operand sets with a saturation, per counter
  int64_t latency = -1;
  const uint64_t total = extremes.size() + n_random;
  while (checked < total) {
    const bool feed = fed < total;
    if (feed) {
      const hw::ContactIn in = next(fed);
      top.dx = rtl::word(in.dx, kDW);
      top.dy = rtl::word(in.dy, kDW);
      top.dvx = rtl::word(in.dvx, W + 1);
      top.dvy = rtl::word(in.dvy, W + 1);
      top.wi = rtl::word(in.wi, W);
      top.wj = rtl::word(in.wj, W);
      top.fs_old = rtl::word(in.fs_old, W);
      for (auto [v, w] : {std::pair{in.dx, kDW}, {in.dy, kDW}, {in.dvx, W + 1}, {in.dvy, W + 1},
                          {in.wi, W}, {in.wj, W}, {in.fs_old, W}})
        if (v != rtl::Operands::sign_extend(static_cast<uint64_t>(v), w)) {
          std::printf("harness error: operand set %" PRIu64 " has %" PRId64 " outside %d bits\n", fed, v, w);
          return 2;
        }
      pending.emplace_back(in, model(k, in));
      ++fed;
    }
    top.in_valid = feed;
    rtl::clock(top);
    ++cycle;
    if (top.out_valid) {
      if (latency < 0) latency = static_cast<int64_t>(cycle);
      const auto [ei, eo] = pending.front();
      pending.pop_front();
      Out ro{};
      ro.c.touching = top.touching != 0;
      ro.c.fn = rtl::port_signed(top.fn, W);
      ro.c.fs = rtl::port_signed(top.fs, W);
      ro.c.fx = rtl::port_signed(top.fx, W);
      ro.c.fy = rtl::port_signed(top.fy, W);
      ro.c.m = rtl::port_signed(top.m, W);
      ro.sat = {top.sat_dv, top.sat_normal, top.sat_fn, top.sat_fs, top.sat_ft, top.sat_fsum};
      const bool same = ro.c.touching == eo.c.touching && ro.c.fn == eo.c.fn && ro.c.fs == eo.c.fs &&
                        ro.c.fx == eo.c.fx && ro.c.fy == eo.c.fy && ro.c.m == eo.c.m && ro.sat == eo.sat;
      if (!same) {
        std::printf("FAIL at operand set %" PRIu64 ": dx %" PRId64 " dy %" PRId64 " dvx %" PRId64
                    " dvy %" PRId64 " wi %" PRId64 " wj %" PRId64 " fs_old %" PRId64 "\n",
                    checked, ei.dx, ei.dy, ei.dvx, ei.dvy, ei.wi, ei.wj, ei.fs_old);
        print("model", eo);
        print("rtl  ", ro);
        return 1;
      }
      if (eo.c.touching) {
        ++touching;
        bin_hit[static_cast<size_t>((ei.dx * ei.dx + ei.dy * ei.dy) >> k.lut_shift)] = true;
      }
      for (size_t i = 0; i < 6; ++i) sats[i] += eo.sat[i] != 0;
      ++checked;
    }
    if (cycle > total + 100) {
      std::printf("FAIL: out_valid missing (%" PRIu64 " of %" PRIu64 " results after %" PRIu64 " clocks)\n",
                  checked, total, cycle);
      return 1;
    }
  }
  top.final();
  if (cycle != total + static_cast<uint64_t>(latency) - 1) {
    std::printf("FAIL: %" PRIu64 " results took %" PRIu64 " clocks at latency %" PRId64 "\n", total, cycle, latency);
    return 1;
  }
  size_t bins = 0;
  for (bool b : bin_hit) bins += b;
  std::printf("force update unit (%d-bit words): %" PRIu64 " operand sets (%zu extremes, %" PRIu64 " random; %" PRIu64
              " touching, %zu of %zu table entries) identical to the model; saturating:",
              W, checked, extremes.size(), n_random, touching, bins, k.lut.size());
  for (size_t i = 0; i < 6; ++i) std::printf(" %s %" PRIu64, hw::sat_name(kSats[i]), sats[i]);
  std::printf("; latency %" PRId64 " clocks, one pair per clock (%" PRIu64 " clocks in all)\n", latency, cycle);
  return 0;
}
