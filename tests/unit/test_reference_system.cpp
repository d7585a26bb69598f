// The float reference on many-particle systems: energy and momentum conservation, determinism,
// exact work counts, the cell search against brute force (docs/reference.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "config/config.hpp"
#include "reference/reference.hpp"
#include "reference_test_config.hpp"
#include "scenario/scenario.hpp"

namespace demvp {
namespace {

using test::make_config;

// A fixed-seed generator independent of the standard library's distributions.
struct Rng {
  uint64_t s;
  explicit Rng(uint64_t seed) : s(seed * 0x9E3779B97F4A7C15ull + 1) {}
  double uniform() {  // [0, 1)
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return static_cast<double>(s >> 11) * (1.0 / 9007199254740992.0);
  }
  double sym(double a) { return a * (2 * uniform() - 1); }
};

// n discs (d = 1) on a jittered square grid of pitch `pitch` (no overlaps if jitter < pitch - 1)
// filling a box with a margin, random velocities up to vmax per component.
Assembly random_box(int nx, int ny, double pitch, double jitter, double vmax, uint64_t seed) {
  Rng rng(seed);
  Assembly a;
  a.domain.width = nx * pitch;
  a.domain.height = ny * pitch;
  uint32_t id = 0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      ParticleInit p{};
      p.id = id++;
      p.x = (i + 0.5) * pitch + rng.sym(0.5 * jitter);
      p.y = (j + 0.5) * pitch + rng.sym(0.5 * jitter);
      p.vx = rng.sym(vmax);
      p.vy = rng.sym(vmax);
      p.omega = rng.sym(vmax);
      p.fixed = false;
      a.particles.push_back(p);
    }
  return a;
}

// No damping, no friction (mu = 0: pure normal springs, nothing can slide or store shear
// energy), spring walls: a 1,000-disc gas at packing ~0.35 for 10,000 steps (about 30
// collisions per disc). Energy estimate: docs/reference.md (kinetic from the two half steps).
TEST(ReferenceEnergy, NoDampingDriftBelowPointOnePercent) {
  const Config cfg = make_config(1e4, 0, 0, 0, 0.1);
  const Assembly a = random_box(40, 25, 1.5, 0.4, 2.0, 42);
  ASSERT_EQ(a.particles.size(), 1000u);
  ReferenceSim sim(cfg, a);
  const double e0 = sim.energy().total();
  ASSERT_GT(e0, 0);
  double worst = 0;
  for (int k = 0; k < 20; ++k) {
    sim.run(500);
    worst = std::max(worst, std::fabs(sim.energy().total() - e0) / e0);
  }
  EXPECT_EQ(sim.steps_done(), 10000);
  EXPECT_LT(worst, 1e-3);
  EXPECT_GT(sim.counts().contacts, 10000u);      // it did collide, a lot
  EXPECT_GT(sim.counts().wall_contacts, 1000u);  // and hit the walls
  const Energy e = sim.energy();
  EXPECT_EQ(e.shear_spring, 0.0);
  EXPECT_EQ(e.potential_gravity, 0.0);
}

// With friction and viscous damping (but no local damping, which acts against each particle's
// own velocity) the contact forces are pairwise equal and opposite: total momentum is kept to
// float rounding in a wall-free case, two clusters colliding in the middle of a big box.
TEST(ReferenceMomentum, ConservedInWallFreeCollision) {
  const Config cfg = make_config(1e4, 10, 0.5, 0, 0.1);
  Assembly a;
  a.domain.width = 60;
  a.domain.height = 60;
  Rng rng(7);
  uint32_t id = 0;
  for (int c = 0; c < 2; ++c) {
    const double cx = c == 0 ? 22.0 : 36.0, cy = c == 0 ? 29.5 : 30.5, vx = c == 0 ? 3.0 : -2.0;
    for (int i = 0; i < 10; ++i)
      for (int j = 0; j < 10; ++j) {
        ParticleInit p{};
        p.id = id++;
        p.x = cx + (i - 4.5) * 1.02 + rng.sym(0.005);
        p.y = cy + (j - 4.5) * 1.02 + rng.sym(0.005);
        p.vx = vx + rng.sym(0.3);
        p.vy = rng.sym(0.3) + (c == 0 ? 0.7 : -1.1);
        p.omega = rng.sym(1.0);
        p.fixed = false;
        a.particles.push_back(p);
      }
  }
  ReferenceSim sim(cfg, a);
  auto momentum = [](const Snapshot& s, double& px, double& py, double& scale, double& pxa) {
    px = py = scale = pxa = 0;
    for (size_t k = 0; k < s.size(); ++k) {
      px += s.vx[k];
      py += s.vy[k];
      scale += std::fabs(s.vx[k]) + std::fabs(s.vy[k]);
      if (k < 100) pxa += s.vx[k];
    }
  };
  double px0, py0, scale, pxa0, px1, py1, scale1, pxa1;
  momentum(sim.snapshot(), px0, py0, scale, pxa0);
  sim.run(4000);
  momentum(sim.snapshot(), px1, py1, scale1, pxa1);
  EXPECT_EQ(sim.counts().wall_contacts, 0u);
  EXPECT_GT(sim.counts().contacts, 1000u);
  EXPECT_GT(std::fabs(pxa1 - pxa0), 50.0);  // cluster 0 gave much of its momentum to cluster 1
  // Float rounding: each force sum and velocity update rounds at ~6e-8 relative; measured
  // |dP| ~ 7e-9 of sum |m v| over 4000 steps.
  EXPECT_NEAR(px1, px0, 1e-7 * scale);
  EXPECT_NEAR(py1, py0, 1e-7 * scale);
}

void expect_same(const Snapshot& a, const Snapshot& b) {
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a.id, b.id);
  auto bits = [](const std::vector<double>& u, const std::vector<double>& v) {
    return u.size() == v.size() && std::memcmp(u.data(), v.data(), u.size() * sizeof(double)) == 0;
  };
  EXPECT_TRUE(bits(a.x, b.x));
  EXPECT_TRUE(bits(a.y, b.y));
  EXPECT_TRUE(bits(a.vx, b.vx));
  EXPECT_TRUE(bits(a.vy, b.vy));
  EXPECT_TRUE(bits(a.omega, b.omega));
}

