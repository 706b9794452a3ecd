// environment_bindings.glsl — the environment's importance-sampling buffer, as
// laid out in shaders/shared/environment_layout.h, for
// shaders/lib/environment.glsl.
//
// A kernel picks the binding by defining ENV_DISTRIBUTION_BINDING before its
// first include of environment.glsl (a test kernel puts it at 0); left
// undefined it is BINDING_ENV_DISTRIBUTION (11). The buffer is read-only and
// sits in set 0.
#ifndef VKRAY_LIB_ENVIRONMENT_BINDINGS_GLSL
#define VKRAY_LIB_ENVIRONMENT_BINDINGS_GLSL

#include "shared/environment_layout.h"

#ifndef ENV_DISTRIBUTION_BINDING
#define ENV_DISTRIBUTION_BINDING BINDING_ENV_DISTRIBUTION
#endif

layout(std430, set = 0, binding = ENV_DISTRIBUTION_BINDING) readonly buffer EnvironmentBuffer {
  EnvironmentData environment;
  float env_cdf[];  // CDFs, row bounds and cell pdfs at environment.offsets
};

#endif
