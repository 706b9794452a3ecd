// textures.cpp — see textures.h; the order of operations follows
// shaders/lib/textures.glsl line by line (the GLSL marks the same steps
// `precise`, and C++ in ISO mode does not contract them into fmas).
#include "core/textures.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace vkray::cpu {

// ---- Flags ---------------------------------------------------------------------

uint32_t texture_kind(const TextureData& t) {
  return (t.flags >> TEXTURE_KIND_SHIFT) & TEXTURE_KIND_MASK;
}
uint32_t texture_wrap(const TextureData& t) {
  return (t.flags >> TEXTURE_WRAP_SHIFT) & TEXTURE_WRAP_MASK;
}
uint32_t texture_wrap_v(const TextureData& t) {
  return (t.flags >> TEXTURE_WRAP_V_SHIFT) & TEXTURE_WRAP_MASK;
}
uint32_t texture_filter(const TextureData& t) {
  return (t.flags >> TEXTURE_FILTER_SHIFT) & TEXTURE_FILTER_MASK;
}
uint32_t texture_space(const TextureData& t) {
  return (t.flags >> TEXTURE_SPACE_SHIFT) & TEXTURE_SPACE_MASK;
}
uint32_t texture_noise(const TextureData& t) {
  return (t.flags >> TEXTURE_NOISE_SHIFT) & TEXTURE_NOISE_MASK;
}
uint32_t texture_format(const TextureData& t) {
  return (t.flags >> TEXTURE_FORMAT_SHIFT) & TEXTURE_FORMAT_MASK;
}

// ---- Image textures --------------------------------------------------------------

float limit_texel_coordinate(float x) {
  return x >= -texel_coordinate_limit ? (x <= texel_coordinate_limit ? x : texel_coordinate_limit)
                                      : -texel_coordinate_limit;
}

int wrap_modulo(int i, int n) {
  if (i >= 0) return int(uint32_t(i) % uint32_t(n));
  return n - 1 - int(uint32_t(-(i + 1)) % uint32_t(n));
}

int wrap_texel_index(int i, int n, uint32_t wrap) {
  if (wrap == WRAP_CLAMP) return std::clamp(i, 0, n - 1);
  if (wrap == WRAP_MIRROR) {
    int m = wrap_modulo(i, 2 * n);
    return m < n ? m : 2 * n - 1 - m;
  }
  return wrap_modulo(i, n);
}

glm::vec4 unpack_unorm_4x8(uint32_t word) {
  return glm::vec4(float(word & 0xffu), float((word >> 8) & 0xffu), float((word >> 16) & 0xffu),
                   float(word >> 24)) /
         255.0f;
}

glm::vec4 load_texel(std::span<const uint32_t> words, const TextureData& t, uint32_t i) {
  uint32_t format = texture_format(t);
  if (format == TEXEL_FORMAT_RGBA32F) {
    size_t first = (size_t(t.first_word) / 4 + size_t(i)) * 4;
    if (first + 4 > words.size()) return glm::vec4(0);
    return glm::vec4(std::bit_cast<float>(words[first]), std::bit_cast<float>(words[first + 1]),
                     std::bit_cast<float>(words[first + 2]), std::bit_cast<float>(words[first + 3]));
  }
  size_t at = size_t(t.first_word) + size_t(i);
  if (at >= words.size()) return glm::vec4(0);
  uint32_t word = words[at];
  glm::vec4 c = unpack_unorm_4x8(word); // (r, g, b, a) = code / 255, r in the low byte
  if (format == TEXEL_FORMAT_SRGB8_ALPHA8) {
    size_t table = t.decode_table;
    if (table + SRGB_DECODE_TABLE_SIZE > words.size()) return glm::vec4(0);
    c.x = std::bit_cast<float>(words[table + (word & 0xffu)]);
    c.y = std::bit_cast<float>(words[table + ((word >> 8) & 0xffu)]);
    c.z = std::bit_cast<float>(words[table + ((word >> 16) & 0xffu)]);
  }
  return c;
}

glm::vec4 texel_fetch(std::span<const uint32_t> words, const TextureData& t, glm::ivec2 xy) {
  int w = int(t.width), h = int(t.height);
  if (w <= 0 || h <= 0) return glm::vec4(0);
  int x = wrap_texel_index(xy.x, w, texture_wrap(t));   // u: glTF wrapS
  int y = wrap_texel_index(xy.y, h, texture_wrap_v(t)); // v: glTF wrapT
  uint32_t i = uint32_t(y) * uint32_t(w) + uint32_t(x);
  return load_texel(words, t, i);
}

glm::vec4 sample_image(std::span<const uint32_t> words, const TextureData& t, glm::vec2 uv) {
  glm::vec2 size = glm::vec2(float(t.width), float(t.height));
  if (texture_filter(t) == FILTER_NEAREST) {
    glm::vec2 p = uv * size;
    glm::vec2 cell =
        glm::floor(glm::vec2(limit_texel_coordinate(p.x), limit_texel_coordinate(p.y)));
    return texel_fetch(words, t, glm::ivec2(cell));
  }
  // bilinear between the four texel centres around uv
  glm::vec2 p = uv * size - 0.5f;
  p = glm::vec2(limit_texel_coordinate(p.x), limit_texel_coordinate(p.y));
  glm::vec2 cell = glm::floor(p);
  glm::vec2 f = p - cell;
  glm::ivec2 i = glm::ivec2(cell);
  glm::vec4 c00 = texel_fetch(words, t, i);
  glm::vec4 c10 = texel_fetch(words, t, i + glm::ivec2(1, 0));
  glm::vec4 c01 = texel_fetch(words, t, i + glm::ivec2(0, 1));
  glm::vec4 c11 = texel_fetch(words, t, i + glm::ivec2(1, 1));
  glm::vec4 bottom = c00 * (1.0f - f.x) + c10 * f.x;
  glm::vec4 top = c01 * (1.0f - f.x) + c11 * f.x;
  return bottom * (1.0f - f.y) + top * f.y;
}

