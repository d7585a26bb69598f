#include "datapath/formats.hpp"

#include <cmath>
#include <sstream>

namespace demvp::hw {

const char* sat_name(Sat s) {
  static const char* names[] = {"fu.dv", "fu.normal", "fu.fn", "fu.fs", "fu.ft", "fu.fsum",
                                "fu.msum", "fu.wall", "mu.v", "mu.omega", "mu.pos", "host.load"};
  return names[static_cast<int>(s)];
}

uint64_t SatCounts::total() const {
  uint64_t t = 0;
  for (uint64_t v : n) t += v;
  return t;
}

SatCounts& SatCounts::operator+=(const SatCounts& o) {
  for (size_t i = 0; i < n.size(); ++i) n[i] += o.n[i];
  return *this;
}

static fx::Round movement_round(Rounding r) {
  switch (r) {
    case Rounding::zero: return fx::Round::trn_zero;
    case Rounding::nearest: return fx::Round::rnd_inf;
    case Rounding::floor: return fx::Round::trn;
  }
  return fx::Round::trn_zero;
}

Constants make_constants(const Config& cfg, const Physics& p) {
  Constants k;
  const int w = cfg.fpga.word_bits;
  k.fmt.w = w;
  k.fmt.pos = {w, cfg.fpga.pos_frac_bits};
  k.fmt.vel = {w, cfg.fpga.vel_frac_bits};
  k.fmt.nrm = {w, w - 2};
  k.fmt.move = movement_round(cfg.fpga.movement_rounding);
  const double dt = p.dt, m = p.mass, d = p.diameter;
  k.dt = dt;
  k.diameter_m = d;
  k.kn = fx::Kcm::make(p.kn * dt * dt / m, w);
  k.kt = fx::Kcm::make(p.kt * dt * dt / m, w);
  k.cn = fx::Kcm::make(p.gamma_n * dt / m, w);
  k.ct = fx::Kcm::make(p.gamma_t * dt / m, w);
  k.mu = fx::Kcm::make(p.friction, w);
  k.alpha = fx::Kcm::make(p.local_damping, w);
  k.omega_to_angle = fx::Kcm::make(std::ldexp(1.0, w - k.fmt.vel.f) / (2 * M_PI), w);
  uint64_t sat = 0;
  k.gravity = fx::from_double(p.gravity * dt * dt / d, k.fmt.vel, sat);
  k.diameter = int64_t{1} << k.fmt.pos.f;
  k.radius = k.diameter / 2;
  k.d2_contact = k.diameter * k.diameter;
  const int lut_bits = std::min(cfg.fpga.lut_bits, 2 * k.fmt.pos.f);
  k.lut_shift = 2 * k.fmt.pos.f - lut_bits;
  k.lut.resize(size_t{1} << lut_bits);
  for (size_t i = 0; i < k.lut.size(); ++i) {
    const double d2 = (static_cast<double>(i) + 0.5) * std::ldexp(1.0, k.lut_shift);
    k.lut[i] = static_cast<int32_t>(std::max(1.0, std::nearbyint(std::sqrt(d2))));
  }
  k.width = static_cast<int64_t>(std::llround(std::ldexp(p.width / d, k.fmt.pos.f)));
  k.half_height = static_cast<int64_t>(std::llround(std::ldexp(p.height / d / 2, k.fmt.pos.f)));
  k.walls = p.walls;
  return k;
}

std::string describe(const Constants& k) {
  std::ostringstream o;
  auto fmt = [&](const char* name, const fx::Format& f, const char* unit) {
    o << "  " << name << ": Q" << (f.w - f.f - 1) << "." << f.f << " (" << f.w
      << " bits), lsb " << f.lsb() << " " << unit << ", range +-" << f.max_value() << " " << unit
      << "\n";
  };
  fmt("position", k.fmt.pos, "d");
  fmt("velocity/force", k.fmt.vel, "d/step");
  fmt("unit normal", k.fmt.nrm, "");
  auto kcm = [&](const char* name, const fx::Kcm& c) {
    o << "  " << name << ": " << c.value() << " (raw " << c.raw << " / 2^" << c.f << ")\n";
  };
  kcm("kn dt^2/m", k.kn);
  kcm("kt dt^2/m", k.kt);
  kcm("gamma_n dt/m", k.cn);
  kcm("gamma_t dt/m", k.ct);
  kcm("friction", k.mu);
  kcm("local damping", k.alpha);
  o << "  gravity dt^2/d: raw " << k.gravity << "\n";
  o << "  distance LUT: " << k.lut.size() << " entries, d^2 >> " << k.lut_shift << "\n";
  return o.str();
}

}  // namespace demvp::hw
