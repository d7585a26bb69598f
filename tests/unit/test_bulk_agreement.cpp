// The float reference and the 16-bit fixed-point engine agree on the bulk
// behaviour of a 5,000-particle implosion over 500 steps (default configuration: stiffness at
// the 16-bit limit): centroid within 0.5 % of the domain width after 500 steps, mean speeds
// within 5 % averaged over the steps and within 10 % at every step (docs/physics.md, "The 34-byte
// record against the full one"). The differences are printed, so the test log states them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/column_engine.hpp"
#include "reference/reference.hpp"

using namespace demvp;

namespace {
struct Bulk {
  double cx = 0, cy = 0, speed = 0;
  size_t n = 0;
};
Bulk bulk(const Snapshot& s) {
  Bulk b;
  for (size_t i = 0; i < s.size(); ++i) {
    b.cx += s.x[i];
    b.cy += s.y[i];
    b.speed += std::hypot(s.vx[i], s.vy[i]);
  }
  b.n = s.size();
  const double n = static_cast<double>(b.n);
  b.cx /= n;
  b.cy /= n;
  b.speed /= n;
  return b;
}
}  // namespace

TEST(BulkAgreement, Implosion5000After500Steps) {
  Config cfg;
  cfg.scenario.particles = 5000;
  validate(cfg);
  const Assembly a = generate(cfg);
  hw::ColumnEngine hw_engine(cfg, a);
  ReferenceSim sw(cfg, a);
  double sum = 0, worst = 0;
  for (int step = 0; step < 500; ++step) {
    hw_engine.run(1);
    sw.run(1);
    const double r = std::fabs(bulk(hw_engine.snapshot()).speed - bulk(sw.snapshot()).speed) / bulk(sw.snapshot()).speed;
    sum += r;
    worst = std::max(worst, r);
  }
  const Bulk h = bulk(hw_engine.snapshot()), s = bulk(sw.snapshot());
  const double centroid = std::hypot(h.cx - s.cx, h.cy - s.cy);
  const double speed = sum / 500;
  std::printf("bulk after 500 steps: centroid difference %.4g m = %.3f %% of the width %.4g m; "
              "mean speed %.5g (16-bit) vs %.5g m/s (float); mean speeds %.2f %% apart on average, %.2f %% at "
              "most; contacts evaluated %llu\n",
              centroid, 100 * centroid / a.domain.width, a.domain.width, h.speed, s.speed, 100 * speed, 100 * worst,
              static_cast<unsigned long long>(hw_engine.stats().contacts_evaluated));
  EXPECT_EQ(h.n, 5000u);
  EXPECT_TRUE(hw_engine.stats().lost.empty());
  EXPECT_GT(hw_engine.stats().touching, 10000u);  // the assembly really collides
  EXPECT_LT(centroid, 0.005 * a.domain.width);
  EXPECT_LT(speed, 0.05);
  EXPECT_LT(worst, 0.10);
  EXPECT_LT(h.speed, 0.9 * cfg.scenario.speed);  // both slowed down by collisions and damping
}
