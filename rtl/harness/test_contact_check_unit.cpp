// rtl/contact_check_unit.v against the model, bit for bit: the bounding-box test
// (hw::bbox_candidate, sc_models/datapath/units.hpp), the direction sector (hw::contact_sector)
// and the L1 distance |dx| + |dy| of a candidate,
// for random pairs (any words; pairs in one column; pairs across a boundary), every combination
// of the extremes of dx and dy (0, +-1, +-(2R-1), +-2R, +-(2R+1)), the sector boundaries and the
// extremes of the boundary registers and words. One pair per clock.
//   test_contact_check_unit CONFIG [N]
#include <deque>

#include "Vcontact_check_unit.h"
#include "harness.hpp"
#include "rtl_constants.hpp"
#include "datapath/units.hpp"
#include "verilated.h"

using namespace demvp;

namespace {

struct In {
  int64_t bi, bj, xi, yi, xj, yj;
};
struct Out {
  bool candidate;
  int sector;
  int64_t l1;
};

Out model(const hw::Constants& k, const In& in) {
  const int64_t dx = (in.bj + in.xj) - (in.bi + in.xi);
  const int64_t dy = in.yj - in.yi;
  Out o{hw::bbox_candidate(dx, dy, k.diameter), 0, 0};
  if (o.candidate) {
    o.sector = hw::contact_sector(dx, dy);
    o.l1 = (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy);
  }
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: test_contact_check_unit CONFIG [N]\n");
    return 2;
  }
  const hw::Constants k = rtl::constants_of(argv[1]);
  const uint64_t n_random = rtl::count_arg(argc, argv, 1000000);
  const int W = k.fmt.w;
  const int XW = 32;
  const int64_t D = k.diameter;
  rtl::Operands rng(0x43435521);

  // The extremes: every (dx, dy) of the list, in one column and across a boundary; the sector
  // boundaries; the words' and registers' limits.
  std::vector<In> extremes;
  const int64_t ds[] = {0, 1, -1, D - 1, -(D - 1), D, -D, D + 1, -(D + 1), D / 2, -(D / 2)};
  const int64_t wmax = (int64_t{1} << (W - 1)) - 1;
  for (int64_t dx : ds)
    for (int64_t dy : ds) {
      extremes.push_back({0, 0, 0, 0, dx, dy});
      extremes.push_back({1000 * D, 1001 * D, D / 4, -5, D / 4 - D + dx, -5 + dy});
      extremes.push_back({-7, -7, wmax - D - 1, -wmax + D + 1, wmax - D - 1 + dx, -wmax + D + 1 + dy});
    }
  for (int64_t t = 1; 443 * t < D; ++t)  // 443 ay = 256 ax exactly, and one LSB either side
    for (int sx : {1, -1})
      for (int sy : {1, -1})
        for (int64_t e : {-1, 0, 1}) {
          extremes.push_back({0, 0, 0, 0, sx * (443 * t + e), sy * 256 * t});
          extremes.push_back({0, 0, 0, 0, sx * 443 * t, sy * (256 * t + e)});
        }
  const int64_t bmax = (int64_t{1} << (XW - 1)) - 1;
  for (int64_t b : {bmax, -bmax - 1, int64_t{0}})
    for (int64_t x : {wmax, -wmax - 1, int64_t{0}}) {
      extremes.push_back({b, b, x, x, x, x});
      extremes.push_back({b, -b - 1, x, -x - 1, -x - 1, x});
    }

  VerilatedContext ctx;
  Vcontact_check_unit top{&ctx};
  std::deque<std::pair<In, Out>> pending;
  uint64_t fed = 0, checked = 0, candidates = 0, cycle = 0;
  int64_t latency = -1;
  const uint64_t total = extremes.size() + n_random;
  auto next = [&](uint64_t i) -> In {
    if (i < extremes.size()) return extremes[i];
    In in{};
    switch (rng.bits() % 4) {
      case 0:  // any words
        in = {rng.any(XW), rng.any(XW), rng.any(W), rng.any(W), rng.any(W), rng.any(W)};
        break;
      case 1:  // one column, j near i
      case 2:
        in.bi = in.bj = rng.any(XW);
        in.xi = rng.any(W);
        in.yi = rng.any(W);
        in.xj = rtl::Operands::sign_extend(static_cast<uint64_t>(in.xi + rng.in(-D - 2, D + 2)), W);
        in.yj = rtl::Operands::sign_extend(static_cast<uint64_t>(in.yi + rng.in(-D - 2, D + 2)), W);
        break;
      default: {  // across a boundary: bnd_j - bnd_i of up to a quarter of the word
        in.bi = rng.in(-bmax / 2, bmax / 2);
        in.bj = in.bi + rng.in(-(wmax / 4), wmax / 4);
        in.xi = rng.in(-wmax / 2, wmax / 2);
        in.yi = rng.any(W);
        in.xj = rtl::Operands::sign_extend(
            static_cast<uint64_t>(in.bi + in.xi - in.bj + rng.in(-D - 2, D + 2)), W);
        in.yj = rtl::Operands::sign_extend(static_cast<uint64_t>(in.yi + rng.in(-D - 2, D + 2)), W);
        break;
      }
    }
    return in;
  };
  while (checked < total) {
    const bool feed = fed < total;
    In in{};
    if (feed) {
      in = next(fed);
      top.bnd_i = rtl::word(in.bi, XW);
      top.bnd_j = rtl::word(in.bj, XW);
      top.xi = rtl::word(in.xi, W);
      top.yi = rtl::word(in.yi, W);
      top.xj = rtl::word(in.xj, W);
      top.yj = rtl::word(in.yj, W);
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
      const Out ro{top.candidate != 0, static_cast<int>(top.sector), static_cast<int64_t>(top.l1)};
      if (ro.candidate != eo.candidate || ro.sector != eo.sector || ro.l1 != eo.l1) {
        std::printf("FAIL at operand set %" PRIu64 ": bnd_i %" PRId64 " bnd_j %" PRId64 " xi %" PRId64
                    " yi %" PRId64 " xj %" PRId64 " yj %" PRId64 "\n"
                    "  model: candidate %d sector %d l1 %" PRId64 "\n  rtl:   candidate %d sector %d l1 %" PRId64 "\n",
                    checked, ei.bi, ei.bj, ei.xi, ei.yi, ei.xj, ei.yj, eo.candidate, eo.sector, eo.l1,
                    ro.candidate, ro.sector, ro.l1);
        return 1;
      }
      candidates += eo.candidate;
      ++checked;
    }
    if (cycle > total + 100) {
      std::printf("FAIL: out_valid missing (%" PRIu64 " of %" PRIu64 " results after %" PRIu64 " clocks)\n",
                  checked, total, cycle);
      return 1;
    }
  }
  top.final();
  // Fed on every clock, the last result arrives latency - 1 clocks after the last operands:
  // an initiation interval of one clock.
  if (cycle != total + static_cast<uint64_t>(latency) - 1) {
    std::printf("FAIL: %" PRIu64 " results took %" PRIu64 " clocks at latency %" PRId64 "\n", total, cycle, latency);
    return 1;
  }
  std::printf("contact check unit (%d-bit words): %" PRIu64 " operand sets (%zu extremes, %" PRIu64
              " random; %" PRIu64 " candidates) identical to the model; latency %" PRId64
              " clocks, one pair per clock (%" PRIu64 " clocks in all)\n",
              W, checked, extremes.size(), n_random, candidates, latency, cycle);
  return 0;
}
