// constants.glsl — mathematical constants shared by the GLSL modules.
// C++ twin: host/core/constants.h (same values, lower-case names).
#ifndef VKRAY_LIB_CONSTANTS_GLSL
#define VKRAY_LIB_CONSTANTS_GLSL

/// pi, rounded to float on use.
const float PI = 3.14159265358979;
/// pi / 2: a quarter turn.
const float HALF_PI = 1.57079632679490;
/// 2 pi: a full turn.
const float TWO_PI = 6.28318530717959;
/// The largest finite float (FLT_MAX): "no value yet" in a running minimum.
const float FLOAT_MAX = 3.402823466e38;

#endif
