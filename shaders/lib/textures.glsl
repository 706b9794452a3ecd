// textures.glsl — texture evaluation: image textures (nearest or bilinear, wrap
// repeat / clamp / mirror), checkerboards, and Perlin noise, turbulence and
// marble veins. Layout and flags: shaders/shared/texture_layout.h; the
// buffers: shaders/lib/texture_bindings.glsl (a kernel #defines
// TEXEL_ADDRESS, and may #define TEXTURE_TABLE_BINDING, first). C++ twin: host/core/textures.cpp
// (same names, same order of operations).
//
// Texel storage (texture_layout.h): 8-bit images one word a texel, unpacked
// with unpackUnorm4x8 (code / 255) and, for sRGB images, r, g and b looked up
// in the decode table the host computed, so that a texel is exactly the float
// the host decoded before; float images four words a texel.
//
// Image sampling. Texel (i, j) of a w x h image has its centre at uv
// ((i + 0.5) / w, (j + 0.5) / h), row 0 at the bottom. Nearest reads texel
// (floor(u w), floor(v h)); bilinear blends the four texels whose centres
// surround uv, at x = u w - 0.5, y = v h - 0.5, with weights fract(x),
// fract(y). Wrapping applies to each texel index, so bilinear across an edge
// blends with the texel the wrap mode names (the opposite edge for repeat).
// Coordinates are limited to +-2^24 before they become integers.
//
// Arithmetic that a compiler could fuse into an fma is `precise`, so that
// lavapipe rounds as the C++ twin does.
#ifndef VKRAY_LIB_TEXTURES_GLSL
#define VKRAY_LIB_TEXTURES_GLSL

#include "lib/texture_bindings.glsl"
#include "shared/texture_layout.h"

// ---- Flags ---------------------------------------------------------------------

uint texture_kind(TextureData t) { return (t.flags >> TEXTURE_KIND_SHIFT) & TEXTURE_KIND_MASK; }
uint texture_wrap(TextureData t) { return (t.flags >> TEXTURE_WRAP_SHIFT) & TEXTURE_WRAP_MASK; }
uint texture_wrap_v(TextureData t) { return (t.flags >> TEXTURE_WRAP_V_SHIFT) & TEXTURE_WRAP_MASK; }
uint texture_filter(TextureData t) {
  return (t.flags >> TEXTURE_FILTER_SHIFT) & TEXTURE_FILTER_MASK;
}
uint texture_space(TextureData t) { return (t.flags >> TEXTURE_SPACE_SHIFT) & TEXTURE_SPACE_MASK; }
uint texture_noise(TextureData t) { return (t.flags >> TEXTURE_NOISE_SHIFT) & TEXTURE_NOISE_MASK; }
uint texture_format(TextureData t) {
  return (t.flags >> TEXTURE_FORMAT_SHIFT) & TEXTURE_FORMAT_MASK;
}

// ---- Image textures --------------------------------------------------------------

/// Texel coordinates are limited to +-2^24 (beyond it floats are whole numbers).
const float TEXEL_COORDINATE_LIMIT = 16777216.0;

/// x limited to [-2^24, 2^24], NaN to -2^24, so that int(x) is defined.
float limit_texel_coordinate(float x) {
  return x >= -TEXEL_COORDINATE_LIMIT ? (x <= TEXEL_COORDINATE_LIMIT ? x : TEXEL_COORDINATE_LIMIT)
                                      : -TEXEL_COORDINATE_LIMIT;
}

/// i mod n in [0, n) for any i and n > 0 (GLSL's % is undefined for negatives).
int wrap_modulo(int i, int n) {
  if (i >= 0) return int(uint(i) % uint(n));
  return n - 1 - int(uint(-(i + 1)) % uint(n));
}

/// Texel index i of an axis of n texels, mapped into [0, n) by `wrap`.
int wrap_texel_index(int i, int n, uint wrap) {
  if (wrap == WRAP_CLAMP) return clamp(i, 0, n - 1);
  if (wrap == WRAP_MIRROR) {
    int m = wrap_modulo(i, 2 * n);
    return m < n ? m : 2 * n - 1 - m;
  }
  return wrap_modulo(i, n);
}

/// Texel i (row-major from the bottom row) of image texture t, as linear
/// RGBA: by its format, from the texel words.
vec4 load_texel(TextureData t, uint i) {
  uint format = texture_format(t);
  if (format == TEXEL_FORMAT_RGBA32F) return TexelFloats(TEXEL_ADDRESS).texels[t.first_word / 4u + i];
  TexelWords words = TexelWords(TEXEL_ADDRESS);
  uint word = words.words[t.first_word + i];
  vec4 c = unpackUnorm4x8(word);  // (r, g, b, a) = code / 255, r in the low byte
  if (format == TEXEL_FORMAT_SRGB8_ALPHA8) {
    uint table = t.decode_table;
    c.r = uintBitsToFloat(words.words[table + (word & 0xffu)]);
    c.g = uintBitsToFloat(words.words[table + ((word >> 8u) & 0xffu)]);
    c.b = uintBitsToFloat(words.words[table + ((word >> 16u) & 0xffu)]);
  }
  return c;
}

