// rng_test.cpp — the C++ rng on its own; tests/gpu/rng_test.cpp compares it
// with the GLSL one.
#include <gtest/gtest.h>

#include "cpu/rng.h"

using namespace vkray;

TEST(CpuRng, IsUniformAndInRange) {
  // a coarse check that the hash spreads: 16 bins of 64k draws within 3%
  uint32_t bins[16] = {};
  const uint32_t n = 1 << 16;
  for (uint32_t i = 0; i < n; ++i) {
    float u = cpu::rng(i, 0, 0, 0);
    ASSERT_GE(u, 0.0f);
    ASSERT_LT(u, 1.0f);
    ++bins[uint32_t(u * 16)];
  }
  for (uint32_t b : bins) EXPECT_NEAR(double(b), n / 16.0, n / 16.0 * 0.03);
}

TEST(CpuRng, EachCounterChangesTheValue) {
  uint32_t base = cpu::rng_bits(10, 20, 30, 40);
  EXPECT_NE(base, cpu::rng_bits(11, 20, 30, 40));
  EXPECT_NE(base, cpu::rng_bits(10, 21, 30, 40));
  EXPECT_NE(base, cpu::rng_bits(10, 20, 31, 40));
  EXPECT_NE(base, cpu::rng_bits(10, 20, 30, 41));
  EXPECT_EQ(base, cpu::rng_bits(10, 20, 30, 40)); // no state
}
