// fast_math.h — C++ twin of shaders/lib/fast_math.glsl: atan, atan2, asin and
// acos as the polynomials of Abramowitz and Stegun, "Handbook of Mathematical
// Functions" (1964), 4.4.49 (atan on [0, 1]) and 4.4.46 (acos on [0, 1]),
// each |error| <= 2e-8 before float rounding. The GLSL kernels use them
// because lavapipe's own atan, asin and acos are good to only about 1e-4;
// the CPU reference uses these rather than the C library so that both sides
// round alike. Same names and order of operations as the GLSL.
// It lives in core/ rather than cpu/ because the host build (render/'s
// compile_scene and environment tables) needs it as well as the CPU
// reference, and imports run only downward (scripts/check_includes.py);
// it keeps the cpu:: namespace of the twins.
#pragma once

namespace vkray::cpu {

/// atan(x) for x in [0, 1] (Abramowitz and Stegun 4.4.49).
float fast_atan_unit(float x);
/// atan(x) for any x: pi / 2 - atan(1 / |x|) above 1; odd in x.
float fast_atan(float x);
/// atan(y, x) in [-pi, pi] from fast_atan_unit of the smaller over the larger
/// magnitude; 0 for (0, 0).
float fast_atan2(float y, float x);
/// acos(a) for a in [0, 1]: sqrt(1 - a) times the polynomial of Abramowitz and
/// Stegun 4.4.46.
float fast_acos_unit(float a);
/// asin(x) for x in [-1, 1] (clamped): pi / 2 - fast_acos_unit(|x|), odd in x.
float fast_asin(float x);
/// acos(x) for x in [-1, 1] (clamped): fast_acos_unit(|x|), pi minus it for x < 0.
float fast_acos(float x);

} // namespace vkray::cpu
