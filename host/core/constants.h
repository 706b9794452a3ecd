// constants.h — C++ twin of shaders/lib/constants.glsl: mathematical constants.
// It lives in core/ rather than cpu/ because the host build (render/'s
// compile_scene and environment tables) needs it as well as the CPU
// reference, and imports run only downward (scripts/check_includes.py);
// it keeps the cpu:: namespace of the twins.
#pragma once

#include <limits>

namespace vkray::cpu {

/// pi, as the float the GLSL constant PI rounds to.
inline constexpr float pi = 3.14159265358979f;
/// pi / 2: a quarter turn (GLSL HALF_PI).
inline constexpr float half_pi = 1.57079632679490f;
/// 2 pi: a full turn (GLSL TWO_PI).
inline constexpr float two_pi = 6.28318530717959f;
/// The largest finite float (GLSL FLOAT_MAX): "no value yet" in a running minimum.
inline constexpr float float_max = std::numeric_limits<float>::max();

} // namespace vkray::cpu
