// fast_math.cpp — see fast_math.h; follows shaders/lib/fast_math.glsl step by step.
#include "core/fast_math.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"

namespace vkray::cpu {

float fast_atan_unit(float x) {
  float x2 = x * x;
  float p = -0.0040540580f;
  p = p * x2 + 0.0218612288f;
  p = p * x2 - 0.0559098861f;
  p = p * x2 + 0.0964200441f;
  p = p * x2 - 0.1390853351f;
  p = p * x2 + 0.1994653599f;
  p = p * x2 - 0.3332985605f;
  p = p * x2 + 0.9999993329f;
  p = p * x;
  return p;
}

float fast_atan(float x) {
  float a = std::abs(x);
  bool inverted = a > 1.0f;
  float r = fast_atan_unit(inverted ? 1.0f / a : a);
  if (inverted) r = half_pi - r;
  return x < 0 ? -r : r;
}

float fast_atan2(float y, float x) {
  float ax = std::abs(x);
  float ay = std::abs(y);
  float hi = std::max(ax, ay);
  if (hi == 0) return 0;
  float r = fast_atan_unit(std::min(ax, ay) / hi);
  if (ay > ax) r = half_pi - r;
  if (x < 0) r = pi - r;
  return y < 0 ? -r : r;
}

float fast_acos_unit(float a) {
  float p = -0.0012624911f;
  p = p * a + 0.0066700901f;
  p = p * a - 0.0170881256f;
  p = p * a + 0.0308918810f;
  p = p * a - 0.0501743046f;
  p = p * a + 0.0889789874f;
  p = p * a - 0.2145988016f;
  p = p * a + 1.5707963050f;
  return std::sqrt(1.0f - a) * p;
}

float fast_asin(float x) {
  float a = std::min(std::abs(x), 1.0f);
  float r = half_pi - fast_acos_unit(a);
  return x < 0 ? -r : r;
}

float fast_acos(float x) {
  float a = std::min(std::abs(x), 1.0f);
  float r = fast_acos_unit(a);
  return x < 0 ? pi - r : r;
}

} // namespace vkray::cpu
