// rtl/movement_update_unit.v against the model, bit for bit: hw::move_particle
// (sc_models/datapath/units.hpp) with the configuration's constants, for random particles
// (the words uniform or at their extremes: 0, +-1, the symmetric limits, -2^(W-1)), small
// realistic ones, and particles at and around the reflecting walls, with the saturation counts
// mu_v, mu_omega and mu_pos compared too; the unit's latency and initiation interval measured.
//   test_movement_update_unit CONFIG [N]
#include <array>
#include <deque>

#include "Vmovement_update_unit.h"
#include "datapath/units.hpp"
#include "harness.hpp"
#include "rtl_constants.hpp"
#include "verilated.h"

using namespace demvp;

namespace {

struct In {
  hw::MoveState s;
  int64_t fx, fy, m;
  int64_t x_base, width, half_height;
  bool reflect;
};
struct Out {
  hw::MoveState s;
  uint64_t sv, sw, sp;
};

Out model(hw::Constants k, const In& in) {
  k.walls = in.reflect ? WallKind::reflect : WallKind::spring;
  k.width = in.width;
  k.half_height = in.half_height;
  hw::SatCounts sat;
  Out o{in.s, 0, 0, 0};
  hw::move_particle(k, o.s, in.fx, in.fy, in.m, in.x_base, sat);
  o.sv = sat[hw::Sat::mu_v];
  o.sw = sat[hw::Sat::mu_omega];
  o.sp = sat[hw::Sat::mu_pos];
  return o;
}

void print(const char* who, const Out& o) {
  std::printf("  %s: x %" PRId64 " y %" PRId64 " theta %" PRId64 " vx %" PRId64 " vy %" PRId64
              " w %" PRId64 "; saturations mu.v %" PRIu64 " mu.omega %" PRIu64 " mu.pos %" PRIu64 "\n",
              who, o.s.x, o.s.y, o.s.theta, o.s.vx, o.s.vy, o.s.w, o.sv, o.sw, o.sp);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: test_movement_update_unit CONFIG [N]\n");
    return 2;
  }
  const hw::Constants k = rtl::constants_of(argv[1]);
  const uint64_t n_random = rtl::count_arg(argc, argv, 1000000);
  const int W = k.fmt.w;
  const int XW = 32;
  const int64_t R = k.radius, M = (int64_t{1} << (W - 1)) - 1;
  rtl::Operands rng(0x4d555f31);

  // The extremes: every word at each of its limits with the others 0 or at the limits, the
  // walls touched exactly, the free flight.
  std::vector<In> extremes;
  const int64_t lim[] = {0, 1, -1, M, -M, -M - 1};
  for (int64_t a : lim)
    for (int64_t b : lim)
      for (int64_t c : lim) {
        extremes.push_back({{a, b, c, b, c, a}, c, a, b, 0, 64 * R, M, false});
        extremes.push_back({{b, c, a, c, a, b}, a, b, c, 0, 64 * R, M, true});
        extremes.push_back({{a, a, a, b, b, b}, c, c, c, 100 * R, 200 * R, M / 2, true});
      }
  for (int64_t d = -3; d <= 3; ++d)  // x_base + x and y at the walls, +-3 LSB, velocities +-
    for (int64_t v : {int64_t{-1000}, int64_t{0}, int64_t{1000}}) {
      const int64_t width = 230 * R, hh = 20 * R;
      extremes.push_back({{R + d, R - hh + d, 0, v, v, 0}, 0, k.gravity, 0, 0, width, hh, true});
      extremes.push_back({{width - R + d - 200 * R, hh - R + d, 0, v, v, 0}, 0, k.gravity, 0,
                          200 * R, width, hh, true});
    }
  extremes.push_back({{5, 6, 7, 8, 9, 10}, 0, k.gravity, 0, 0, 64 * R, M, false});  // free flight