TEST(ReferenceDeterminism, TwoRunsBitIdentical) {
  Config cfg = make_config(1e4, 20, 0.5, 0.1, 0.1, WallKind::spring, 9.81);
  const Assembly a = random_box(40, 25, 1.1, 0.09, 3.0, 3);
  ReferenceSim s1(cfg, a), s2(cfg, a);
  s1.run(1500);
  s2.run(700);
  s2.run(800);
  expect_same(s1.snapshot(), s2.snapshot());
  EXPECT_EQ(s1.counts().contacts, s2.counts().contacts);
  EXPECT_EQ(s1.counts().reboxes, s2.counts().reboxes);
  EXPECT_GT(s1.counts().reboxes, 1000u);
  EXPECT_EQ(s1.energy().total(), s2.energy().total());
  // The reflecting walls too.
  cfg.physics.walls = WallKind::reflect;
  ReferenceSim r1(cfg, a), r2(cfg, a);
  r1.run(1000);
  r2.run(1000);
  expect_same(r1.snapshot(), r2.snapshot());
}

// Hand count. d = 1, cell edge 1, box 4 x 4 = 4 x 4 cells. Cells (column, row):
//   A (0.45, 0.5) in (0,0): overlaps B (0.95 apart) and the left wall (h = 0.45 < R).
//   B (1.4, 0.5)  in (1,0): neighbours A and D's cell.
//   D (2.5, 1.5)  in (2,1): candidate with B (diagonal cells), 1.49 apart: no contact.
//   C (3.0005, 3.5) in (3,3), moving at -1 m/s: after step 1 (dt = 1 ms) it is at 2.9995, in
//     (2,3): one rebox. No neighbours before or after. Touching y = H - R exactly: no contact.
//   E (0.5, 3.5) fixed, in (0,3): no neighbours, not updated, no wall check.
// Per step: 2 pair checks (A-B, B-D), 1 contact, 1 wall contact, 4 position updates.
TEST(ReferenceCounts, TinyCaseMatchesHandCount) {
  const Config cfg = make_config(1e4, 0, 0.5, 0, 0.1);
  Assembly a;
  a.domain.width = 4;
  a.domain.height = 4;
  a.particles = {{0, 0.45, 0.5, 0, 0, 0, false}, {1, 1.4, 0.5, 0, 0, 0, false},
                 {2, 2.5, 1.5, 0, 0, 0, false},  {3, 3.0005, 3.5, -1.0, 0, 0, false},
                 {4, 0.5, 3.5, 0, 0, 0, true}};
  ReferenceSim sim(cfg, a, 1.0);
  EXPECT_DOUBLE_EQ(sim.cell_size(), 1.0);
  EXPECT_EQ(sim.cells_x(), 4);
  EXPECT_EQ(sim.cells_y(), 4);
  sim.run(2);
  const ReferenceCounts& c = sim.counts();
  EXPECT_EQ(c.steps, 2u);
  EXPECT_EQ(c.pair_checks, 4u);
  EXPECT_EQ(c.contacts, 2u);
  EXPECT_EQ(c.wall_contacts, 2u);
  EXPECT_EQ(c.position_updates, 8u);
  EXPECT_EQ(c.reboxes, 1u);
  const Snapshot s = sim.snapshot();
  EXPECT_NEAR(s.x[3], 2.9985, 1e-6);

  // With cells of 2: 2 x 2 cells; A, B in (0,0); D in (1,0); C in (1,1); E in (0,1). Every
  // pair of cells is adjacent, so all 10 pairs are candidates.
  ReferenceSim big(cfg, a, 2.0);
  big.step();
  EXPECT_EQ(big.counts().pair_checks, 10u);
  EXPECT_EQ(big.counts().contacts, 1u);
  EXPECT_EQ(big.counts().reboxes, 0u);

  // Reflecting walls count each reflection as a wall contact; nothing else touches a wall.
  Config rc = cfg;
  rc.physics.walls = WallKind::reflect;
  Assembly b;
  b.domain.width = 4;
  b.domain.height = 4;
  b.particles = {{0, 2.0, 0.5005, 0, -1.0, 0, false}, {1, 0.45, 2.0, 0, 0, 0, false}};
  ReferenceSim refl(rc, b, 1.0);
  refl.step();
  EXPECT_EQ(refl.counts().wall_contacts, 2u);  // disc 0 crossed y = R, disc 1 sits inside R
  EXPECT_EQ(refl.counts().pair_checks, 0u);
}

