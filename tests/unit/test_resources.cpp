// The resource model (sc_models/resources): its operator counts are the paper's
// Table 4 (transcribed here independently), the default design fits an XCV2000E, and designs with
// many contact check units or a larger block-RAM column stop fitting.
#include <gtest/gtest.h>

#include "resources/resources.hpp"

namespace r = demvp::resources;

namespace {

// Table 4, "Hardware requirements", of Carrion Schafer, Quigley and Chan (2004), as printed:
//   Contact checking: 2 adders, 2 subtractions
//   Force update:     20 adders, 10 multiplications, 8 KCM, 1 divider, 1 Look Up Table (LUT)
//   Movement update:  8 adders, 15 KCM
struct Table4Row { int adders, subtractors, multipliers, kcms, dividers, luts; };
constexpr Table4Row kContactCheck{2, 2, 0, 0, 0, 0};
constexpr Table4Row kForceUpdate{20, 0, 10, 8, 1, 1};
constexpr Table4Row kMovementUpdate{8, 0, 0, 15, 0, 0};

void expect_table4(const r::Operators& o, const Table4Row& t) {
  EXPECT_EQ(o.adders, t.adders);
  EXPECT_EQ(o.subtractors, t.subtractors);
  EXPECT_EQ(o.multipliers, t.multipliers);
  EXPECT_EQ(o.kcms, t.kcms);
  EXPECT_EQ(o.dividers, t.dividers);
  EXPECT_EQ(o.luts, t.luts);
}

}  // namespace

TEST(Resources, OperatorCountsAreTable4) {
  expect_table4(r::contact_check_ops(), kContactCheck);
  expect_table4(r::force_update_ops(), kForceUpdate);
  expect_table4(r::movement_update_ops(), kMovementUpdate);
}

TEST(Resources, DeviceIsTheXcv2000e) {
  const r::Device d;
  EXPECT_EQ(d.slices, 19200);
  EXPECT_EQ(d.luts, 38400);
  EXPECT_EQ(d.brams, 160);
  EXPECT_EQ(d.bram_bits, 4096);
}

TEST(Resources, PaperDesignFits) {
  const r::Estimate e = r::estimate(r::Design{});
  EXPECT_TRUE(e.fits);
  // Six slots of 128 particles x two 256-bit entries = 6 x 16 block RAMs, plus the 1024 x 16 LUT.
  EXPECT_EQ(e.brams_columns, 96);
  EXPECT_EQ(e.brams_lut, 4);
  EXPECT_EQ(e.slices, e.slices_ccus + e.slices_force + e.slices_movement + e.slices_infrastructure);
}

TEST(Resources, ManyCcusStopFitting) {
  r::Design d;
  int first_misfit = 0;
  for (int n = 1; n <= 1000 && !first_misfit; ++n) {
    d.fpga.ccus = n;
    if (!r::estimate(d).fits) first_misfit = n;
  }
  ASSERT_GT(first_misfit, 8);  // the paper's counts all fit
  d.fpga.ccus = first_misfit - 1;
  EXPECT_TRUE(r::estimate(d).fits);
  d.fpga.ccus = first_misfit;
  EXPECT_GT(r::estimate(d).slices, r::Device{}.slices);
  // Slices grow with every added unit.
  d.fpga.ccus = 4;
  const int64_t s4 = r::estimate(d).slices;
  d.fpga.ccus = 5;
  EXPECT_GT(r::estimate(d).slices, s4);
}

TEST(Resources, LargerColumnSlotsStopFittingBlockRam) {
  r::Design d;
  d.fpga.bram_capacity = 256;  // 6 x 32 block RAMs > 160
  const r::Estimate e = r::estimate(d);
  EXPECT_FALSE(e.fits);
  EXPECT_GT(e.brams, r::Device{}.brams);
}

TEST(Resources, WiderWordsCostMore) {
  r::Design d16, d24;
  d24.fpga.word_bits = 24;
  EXPECT_GT(r::estimate(d24).slices, r::estimate(d16).slices);
  EXPECT_GT(r::estimate(d24).brams, r::estimate(d16).brams);
}