/// Texel xy of image texture t (row 0 at the bottom), x wrapped by t's u
/// mode, y by its v mode.
/// Zero for an image without texels.
vec4 texel_fetch(TextureData t, ivec2 xy) {
  int w = int(t.width), h = int(t.height);
  if (w <= 0 || h <= 0) return vec4(0.0);
  int x = wrap_texel_index(xy.x, w, texture_wrap(t));    // u: glTF wrapS
  int y = wrap_texel_index(xy.y, h, texture_wrap_v(t));  // v: glTF wrapT
  uint i = uint(y) * uint(w) + uint(x);
  return load_texel(t, i);
}

/// Image texture t at uv, filtered nearest or bilinear.
vec4 sample_image(TextureData t, vec2 uv) {
  vec2 size = vec2(t.width, t.height);
  if (texture_filter(t) == FILTER_NEAREST) {
    vec2 p = uv * size;
    vec2 cell = floor(vec2(limit_texel_coordinate(p.x), limit_texel_coordinate(p.y)));
    return texel_fetch(t, ivec2(cell));
  }
  // bilinear between the four texel centres around uv
  precise vec2 p = uv * size - 0.5;
  p = vec2(limit_texel_coordinate(p.x), limit_texel_coordinate(p.y));
  vec2 cell = floor(p);
  precise vec2 f = p - cell;
  ivec2 i = ivec2(cell);
  vec4 c00 = texel_fetch(t, i);
  vec4 c10 = texel_fetch(t, i + ivec2(1, 0));
  vec4 c01 = texel_fetch(t, i + ivec2(0, 1));
  vec4 c11 = texel_fetch(t, i + ivec2(1, 1));
  precise vec4 bottom = c00 * (1.0 - f.x) + c10 * f.x;
  precise vec4 top = c01 * (1.0 - f.x) + c11 * f.x;
  precise vec4 c = bottom * (1.0 - f.y) + top * f.y;
  return c;
}

// ---- Procedural textures ---------------------------------------------------------

/// Where a procedural texture is evaluated: (u, v, 0) or the object-space point.
vec3 texture_point(TextureData t, vec2 uv, vec3 object_point) {
  return texture_space(t) == TEXTURE_SPACE_OBJECT ? object_point : vec3(uv, 0.0);
}

/// color_a where floor(s x) + floor(s y) + floor(s z) is even, color_b where
/// odd, at the texture point scaled by s = t.scale.
vec4 checkerboard(TextureData t, vec2 uv, vec3 object_point) {
  vec3 cell = floor(t.scale * texture_point(t, uv, object_point));
  precise float sum = cell.x + cell.y + cell.z;
  precise float parity = sum - 2.0 * floor(0.5 * sum);
  return parity == 0.0 ? t.color_a : t.color_b;
}

// ---- Perlin noise ----------------------------------------------------------------
// Ken Perlin, "Improving Noise", SIGGRAPH 2002, and its reference
// implementation (https://mrl.cs.nyu.edu/~perlin/noise/): the quintic fade
// 6t^5 - 15t^4 + 10t^3, the 12 gradients to the cube's edge midpoints
// (16 hashes, four repeated), and his permutation table.

// A global, not `const`: glslang copies a dynamically indexed const array
// into a fresh local at every use, 256 stores per lookup. On lavapipe that
// made a kernel with six inlined noise calls take 19 s to JIT and 17x longer
// to run than this private array (measured on 1M 8-octave turbulences: 4.5 s
// against 0.27 s; an arithmetic hash in place of the table takes 0.14 s).
int PERLIN_PERMUTATION[256] = int[256](VKRAY_PERLIN_PERMUTATION);

/// The permutation, repeating every 256 (Perlin's p[] doubled to 512).
int perlin_hash(int i) { return PERLIN_PERMUTATION[i & 255]; }

/// 6t^5 - 15t^4 + 10t^3: 0 at 0, 1 at 1, first and second derivatives 0 at both.
float noise_fade(float t) {
  precise float r = t * t * t * (t * (t * 6.0 - 15.0) + 10.0);
  return r;
}

/// a + t (b - a).
float noise_lerp(float t, float a, float b) {
  precise float r = a + t * (b - a);
  return r;
}