// ---- Procedural textures ---------------------------------------------------------

glm::vec3 texture_point(const TextureData& t, glm::vec2 uv, glm::vec3 object_point) {
  return texture_space(t) == TEXTURE_SPACE_OBJECT ? object_point : glm::vec3(uv, 0.0f);
}

glm::vec4 checkerboard(const TextureData& t, glm::vec2 uv, glm::vec3 object_point) {
  glm::vec3 cell = glm::floor(t.scale * texture_point(t, uv, object_point));
  float sum = cell.x + cell.y + cell.z;
  float parity = sum - 2.0f * std::floor(0.5f * sum);
  return parity == 0.0f ? t.color_a : t.color_b;
}

// ---- Perlin noise ----------------------------------------------------------------
// Ken Perlin, "Improving Noise", SIGGRAPH 2002, after his reference
// implementation (https://mrl.cs.nyu.edu/~perlin/noise/).

float noise_fade(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

float noise_lerp(float t, float a, float b) { return a + t * (b - a); }

float noise_gradient(int hash, float x, float y, float z) {
  int h = hash & 15;
  float u = h < 8 ? x : y;
  float v = h < 4 ? y : (h == 12 || h == 14 ? x : z);
  return ((h & 1) == 0 ? u : -u) + ((h & 2) == 0 ? v : -v);
}

float perlin_noise(glm::vec3 p) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return 0.0f;
  glm::vec3 cell = glm::floor(p);
  glm::vec3 f = p - cell;
  glm::ivec3 c = glm::ivec3(cell - 256.0f * glm::floor(cell / 256.0f)); // cell mod 256, exactly
  float u = noise_fade(f.x), v = noise_fade(f.y), w = noise_fade(f.z);
  int a = perlin_hash(c.x) + c.y, aa = perlin_hash(a) + c.z, ab = perlin_hash(a + 1) + c.z;
  int b = perlin_hash(c.x + 1) + c.y, ba = perlin_hash(b) + c.z, bb = perlin_hash(b + 1) + c.z;
  float x = f.x, y = f.y, z = f.z;
  float near_z = noise_lerp(v,
                            noise_lerp(u, noise_gradient(perlin_hash(aa), x, y, z),
                                       noise_gradient(perlin_hash(ba), x - 1.0f, y, z)),
                            noise_lerp(u, noise_gradient(perlin_hash(ab), x, y - 1.0f, z),
                                       noise_gradient(perlin_hash(bb), x - 1.0f, y - 1.0f, z)));
  float far_z =
      noise_lerp(v,
                 noise_lerp(u, noise_gradient(perlin_hash(aa + 1), x, y, z - 1.0f),
                            noise_gradient(perlin_hash(ba + 1), x - 1.0f, y, z - 1.0f)),
                 noise_lerp(u, noise_gradient(perlin_hash(ab + 1), x, y - 1.0f, z - 1.0f),
                            noise_gradient(perlin_hash(bb + 1), x - 1.0f, y - 1.0f, z - 1.0f)));
  return noise_lerp(w, near_z, far_z);
}

float noise_sum(glm::vec3 p, int octaves, bool absolute) {
  float sum = 0.0f;
  float weight = 1.0f;
  glm::vec3 q = p;
  for (int k = 0; k < octaves; ++k) {
    float n = perlin_noise(q);
    sum += weight * (absolute ? std::abs(n) : n);
    weight *= 0.5f;
    q *= 2.0f;
  }
  return sum;
}

float turbulence(glm::vec3 p, int octaves) { return noise_sum(p, octaves, true); }

int noise_octaves(const TextureData& t) {
  float o = t.octaves >= 1.0f ? std::min(t.octaves, float(MAX_NOISE_OCTAVES)) : 1.0f;
  return int(o);
}

float noise_value(const TextureData& t, glm::vec3 p) {
  uint32_t mode = texture_noise(t);
  bool plain = mode == NOISE_PERLIN;
  float sum = noise_sum(p, plain ? 1 : noise_octaves(t), !plain);
  if (plain) {
    float v = 0.5f * (1.0f + sum);
    return std::clamp(v, 0.0f, 1.0f);
  }
  if (mode == NOISE_TURBULENCE) return std::min(sum, 1.0f);
  // NOISE_VEIN: marble, sin(x + strength * turbulence)
  float phase = p.x + t.vein_strength * sum;
  float v = 0.5f * (1.0f + std::sin(phase));
  return std::clamp(v, 0.0f, 1.0f);
}

glm::vec4 noise_texture(const TextureData& t, glm::vec2 uv, glm::vec3 object_point) {
  glm::vec3 p = t.scale * texture_point(t, uv, object_point);
  float v = noise_value(t, p);
  return t.color_a * (1.0f - v) + t.color_b * v;
}

// ---- Dispatch --------------------------------------------------------------------

glm::vec4 evaluate_texture(std::span<const TextureData> textures, std::span<const uint32_t> words,
                           uint32_t index, glm::vec2 uv, glm::vec3 object_point) {
  if (index >= textures.size()) return glm::vec4(0);
  const TextureData& t = textures[index];
  uint32_t kind = texture_kind(t);
  if (kind == TEXTURE_IMAGE) return sample_image(words, t, uv);
  if (kind == TEXTURE_CHECKER) return checkerboard(t, uv, object_point);
  if (kind == TEXTURE_NOISE) return noise_texture(t, uv, object_point);
  return glm::vec4(0);
}

} // namespace vkray::cpu