  auto next = [&](uint64_t i) -> In {
    if (i < extremes.size()) return extremes[i];
    In in{};
    const unsigned kind = static_cast<unsigned>(rng.bits() % 4);
    if (kind == 0) {  // small, realistic
      in.s = {rng.in(-M, M), rng.in(-M, M), rng.any(W), rng.in(-4000, 4000), rng.in(-4000, 4000),
              rng.in(-4000, 4000)};
      in.fx = rng.in(-300, 300);
      in.fy = k.gravity + rng.in(-300, 300);
      in.m = rng.in(-300, 300);
    } else {
      in.s = {rng.edgy(W), rng.edgy(W), rng.any(W), rng.edgy(W), rng.edgy(W), rng.edgy(W)};
      in.fx = rng.edgy(W);
      in.fy = rng.edgy(W);
      in.m = rng.edgy(W);
    }
    in.reflect = (rng.bits() & 1) != 0;
    in.width = rng.in(2 * R, int64_t{1} << 24);
    switch (rng.bits() % 3) {
      case 0: in.x_base = 0; break;
      case 1: in.x_base = std::max<int64_t>(0, in.width - rng.in(0, 2 * M)); break;
      default: in.x_base = rng.in(0, in.width); break;
    }
    in.half_height = rng.in(R + 1, M + 1);
    if (kind == 1) {  // near a wall
      in.s.y = rtl::Operands::sign_extend(
          static_cast<uint64_t>((rng.bits() & 1 ? in.half_height : -in.half_height) + rng.in(-2 * R, 2 * R)), W);
    }
    return in;
  };

