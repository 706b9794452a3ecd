// rng_test.comp — writes rng() and rng_bits() for a grid of counters, so
// tests/gpu/rng_test.cpp can compare them value for value with the C++ twin.
// Invocation i covers pixel = i, sample = push.sample_index, dimension =
// push.first_dimension + k.
// The workgroup size comes from the build (-DRNG_TEST_GROUP_SIZE=N, see
// CMakeLists.txt), so the test also covers glslang -D variants.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "lib/rng.glsl"

#ifndef RNG_TEST_GROUP_SIZE
#error "compile with -DRNG_TEST_GROUP_SIZE=N"
#endif
layout(local_size_x = RNG_TEST_GROUP_SIZE) in;

struct RngValue {
  uint bits;       // rng_bits
  float value;     // rng
  uint pixel;
  uint dimension;
};

layout(std430, set = 0, binding = 0) buffer Out {
  RngValue values[];
};

struct RngPush {
  uint sample_index;
  uint first_dimension;
  uint dimensions;  // per pixel
  uint seed;
  uint pixels;
  uint unused0;
  uint unused1;
  uint unused2;
};

layout(push_constant) uniform Push { RngPush push; };

void main() {
  uint pixel = gl_GlobalInvocationID.x;
  if (pixel >= push.pixels) return;
  for (uint k = 0u; k < push.dimensions; ++k) {
    uint dimension = push.first_dimension + k;
    RngValue v;
    v.bits = rng_bits(pixel, push.sample_index, dimension, push.seed);
    v.value = rng(pixel, push.sample_index, dimension, push.seed);
    v.pixel = pixel;
    v.dimension = dimension;
    values[pixel * push.dimensions + k] = v;
  }
}
