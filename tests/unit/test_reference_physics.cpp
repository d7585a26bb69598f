// The float reference against closed forms: binary impacts, Coulomb limit, rest on a wall,
// reflecting walls, fixed particles (docs/physics.md, docs/reference.md).
#include <gtest/gtest.h>

#include <cmath>

#include "config/config.hpp"
#include "reference/reference.hpp"
#include "reference_test_config.hpp"
#include "scenario/scenario.hpp"

namespace demvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

using test::make_config;

ParticleInit disc(uint32_t id, double x, double y, double vx = 0, double vy = 0,
                  double omega = 0, bool fixed = false) {
  return ParticleInit{id, x, y, vx, vy, omega, fixed};
}

Assembly box(double w, double h) {
  Assembly a;
  a.domain.width = w;
  a.domain.height = h;
  return a;
}

struct Impact {
  int contact_steps = 0;  // steps whose force evaluation found the overlap > 0
  double e = 0;           // coefficient of restitution from the relative normal velocity
};

// Two discs approaching head-on along x, each at speed v; run until well after separation.
Impact head_on(const Config& cfg, double v) {
  Assembly a = box(6, 4);
  a.particles = {disc(0, 2.0, 2.0, v, 0), disc(1, 3.05, 2.0, -v, 0)};
  ReferenceSim sim(cfg, a);
  Impact r;
  uint64_t last = 0;
  for (int k = 0; k < 4000; ++k) {
    sim.step();
    if (sim.counts().contacts != last) ++r.contact_steps;
    last = sim.counts().contacts;
  }
  EXPECT_EQ(sim.counts().wall_contacts, 0u);
  const Snapshot s = sim.snapshot();
  r.e = (s.vx[1] - s.vx[0]) / (2 * v);
  return r;
}

// Undamped linear spring, reduced mass m/2: duration pi / sqrt(2 kn / m), e = 1. The duration is
// measured as (force evaluations with overlap > 0) * dt, so it is quantised to one dt.
TEST(ReferenceHeadOn, UndampedDurationAndRestitution) {
  const Config cfg = make_config(1e4, 0, 0.5, 0, 0.01);
  const double dt = 0.01 * std::sqrt(1.0 / 1e4);
  const double tc = kPi / std::sqrt(2 * 1e4 / 1.0);
  const Impact r = head_on(cfg, 1.0);
  EXPECT_NEAR(r.contact_steps * dt, tc, 1.0 * dt);
  EXPECT_NEAR(r.e, 1.0, 1e-3);
}

// Linear spring-dashpot with Fn clamped at >= 0 (Schwager and Poeschel 2007): with
// w0 = sqrt(kn/mu_r), zeta = gamma_n / (2 sqrt(kn mu_r)), s = sqrt(1 - zeta^2),
// phi = pi - atan(2 zeta s / (1 - 2 zeta^2)): the force vanishes at t_f = phi / (w0 s), then
// e = exp(-zeta phi / s), and the overlap closes 2 zeta / w0 later (free flight at e v).
TEST(ReferenceHeadOn, DampedMatchesClosedForm) {
  const double kn = 1e4, mr = 0.5, zeta = 0.2;
  const double gamma = 2 * zeta * std::sqrt(kn * mr);
  const Config cfg = make_config(kn, gamma, 0.5, 0, 0.01);
  const double dt = 0.01 * std::sqrt(1.0 / kn);
  const double w0 = std::sqrt(kn / mr), s = std::sqrt(1 - zeta * zeta);
  const double phi = kPi - std::atan(2 * zeta * s / (1 - 2 * zeta * zeta));
  const double e = std::exp(-zeta * phi / s);
  const double t_overlap = phi / (w0 * s) + 2 * zeta / w0;
  const Impact r = head_on(cfg, 1.0);
  // The dashpot sees the previous half step's velocity: an O(dt) lag, hence 0.5 % on e.
  EXPECT_NEAR(r.e, e, 0.005 * e);
  EXPECT_NEAR(r.contact_steps * dt, t_overlap, 2.0 * dt);
  // And it is really damped: the undamped value is far outside the tolerance.
  EXPECT_LT(r.e, 0.7);
}

struct Impulses {
  double jn = 0, jt = 0;      // normal and tangential impulse on disc 1, from its momentum change
  double ang1 = 0, ang0 = 0;  // I * change of omega of each disc
};

