// The datapath's two code paths give the same results bit for bit: the unit functions of
// datapath/units.hpp with the formats and rounding modes read from the constants at run time
// (detail::RuntimeModes) and with the default formats as compile-time constants
// (detail::FixedFormats, what the engine's column loops use for the default configuration),
// and the inline division fast path against the general one. Then whole engine runs with
// ColumnEngine::set_fixed_formats(false) against the default, compared record by record.
#include <gtest/gtest.h>

#include <random>

#include "datapath/units.hpp"
#include "engine/column_engine.hpp"
#include "engine_test_config.hpp"
#include "scenario/scenario.hpp"

using namespace demvp;
using namespace demvp::hw;

namespace {

template <fx::Round Move>
using Default = detail::FixedFormats<Move, fx::Round::rnd_inf, 16, 10, 18>;

Constants default_constants(double kn, double damping, double gravity) {
  Config c = test::engine_config();
  c.physics.kn = kn;
  c.physics.local_damping = damping;
  c.physics.gamma_n = 5;
  c.physics.gravity = gravity;
  validate(c);
  return make_constants(c, resolve_physics(c, 100, 20));
}

// Values spread over the whole word and beyond (so that every saturation is reached), with
// small values and zeros often.
struct Gen {
  std::mt19937_64 rng{20261217};
  int64_t any(int64_t lim) {
    switch (rng() % 4) {
      case 0: return 0;
      case 1: return static_cast<int64_t>(rng() % 65) - 32;
      case 2: return static_cast<int64_t>(rng() % static_cast<uint64_t>(2 * lim + 1)) - lim;
      default: return static_cast<int64_t>(rng() % static_cast<uint64_t>(8 * lim + 1)) - 4 * lim;
    }
  }
};

bool same_sat(const SatCounts& a, const SatCounts& b) { return a.n == b.n; }

TEST(DatapathPaths, ConstantsMatchTheCompileTimeFormats) {
  const Constants k = default_constants(100, 0.1, 0);
  EXPECT_TRUE(Default<fx::Round::trn_zero>::matches(k));
  EXPECT_FALSE(Default<fx::Round::trn>::matches(k));  // the movement rounding differs
  EXPECT_TRUE(Default<fx::Round::trn>::matches_formats(k));
  Config c = test::engine_config();
  c.fpga.vel_frac_bits = 17;
  validate(c);
  EXPECT_FALSE(Default<fx::Round::trn_zero>::matches_formats(make_constants(c, resolve_physics(c, 100, 20))));
}

TEST(DatapathPaths, ForceContactAndWallsAgree) {
  Gen g;
  uint64_t touching = 0, saturated = 0;
  for (const double kn : {1.0, 100.0, 2000.0}) {
    const Constants k = default_constants(kn, 0.1, 0);
    ASSERT_TRUE(Default<fx::Round::trn_zero>::matches(k));
    const int64_t D = k.diameter, V = k.fmt.vel.max_raw();
    for (int i = 0; i < 200000; ++i) {
      ContactIn in;
      in.dx = g.any(D);
      in.dy = g.any(D);
      in.dvx = g.any(V);
      in.dvy = g.any(V);
      in.wi = g.any(V);
      in.wj = g.any(V);
      in.fs_old = g.any(V);
      SatCounts s1, s2;
      const ContactOut a = force_contact(k, in, s1);
      const ContactOut b = force_contact(k, Default<fx::Round::trn_zero>{}, in, s2);
      ASSERT_EQ(a.touching, b.touching);
      ASSERT_EQ(a.fn, b.fn);
      ASSERT_EQ(a.fs, b.fs);
      ASSERT_EQ(a.fx, b.fx);
      ASSERT_EQ(a.fy, b.fy);
      ASSERT_EQ(a.m, b.m);
      ASSERT_TRUE(same_sat(s1, s2));
      touching += a.touching;
      saturated += s1.total() != 0;
      const int64_t h = g.any(D), v = g.any(V);
      ASSERT_EQ(wall_force(k, h, v, s1), wall_force(k, Default<fx::Round::trn_zero>{}, h, v, s2));
      ASSERT_TRUE(same_sat(s1, s2));
    }
  }
  EXPECT_GT(touching, 10000u);  // the comparisons covered real contacts
  EXPECT_GT(saturated, 1000u);  // and saturations
}

template <fx::Round Move>
void movement_agrees(const Constants& k, Gen& g, uint64_t& saturated) {
  const int64_t P = k.fmt.pos.max_raw(), V = k.fmt.vel.max_raw();
  for (int i = 0; i < 100000; ++i) {
    MoveState s{g.any(P), g.any(P), g.any(P), g.any(V), g.any(V), g.any(V)};
    MoveState t = s;
    const int64_t f1 = g.any(V), f2 = g.any(V), m = g.any(V), base = g.any(4 * P);
    SatCounts s1, s2;
    move_particle(k, s, f1, f2, m, base, s1);
    move_particle(k, Default<Move>{}, t, f1, f2, m, base, s2);
    ASSERT_EQ(s.x, t.x);
    ASSERT_EQ(s.y, t.y);
    ASSERT_EQ(s.theta, t.theta);
    ASSERT_EQ(s.vx, t.vx);
    ASSERT_EQ(s.vy, t.vy);
    ASSERT_EQ(s.w, t.w);
    ASSERT_TRUE(same_sat(s1, s2));
    saturated += s1.total() != 0;
  }
}

TEST(DatapathPaths, MovementAgreesForEveryRounding) {
  Gen g;
  uint64_t saturated = 0;
  for (const auto& [name, r] : {std::pair{"zero", Rounding::zero}, std::pair{"nearest", Rounding::nearest},
                               std::pair{"floor", Rounding::floor}}) {
    for (const WallKind walls : {WallKind::spring, WallKind::reflect}) {
      Config c = test::engine_config();
      c.physics.local_damping = 0.1;
      c.physics.gravity = 9.81;
      c.physics.walls = walls;
      c.fpga.movement_rounding = r;
      validate(c);
      const Constants k = make_constants(c, resolve_physics(c, 100, 20));
      SCOPED_TRACE(name);
      if (r == Rounding::zero) movement_agrees<fx::Round::trn_zero>(k, g, saturated);
      if (r == Rounding::nearest) movement_agrees<fx::Round::rnd_inf>(k, g, saturated);
      if (r == Rounding::floor) movement_agrees<fx::Round::trn>(k, g, saturated);
    }
  }
  EXPECT_GT(saturated, 1000u);
}

TEST(DatapathPaths, DivisionFastPathAgreesWithTheGeneralOne) {
  Gen g;
  const fx::Round modes[] = {fx::Round::trn, fx::Round::trn_zero, fx::Round::rnd, fx::Round::rnd_inf,
                             fx::Round::rnd_conv};
  for (int i = 0; i < 300000; ++i) {
    const fx::Format to{16 + static_cast<int>(g.rng() % 9), static_cast<int>(g.rng() % 30) - 4};
    const int fa = static_cast<int>(g.rng() % 24), fb = static_cast<int>(g.rng() % 24);
    const int64_t a = g.any(int64_t{1} << (g.rng() % 40)), b = g.any(int64_t{1} << (g.rng() % 40));
    const fx::Round r = modes[g.rng() % 5];
    uint64_t s1 = 0, s2 = 0;
    ASSERT_EQ(fx::div(a, fa, b, fb, to, r, s1), fx::detail::div_general(a, fa, b, fb, to, r, s2))
        << a << " / " << b;
    ASSERT_EQ(s1, s2);
  }
}

// Whole runs: the engine's fixed-format loops against the run-time ones.
void engines_agree(Config c, int64_t steps) {
  validate(c);
  const Assembly a = generate(c);
  ColumnEngine fast(c, a), slow(c, a);
  slow.set_fixed_formats(false);
  fast.run(steps);
  slow.run(steps);
  const std::vector<Record> r1 = fast.records(), r2 = slow.records();
  ASSERT_EQ(r1.size(), r2.size());
  for (size_t i = 0; i < r1.size(); ++i) {
    const Record &p = r1[i], &q = r2[i];
    ASSERT_EQ(p.id, q.id);
    ASSERT_TRUE(p.x == q.x && p.y == q.y && p.theta == q.theta && p.vx == q.vx && p.vy == q.vy &&
                p.w == q.w && p.fx == q.fx && p.fy == q.fy && p.m == q.m && p.live == q.live)
        << "particle " << p.id;
    for (size_t s = 0; s < p.slots.size(); ++s) {
      const Slot &u = p.slots[s], &v = q.slots[s];
      ASSERT_TRUE(u.id == v.id && u.state == v.state && u.fn == v.fn && u.fs == v.fs) << "particle " << p.id;
    }
  }
  const EngineStats &s1 = fast.stats(), &s2 = slow.stats();
  EXPECT_EQ(s1.contacts_evaluated, s2.contacts_evaluated);
  EXPECT_EQ(s1.touching, s2.touching);
  EXPECT_EQ(s1.reboxed, s2.reboxed);
  EXPECT_EQ(s1.saturations.n, s2.saturations.n);
  EXPECT_GT(s1.touching, 0u);
}

TEST(DatapathPaths, EngineRunsAgree) {
  Config c = test::engine_config();
  c.scenario.kind = ScenarioKind::random;
  c.scenario.particles = 3000;
  c.scenario.packing = 0.7;
  c.scenario.speed = 2;
  c.physics.local_damping = 0.1;
  engines_agree(c, 150);
}

TEST(DatapathPaths, EngineRunsAgreeOnTheBenchmarkConfiguration) {
  Config c = load_config_file(DEMVP_SOURCE_DIR "/configs/benchmark.ini");
  c.scenario.particles = 6000;
  engines_agree(c, 150);
}

TEST(DatapathPaths, EngineRunsAgreeWithSaturationsAndReflectingWalls) {
  Config c = test::engine_config();
  c.scenario.kind = ScenarioKind::random;
  c.scenario.particles = 3000;
  c.scenario.packing = 0.75;
  c.scenario.speed = 3;
  c.physics.walls = WallKind::reflect;
  c.fpga.movement_rounding = Rounding::nearest;
  engines_agree(c, 150);
}

}  // namespace
