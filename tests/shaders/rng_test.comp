// rng_test.comp — writes rng() and rng_bits() for a grid of counters, so
// tests/gpu/rng_test.cpp can compare them value for value with the C++ twin.
// Invocation i covers pixel = i, sample = push.x, dimension = push.y + k.
// The workgroup size comes from the build (-DRNG_TEST_GROUP_SIZE=N, see
// CMakeLists.txt), so the test also covers glslang -D variants.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "lib/rng.glsl"

#ifndef RNG_TEST_GROUP_SIZE
#error "compile with -DRNG_TEST_GROUP_SIZE=N"
#endif
layout(local_size_x = RNG_TEST_GROUP_SIZE) in;

layout(std430, set = 0, binding = 0) buffer Out {
  uvec4 values[];  // x = bits, y = floatBitsToUint(rng), z = pixel, w = dimension
};

layout(push_constant) uniform Push {
  uvec4 params;  // x = sample, y = first dimension, z = dimensions per pixel, w = seed
  uvec4 count;   // x = pixels
};

void main() {
  uint pixel = gl_GlobalInvocationID.x;
  if (pixel >= count.x) return;
  for (uint k = 0u; k < params.z; ++k) {
    uint dimension = params.y + k;
    values[pixel * params.z + k] =
        uvec4(rng_bits(pixel, params.x, dimension, params.w),
              floatBitsToUint(rng(pixel, params.x, dimension, params.w)), pixel, dimension);
  }
}
