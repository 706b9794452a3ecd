// color_test.cpp — the sRGB transfer function against IEC 61966-2-1 values.
#include "core/color.h"

#include <cmath>

#include <gtest/gtest.h>

namespace vkray {
namespace {

TEST(SrgbEncode, EndPoints) {
  EXPECT_EQ(srgb_encode(0.0f), 0.0f);
  EXPECT_NEAR(srgb_encode(1.0f), 1.0f, 1e-7f);
}

TEST(SrgbDecode, EndPoints) {
  EXPECT_EQ(srgb_decode(0.0f), 0.0f);
  EXPECT_NEAR(srgb_decode(1.0f), 1.0f, 1e-7f);
}

TEST(SrgbEncode, KnownValues) {
  EXPECT_NEAR(srgb_encode(0.5f), 0.735357f, 1e-6f);
  EXPECT_NEAR(srgb_encode(0.18f), 0.461356f, 1e-6f);
  EXPECT_NEAR(srgb_encode(0.001f), 0.01292f, 1e-7f); // linear segment
  EXPECT_NEAR(srgb_encode(0.75f), 0.880825f, 1e-6f);
}

TEST(SrgbDecode, KnownValues) {
  EXPECT_NEAR(srgb_decode(0.735357f), 0.5f, 1e-6f);
  EXPECT_NEAR(srgb_decode(0.5f), 0.214041f, 1e-6f);
  EXPECT_NEAR(srgb_decode(0.01292f), 0.001f, 1e-8f); // linear segment
  EXPECT_NEAR(srgb_decode(188.0f / 255.0f), 0.502886f, 1e-6f);
}

TEST(SrgbEncode, Breakpoint) {
  // Both segments meet (to within the standard's rounding) at the breakpoint.
  const float bp = srgb_linear_breakpoint;
  EXPECT_NEAR(srgb_encode(bp), 0.04045f, 1e-6f);
  EXPECT_NEAR(float(12.92 * double(bp)), 0.04045f, 1e-6f);
  EXPECT_NEAR(float(1.055 * std::pow(double(bp), 1.0 / 2.4) - 0.055), 0.04045f, 1e-6f);
  // Just below the breakpoint is the linear segment, exactly.
  const float below = 0.003f;
  EXPECT_FLOAT_EQ(srgb_encode(below), 12.92f * below);
  // The curve is continuous and increasing across it.
  EXPECT_LT(srgb_encode(0.00313f), srgb_encode(0.0031316f));
  EXPECT_NEAR(srgb_encode(0.00313f), srgb_encode(0.0031316f), 12.92f * 2e-6f);
}

TEST(SrgbDecode, Breakpoint) {
  const float bp = srgb_encoded_breakpoint;
  EXPECT_NEAR(srgb_decode(bp), 0.0031308f, 1e-7f);
  EXPECT_FLOAT_EQ(srgb_decode(0.04f), 0.04f / 12.92f);
  EXPECT_LT(srgb_decode(0.0404f), srgb_decode(0.0405f));
}

TEST(SrgbEncode, OutOfRangeIsNotClamped) {
  EXPECT_NEAR(srgb_encode(-0.5f), -6.46f, 1e-5f);
  EXPECT_GT(srgb_encode(2.0f), 1.0f);
}

TEST(Srgb, RoundTripLinear) {
  for (int i = 0; i <= 1000; ++i) {
    const float x = float(i) / 1000.0f;
    EXPECT_NEAR(srgb_decode(srgb_encode(x)), x, 2e-6f) << "x = " << x;
  }
}

TEST(Srgb, RoundTripEncoded) {
  for (int i = 0; i <= 1000; ++i) {
    const float e = float(i) / 1000.0f;
    EXPECT_NEAR(srgb_encode(srgb_decode(e)), e, 2e-6f) << "e = " << e;
  }
}

TEST(Srgb, EightBitCodesRoundTrip) {
  // Every 8-bit code decodes to a linear value that encodes back to it.
  for (int code = 0; code <= 255; ++code) {
    const float linear = srgb_decode(float(code) / 255.0f);
    EXPECT_EQ(int(std::lround(srgb_encode(linear) * 255.0f)), code);
  }
}

TEST(Srgb, Vec3Overloads) {
  const glm::vec3 linear(0.0f, 0.5f, 1.0f);
  const glm::vec3 encoded = srgb_encode(linear);
  EXPECT_EQ(encoded.x, srgb_encode(0.0f));
  EXPECT_EQ(encoded.y, srgb_encode(0.5f));
  EXPECT_EQ(encoded.z, srgb_encode(1.0f));
  const glm::vec3 back = srgb_decode(encoded);
  EXPECT_EQ(back.x, srgb_decode(encoded.x));
  EXPECT_EQ(back.y, srgb_decode(encoded.y));
  EXPECT_EQ(back.z, srgb_decode(encoded.z));
  EXPECT_NEAR(back.y, 0.5f, 1e-6f);
}

} // namespace
} // namespace vkray