  // The unit takes a particle at an edge where in_valid and in_ready are both 1. Operand sets
  // are offered as soon as the previous one is taken, but for a gap of 1 to 7 idle clocks
  // before every 1,000th (the unit must then wait and restart). The harness measures, not
  // assumes, the initiation interval (the clocks between two particles taken while the next one
  // was offered all along) and the latency (from the edge that takes a particle to the edge
  // whose out_valid gives its results, counting both).
  VerilatedContext ctx;
  Vmovement_update_unit top{&ctx};
  struct Pending {
    In in;
    Out out;
    uint64_t taken;  // the clock whose edge took it
  };
  std::deque<Pending> pending;
  uint64_t fed = 0, checked = 0, cycle = 0;
  std::array<uint64_t, 3> sats{};  // operand sets with a saturation: mu_v, mu_omega, mu_pos
  uint64_t reflected = 0;
  rtl::Span latency, interval;  // measured
  uint64_t last_taken = 0, gaps = 0;
  bool offered_since_taken = false;  // the next set was offered on every clock since the last was taken
  int idle = 0;
  In cur{};
  bool have = false;
  const uint64_t total = extremes.size() + n_random;
  while (checked < total) {
    if (!have && fed < total) {
      cur = next(fed);
      have = true;
      for (int64_t v : {cur.s.x, cur.s.y, cur.s.theta, cur.s.vx, cur.s.vy, cur.s.w, cur.fx, cur.fy, cur.m})
        if (v != rtl::Operands::sign_extend(static_cast<uint64_t>(v), W)) {
          std::printf("harness error: operand set %" PRIu64 " has a word outside %d bits (%" PRId64 ")\n", fed, W, v);
          return 2;
        }
      if (fed > 0 && fed % 1000 == 0) {
        idle = 1 + static_cast<int>((fed / 1000) % 7);
        ++gaps;
      }
    }
    const bool offer = have && idle == 0;
    if (offer) {
      top.x = rtl::word(cur.s.x, W);
      top.y = rtl::word(cur.s.y, W);
      top.theta = rtl::word(cur.s.theta, W);
      top.vx = rtl::word(cur.s.vx, W);
      top.vy = rtl::word(cur.s.vy, W);
      top.w = rtl::word(cur.s.w, W);
      top.fx = rtl::word(cur.fx, W);
      top.fy = rtl::word(cur.fy, W);
      top.m = rtl::word(cur.m, W);
      top.x_base = rtl::word(cur.x_base, XW);
      top.width = rtl::word(cur.width, XW);
      top.half_height = rtl::word(cur.half_height, XW);
      top.reflect = cur.reflect;
    }
    top.in_valid = offer;
    top.eval();
    const bool taken = offer && top.in_ready;
    rtl::clock(top);
    ++cycle;
    if (idle > 0) {
      --idle;
      offered_since_taken = false;
    }
    if (taken) {
      if (fed > 0 && offered_since_taken) interval.add(cycle - last_taken);
      last_taken = cycle;
      offered_since_taken = true;
      pending.push_back({cur, model(k, cur), cycle});
      ++fed;
      have = false;
    }
    if (top.out_valid) {
      if (pending.empty()) {
        std::printf("FAIL: out_valid at clock %" PRIu64 " with no operand set in the unit\n", cycle);
        return 1;
      }
      const Pending p = pending.front();
      pending.pop_front();
      latency.add(cycle - p.taken + 1);
      const In& ei = p.in;
      const Out& eo = p.out;
      Out ro;
      ro.s = {rtl::port_signed(top.x_o, XW), rtl::port_signed(top.y_o, XW),
              rtl::port_signed(top.theta_o, W), rtl::port_signed(top.vx_o, W),
              rtl::port_signed(top.vy_o, W), rtl::port_signed(top.w_o, W)};
      ro.sv = top.sat_v;
      ro.sw = top.sat_w;
      ro.sp = top.sat_pos;
      const bool same = ro.s.x == eo.s.x && ro.s.y == eo.s.y && ro.s.theta == eo.s.theta &&
                        ro.s.vx == eo.s.vx && ro.s.vy == eo.s.vy && ro.s.w == eo.s.w &&
                        ro.sv == eo.sv && ro.sw == eo.sw && ro.sp == eo.sp;
      if (!same) {
        std::printf("FAIL at operand set %" PRIu64 ": x %" PRId64 " y %" PRId64 " theta %" PRId64
                    " vx %" PRId64 " vy %" PRId64 " w %" PRId64 " fx %" PRId64 " fy %" PRId64
                    " m %" PRId64 " x_base %" PRId64 " width %" PRId64 " half_height %" PRId64
                    " reflect %d\n",
                    checked, ei.s.x, ei.s.y, ei.s.theta, ei.s.vx, ei.s.vy, ei.s.w, ei.fx, ei.fy, ei.m,
                    ei.x_base, ei.width, ei.half_height, ei.reflect);
        print("model", eo);
        print("rtl  ", ro);
        return 1;
      }
      sats[0] += eo.sv != 0;
      sats[1] += eo.sw != 0;
      sats[2] += eo.sp != 0;
      if (ei.reflect) {  // a wall changed something: the same particle without walls differs
        In free = ei;
        free.reflect = false;
        const Out fo = model(k, free);
        reflected += fo.s.x != eo.s.x || fo.s.y != eo.s.y || fo.s.vx != eo.s.vx || fo.s.vy != eo.s.vy;
      }
      ++checked;
    }
    if (cycle > 64 * (total + 1)) {
      std::printf("FAIL: out_valid missing (%" PRIu64 " of %" PRIu64 " results after %" PRIu64 " clocks)\n",
                  checked, total, cycle);
      return 1;
    }
  }
  top.final();
  // One latency and one initiation interval for every particle: a unit whose timing depended on
  // its operands or on the gaps would show a span.
  if (!latency.fixed() || !interval.fixed()) {
    std::printf("FAIL: the timing varies: latency %s clocks, initiation interval %s clocks\n",
                latency.str().c_str(), interval.str().c_str());
    return 1;
  }
  std::printf("movement update unit (%d-bit words): %" PRIu64 " operand sets (%zu extremes, %" PRIu64
              " random) identical to the model; saturating: mu.v %" PRIu64 ", mu.omega %" PRIu64
              ", mu.pos %" PRIu64 "; %" PRIu64 " reflected at a wall; measured: latency %s clocks, "
              "initiation interval %s clocks (%" PRIu64 " intervals; %" PRIu64 " idle gaps; %" PRIu64
              " clocks in all)\n",
              W, checked, extremes.size(), n_random, sats[0], sats[1], sats[2], reflected,
              latency.str().c_str(), interval.str().c_str(), interval.n, gaps, cycle);
  return 0;
}