/// The dot product of the hash's gradient with (x, y, z).
float noise_gradient(int hash, float x, float y, float z) {
  int h = hash & 15;
  float u = h < 8 ? x : y;
  float v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

/// Improved Perlin noise at p, in [-1, 1], 0 at every lattice point; 0 for a
/// point that is not finite.
float perlin_noise(vec3 p) {
  if (any(isnan(p)) || any(isinf(p))) return 0.0;
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 c = ivec3(cell - 256.0 * floor(cell / 256.0));  // cell mod 256, exactly
  float u = noise_fade(f.x), v = noise_fade(f.y), w = noise_fade(f.z);
  int a = perlin_hash(c.x) + c.y, aa = perlin_hash(a) + c.z, ab = perlin_hash(a + 1) + c.z;
  int b = perlin_hash(c.x + 1) + c.y, ba = perlin_hash(b) + c.z, bb = perlin_hash(b + 1) + c.z;
  float x = f.x, y = f.y, z = f.z;
  float near_z = noise_lerp(v,
      noise_lerp(u, noise_gradient(perlin_hash(aa), x, y, z),
                 noise_gradient(perlin_hash(ba), x - 1.0, y, z)),
      noise_lerp(u, noise_gradient(perlin_hash(ab), x, y - 1.0, z),
                 noise_gradient(perlin_hash(bb), x - 1.0, y - 1.0, z)));
  float far_z = noise_lerp(v,
      noise_lerp(u, noise_gradient(perlin_hash(aa + 1), x, y, z - 1.0),
                 noise_gradient(perlin_hash(ba + 1), x - 1.0, y, z - 1.0)),
      noise_lerp(u, noise_gradient(perlin_hash(ab + 1), x, y - 1.0, z - 1.0),
                 noise_gradient(perlin_hash(bb + 1), x - 1.0, y - 1.0, z - 1.0)));
  return noise_lerp(w, near_z, far_z);
}

/// The sum over k < octaves of noise(2^k p) / 2^k, each term |noise| if
/// `absolute`: one loop over a single perlin_noise, which every noise texture
/// reads (lavapipe inlines each call of perlin_noise).
float noise_sum(vec3 p, int octaves, bool absolute) {
  precise float sum = 0.0;
  float weight = 1.0;
  vec3 q = p;
  for (int k = 0; k < octaves; ++k) {
    float n = perlin_noise(q);
    sum += weight * (absolute ? abs(n) : n);
    weight *= 0.5;
    q *= 2.0;
  }
  return sum;
}

/// Turbulence (Perlin 1985): sum over k < octaves of |noise(2^k p)| / 2^k.
float turbulence(vec3 p, int octaves) { return noise_sum(p, octaves, true); }

/// t.octaves as a whole number of octaves in [1, MAX_NOISE_OCTAVES].
int noise_octaves(TextureData t) {
  float o = t.octaves >= 1.0 ? min(t.octaves, float(MAX_NOISE_OCTAVES)) : 1.0;
  return int(o);
}

/// The blend value in [0, 1] of noise texture t at the scaled point p: plain
/// noise is one octave of noise_sum without the absolute value (0 + 1 n = n).
float noise_value(TextureData t, vec3 p) {
  uint mode = texture_noise(t);
  bool plain = mode == NOISE_PERLIN;
  float sum = noise_sum(p, plain ? 1 : noise_octaves(t), !plain);
  if (plain) {
    precise float v = 0.5 * (1.0 + sum);
    return clamp(v, 0.0, 1.0);
  }
  if (mode == NOISE_TURBULENCE) return min(sum, 1.0);
  // NOISE_VEIN: marble, sin(x + strength * turbulence)
  precise float phase = p.x + t.vein_strength * sum;
  precise float v = 0.5 * (1.0 + sin(phase));
  return clamp(v, 0.0, 1.0);
}

/// mix(color_a, color_b, value) of noise texture t at scale * the texture point.
vec4 noise_texture(TextureData t, vec2 uv, vec3 object_point) {
  vec3 p = t.scale * texture_point(t, uv, object_point);
  float v = noise_value(t, p);
  precise vec4 c = t.color_a * (1.0 - v) + t.color_b * v;
  return c;
}

// ---- Dispatch --------------------------------------------------------------------

/// Texture `index` of textures[] at uv (image textures, uv-space procedurals)
/// or the object-space point (object-space procedurals). Zero for an unknown kind.
vec4 evaluate_texture(uint index, vec2 uv, vec3 object_point) {
  TextureData t = textures[index];
  uint kind = texture_kind(t);
  if (kind == TEXTURE_IMAGE) return sample_image(t, uv);
  if (kind == TEXTURE_CHECKER) return checkerboard(t, uv, object_point);
  if (kind == TEXTURE_NOISE) return noise_texture(t, uv, object_point);
  return vec4(0.0);
}

#endif