// The cell search finds exactly the overlapping pairs (brute force over all pairs), also after
// many reboxes, for several cell sizes.
TEST(ReferenceCells, ContactsMatchBruteForceAfterReboxing) {
  const Config cfg = make_config(1e4, 20, 0.5, 0, 0.1, WallKind::spring);
  const Assembly a = random_box(30, 20, 1.05, 0.04, 4.0, 11);
  for (double cell : {1.0, 1.37, 2.0, 3.1}) {
    ReferenceSim sim(cfg, a, cell);
    for (int round = 0; round < 4; ++round) {
      sim.run(250);
      const Snapshot s = sim.snapshot();
      int strict = 0, loose = 0;
      for (size_t i = 0; i < s.size(); ++i)
        for (size_t j = i + 1; j < s.size(); ++j) {
          const double d = std::hypot(s.x[j] - s.x[i], s.y[j] - s.y[i]);
          strict += d < 1.0 - 1e-5;
          loose += d < 1.0 + 1e-5;
        }
      const uint64_t before = sim.counts().contacts;
      sim.step();
      const uint64_t found = sim.counts().contacts - before;
      EXPECT_GE(found, static_cast<uint64_t>(strict)) << "cell " << cell;
      EXPECT_LE(found, static_cast<uint64_t>(loose)) << "cell " << cell;
      EXPECT_GT(strict, 50);
    }
    EXPECT_GT(sim.counts().reboxes, 150u) << "cell " << cell;
  }
}

// Heavy overlap: twelve discs within 0.6 of each other, so all 66 pairs are contacts and the
// lowest id owns 11 of them, more than the initial per-particle history capacity (8): the flat
// history arrays must grow (this runs that path, under the sanitizers too) without losing a
// contact.
TEST(ReferenceCells, HistoryGrowsBeyondEightContactsPerParticle) {
  const Config cfg = make_config(1e4, 0, 0.5, 0, 0.1, WallKind::spring);
  Assembly a;
  a.domain.width = 10;
  a.domain.height = 10;
  for (uint32_t k = 0; k < 12; ++k) {
    const double phi = 2 * 3.14159265358979 * k / 12;
    a.particles.push_back({k, 5 + 0.3 * std::cos(phi), 5 + 0.3 * std::sin(phi),
                           -2.0 * std::sin(phi), 2.0 * std::cos(phi), 0, false});
  }
  ReferenceSim sim(cfg, a);
  ReferenceSim twin(cfg, a);
  for (int k = 0; k < 3; ++k) {
    sim.step();
    EXPECT_EQ(sim.counts().contacts, 66u * (k + 1));
  }
  // The spinning ring loads the shear springs.
  EXPECT_GT(sim.energy().shear_spring, 0.0);
  twin.run(3);
  expect_same(sim.snapshot(), twin.snapshot());
}

// Energy bookkeeping of a single compressed pair at rest: the normal spring term is kn delta^2/2.
TEST(ReferenceEnergyTerms, StaticPairAndShearSpring) {
  const Config cfg = make_config(1e4, 0, 0.5, 0, 0.1, WallKind::spring, 2.0);
  Assembly a;
  a.domain.width = 5;
  a.domain.height = 5;
  a.particles = {{0, 2.0, 2.5, 0, 0, 0, false}, {1, 2.9, 2.5, 0, 0, 0, false}};
  ReferenceSim sim(cfg, a);
  const Energy e = sim.energy();
  EXPECT_NEAR(e.normal_spring, 0.5 * 1e4 * 0.1 * 0.1, 1e-3);
  EXPECT_EQ(e.shear_spring, 0.0);
  EXPECT_NEAR(e.potential_gravity, 2 * 1.0 * 2.0 * 2.5, 1e-5);
  EXPECT_EQ(e.wall_spring, 0.0);
  // Sliding one disc tangentially loads the shear spring: Fs = kt vt dt per step up to mu Fn.
  Assembly b = a;
  b.particles[1].vy = 0.01;
  ReferenceSim sh(cfg, b);
  sh.step();
  EXPECT_GT(sh.energy().shear_spring, 0.0);
}

}  // namespace
}  // namespace demvp
