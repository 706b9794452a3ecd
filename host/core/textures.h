// textures.h — C++ twin of shaders/lib/textures.glsl: image textures (nearest
// or bilinear, wrap repeat / clamp / mirror), checkerboards, and improved
// Perlin noise (Perlin, "Improving Noise", SIGGRAPH 2002), turbulence and
// marble veins (Perlin, "An Image Synthesizer", SIGGRAPH 1985). The
// conventions are documented in the GLSL file; in short: texel (i, j) of a
// w x h image is centred at ((i + 0.5) / w, (j + 0.5) / h), row 0 at the
// bottom; nearest reads (floor(u w), floor(v h)); bilinear blends the four
// centres around uv; wrapping applies to each texel index.
//
// Where GLSL reads the textures[] buffer and the texel words (by device
// address), these functions take the TextureTable's arrays
// (host/render/texture_table.h) as spans, in front of the GLSL parameters
// (scripts/check_twins.py); texels are stored as
// texture_layout.h says (8-bit images one word a texel, float images four).
// It lives in core/ rather than cpu/ because the host build (render/'s
// compile_scene and environment tables) needs it as well as the CPU
// reference, and imports run only downward (scripts/check_includes.py);
// it keeps the cpu:: namespace of the twins.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "shared/texture_layout.h"

namespace vkray::cpu {

// ---- Flags ---------------------------------------------------------------------

/// TEXTURE_* of t.
uint32_t texture_kind(const TextureData& t);
/// WRAP_* of t's u axis (texel columns).
uint32_t texture_wrap(const TextureData& t);
/// WRAP_* of t's v axis (texel rows).
uint32_t texture_wrap_v(const TextureData& t);
/// FILTER_* of t.
uint32_t texture_filter(const TextureData& t);
/// TEXTURE_SPACE_* of t.
uint32_t texture_space(const TextureData& t);
/// NOISE_* of t.
uint32_t texture_noise(const TextureData& t);
/// TEXEL_FORMAT_* of t.
uint32_t texture_format(const TextureData& t);

// ---- Image textures --------------------------------------------------------------

/// Texel coordinates are limited to +-2^24 (beyond it floats are whole numbers).
inline constexpr float texel_coordinate_limit = 16777216.0f;

/// x limited to [-2^24, 2^24], NaN to -2^24, so that int(x) is defined.
float limit_texel_coordinate(float x);

/// i mod n in [0, n) for any i and n > 0.
int wrap_modulo(int i, int n);

/// Texel index i of an axis of n texels, mapped into [0, n) by `wrap` (WRAP_*).
int wrap_texel_index(int i, int n, uint32_t wrap);

/// (r, g, b, a) = each byte of `word` / 255, r the least significant: GLSL's
/// unpackUnorm4x8.
glm::vec4 unpack_unorm_4x8(uint32_t word);

/// Texel i (row-major from the bottom row) of image texture t, as linear
/// RGBA, by its format from the texel words. Zero for a texel (or a decode
/// table) that runs past `words`.
glm::vec4 load_texel(std::span<const uint32_t> words, const TextureData& t, uint32_t i);

/// Texel xy of image texture t (row 0 at the bottom), x wrapped by t's u
/// mode, y by its v mode.
/// Zero for an image without texels or one that runs past `words`.
glm::vec4 texel_fetch(std::span<const uint32_t> words, const TextureData& t, glm::ivec2 xy);

/// Image texture t at uv, filtered nearest or bilinear.
glm::vec4 sample_image(std::span<const uint32_t> words, const TextureData& t, glm::vec2 uv);

// ---- Procedural textures ---------------------------------------------------------

/// Where a procedural texture is evaluated: (u, v, 0) or the object-space point.
glm::vec3 texture_point(const TextureData& t, glm::vec2 uv, glm::vec3 object_point);

/// color_a where floor(s x) + floor(s y) + floor(s z) is even, color_b where
/// odd, at the texture point scaled by s = t.scale.
glm::vec4 checkerboard(const TextureData& t, glm::vec2 uv, glm::vec3 object_point);

// ---- Perlin noise ----------------------------------------------------------------

/// Perlin's permutation of 0..255 (texture_layout.h).
inline constexpr int perlin_permutation[256] = {VKRAY_PERLIN_PERMUTATION};

/// The permutation, repeating every 256.
inline int perlin_hash(int i) { return perlin_permutation[i & 255]; }

/// 6t^5 - 15t^4 + 10t^3: 0 at 0, 1 at 1, first and second derivatives 0 at both.
float noise_fade(float t);

/// a + t (b - a).
float noise_lerp(float t, float a, float b);

/// The dot product of the hash's gradient (one of the 12 directions to the
/// midpoints of a cube's edges) with (x, y, z).
float noise_gradient(int hash, float x, float y, float z);

/// Improved Perlin noise at p, in [-1, 1], 0 at every lattice point; 0 for a
/// point that is not finite.
float perlin_noise(glm::vec3 p);

/// The sum over k < octaves of noise(2^k p) / 2^k, each term |noise| if
/// `absolute` (one loop over one perlin_noise, as textures.glsl).
float noise_sum(glm::vec3 p, int octaves, bool absolute);

/// Turbulence: sum over k < octaves of |noise(2^k p)| / 2^k.
float turbulence(glm::vec3 p, int octaves);

/// t.octaves as a whole number of octaves in [1, MAX_NOISE_OCTAVES].
int noise_octaves(const TextureData& t);

/// The blend value in [0, 1] of noise texture t (NOISE_* mode) at the scaled point p.
float noise_value(const TextureData& t, glm::vec3 p);

/// mix(color_a, color_b, value) of noise texture t at scale * the texture point.
glm::vec4 noise_texture(const TextureData& t, glm::vec2 uv, glm::vec3 object_point);

// ---- Dispatch --------------------------------------------------------------------

/// Texture `index` of `textures` at uv or the object-space point, by kind.
/// Zero for an unknown kind or an index past the table.
glm::vec4 evaluate_texture(std::span<const TextureData> textures, std::span<const uint32_t> words,
                           uint32_t index, glm::vec2 uv, glm::vec3 object_point);

} // namespace vkray::cpu
