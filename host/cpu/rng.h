// rng.h — C++ twin of shaders/lib/rng.glsl: PCG4D (Jarzynski and Olano,
// "Hash Functions for GPU Rendering", JCGT 9(3), 2020) keyed on
// (pixel, sample, dimension, seed).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "shared/scene_layout.h"

namespace vkray::cpu {

/// PCG4D: a 4-to-4 32-bit integer hash (unsigned arithmetic wraps as in GLSL).
inline glm::uvec4 pcg4d(glm::uvec4 v) {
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
inline uint32_t rng_bits(uint32_t pixel, uint32_t sample_index, uint32_t dimension, uint32_t seed) {
  return pcg4d(glm::uvec4(pixel, sample_index, dimension, seed)).x;
}

/// A uniform float in [0, 1) from the top 24 bits, exact in float.
inline float rng(uint32_t pixel, uint32_t sample_index, uint32_t dimension, uint32_t seed) {
  return float(rng_bits(pixel, sample_index, dimension, seed) >> 8u) * (1.0f / 16777216.0f);
}

/// The seed for sub-sample `sub` of one use (shadow sample k of light l):
/// the same dimension, a different fourth word of the hash. sub 0 is `seed`.
inline uint32_t sub_seed(uint32_t seed, uint32_t sub) { return seed ^ (sub * 0x9e3779b9u); }

/// Dimension `offset` of the block of the Whitted ray numbered `ray_key`
/// (scene_layout.h "RNG dimensions").
inline uint32_t ray_dimension(uint32_t ray_key, uint32_t offset) {
  return DIM_CAMERA_COUNT + ray_key * DIM_RAY_BLOCK + offset;
}

} // namespace vkray::cpu
