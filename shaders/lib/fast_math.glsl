// fast_math.glsl — inverse trigonometric functions as polynomials, for the
// kernels that need them to about 1e-7: lavapipe's atan, asin and acos are
// good to only about 1e-4, which moves a lat-long texel or a slerped
// rotation visibly against the CPU reference. C++ twin: host/core/fast_math.h
// (same names, same order of operations); tests/cpu/fast_math_test.cpp bounds
// the error against the C library, tests/gpu/fast_math_test.cpp compares the
// two sides.
//
// The polynomials are those of Abramowitz and Stegun, "Handbook of
// Mathematical Functions" (1964), after Hastings, "Approximations for Digital
// Computers" (1955):
//   4.4.49  atan(x) = x (1 + a2 x^2 + ... + a16 x^16) on [0, 1], |error| <= 2e-8;
//   4.4.46  acos(x) = sqrt(1 - x) (a0 + a1 x + ... + a7 x^7) on [0, 1],
//           |error| <= 2e-8;
// extended by symmetry (atan(x) = pi / 2 - atan(1 / x), acos(-x) = pi -
// acos(x), asin(x) = pi / 2 - acos(x)). In float the rounding of the
// arguments and of pi / 2, not the polynomials, sets the error (a few 1e-7).
// `precise` keeps the GPU from fusing multiply-adds that the CPU rounds apart.
#ifndef VKRAY_LIB_FAST_MATH_GLSL
#define VKRAY_LIB_FAST_MATH_GLSL

#include "lib/constants.glsl"

/// atan(x) for x in [0, 1]: the odd polynomial of Abramowitz and Stegun
/// 4.4.49, |error| <= 2e-8.
float fast_atan_unit(float x) {
  precise float x2 = x * x;
  precise float p = -0.0040540580;
  p = p * x2 + 0.0218612288;
  p = p * x2 - 0.0559098861;
  p = p * x2 + 0.0964200441;
  p = p * x2 - 0.1390853351;
  p = p * x2 + 0.1994653599;
  p = p * x2 - 0.3332985605;
  p = p * x2 + 0.9999993329;
  p = p * x;
  return p;
}

/// atan(x) for any x: fast_atan_unit of x, or of 1 / |x| above 1 as
/// pi / 2 - atan(1 / |x|); odd in x.
float fast_atan(float x) {
  float a = abs(x);
  bool inverted = a > 1.0;
  precise float r = fast_atan_unit(inverted ? 1.0 / a : a);
  if (inverted) r = HALF_PI - r;
  return x < 0.0 ? -r : r;
}

/// atan(y, x) in [-pi, pi] from fast_atan_unit of the smaller over the larger
/// magnitude; 0 for (0, 0).
float fast_atan2(float y, float x) {
  float ax = abs(x);
  float ay = abs(y);
  float hi = max(ax, ay);
  if (hi == 0.0) return 0.0;
  precise float r = fast_atan_unit(min(ax, ay) / hi);
  if (ay > ax) r = HALF_PI - r;
  if (x < 0.0) r = PI - r;
  return y < 0.0 ? -r : r;
}

/// sqrt(1 - a) (a0 + a1 a + ... + a7 a^7) for a in [0, 1]: acos(a) by
/// Abramowitz and Stegun 4.4.46, |error| <= 2e-8.
float fast_acos_unit(float a) {
  precise float p = -0.0012624911;
  p = p * a + 0.0066700901;
  p = p * a - 0.0170881256;
  p = p * a + 0.0308918810;
  p = p * a - 0.0501743046;
  p = p * a + 0.0889789874;
  p = p * a - 0.2145988016;
  p = p * a + 1.5707963050;
  precise float r = sqrt(1.0 - a) * p;
  return r;
}

/// asin(x) for x in [-1, 1] (clamped): pi / 2 - fast_acos_unit(|x|), odd in x.
float fast_asin(float x) {
  float a = min(abs(x), 1.0);
  precise float r = HALF_PI - fast_acos_unit(a);
  return x < 0.0 ? -r : r;
}

/// acos(x) for x in [-1, 1] (clamped): fast_acos_unit(|x|), or pi minus it
/// for x < 0.
float fast_acos(float x) {
  float a = min(abs(x), 1.0);
  precise float r = fast_acos_unit(a);
  return x < 0.0 ? PI - r : r;
}

#endif