// Disc 0 moves at speed v along +x into disc 1 at rest; at first touch the normal makes the
// angle theta with x. Impulses are summed per step along the normal of that step's positions.
Impulses oblique(double theta, double mu) {
  const Config cfg = make_config(1e5, 0, mu, 0, 0.01);
  const double D = 1.0, v = 1.0;
  Assembly a = box(8, 8);
  const double bx = 4.0, by = 4.0;
  const double ax = bx - D * std::cos(theta) - 0.01, ay = by - D * std::sin(theta);
  a.particles = {disc(0, ax, ay, v, 0), disc(1, bx, by)};
  ReferenceSim sim(cfg, a);
  const double m = 1.0, I = 0.5 * m * 0.25;
  Impulses r;
  Snapshot before = sim.snapshot();
  const double w00 = before.omega[0], w10 = before.omega[1];
  double jt_signed = 0;
  for (int k = 0; k < 3000; ++k) {
    sim.step();
    const Snapshot after = sim.snapshot();
    const double nx0 = before.x[1] - before.x[0], ny0 = before.y[1] - before.y[0];
    const double d = std::hypot(nx0, ny0), nx = nx0 / d, ny = ny0 / d;
    const double dpx = m * (after.vx[1] - before.vx[1]), dpy = m * (after.vy[1] - before.vy[1]);
    r.jn += dpx * nx + dpy * ny;
    jt_signed += dpx * -ny + dpy * nx;
    before = after;
  }
  EXPECT_GT(sim.counts().contacts, 0u);
  r.jt = std::fabs(jt_signed);
  r.ang0 = I * (before.omega[0] - w00);
  r.ang1 = I * (before.omega[1] - w10);
  return r;
}

TEST(ReferenceOblique, TangentialImpulseAtMostMuTimesNormal) {
  const double mu = 0.5;
  // A moderately oblique impact: the contact sticks for part of the time, |Jt| < mu Jn.
  const Impulses r = oblique(20 * kPi / 180, mu);
  EXPECT_GT(r.jn, 0.5);  // about (1 + e) (m/2) v cos(theta)
  EXPECT_GT(r.jt, 0.01);
  EXPECT_LE(r.jt, mu * r.jn * (1 + 1e-4));
  EXPECT_LT(r.jt, 0.9 * mu * r.jn);
  // Moments: the same moment R Ft acts on both discs, so both spin up equally, by R Jt.
  EXPECT_NEAR(r.ang0, r.ang1, 1e-4 * r.jt);
  EXPECT_NEAR(std::fabs(r.ang1), 0.5 * r.jt, 2e-3 * r.jt);
}

TEST(ReferenceOblique, GrazingFastImpactSlidesAtCoulombLimit) {
  // tan(theta) = 10: the slip needs more than mu Jn to stop (it would need > 3 mu (1 + e)),
  // so the contact slides throughout and |Jt| reaches mu Jn.
  const double mu = 0.5;
  const Impulses r = oblique(std::atan(10.0), mu);
  EXPECT_GT(r.jn, 0.05);
  EXPECT_LE(r.jt, mu * r.jn * (1 + 1e-4));
  EXPECT_GE(r.jt, mu * r.jn * (1 - 1e-3));
}

// Under gravity with damping a disc on the bottom (spring) wall settles where kn delta = m g.
TEST(ReferenceRest, DiscSettlesOnBottomWallAtRMinusMgOverKn) {
  const double kn = 1e4, g = 9.81;
  const Config cfg = make_config(kn, 20, 0.5, 0.1, 0.1, WallKind::spring, g);
  Assembly a = box(4, 4);
  a.particles = {disc(0, 2.0, 1.5)};
  ReferenceSim sim(cfg, a);
  sim.run(20000);
  const Snapshot s = sim.snapshot();
  const double expected = 0.5 - 1.0 * g / kn;  // 0.499019
  // Tolerance 2e-7 m: 0.02 % of the overlap m g / kn, ~3 float ulps of y.
  EXPECT_NEAR(s.y[0], expected, 2e-7);
  EXPECT_NEAR(s.vy[0], 0.0, 1e-5);
  EXPECT_DOUBLE_EQ(s.x[0], 2.0);
  EXPECT_EQ(s.vx[0], 0.0);
  const Energy e = sim.energy();
  EXPECT_NEAR(e.wall_spring, 0.5 * kn * (g / kn) * (g / kn), 1e-3 * 0.5 * g * g / kn);
}

