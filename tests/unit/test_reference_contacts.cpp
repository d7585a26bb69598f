// ReferenceSim::contacts(): the touching pairs of the current state with the forces the next
// step applies (the output of force chains, platform/outputs/vtk_output.cpp).
#include <gtest/gtest.h>

#include <cmath>

#include "reference/reference.hpp"
#include "reference_test_config.hpp"

using namespace demvp;

TEST(ReferenceContacts, ListsTouchingPairsWithSpringForceAndOverlap) {
  const Config cfg = test::make_config(1e4, 0, 0.5, 0, 0.1);
  Assembly a;
  a.domain = {10.0, 10.0};
  auto disc = [](uint32_t id, double x, double y) {
    ParticleInit p{};
    p.id = id;
    p.x = x;
    p.y = y;
    return p;
  };
  // 7 and 3 overlap by 0.1 m, 3 and 9 do not touch, 5 is alone.
  a.particles = {disc(7, 4.0, 5.0), disc(3, 4.9, 5.0), disc(9, 6.0, 5.0), disc(5, 2.0, 2.0)};
  ReferenceSim ref(cfg, a);
  const std::vector<ReferenceContact> c = ref.contacts();
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].id_a, 3u);
  EXPECT_EQ(c[0].id_b, 7u);
  EXPECT_NEAR(c[0].overlap, 0.1, 1e-6);
  EXPECT_NEAR(c[0].normal_force, 1e4 * 0.1, 1e-2);  // at rest: the spring alone
  EXPECT_EQ(c[0].shear_force, 0.0);
  EXPECT_EQ(ref.steps_done(), 0);  // nothing changed
  ref.step();
  ASSERT_EQ(ref.contacts().size(), 1u);
  EXPECT_LT(ref.contacts()[0].overlap, 0.1);  // pushed apart
}
