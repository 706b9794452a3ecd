// rng_test.cpp — the C++ rng on its own; tests/gpu/rng_test.cpp compares it
// with the GLSL one.
#include <gtest/gtest.h>

#include "cpu/rng.h"

using namespace vkray;

TEST(CpuRng, IsUniformAndInRange) {
  // chi-square over 64 bins of 2^16 draws along each counter; 63 degrees of
  // freedom, critical value 103.4 at alpha = 0.001
  for (int counter = 0; counter < 4; ++counter) {
    uint32_t bins[64] = {};
    const uint32_t n = 1 << 16;
    for (uint32_t i = 0; i < n; ++i) {
      glm::uvec4 c(5, 6, 7, 8);
      c[counter] = i;
      float u = cpu::rng(c.x, c.y, c.z, c.w);
      ASSERT_GE(u, 0.0f);
      ASSERT_LT(u, 1.0f);
      ++bins[uint32_t(u * 64)];
    }
    double expected = n / 64.0, chi2 = 0;
    for (uint32_t b : bins) chi2 += (b - expected) * (b - expected) / expected;
    EXPECT_LT(chi2, 103.4) << "counter " << counter;
  }
}

TEST(CpuRng, EachCounterChangesTheValue) {
  uint32_t base = cpu::rng_bits(10, 20, 30, 40);
  EXPECT_NE(base, cpu::rng_bits(11, 20, 30, 40));
  EXPECT_NE(base, cpu::rng_bits(10, 21, 30, 40));
  EXPECT_NE(base, cpu::rng_bits(10, 20, 31, 40));
  EXPECT_NE(base, cpu::rng_bits(10, 20, 30, 41));
  EXPECT_EQ(base, cpu::rng_bits(10, 20, 30, 40)); // no state
}