// Reflecting walls: specular, speed kept, the centre mirrored in the plane at distance R.
TEST(ReferenceWalls, ReflectMirrorsPositionAndVelocity) {
  const Config cfg = make_config(1e4, 0, 0.5, 0, 0.1, WallKind::reflect);
  const double dt = 0.1 * std::sqrt(1.0 / 1e4);
  Assembly a = box(4, 4);
  // Four discs each one step (plus a bit) from one wall, moving into it at 2 m/s.
  const double eps = 0.5 * 2.0 * dt;  // half a step's travel
  a.particles = {disc(0, 0.5 + eps, 2.0, -2.0, 0.3), disc(1, 3.5 - eps, 1.0, 2.0, 0),
                 disc(2, 1.0, 0.5 + eps, 0, -2.0), disc(3, 3.0, 3.5 - eps, 0.1, 2.0)};
  ReferenceSim sim(cfg, a);
  sim.step();
  const Snapshot s = sim.snapshot();
  EXPECT_EQ(sim.counts().wall_contacts, 4u);
  EXPECT_NEAR(s.x[0], 0.5 + eps, 1e-6);
  EXPECT_FLOAT_EQ(s.vx[0], 2.0);
  EXPECT_FLOAT_EQ(s.vy[0], 0.3);
  EXPECT_NEAR(s.x[1], 3.5 - eps, 1e-6);
  EXPECT_FLOAT_EQ(s.vx[1], -2.0);
  EXPECT_NEAR(s.y[2], 0.5 + eps, 1e-6);
  EXPECT_FLOAT_EQ(s.vy[2], 2.0);
  EXPECT_NEAR(s.y[3], 3.5 - eps, 1e-6);
  EXPECT_FLOAT_EQ(s.vy[3], -2.0);
  EXPECT_FLOAT_EQ(s.vx[3], 0.1);
}

// Spring walls: a disc bouncing off a frictionless spring wall keeps its speed (no damping)
// and its tangential velocity and spin.
TEST(ReferenceWalls, SpringWallIsElasticAndFrictionless) {
  const Config cfg = make_config(1e4, 0, 0.5, 0, 0.02, WallKind::spring);
  Assembly a = box(4, 4);
  a.particles = {disc(0, 0.6, 2.0, -1.0, 0.5, 3.0)};
  ReferenceSim sim(cfg, a);
  sim.run(1500);  // 0.3 s: wall contact ~0.03 s, no other wall reached
  const Snapshot s = sim.snapshot();
  EXPECT_GT(sim.counts().wall_contacts, 0u);
  EXPECT_NEAR(s.vx[0], 1.0, 2e-3);
  EXPECT_FLOAT_EQ(s.vy[0], 0.5);
  EXPECT_FLOAT_EQ(s.omega[0], 3.0);
}

// Fixed particles never move, whatever hits them; they do push back.
TEST(ReferenceFixed, FixedParticlesNeverMove) {
  const Config cfg = make_config(1e4, 5, 0.5, 0.1, 0.1, WallKind::spring, 9.81);
  Assembly a = box(6, 4);
  a.particles = {disc(7, 3.0, 0.5, 0, 0, 0, true), disc(3, 4.0, 0.5, 0, 0, 0, true),
                 disc(5, 3.5, 1.6, 0, -1.0, 0)};
  ReferenceSim sim(cfg, a);
  sim.run(3000);
  const Snapshot s = sim.snapshot();
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s.id[0], 3u);  // ordered by id
  EXPECT_EQ(s.id[1], 5u);
  EXPECT_EQ(s.id[2], 7u);
  EXPECT_EQ(s.x[0], 4.0);
  EXPECT_EQ(s.y[0], 0.5);
  EXPECT_EQ(s.x[2], 3.0);
  EXPECT_EQ(s.y[2], 0.5);
  EXPECT_EQ(s.vx[0], 0.0);
  EXPECT_EQ(s.omega[2], 0.0);
  // The free disc rests on the two fixed ones, above them.
  EXPECT_GT(s.y[1], 0.5 + 0.8);
  EXPECT_NEAR(s.x[1], 3.5, 1e-4);
  EXPECT_EQ(sim.counts().position_updates, 3000u);
}

}  // namespace
}  // namespace demvp
