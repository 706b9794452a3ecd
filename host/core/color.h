// color.h — the sRGB transfer function (IEC 61966-2-1), linear <-> encoded.
//
// The exact piecewise curve, not a 2.2 gamma: a linear segment of slope
// 12.92 below the breakpoint and a 1/2.4 power curve above it. Image output
// encodes with it, texture and 8-bit image input decode with it.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

namespace vkray {

/// Linear values at or below this use the linear segment of the sRGB curve.
inline constexpr float srgb_linear_breakpoint = 0.0031308f;
/// Encoded values at or below this use the linear segment of the sRGB curve.
inline constexpr float srgb_encoded_breakpoint = 0.04045f;

/// Encodes a linear value with the sRGB transfer function. Inputs outside
/// [0, 1] are not clamped: negatives follow the linear segment, values above
/// 1 the power curve. Computed in double so that 8-bit quantization of the
/// result is exact.
inline float srgb_encode(float linear) {
  const double x = linear;
  if (!(x > double(srgb_linear_breakpoint)))
    return float(12.92 * x);
  return float(1.055 * std::pow(x, 1.0 / 2.4) - 0.055);
}

/// Decodes an sRGB-encoded value to linear; the inverse of srgb_encode.
inline float srgb_decode(float encoded) {
  const double e = encoded;
  if (!(e > double(srgb_encoded_breakpoint)))
    return float(e / 12.92);
  return float(std::pow((e + 0.055) / 1.055, 2.4));
}

/// srgb_encode applied to each component.
inline glm::vec3 srgb_encode(const glm::vec3& linear) {
  return {srgb_encode(linear.x), srgb_encode(linear.y), srgb_encode(linear.z)};
}

/// srgb_decode applied to each component.
inline glm::vec3 srgb_decode(const glm::vec3& encoded) {
  return {srgb_decode(encoded.x), srgb_decode(encoded.y), srgb_decode(encoded.z)};
}

} // namespace vkray
