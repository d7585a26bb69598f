// What each arithmetic unit of the FPGA computes, as pure functions over the datapath formats
// (paper sections 4.3.2-4.3.4, Figs. 4-6, Tables 1-4). The functional engine and, through it,
// the SystemC units call exactly these; the float reference implements the same law in float
// (docs/physics.md). Every rounding is explicit and symmetric, so that a contact evaluated from
// either side gives exactly opposite forces.
#pragma once

#include <cstdint>
#include <cstdlib>

#include "datapath/formats.hpp"

namespace demvp::hw {

namespace detail {
// The rounding modes and the number formats, either as run-time values (RuntimeModes: any
// Constants) or as compile-time constants (FixedModes: the modes; FixedFormats: the modes and
// the formats of one word length and pos/vel fraction bits). A caller that knows them, such as
// the engine's column loops, has the mode switches and the format shifts folded away. Every
// variant runs the same code, so the results agree bit for bit (tests/unit/test_datapath_paths.cpp).
// The formats are read through pos(k), vel(k), nrm(k) and word(k): from k unless fixed.
// The formats and the constants that follow from them, read from k.
struct FormatsOf {
  static const fx::Format& pos(const Constants& k) { return k.fmt.pos; }
  static const fx::Format& vel(const Constants& k) { return k.fmt.vel; }
  static const fx::Format& nrm(const Constants& k) { return k.fmt.nrm; }
  static int word(const Constants& k) { return k.fmt.w; }
  static int64_t diameter(const Constants& k) { return k.diameter; }  // 2R, pos raw
  static int64_t radius(const Constants& k) { return k.radius; }
  static int64_t d2_contact(const Constants& k) { return k.d2_contact; }
  static const fx::Kcm& omega_to_angle(const Constants& k) { return k.omega_to_angle; }
};
struct RuntimeModes : FormatsOf {
  fx::Round move, prod;
  RuntimeModes(fx::Round move_, fx::Round prod_) : move(move_), prod(prod_) {}
};
template <fx::Round Move, fx::Round Prod>
struct FixedModes : FormatsOf {
  static constexpr fx::Round move = Move, prod = Prod;
};
// W-bit words, PF fraction bits of positions, VF of velocities, W - 2 of the unit normal, and
// 2R = 2^PF (make_constants). Only for a k whose formats are these: matches(k).
template <fx::Round Move, fx::Round Prod, int W, int PF, int VF>
struct FixedFormats {
  static constexpr fx::Round move = Move, prod = Prod;
  static constexpr fx::Format pos(const Constants&) { return {W, PF}; }
  static constexpr fx::Format vel(const Constants&) { return {W, VF}; }
  static constexpr fx::Format nrm(const Constants&) { return {W, W - 2}; }
  static constexpr int word(const Constants&) { return W; }
  static constexpr int64_t diameter(const Constants&) { return int64_t{1} << PF; }
  static constexpr int64_t radius(const Constants&) { return int64_t{1} << (PF - 1); }
  static constexpr int64_t d2_contact(const Constants&) { return int64_t{1} << (2 * PF); }
  // The KCM of 2^(W - VF) / (2 pi) (make_constants): the constant is 0.64 2^(W - VF - 2), so
  // fx::Kcm::make gives it VF + 1 fraction bits and the raw value round(2^(W + 1) / (2 pi)).
  static constexpr fx::Kcm omega_to_angle(const Constants&) {
    return {static_cast<int64_t>(static_cast<double>(int64_t{1} << (W + 1)) /
                                     (2 * 3.14159265358979323846) + 0.5),
            VF + 1};
  }
  // k has these formats and product rounding (all the force unit uses), and this movement
  // rounding too.
  static bool matches_formats(const Constants& k) {
    return k.fmt.w == W && k.fmt.pos.w == W && k.fmt.pos.f == PF && k.fmt.vel.w == W &&
           k.fmt.vel.f == VF && k.fmt.nrm.w == W && k.fmt.nrm.f == W - 2 && k.fmt.prod == Prod &&
           k.diameter == diameter(k) && k.radius == radius(k) && k.d2_contact == d2_contact(k) &&
           k.omega_to_angle.raw == omega_to_angle(k).raw && k.omega_to_angle.f == omega_to_angle(k).f;
  }
  static bool matches(const Constants& k) { return matches_formats(k) && k.fmt.move == Move; }
};
inline RuntimeModes modes_of(const Constants& k) { return {k.fmt.move, k.fmt.prod}; }

}  // namespace detail

// Operation counts per evaluation, for the resource model and the docs (compare Table 4).
struct OpCounts {
  int adders, subtractors, multipliers, kcms, dividers, luts, comparators;
};

// Contact check unit (section 4.3.2, Fig. 4): the bounding-box filter |dx| < 2R and |dy| < 2R.
// dx is formed from column-relative x and the two columns' boundary registers (two adders),
// dy from y (a subtractor; the second subtractor forms the column offset).
constexpr OpCounts kContactCheckOps{2, 2, 0, 0, 0, 0, 4};
inline bool bbox_candidate(int64_t dx, int64_t dy, int64_t diameter) {
  // -D < dx < D as one unsigned comparison (dx + D - 1 wraps for dx <= -D), the three tests
  // combined without branches (speed only: the outcome is badly predicted). |dx|, |dy| < 2^62.
  const uint64_t span = 2 * static_cast<uint64_t>(diameter) - 2;
  return (diameter > 0) & (static_cast<uint64_t>(dx + diameter - 1) <= span) &
         (static_cast<uint64_t>(dy + diameter - 1) <= span);
}

// The direction sector of a candidate pair (fpga.slot_policy = sector; docs/hardware-rules.md):
// (dx, dy) = neighbour minus self, pos raw. Six 60-degree sectors centred on 0, 60, ..., 300
// degrees, the slot index of the contact: with equal discs each of up to six neighbours lies in
// its own sector unless the discs overlap deeply. The 30-degree boundaries |dy| = |dx| tan 30
// are tested as 443 |dy| < 256 |dx| (443 / 256 = 1.7305 for sqrt(3): a constant-coefficient
// multiplier and a comparator), the others by signs alone. The rule is odd: the two records of a
// pair get opposite sectors, s and s + 3 (mod 6), except for coincident centres (both 4).
constexpr int kSectors = 6;
inline int contact_sector(int64_t dx, int64_t dy) {
  const int64_t ax = dx < 0 ? -dx : dx, ay = dy < 0 ? -dy : dy;
  if (443 * ay < 256 * ax) return dx > 0 ? 0 : 3;
  if (dy > 0) return dx >= 0 ? 1 : 2;
  return dx <= 0 ? 4 : 5;
}

// Force update unit (section 4.3.3, Fig. 5), one contact from particle i's side.
struct ContactIn {
  int64_t dx, dy;    // xj - xi, yj - yi, pos raw
  int64_t dvx, dvy;  // vj - vi, vel raw (already formed; the unit's subtractors)
  int64_t wi, wj;    // angular velocities, vel raw (rad/step)
  int64_t fs_old;    // stored shear spring force, vel raw
};
struct ContactOut {
  bool touching = false;  // true overlap (the bounding box admits pairs that do not touch)
  int64_t fn = 0;         // normal force magnitude
  int64_t fs = 0;         // shear spring force to store
  int64_t fx = 0, fy = 0; // force on i
  int64_t m = 0;          // moment on i divided by R (= tangential force)
};
constexpr OpCounts kForceUpdateOps{8, 6, 12, 6, 1, 1, 6};

#ifdef DEMVP_DATAPATH_RTL
// The Verilated RTL of the force and movement units (rtl/harness/rtl_datapath.cpp), which
// force_contact and move_particle call instead of their own arithmetic when the engine is built
// with DEMVP_DATAPATH_RTL (the library demvp_engine_rtl of rtl/CMakeLists.txt; docs/rtl.md).
struct MoveState;
namespace rtl_datapath {
ContactOut force_contact(const Constants& k, const ContactIn& in, SatCounts& sat);
void move_particle(const Constants& k, MoveState& s, int64_t fx, int64_t fy, int64_t m, int64_t x_base,
                   SatCounts& sat);
}  // namespace rtl_datapath
#endif

// md: k's rounding modes (detail::modes_of(k)), possibly as compile-time constants.
template <class Modes>
inline ContactOut force_contact(const Constants& k, const Modes& md, const ContactIn& in,
                                SatCounts& sat) {
#ifdef DEMVP_DATAPATH_RTL
  (void)md;
  return rtl_datapath::force_contact(k, in, sat);
#endif
  ContactOut out;
  const fx::Format P = md.pos(k);
  const fx::Format V = md.vel(k);
  const fx::Format N = md.nrm(k);
  const fx::Round r = md.prod;
  const int64_t d2 = in.dx * in.dx + in.dy * in.dy;  // two multipliers, one adder
  if (d2 >= md.d2_contact(k)) return out;             // not touching: history is dropped
  out.touching = true;
  const int64_t dist = k.lut[static_cast<size_t>(d2 >> k.lut_shift)];  // LUT instead of sqrt
  const int64_t delta = md.diameter(k) - dist;                          // overlap, pos raw
  const int64_t nx = fx::div(in.dx, P.f, dist, P.f, N, r, sat[Sat::fu_normal]);
  const int64_t ny = fx::div(in.dy, P.f, dist, P.f, N, r, sat[Sat::fu_normal]);
  // Relative velocity in the contact frame.
  const int64_t dvx = fx::saturate(in.dvx, V, sat[Sat::fu_dv]);
  const int64_t dvy = fx::saturate(in.dvy, V, sat[Sat::fu_dv]);
  uint64_t& sdv = sat[Sat::fu_dv];
  const int64_t vn = fx::add(fx::mul(dvx, V.f, nx, N.f, V, r, sdv), V.f,
                             fx::mul(dvy, V.f, ny, N.f, V, r, sdv), V.f, V, r, sdv);
  const int64_t spin = fx::quantise(in.wi + in.wj, V.f + 1, V, r, sdv);  // R (wi + wj), R = d/2
  const int64_t vt =
      fx::sub(fx::sub(fx::mul(dvy, V.f, nx, N.f, V, r, sdv), V.f,
                      fx::mul(dvx, V.f, ny, N.f, V, r, sdv), V.f, V, r, sdv),
              V.f, spin, V.f, V, r, sdv);
  // Normal force: spring minus dashpot, never attractive.
  int64_t fn = fx::sub(k.kn.apply(delta, P.f, V, r, sat[Sat::fu_fn]), V.f,
                       k.cn.apply(vn, V.f, V, r, sat[Sat::fu_fn]), V.f, V, r, sat[Sat::fu_fn]);
  if (fn < 0) fn = 0;
  // Shear spring with Coulomb limit, then the dashpot, limited again.
  const int64_t limit = k.mu.apply(fn, V.f, V, r, sat[Sat::fu_fs]);
  int64_t fs = fx::add(in.fs_old, V.f, k.kt.apply(vt, V.f, V, r, sat[Sat::fu_fs]), V.f, V, r,
                       sat[Sat::fu_fs]);
  if (fs > limit) fs = limit;
  if (fs < -limit) fs = -limit;
  int64_t ft = fx::add(fs, V.f, k.ct.apply(vt, V.f, V, r, sat[Sat::fu_ft]), V.f, V, r,
                       sat[Sat::fu_ft]);
  if (ft > limit) ft = limit;
  if (ft < -limit) ft = -limit;
  // Force on i: -Fn n + Ft t with t = (-ny, nx).
  uint64_t& sf = sat[Sat::fu_fsum];
  out.fx = fx::sub(-fx::mul(fn, V.f, nx, N.f, V, r, sf), V.f, fx::mul(ft, V.f, ny, N.f, V, r, sf),
                   V.f, V, r, sf);
  out.fy = fx::add(-fx::mul(fn, V.f, ny, N.f, V, r, sf), V.f, fx::mul(ft, V.f, nx, N.f, V, r, sf),
                   V.f, V, r, sf);
  out.fn = fn;
  out.fs = fs;
  out.m = ft;
  return out;
}
inline ContactOut force_contact(const Constants& k, const ContactIn& in, SatCounts& sat) {
  return force_contact(k, detail::modes_of(k), in, sat);
}

// A frictionless spring wall (docs/physics.md): h is the distance from the centre to the wall
// (pos raw), v_in the velocity component towards the wall (vel raw). Returns the force
// magnitude pushing away from the wall (0 when not touching).
constexpr OpCounts kWallOps{0, 2, 0, 2, 0, 0, 1};
template <class Modes>
inline int64_t wall_force(const Constants& k, const Modes& md, int64_t h, int64_t v_in,
                          SatCounts& sat) {
  const int64_t radius = md.radius(k);
  if (h >= radius) return 0;
  const fx::Format V = md.vel(k);
  const fx::Round r = md.prod;
  uint64_t& s = sat[Sat::fu_wall];
  int64_t f = fx::add(k.kn.apply(radius - h, md.pos(k).f, V, r, s), V.f,
                      k.cn.apply(v_in, V.f, V, r, s), V.f, V, r, s);
  return f < 0 ? 0 : f;
}
inline int64_t wall_force(const Constants& k, int64_t h, int64_t v_in, SatCounts& sat) {
  return wall_force(k, detail::modes_of(k), h, v_in, sat);
}

// Movement update unit (section 4.3.4, Fig. 6): three pipelines, (x, vx), (y, vy), (theta, w).
struct MoveState {
  int64_t x, y, theta, vx, vy, w;  // x relative to the column's left boundary
};
constexpr OpCounts kMovementOps{8, 0, 0, 15, 0, 0, 4};

namespace detail {
// Cundall local damping: f - alpha |f| sign(v).
template <class Modes>
inline int64_t damp(const Constants& k, const Modes& md, int64_t f, int64_t v, uint64_t& s) {
  // f == 0 short cut (speed only): alpha |0| quantises to 0 without saturating, so f stays 0.
  if (v == 0 || f == 0 || k.alpha.raw == 0) return f;
  const fx::Format V = md.vel(k);
  const int64_t a = k.alpha.apply(f < 0 ? -f : f, V.f, V, md.prod, s);
  return fx::saturate(v > 0 ? f - a : f + a, V, s);
}
inline int64_t damp(const Constants& k, int64_t f, int64_t v, uint64_t& s) {
  return damp(k, modes_of(k), f, v, s);
}
// Reflecting wall at `lo` (centre may not go below lo): mirror position, velocity inwards.
inline void reflect_low(int64_t& pos, int64_t& v, int64_t lo) {
  if (pos < lo) { pos = 2 * lo - pos; v = v < 0 ? -v : v; }
}
inline void reflect_high(int64_t& pos, int64_t& v, int64_t hi) {
  if (pos > hi) { pos = 2 * hi - pos; v = v > 0 ? -v : v; }
}
}  // namespace detail

// x_base: the column's left boundary (pos raw, control-unit register). fx, fy, m: the sums the
// force update unit wrote back (vel raw). md: k's rounding modes (detail::modes_of(k)), possibly
// as compile-time constants.
template <class Modes>
inline void move_particle(const Constants& k, const Modes& md, MoveState& s, int64_t fx_,
                          int64_t fy_, int64_t m, int64_t x_base, SatCounts& sat) {
#ifdef DEMVP_DATAPATH_RTL
  (void)md;
  return rtl_datapath::move_particle(k, s, fx_, fy_, m, x_base, sat);
#endif
  const fx::Format P = md.pos(k);
  const fx::Format V = md.vel(k);
  uint64_t& sv = sat[Sat::mu_v];
  uint64_t& sw = sat[Sat::mu_omega];
  // In free flight (no force and moment but gravity) every damped term is 0: detail::damp gives
  // 0 for f = 0, and fy - gravity = 0 does not saturate. They are not formed then (speed only).
  const bool free_flight = (fx_ | m) == 0 && fy_ == k.gravity;
  const int64_t fxd = free_flight ? 0 : detail::damp(k, md, fx_, s.vx, sv);
  const int64_t fyd =
      free_flight ? 0 : detail::damp(k, md, fx::saturate(fy_ - k.gravity, V, sv), s.vy, sv);
  const int64_t mdamp = free_flight ? 0 : detail::damp(k, md, m, s.w, sw);
  s.vx = fx::saturate(s.vx + fxd, V, sv);
  s.vy = fx::saturate(s.vy + fyd, V, sv);
  uint64_t& sp = sat[Sat::mu_pos];
  s.x = fx::saturate(s.x + fx::requantise(s.vx, V.f - P.f, md.move), P, sp);
  s.y = fx::saturate(s.y + fx::requantise(s.vy, V.f - P.f, md.move), P, sp);
  s.w = fx::saturate(s.w + 4 * mdamp, V, sw);  // dw = M dt^2 / I = 4 Ft for R = d/2, I = m R^2/2
  const fx::Kcm o2a = md.omega_to_angle(k);
  s.theta = fx::wrap(s.theta + fx::requantise(s.w * o2a.raw, o2a.f,
                                               md.prod),
                     md.word(k));
  if (k.walls == WallKind::reflect) {
    const int64_t radius = md.radius(k);
    int64_t xg = x_base + s.x;
    detail::reflect_low(xg, s.vx, radius);
    detail::reflect_high(xg, s.vx, k.width - radius);
    s.x = xg - x_base;
    detail::reflect_low(s.y, s.vy, -k.half_height + radius);
    detail::reflect_high(s.y, s.vy, k.half_height - radius);
  }
}
inline void move_particle(const Constants& k, MoveState& s, int64_t fx_, int64_t fy_, int64_t m,
                          int64_t x_base, SatCounts& sat) {
  move_particle(k, detail::modes_of(k), s, fx_, fy_, m, x_base, sat);
}

}  // namespace demvp::hw
