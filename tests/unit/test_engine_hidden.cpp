// Failures the hardware would hide, counted by the engine: particles leaving
// the domain or clamped at the position word's edge, and steps whose contact check found no
// contact although discs overlapped.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/column_engine.hpp"
#include "engine_test_config.hpp"

using namespace demvp;
using namespace demvp::hw;

namespace {

Config base_config() { return test::engine_config(); }

ParticleInit disc(uint32_t id, double x, double y, double vx = 0, double vy = 0) {
  ParticleInit p{};
  p.id = id;
  p.x = x;
  p.y = y;
  p.vx = vx;
  p.vy = vy;
  return p;
}

// Two overlapping discs (0 and 2) in columns k and k + 2, with a column of one far-away disc
// between them narrower than a diameter: the contact check only pairs neighbouring columns, so
// the hardware cannot find the contact. fpga.col_min_width = 0.1 d is refused by the
// configuration (at least 1 d); the engine is given it directly.
Assembly straddling_pair() {
  Assembly a;
  a.domain = {10.0, 20.0};
  a.particles = {disc(0, 4.0, 10.0), disc(1, 4.3, 16.0), disc(2, 4.6, 10.0)};
  return a;
}

}  // namespace

TEST(EngineHidden, MissedContactAcrossANarrowColumnIsCounted) {
  Config cfg = base_config();
  cfg.fpga.col_target = 1;
  cfg.fpga.col_min_width = 0.1;
  ColumnEngine e(cfg, straddling_pair());
  ASSERT_EQ(e.columns(), 3);
  e.run_step();
  const EngineStats& s = e.stats();
  EXPECT_EQ(s.touching, 0u) << "the contact check should miss the straddling pair";
  EXPECT_EQ(s.missed_contact_steps, 1u);
  ASSERT_EQ(s.missed_contacts.size(), 1u);
  EXPECT_EQ(s.missed_contacts[0].step, 1);
  EXPECT_EQ(s.missed_contacts[0].pairs, 1u);
  EXPECT_EQ(s.missed_contacts[0].id_a, 0u);
  EXPECT_EQ(s.missed_contacts[0].id_b, 2u);
  e.run(4);  // the discs do not move (no force found): every step misses it again
  EXPECT_EQ(e.stats().missed_contact_steps, 5u);
}

TEST(EngineHidden, TheColumnRuleFindsThePairWithWideColumns) {
  Config cfg = base_config();
  cfg.fpga.col_target = 1;  // col_min_width = 2 d (the default): the middle cut is refused
  ColumnEngine e(cfg, straddling_pair());
  ASSERT_EQ(e.columns(), 2);
  e.run(5);
  EXPECT_GT(e.stats().touching, 0u);
  EXPECT_EQ(e.stats().missed_contact_steps, 0u);
  EXPECT_TRUE(e.stats().missed_contacts.empty());
}

TEST(EngineHidden, SeparatedDiscsAreNoMissedContact) {
  Config cfg = base_config();
  Assembly a;
  a.domain = {10.0, 20.0};
  a.particles = {disc(0, 3.0, 10.0), disc(1, 4.001, 10.0), disc(2, 6.0, 5.0)};
  ColumnEngine e(cfg, a);
  e.run(3);
  EXPECT_EQ(e.stats().touching, 0u);
  EXPECT_EQ(e.stats().missed_contact_steps, 0u);
}

// A disc thrown at a spring wall with more kinetic energy than the wall's spring holds at an
// overlap of R: its centre crosses the wall. Speed in units of R sqrt(kn / m).
TEST(EngineHidden, ADiscThroughTheWallIsADomainExit) {
  const Config cfg = base_config();
  const double v = 3.0 * 0.5 * std::sqrt(cfg.physics.kn / cfg.physics.mass);
  Assembly a;
  a.domain = {10.0, 20.0};
  a.particles = {disc(0, 0.8, 10.0, -v, 0.0), disc(1, 5.0, 10.0)};
  ColumnEngine e(cfg, a);
  int64_t first = -1;
  for (int s = 0; s < 200 && first < 0; ++s) {
    e.run_step();
    if (e.stats().domain_exits > 0) first = e.step();
  }
  ASSERT_GT(first, 0) << "the disc never left the domain";
  const EngineStats& s = e.stats();
  ASSERT_FALSE(s.left_domain.empty());
  EXPECT_EQ(s.left_domain[0].id, 0u);
  EXPECT_EQ(s.left_domain[0].step, first);
  EXPECT_EQ(s.left_domain[0].column, 0);
  EXPECT_EQ(s.left_domain[0].reason, "left the domain");
  EXPECT_EQ(e.outside_domain(), 1);
  EXPECT_TRUE(s.lost.empty()) << "the hardware keeps it (column 0 holds what lies beyond)";
  EXPECT_EQ(e.particles(), 2);
}

// The same at the top of a domain as tall as the position word: beyond the wall, y is clamped at
// the word's edge; each clamp is listed once, not once per step at the edge.
TEST(EngineHidden, APositionClampedAtTheWordEdgeIsCounted) {
  const Config cfg = base_config();
  const Constants k = make_constants(cfg, resolve_physics(cfg, 10.0, 63.0));
  const double edge_d = k.fmt.pos.max_value();  // diameters above the centre line
  ASSERT_GT(edge_d, 31.5);
  const double v = 6.0 * 0.5 * std::sqrt(cfg.physics.kn / cfg.physics.mass);
  Assembly a;
  a.domain = {10.0, 63.0};
  a.particles = {disc(0, 5.0, 62.2, 0.0, v), disc(1, 2.0, 30.0)};
  ColumnEngine e(cfg, a);
  e.run(300);
  const EngineStats& s = e.stats();
  EXPECT_GE(s.domain_exits, 1u);
  EXPECT_GE(s.position_clamps, 1u);
  EXPECT_GT(s.saturations[Sat::mu_pos], 0u);
  EXPECT_LE(s.position_clamps, s.saturations[Sat::mu_pos]);
  bool clamp_listed = false;
  for (const LostParticle& l : s.left_domain) {
    EXPECT_EQ(l.id, 0u);
    clamp_listed |= l.reason.find("clamped") != std::string::npos;
  }
  EXPECT_TRUE(clamp_listed);
}

TEST(EngineHidden, ADiscInsideTheDomainCountsNothing) {
  const Config cfg = base_config();
  Assembly a;
  a.domain = {10.0, 20.0};
  a.particles = {disc(0, 3.0, 10.0, 1.0, 0.5), disc(1, 7.0, 10.0, -1.0, -0.5)};
  ColumnEngine e(cfg, a);
  e.run(300);
  EXPECT_EQ(e.stats().domain_exits, 0u);
  EXPECT_EQ(e.stats().position_clamps, 0u);
  EXPECT_EQ(e.outside_domain(), 0);
}
