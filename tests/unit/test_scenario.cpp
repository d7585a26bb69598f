// Particle generation: counts, ids, determinism, no overlaps, inside the domain, implosion
// velocities, the host's column-overflow warning.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "config/config.hpp"
#include "scenario/scenario.hpp"

namespace demvp {
namespace {

constexpr double kPi = 3.14159265358979323846;

Config scenario(ScenarioKind kind, int64_t n, double packing = 0.6, uint64_t seed = 1) {
  Config c;
  c.scenario.kind = kind;
  c.scenario.particles = n;
  c.scenario.packing = packing;
  c.scenario.seed = seed;
  return c;
}

void expect_ids_and_inside(const Config& c, const Assembly& a) {
  const double r = c.physics.radius;
  ASSERT_EQ(a.particles.size(), static_cast<size_t>(c.scenario.particles));
  EXPECT_DOUBLE_EQ(a.domain.height, c.scenario.height * 2 * r);
  for (size_t i = 0; i < a.particles.size(); ++i) {
    const ParticleInit& p = a.particles[i];
    ASSERT_EQ(p.id, i);
    EXPECT_FALSE(p.fixed);
    EXPECT_EQ(p.omega, 0.0);
    ASSERT_TRUE(p.x >= r && p.x <= a.domain.width - r) << "id " << i << " x " << p.x;
    ASSERT_TRUE(p.y >= r && p.y <= a.domain.height - r) << "id " << i << " y " << p.y;
    ASSERT_LT(p.x, a.domain.width);
  }
}

// All pairs, with a sort on x to stay fast: no two centres closer than one diameter.
void expect_no_overlap(const Config& c, const Assembly& a) {
  const double d = 2 * c.physics.radius;
  std::vector<ParticleInit> s = a.particles;
  std::sort(s.begin(), s.end(), [](const auto& p, const auto& q) { return p.x < q.x; });
  size_t overlaps = 0;
  for (size_t i = 0; i < s.size(); ++i)
    for (size_t j = i + 1; j < s.size() && s[j].x - s[i].x < d; ++j) {
      const double dx = s[j].x - s[i].x, dy = s[j].y - s[i].y;
      if (dx * dx + dy * dy < d * d) ++overlaps;
    }
  EXPECT_EQ(overlaps, 0u);
}

bool identical(const Assembly& a, const Assembly& b) {
  if (a.particles.size() != b.particles.size() || a.domain.width != b.domain.width ||
      a.domain.height != b.domain.height)
    return false;
  for (size_t i = 0; i < a.particles.size(); ++i) {
    const auto &p = a.particles[i], &q = b.particles[i];
    if (p.id != q.id || p.x != q.x || p.y != q.y || p.vx != q.vx || p.vy != q.vy) return false;
  }
  return true;
}

TEST(ScenarioImplosion, LatticeCountIdsAndDomain) {
  Config c = scenario(ScenarioKind::implosion, 2000);
  Assembly a = generate(c);
  expect_ids_and_inside(c, a);
  expect_no_overlap(c, a);
  const double d = 1.0, s = 1.01 * d;  // default radius 0.5
  const int64_t rows = 39;             // floor(40 / 1.01)
  const int64_t cols = (2000 + rows - 1) / rows;
  EXPECT_DOUBLE_EQ(a.domain.width, cols * s);
  EXPECT_DOUBLE_EQ(a.domain.height, 40 * d);
  // column by column, first row centred at s/2
  EXPECT_DOUBLE_EQ(a.particles[0].x, s / 2);
  EXPECT_DOUBLE_EQ(a.particles[0].y, s / 2);
  EXPECT_DOUBLE_EQ(a.particles[1].x, s / 2);
  EXPECT_DOUBLE_EQ(a.particles[1].y, s / 2 + s);
  EXPECT_DOUBLE_EQ(a.particles[rows].x, s / 2 + s);
  EXPECT_DOUBLE_EQ(a.particles[rows].y, s / 2);
  EXPECT_DOUBLE_EQ(a.particles[1999].x, s / 2 + (1999 / rows) * s);
  EXPECT_DOUBLE_EQ(a.particles[1999].y, s / 2 + (1999 % rows) * s);
  EXPECT_TRUE(a.warnings.empty()) << a.warnings.front();
}

TEST(ScenarioImplosion, VelocitiesPointToTheCentre) {
  Config c = scenario(ScenarioKind::implosion, 1000);
  c.scenario.speed = 2.5;
  c.scenario.spacing = 1.25;    // exact in binary
  c.scenario.height = 11.25;    // 9 rows: the middle row passes through the centre
  c.scenario.particles = 9 * 9;  // 9 columns: one disc sits exactly at the centre
  Assembly a = generate(c);
  const double cx = a.domain.width / 2, cy = a.domain.height / 2;
  int at_centre = 0;
  for (const ParticleInit& p : a.particles) {
    const double dx = cx - p.x, dy = cy - p.y, len = std::hypot(dx, dy);
    if (len < 1e-12) {
      ++at_centre;
      EXPECT_EQ(p.vx, 0.0);
      EXPECT_EQ(p.vy, 0.0);
      continue;
    }
    EXPECT_NEAR(std::hypot(p.vx, p.vy), 2.5, 1e-12);
    // parallel to the direction to the centre and pointing towards it
    EXPECT_NEAR(p.vx * dy - p.vy * dx, 0.0, 1e-9 * len);
    EXPECT_GT(p.vx * dx + p.vy * dy, 0.0);
  }
  EXPECT_EQ(at_centre, 1);
}

TEST(ScenarioImplosion, DeterministicAndSpeedZero) {
  Config c = scenario(ScenarioKind::implosion, 3000);
  EXPECT_TRUE(identical(generate(c), generate(c)));
  c.scenario.speed = 0;
  for (const ParticleInit& p : generate(c).particles) {
    EXPECT_EQ(p.vx, 0.0);
    EXPECT_EQ(p.vy, 0.0);
  }
}

TEST(ScenarioRandom, CountIdsInsideNoOverlapAcrossPackings) {
  for (double packing : {0.05, 0.3, 0.45, 0.5, 0.6, 0.7, 0.79}) {
    SCOPED_TRACE(packing);
    Config c = scenario(ScenarioKind::random, 3000, packing, 7);
    Assembly a = generate(c);
    expect_ids_and_inside(c, a);
    expect_no_overlap(c, a);
    // the box was sized for the packing
    const double r = c.physics.radius;
    EXPECT_NEAR(3000 * kPi * r * r / (a.domain.width * a.domain.height), packing, 1e-9);
  }
}

TEST(ScenarioRandom, DeterministicAndSeedDependent) {
  for (double packing : {0.3, 0.6}) {
    SCOPED_TRACE(packing);
    Config c = scenario(ScenarioKind::random, 1500, packing, 42);
    const Assembly a = generate(c);
    EXPECT_TRUE(identical(a, generate(c)));
    c.scenario.seed = 43;
    const Assembly b = generate(c);
    EXPECT_FALSE(identical(a, b));
    size_t moved = 0;
    for (size_t i = 0; i < a.particles.size(); ++i)
      moved += a.particles[i].x != b.particles[i].x;
    EXPECT_GT(moved, a.particles.size() / 2);
  }
}

TEST(ScenarioRandom, VelocitiesHaveTheSpeedInRandomDirections) {
  Config c = scenario(ScenarioKind::random, 2000, 0.4);
  c.scenario.speed = 0.75;
  Assembly a = generate(c);
  double sx = 0, sy = 0;
  for (const ParticleInit& p : a.particles) {
    EXPECT_NEAR(std::hypot(p.vx, p.vy), 0.75, 1e-12);
    sx += p.vx, sy += p.vy;
  }
  // isotropic: the mean velocity is small against the speed (2000 samples: ~0.75/sqrt(2000))
  EXPECT_LT(std::hypot(sx, sy) / 2000, 0.1);
}

TEST(ScenarioDeposit, AtRestNoOverlapInside) {
  for (double packing : {0.35, 0.6}) {
    SCOPED_TRACE(packing);
    Config c = scenario(ScenarioKind::deposit, 2500, packing, 3);
    Assembly a = generate(c);
    expect_ids_and_inside(c, a);
    expect_no_overlap(c, a);
    for (const ParticleInit& p : a.particles) {
      EXPECT_EQ(p.vx, 0.0);
      EXPECT_EQ(p.vy, 0.0);
    }
    EXPECT_TRUE(identical(a, generate(c)));
    // spread over the whole box height, not settled at the bottom
    double ymax = 0;
    for (const ParticleInit& p : a.particles) ymax = std::max(ymax, p.y);
    EXPECT_GT(ymax, 0.9 * a.domain.height);
  }
}

TEST(ScenarioErrors, ParticlesThatCannotBePlaced) {
  // too few discs for the height: the box would be narrower than one disc
  Config c = scenario(ScenarioKind::random, 2, 0.6);
  try {
    generate(c);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scenario.particles = 2"), std::string::npos) << m;
    EXPECT_NE(m.find("scenario.packing"), std::string::npos) << m;
  }
  // a one-diameter-high box at 0.79 holds fewer discs than requested
  c = scenario(ScenarioKind::deposit, 100, 0.79);
  c.scenario.height = 1;
  try {
    generate(c);
    FAIL() << "no ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("scenario.particles = 100"), std::string::npos) << m;
    EXPECT_NE(m.find("scenario.packing = 0.79"), std::string::npos) << m;
  }
  c = scenario(ScenarioKind::random, 100, 0.85);
  EXPECT_THROW(generate(c), ConfigError);
}

TEST(ScenarioWarnings, TallDomainWarnsDefaultDoesNot) {
  for (ScenarioKind k : {ScenarioKind::implosion, ScenarioKind::random, ScenarioKind::deposit}) {
    Config c = scenario(k, 3000);
    EXPECT_TRUE(generate(c).warnings.empty());
    c.scenario.height = 100;  // column of 2 d: implosion 99*2/1.01 = 196, random 153
    Assembly a = generate(c);
    ASSERT_EQ(a.warnings.size(), 2u);
    EXPECT_NE(a.warnings[0].find("fpga.bram_capacity = 128"), std::string::npos) << a.warnings[0];
    EXPECT_NE(a.warnings[0].find("scenario.height = 100"), std::string::npos) << a.warnings[0];
    EXPECT_NE(a.warnings[1].find("fpga.col_high = 120"), std::string::npos) << a.warnings[1];
  }
}

TEST(ScenarioWarnings, ColHighAloneAndPopulation) {
  Config c = scenario(ScenarioKind::implosion, 3000);
  c.scenario.height = 62.72;  // 62 rows: 62 * 2 / 1.01 = 122.8, between col_high and capacity
  EXPECT_NEAR(expected_column_population(c, 2.0), 62 * 2 / 1.01, 1e-9);
  Assembly a = generate(c);
  ASSERT_EQ(a.warnings.size(), 1u);
  EXPECT_NE(a.warnings[0].find("fpga.col_high"), std::string::npos);
  // the estimate matches what a random assembly actually puts in a column of 10 diameters
  c = scenario(ScenarioKind::random, 4000, 0.5);
  a = generate(c);
  const double x0 = a.domain.width / 2 - 5, x1 = x0 + 10;
  int in_column = 0;
  for (const ParticleInit& p : a.particles) in_column += p.x >= x0 && p.x < x1;
  const double expected = expected_column_population(c, 10);
  EXPECT_NEAR(expected, 4 * 0.5 * 10 * 40 / kPi, 1e-9);
  EXPECT_NEAR(in_column, expected, 0.15 * expected);
}

}  // namespace
}  // namespace demvp
