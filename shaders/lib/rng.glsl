// rng.glsl — counter-based random numbers (DESIGN.md "Rules that keep GPU and CPU in step").
//
// No state: each number is a hash of (pixel, sample, dimension, seed), so the
// GPU and the CPU reference draw identical samples in any evaluation order.
// The hash is PCG4D from Jarzynski and Olano, "Hash Functions for GPU
// Rendering", JCGT 9(3), 2020. C++ twin: host/cpu/rng.h.
#ifndef VKRAY_LIB_RNG_GLSL
#define VKRAY_LIB_RNG_GLSL

#include "shared/scene_layout.h"

/// PCG4D: a 4-to-4 32-bit integer hash.
uvec4 pcg4d(uvec4 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  v ^= v >> 16u;
  v.x += v.y * v.w;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v.w += v.y * v.z;
  return v;
}

/// The 32 random bits for one use.
uint rng_bits(uint pixel, uint sample_index, uint dimension, uint seed) {
  return pcg4d(uvec4(pixel, sample_index, dimension, seed)).x;
}

/// A uniform float in [0, 1) from the top 24 bits, exact in float.
float rng(uint pixel, uint sample_index, uint dimension, uint seed) {
  return float(rng_bits(pixel, sample_index, dimension, seed) >> 8u) * (1.0 / 16777216.0);
}

/// The seed for sub-sample `sub` of one use (shadow sample k of light l):
/// the same dimension, a different fourth word of the hash. sub 0 is `seed`.
uint sub_seed(uint seed, uint sub) { return seed ^ (sub * 0x9e3779b9u); }

/// The first dimension of the block of the Whitted ray numbered `ray_key`
/// (scene_layout.h "RNG dimensions").
uint ray_dimension(uint ray_key, uint offset) {
  return DIM_CAMERA_COUNT + ray_key * DIM_RAY_BLOCK + offset;
}

#endif
