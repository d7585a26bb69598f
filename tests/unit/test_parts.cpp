// The resource model's part table (sc_models/resources/resources.hpp): the XCV2000E is the default
// and first part, the XCVU9P carries the DS890 figures in the model's measures (LUTs / 2 as
// Virtex-E-slice equivalents, RAMB36 blocks of 36,864 bits), lookup is case-insensitive and
// refuses unknown names, and the clock limits scale as 16 / word_bits.
#include <gtest/gtest.h>

#include "resources/resources.hpp"

namespace r = demvp::resources;

TEST(Parts, TableHoldsTheXcv2000eFirstAndTheXcvu9p) {
  const std::vector<r::Device> p = r::parts();
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].name, "XCV2000E");
  EXPECT_EQ(p[0].slices, r::Device{}.slices);
  EXPECT_EQ(p[1].name, "XCVU9P");
  // DS890, VU9P: 1,182K CLB LUTs, 75.9 Mb of block RAM in 2,160 blocks of 36 Kb.
  EXPECT_EQ(p[1].luts, 1182240);
  EXPECT_EQ(p[1].slices, 591120);
  EXPECT_EQ(p[1].brams, 2160);
  EXPECT_EQ(p[1].bram_bits, 36 * 1024);
  EXPECT_NEAR(static_cast<double>(p[1].brams * p[1].bram_bits) / (1024.0 * 1024.0), 75.9, 0.05);
}

TEST(Parts, LookupIsCaseInsensitiveAndRefusesUnknownNames) {
  r::Device d;
  ASSERT_TRUE(r::find_part("xcvu9p", d));
  EXPECT_EQ(d.name, "XCVU9P");
  ASSERT_TRUE(r::find_part("XCV2000E", d));
  EXPECT_EQ(d.slices, 19200);
  EXPECT_FALSE(r::find_part("XC7Z020", d));
  EXPECT_FALSE(r::find_part("", d));
}

TEST(Parts, ClockLimitsAreThePapersAndScaleWithTheWord) {
  const r::Device e;
  EXPECT_EQ(e.fast_clock_max_hz, 30e6);
  EXPECT_EQ(e.slow_clock_max_hz, 7.5e6);
  EXPECT_DOUBLE_EQ(r::clock_limit_hz(e.fast_clock_max_hz, 16), 30e6);
  EXPECT_DOUBLE_EQ(r::clock_limit_hz(e.fast_clock_max_hz, 20), 24e6);
  EXPECT_DOUBLE_EQ(r::clock_limit_hz(e.slow_clock_max_hz, 12), 10e6);
  const r::Device u = r::xcvu9p();
  EXPECT_EQ(u.fast_clock_max_hz, 10 * e.fast_clock_max_hz);
  EXPECT_EQ(u.slow_clock_max_hz, 10 * e.slow_clock_max_hz);
}

TEST(Parts, A256ParticleColumnFitsOnlyThePresentDayPart) {
  r::Design d;
  d.fpga.bram_capacity = 256;
  EXPECT_FALSE(r::estimate(d).fits);  // 6 x 32 + 4 = 196 block RAMs > 160
  const r::Estimate u = r::estimate(d, r::xcvu9p());
  EXPECT_TRUE(u.fits);
  EXPECT_EQ(u.slices, r::estimate(d).slices);  // the same design, the same slices
  EXPECT_EQ(u.brams, 6 * 4 + 1);               // ceil(256 x 512 / 36864) per slot, the LUT in one
}
