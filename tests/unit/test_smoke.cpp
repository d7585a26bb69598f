#include <gtest/gtest.h>
#include "config/config.hpp"
TEST(Smoke, DefaultsAreSane) { demvp::Config c; EXPECT_EQ(c.fpga.slots, 6); }
