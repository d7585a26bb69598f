// The force update and movement update units evaluated by their Verilated RTL
// (rtl/force_update_unit.v, rtl/movement_update_unit.v, built at tests/configs/dense.ini's
// parameters) in place of hw::force_contact and hw::move_particle: the engine's variant
// demvp_engine_rtl is compiled with DEMVP_DATAPATH_RTL, which routes those two functions here
// (sc_models/datapath/units.hpp). A force update call holds the operands at the unit's inputs
// for as many clocks as its latency; a movement update call offers the particle until the unit
// takes it (in_ready) and clocks it until out_valid. Each then reads the result and the
// saturation flags. One pair of Verilated
// models per thread (the engine's worker threads, docs/architecture.md).
#include <stdexcept>
#include <string>

#include "Vforce_update_unit.h"
#include "Vmovement_update_unit.h"
#include "datapath/units.hpp"
#include "harness.hpp"
#include "params_fu.hpp"
#include "params_mu.hpp"
#include "verilated.h"

namespace demvp::hw::rtl_datapath {
namespace {

constexpr int kFuLatency = 16;  // the module's header; its harness measures it
constexpr int kMuClocksMax = 64;  // the movement update unit answers within its latency (7)
constexpr int kDW = 24, kXW = 32;               // force_update_unit's DW, movement_update_unit's XW

struct Units {
  VerilatedContext ctx;
  Vforce_update_unit fu{&ctx};
  Vmovement_update_unit mu{&ctx};
};
Units& units() {
  thread_local Units u;
  return u;
}

bool fits(int64_t v, int w) { return v == rtl::Operands::sign_extend(static_cast<uint64_t>(v), w); }
[[noreturn]] void out_of_range(const char* unit, const char* what, int64_t v, int w) {
  throw std::runtime_error(std::string("the Verilated ") + unit + ": " + what + " = " + std::to_string(v) +
                           " does not fit its " + std::to_string(w) + "-bit port");
}

}  // namespace

// The configuration's constants must be those the units were Verilated with.
void check_constants(const Constants& k) {
  namespace f = rtl::params_fu;
  namespace m = rtl::params_mu;
  std::string diff;
  auto need = [&](const char* what, long long have, long long want) {
    if (have != want) diff += std::string(diff.empty() ? "" : ", ") + what + " " + std::to_string(have) +
                              " (the units: " + std::to_string(want) + ")";
  };
  need("word", k.fmt.w, f::W);
  need("pos.f", k.fmt.pos.f, f::PF);
  need("vel.f", k.fmt.vel.f, f::VF);
  need("product rounding", static_cast<int>(k.fmt.prod), f::PROD_MODE);
  need("table shift", k.lut_shift, 2 * f::PF - f::LUT_BITS);  // the engine keeps the table elsewhere
  need("kn raw", k.kn.raw, f::KN_RAW);
  need("kn f", k.kn.f, f::KN_F);
  need("kt raw", k.kt.raw, f::KT_RAW);
  need("kt f", k.kt.f, f::KT_F);
  need("cn raw", k.cn.raw, f::CN_RAW);
  need("cn f", k.cn.f, f::CN_F);
  need("ct raw", k.ct.raw, f::CT_RAW);
  need("ct f", k.ct.f, f::CT_F);
  need("mu raw", k.mu.raw, f::MU_RAW);
  need("mu f", k.mu.f, f::MU_F);
  need("movement rounding", static_cast<int>(k.fmt.move), m::MOVE_MODE);
  need("alpha raw", k.alpha.raw, m::ALPHA_RAW);
  need("alpha f", k.alpha.f, m::ALPHA_F);
  need("omega_to_angle raw", k.omega_to_angle.raw, m::O2A_RAW);
  need("omega_to_angle f", k.omega_to_angle.f, m::O2A_F);
  need("gravity", k.gravity, m::GRAVITY);
  if (!diff.empty())
    throw std::runtime_error(
        "the Verilated datapath units hold tests/configs/dense.ini's formats and constants "
        "(rtl/harness/rtl_datapath.cpp); this configuration's differ: " + diff);
}

ContactOut force_contact(const Constants& k, const ContactIn& in, SatCounts& sat) {
  check_constants(k);
  const int W = k.fmt.w;
  if (!fits(in.dx, kDW)) out_of_range("force update unit", "dx", in.dx, kDW);
  if (!fits(in.dy, kDW)) out_of_range("force update unit", "dy", in.dy, kDW);
  if (!fits(in.dvx, W + 1)) out_of_range("force update unit", "dvx", in.dvx, W + 1);
  if (!fits(in.dvy, W + 1)) out_of_range("force update unit", "dvy", in.dvy, W + 1);
  for (int64_t v : {in.wi, in.wj, in.fs_old})
    if (!fits(v, W)) out_of_range("force update unit", "wi, wj or fs_old", v, W);
  Vforce_update_unit& u = units().fu;
  u.dx = static_cast<uint32_t>(in.dx) & ((1u << kDW) - 1);
  u.dy = static_cast<uint32_t>(in.dy) & ((1u << kDW) - 1);
  u.dvx = static_cast<uint32_t>(in.dvx) & ((1u << (W + 1)) - 1);
  u.dvy = static_cast<uint32_t>(in.dvy) & ((1u << (W + 1)) - 1);
  u.wi = static_cast<uint16_t>(in.wi);
  u.wj = static_cast<uint16_t>(in.wj);
  u.fs_old = static_cast<uint16_t>(in.fs_old);
  u.in_valid = 1;
  for (int c = 0; c < kFuLatency; ++c) rtl::clock(u);
  ContactOut out;
  out.touching = u.touching != 0;
  out.fn = rtl::port_signed(u.fn, W);
  out.fs = rtl::port_signed(u.fs, W);
  out.fx = rtl::port_signed(u.fx, W);
  out.fy = rtl::port_signed(u.fy, W);
  out.m = rtl::port_signed(u.m, W);
  sat[Sat::fu_dv] += u.sat_dv;
  sat[Sat::fu_normal] += u.sat_normal;
  sat[Sat::fu_fn] += u.sat_fn;
  sat[Sat::fu_fs] += u.sat_fs;
  sat[Sat::fu_ft] += u.sat_ft;
  sat[Sat::fu_fsum] += u.sat_fsum;
  return out;
}

void move_particle(const Constants& k, MoveState& s, int64_t fx, int64_t fy, int64_t m, int64_t x_base,
                   SatCounts& sat) {
  check_constants(k);
  const int W = k.fmt.w;
  for (int64_t v : {s.x, s.y, s.theta, s.vx, s.vy, s.w, fx, fy, m})
    if (!fits(v, W)) out_of_range("movement update unit", "a state or force word", v, W);
  for (int64_t v : {x_base, k.width, k.half_height})
    if (!fits(v, kXW)) out_of_range("movement update unit", "x_base, width or half_height", v, kXW);
  Vmovement_update_unit& u = units().mu;
  u.x = static_cast<uint16_t>(s.x);
  u.y = static_cast<uint16_t>(s.y);
  u.theta = static_cast<uint16_t>(s.theta);
  u.vx = static_cast<uint16_t>(s.vx);
  u.vy = static_cast<uint16_t>(s.vy);
  u.w = static_cast<uint16_t>(s.w);
  u.fx = static_cast<uint16_t>(fx);
  u.fy = static_cast<uint16_t>(fy);
  u.m = static_cast<uint16_t>(m);
  u.x_base = static_cast<uint32_t>(x_base);
  u.width = static_cast<uint32_t>(k.width);
  u.half_height = static_cast<uint32_t>(k.half_height);
  u.reflect = k.walls == WallKind::reflect;
  u.in_valid = 1;
  int c = 0;
  for (bool taken = false; !taken; ++c) {
    if (c == kMuClocksMax) throw std::runtime_error("the Verilated movement update unit does not take a particle");
    u.eval();
    taken = u.in_ready != 0;
    rtl::clock(u);
  }
  u.in_valid = 0;
  for (; !u.out_valid; ++c) {
    if (c == kMuClocksMax) throw std::runtime_error("the Verilated movement update unit gives no result");
    rtl::clock(u);
  }
  s = {rtl::port_signed(u.x_o, kXW), rtl::port_signed(u.y_o, kXW), rtl::port_signed(u.theta_o, W),
       rtl::port_signed(u.vx_o, W), rtl::port_signed(u.vy_o, W), rtl::port_signed(u.w_o, W)};
  sat[Sat::mu_v] += u.sat_v;
  sat[Sat::mu_omega] += u.sat_w;
  sat[Sat::mu_pos] += u.sat_pos;
}

}  // namespace demvp::hw::rtl_datapath
