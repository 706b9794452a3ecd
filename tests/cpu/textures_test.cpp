// textures_test.cpp — the C++ texture twin (host/core/textures.h) on texels
// built by hand: exact values at texel centres, bilinear midpoints that are
// exact averages, every wrap mode outside [0, 1], nearest vs bilinear,
// checkerboards in uv and object space, and Perlin noise (Perlin's reference
// values, zero at lattice points, bounded, continuous, the fade's flat ends).
#include <algorithm>
#include <bit>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/textures.h"
#include "shared/texture_layout.h"

using namespace vkray;
using namespace vkray::cpu;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {

constexpr uint32_t W = 4, H = 2;

/// Texel (i, j) of the 4 x 2 test image (row 0 at the bottom): exact binary fractions.
vec4 texel(int i, int j) { return vec4(0.125f * float(i), 0.25f * float(j), 0.5f, 1.0f); }

/// The texel words (TEXEL_FORMAT_RGBA32F: four a texel) of three texels of
/// another image, so that the offset matters, then the test image.
std::vector<uint32_t> test_texels() {
  std::vector<vec4> t(3, vec4(9));
  for (int j = 0; j < int(H); ++j)
    for (int i = 0; i < int(W); ++i)
      t.push_back(texel(i, j));
  std::vector<uint32_t> words;
  for (const vec4& c : t)
    for (int k = 0; k < 4; ++k) words.push_back(std::bit_cast<uint32_t>(c[k]));
  return words;
}

TextureData image(uint32_t wrap, uint32_t filter) {
  uint32_t flags = TEXTURE_IMAGE << TEXTURE_KIND_SHIFT | wrap << TEXTURE_WRAP_SHIFT |
                   wrap << TEXTURE_WRAP_V_SHIFT | filter << TEXTURE_FILTER_SHIFT;
  return {12, W, H, flags, 0, 0, 0, 0, vec4(0), vec4(0)}; // from word 12: texel 3
}

/// uv of the centre of texel (i, j).
vec2 centre(float i, float j) { return {(i + 0.5f) / float(W), (j + 0.5f) / float(H)}; }

const std::vector<uint32_t> texels = test_texels();

vec4 sample(uint32_t wrap, uint32_t filter, vec2 uv) {
  return sample_image(texels, image(wrap, filter), uv);
}

TextureData noise(uint32_t mode, float octaves = 4, float strength = 10, float scale = 1) {
  uint32_t flags = TEXTURE_NOISE << TEXTURE_KIND_SHIFT | mode << TEXTURE_NOISE_SHIFT |
                   TEXTURE_SPACE_OBJECT << TEXTURE_SPACE_SHIFT;
  return {0, 0, 0, flags, scale, octaves, strength, 0, vec4(0, 0, 0, 1), vec4(1, 0.5f, 0.25f, 1)};
}

} // namespace

// ---- Image sampling ----------------------------------------------------------------

TEST(TextureSampling, TexelCentresAreExactInBothFilters) {
  for (uint32_t filter : {FILTER_NEAREST, FILTER_BILINEAR})
    for (uint32_t wrap : {WRAP_REPEAT, WRAP_CLAMP, WRAP_MIRROR})
      for (int j = 0; j < int(H); ++j)
        for (int i = 0; i < int(W); ++i)
          EXPECT_EQ(sample(wrap, filter, centre(float(i), float(j))), texel(i, j))
              << "texel " << i << "," << j << " filter " << filter << " wrap " << wrap;
}

TEST(TextureSampling, BilinearMidpointsAreExactAverages) {
  // between the centres of (1, 0) and (2, 0): u = 2 / 4, v on row 0's centre
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_BILINEAR, centre(1.5f, 0)),
            0.5f * texel(1, 0) + 0.5f * texel(2, 0));
  // vertically between (3, 0) and (3, 1)
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_BILINEAR, centre(3, 0.5f)),
            0.5f * texel(3, 0) + 0.5f * texel(3, 1));
  // the corner shared by (0, 0), (1, 0), (0, 1), (1, 1)
  vec4 four = 0.5f * (0.5f * texel(0, 0) + 0.5f * texel(1, 0)) +
              0.5f * (0.5f * texel(0, 1) + 0.5f * texel(1, 1));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_BILINEAR, centre(0.5f, 0.5f)), four);
  EXPECT_EQ(four, 0.25f * (texel(0, 0) + texel(1, 0) + texel(0, 1) + texel(1, 1)));
  // a quarter of the way: weights 3/4 and 1/4
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_BILINEAR, centre(2.25f, 1)),
            0.75f * texel(2, 1) + 0.25f * texel(3, 1));
}

TEST(TextureSampling, NearestVersusBilinear) {
  // just right of the centre of (1, 0): nearest keeps (1, 0), bilinear leans to (2, 0)
  vec2 uv = centre(1.25f, 0);
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, uv), texel(1, 0));
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_BILINEAR, uv), 0.75f * texel(1, 0) + 0.25f * texel(2, 0));
  // nearest is constant across a texel, up to its right edge
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, vec2(0.2499f, 0.01f)), texel(0, 0));
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, vec2(0.25f, 0.01f)), texel(1, 0));
}

TEST(TextureWrap, IndicesMatchTheirDefinitions) {
  for (int n : {1, 2, 3, 4, 7})
    for (int i = -40; i <= 40; ++i) {
      int repeat = ((i % n) + n) % n;
      int m = ((i % (2 * n)) + 2 * n) % (2 * n);
      int mirror = m < n ? m : 2 * n - 1 - m;
      EXPECT_EQ(wrap_texel_index(i, n, WRAP_REPEAT), repeat) << i << " of " << n;
      EXPECT_EQ(wrap_texel_index(i, n, WRAP_CLAMP), std::clamp(i, 0, n - 1)) << i << " of " << n;
      EXPECT_EQ(wrap_texel_index(i, n, WRAP_MIRROR), mirror) << i << " of " << n;
    }
  EXPECT_EQ(wrap_modulo(-16777217, 4), 3);
  EXPECT_EQ(wrap_texel_index(-1, 4, WRAP_MIRROR), 0); // the edge texel repeats once
  EXPECT_EQ(wrap_texel_index(4, 4, WRAP_MIRROR), 3);
}

TEST(TextureWrap, NearestOutsideTheUnitSquare) {
  const float v = centre(0, 1).y; // row 1
  // u = -0.25 is texel -1, u = 1.25 texel 5 (u = 1 texel 4)
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, {-0.25f, v}), texel(3, 1));
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, {1.25f, v}), texel(1, 1));
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, {1.0f, v}), texel(0, 1));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_NEAREST, {-0.25f, v}), texel(0, 1));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_NEAREST, {1.25f, v}), texel(3, 1));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_NEAREST, {1.0f, v}), texel(3, 1));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_NEAREST, {-0.25f, v}), texel(0, 1));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_NEAREST, {1.25f, v}), texel(2, 1));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_NEAREST, {1.0f, v}), texel(3, 1));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_NEAREST, {-0.8f, v}), texel(3, 1)); // texel -4
  // v wraps the same way: v = -0.25 is row -1, v = 1.75 row 3
  const float u = centre(2, 0).x;
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, {u, -0.25f}), texel(2, 1));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_NEAREST, {u, -0.25f}), texel(2, 0));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_NEAREST, {u, 1.75f}), texel(2, 0));
  // whole periods away
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_NEAREST, centre(1, 1) + vec2(-3, 5)), texel(1, 1));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_NEAREST, centre(1, 1) + vec2(-4, 6)), texel(1, 1));
}

TEST(TextureWrap, BilinearAcrossTheEdge) {
  const float v = centre(0, 0).y;
  // u = 0 lies between the centres of texel -1 and texel 0
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_BILINEAR, {0, v}), 0.5f * texel(3, 0) + 0.5f * texel(0, 0));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_BILINEAR, {0, v}), texel(0, 0));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_BILINEAR, {0, v}), texel(0, 0));
  // u = 1.25 is x = 4.5: between texels 4 and 5
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_BILINEAR, {1.25f, v}),
            0.5f * texel(0, 0) + 0.5f * texel(1, 0));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_BILINEAR, {1.25f, v}), texel(3, 0));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_BILINEAR, {1.25f, v}),
            0.5f * texel(3, 0) + 0.5f * texel(2, 0));
  // u = -0.25 is x = -1.5: between texels -2 and -1
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_BILINEAR, {-0.25f, v}),
            0.5f * texel(2, 0) + 0.5f * texel(3, 0));
  EXPECT_EQ(sample(WRAP_MIRROR, FILTER_BILINEAR, {-0.25f, v}),
            0.5f * texel(1, 0) + 0.5f * texel(0, 0));
  // v = 0 at the bottom edge: repeat blends row 0 with row 1 (the top)
  const float u = centre(1, 0).x;
  EXPECT_EQ(sample(WRAP_REPEAT, FILTER_BILINEAR, {u, 0}), 0.5f * texel(1, 1) + 0.5f * texel(1, 0));
  EXPECT_EQ(sample(WRAP_CLAMP, FILTER_BILINEAR, {u, 0}), texel(1, 0));
}

TEST(TextureSampling, HugeAndNonFiniteUvStayInside) {
  for (float x : {1e30f, -1e30f, INFINITY, -INFINITY, NAN}) {
    for (uint32_t filter : {FILTER_NEAREST, FILTER_BILINEAR}) {
      vec4 c = sample(WRAP_REPEAT, filter, {x, 0.3f});
      EXPECT_TRUE(std::isfinite(c.x) && c.w == 1.0f) << x;
    }
  }
  EXPECT_EQ(texel_fetch(std::vector<uint32_t>(8), image(WRAP_REPEAT, FILTER_NEAREST), {0, 0}),
            vec4(0)); // runs past the buffer
}

// ---- Checkerboard ---------------------------------------------------------------

TEST(TextureChecker, UvAndObjectSpace) {
  const vec4 a(1, 0, 0, 1), b(0, 0, 1, 1);
  TextureData uv{0, 0, 0, TEXTURE_CHECKER << TEXTURE_KIND_SHIFT, 2, 0, 0, 0, a, b};
  EXPECT_EQ(checkerboard(uv, {0.1f, 0.1f}, vec3(5)), a);   // cell (0, 0)
  EXPECT_EQ(checkerboard(uv, {0.6f, 0.1f}, vec3(5)), b);   // (1, 0)
  EXPECT_EQ(checkerboard(uv, {0.6f, 0.6f}, vec3(5)), a);   // (1, 1)
  EXPECT_EQ(checkerboard(uv, {-0.1f, 0.1f}, vec3(5)), b);  // (-1, 0)
  EXPECT_EQ(checkerboard(uv, {-0.1f, -0.1f}, vec3(5)), a); // (-1, -1)
  EXPECT_EQ(checkerboard(uv, {0.5f, 0.0f}, vec3(5)), b);   // an edge belongs to the cell above
  EXPECT_EQ(checkerboard(uv, {1e6f + 0.75f, 0.25f}, vec3(5)), b); // (2000001, 0)
  TextureData obj = uv;
  obj.flags |= TEXTURE_SPACE_OBJECT << TEXTURE_SPACE_SHIFT;
  EXPECT_EQ(checkerboard(obj, vec2(0), {0.1f, 0.1f, 0.1f}), a);   // (0, 0, 0)
  EXPECT_EQ(checkerboard(obj, vec2(0), {0.1f, 0.1f, 0.6f}), b);   // (0, 0, 1)
  EXPECT_EQ(checkerboard(obj, vec2(0), {0.6f, -0.1f, 0.6f}), b);  // (1, -1, 1): odd
  EXPECT_EQ(checkerboard(obj, vec2(0), {-0.6f, -0.1f, 0.6f}), a); // (-2, -1, 1): even
  EXPECT_EQ(evaluate_texture(std::vector<TextureData>{uv}, {}, 0, {0.6f, 0.1f}, vec3(0)), b);
}

// ---- Perlin noise ------------------------------------------------------------------

TEST(TextureNoise, PermutationIsPerlins) {
  std::vector<int> p(std::begin(perlin_permutation), std::end(perlin_permutation));
  EXPECT_EQ(p[0], 151);
  EXPECT_EQ(p[1], 160);
  EXPECT_EQ(p[255], 180);
  std::sort(p.begin(), p.end());
  for (int i = 0; i < 256; ++i)
    EXPECT_EQ(p[size_t(i)], i);
  EXPECT_EQ(perlin_hash(256 + 1), 160);
  EXPECT_EQ(perlin_hash(-1), 180); // & 255 wraps negatives too
}

TEST(TextureNoise, MatchesPerlinsReferenceImplementation) {
  // ImprovedNoise.noise(3.14, 42, 7) of Perlin's Java code is 0.13691995878400012
  EXPECT_NEAR(perlin_noise({3.14f, 42.0f, 7.0f}), 0.13691995878400012, 2e-6);
  // his algorithm in double at these float inputs (a Python transcription)
  EXPECT_NEAR(perlin_noise({3.14f, 42.0f, 7.0f}), 0.13692005499327092, 1e-6);
  EXPECT_EQ(perlin_noise({0.5f, 0.5f, 0.5f}), -0.25f);
  EXPECT_NEAR(perlin_noise({-1.25f, 2.75f, -0.375f}), 0.1380264431645628, 1e-6);
  EXPECT_NEAR(perlin_noise({10.3f, -7.7f, 100.1f}), 0.27217088829811376, 1e-6);
  EXPECT_NEAR(perlin_noise({0.1f, 0.2f, 0.3f}), 0.351229256910299, 1e-6);
}

TEST(TextureNoise, ZeroAtLatticePoints) {
  for (int x = -5; x <= 5; ++x)
    for (int y = -5; y <= 5; ++y)
      for (int z : {-300, -1, 0, 2, 255, 256, 1000})
        EXPECT_EQ(perlin_noise(vec3(float(x), float(y), float(z))), 0.0f)
            << x << " " << y << " " << z;
  EXPECT_EQ(perlin_noise(vec3(NAN, 0.5f, 0.5f)), 0.0f);
  EXPECT_EQ(perlin_noise(vec3(0.5f, INFINITY, 0.5f)), 0.0f);
}

TEST(TextureNoise, BoundedAndContinuous) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> uni(-50, 50), dir(-1, 1);
  float largest = 0, steepest = 0;
  const float step = 1e-3f;
  for (int i = 0; i < 200000; ++i) {
    vec3 p(uni(rng), uni(rng), uni(rng));
    float n = perlin_noise(p);
    largest = std::max(largest, std::abs(n));
    vec3 d = step * glm::normalize(vec3(dir(rng), dir(rng), dir(rng)) + vec3(1e-3f));
    steepest = std::max(steepest, std::abs(perlin_noise(p + d) - n) / step);
  }
  std::printf("[ noise ] max |noise| %.6f, max slope %.3f\n", largest, steepest);
  EXPECT_LE(largest, 1.0f);
  EXPECT_GT(largest, 0.5f);
  EXPECT_LT(steepest, 4.0f); // |gradient| <= 2.2 or so; a jump would show as ~1000
  // across cell faces: the two sides meet
  for (float k : {-2.0f, 0.0f, 1.0f, 7.0f})
    EXPECT_NEAR(perlin_noise({k - 1e-4f, 0.3f, 0.7f}), perlin_noise({k + 1e-4f, 0.3f, 0.7f}),
                1e-3f);
}

TEST(TextureNoise, FadeIsFlatAtBothEnds) {
  EXPECT_EQ(noise_fade(0), 0.0f);
  EXPECT_EQ(noise_fade(1), 1.0f);
  EXPECT_EQ(noise_fade(0.5f), 0.5f);
  // f'(t) = 30 t^2 (t - 1)^2: zero at 0 and 1, 1.875 at 1/2. A one-sided
  // difference over h is 10 h^2 at either end (h = 1/64: 2.4e-3), and float
  // rounding near 1 adds about 1e-7 / h.
  const float h = 1.0f / 64;
  EXPECT_LT(std::abs(noise_fade(h) - noise_fade(0)) / h, 2.6e-3f);
  EXPECT_LT(std::abs(noise_fade(1) - noise_fade(1 - h)) / h, 2.6e-3f);
  EXPECT_NEAR((noise_fade(0.5f + h) - noise_fade(0.5f - h)) / (2 * h), 1.875f, 1e-2f);
  // and the slope shrinks as h^2: a quarter for half the step
  EXPECT_NEAR(noise_fade(h / 2) / (h / 2), 0.25f * noise_fade(h) / h, 1e-4f);
  for (float t = 0; t <= 1; t += 1.0f / 64)
    EXPECT_NEAR(noise_fade(t), 6 * std::pow(t, 5.f) - 15 * std::pow(t, 4.f) + 10 * std::pow(t, 3.f),
                1e-6f);
}

TEST(TextureNoise, TurbulenceVeinAndBlend) {
  const vec3 p(0.3f, 1.7f, -2.2f);
  EXPECT_EQ(turbulence(p, 1), std::abs(perlin_noise(p)));
  EXPECT_EQ(turbulence(p, 2), std::abs(perlin_noise(p)) + 0.5f * std::abs(perlin_noise(2.0f * p)));
  EXPECT_EQ(noise_octaves(noise(NOISE_TURBULENCE, 0)), 1);
  EXPECT_EQ(noise_octaves(noise(NOISE_TURBULENCE, 99)), int(MAX_NOISE_OCTAVES));
  EXPECT_EQ(noise_octaves(noise(NOISE_TURBULENCE, NAN)), 1);

  EXPECT_EQ(noise_value(noise(NOISE_PERLIN), p), 0.5f * (1 + perlin_noise(p)));
  EXPECT_EQ(noise_value(noise(NOISE_PERLIN), vec3(3, 4, 5)), 0.5f); // a lattice point
  EXPECT_EQ(noise_value(noise(NOISE_TURBULENCE, 3), p), std::min(turbulence(p, 3), 1.0f));
  float vein = 0.5f * (1 + std::sin(p.x + 10 * turbulence(p, 4)));
  EXPECT_EQ(noise_value(noise(NOISE_VEIN, 4, 10), p), vein);

  // the texture blends color_a -> color_b at scale * the object point
  TextureData t = noise(NOISE_VEIN, 4, 10, 2);
  float v = noise_value(t, 2.0f * p);
  EXPECT_EQ(noise_texture(t, vec2(0), p), t.color_a * (1 - v) + t.color_b * v);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uni(-10, 10);
  for (int i = 0; i < 2000; ++i)
    for (uint32_t mode : {NOISE_PERLIN, NOISE_TURBULENCE, NOISE_VEIN}) {
      float x = noise_value(noise(mode), vec3(uni(rng), uni(rng), uni(rng)));
      ASSERT_TRUE(x >= 0 && x <= 1) << mode;
    }
}

TEST(TextureNoise, EvaluateDispatchesOnTheKind) {
  std::vector<TextureData> table = {image(WRAP_REPEAT, FILTER_BILINEAR),
                                    noise(NOISE_TURBULENCE),
                                    {0, 0, 0, 15, 1, 1, 1, 0, vec4(1), vec4(1)}};
  const vec2 uv(0.3f, 0.8f);
  const vec3 p(1.5f, -0.25f, 0.6f);
  EXPECT_EQ(evaluate_texture(table, texels, 0, uv, p), sample_image(texels, table[0], uv));
  EXPECT_EQ(evaluate_texture(table, texels, 1, uv, p), noise_texture(table[1], uv, p));
  EXPECT_EQ(evaluate_texture(table, texels, 2, uv, p), vec4(0)); // unknown kind
  EXPECT_EQ(evaluate_texture(table, texels, 3, uv, p), vec4(0)); // past the table
  // uv space: the point is (u, v, 0)
  TextureData in_uv = table[1];
  in_uv.flags &= ~(TEXTURE_SPACE_MASK << TEXTURE_SPACE_SHIFT);
  EXPECT_EQ(noise_texture(in_uv, uv, p), noise_texture(table[1], vec2(0), vec3(uv, 0)));
}

TEST(TextureSampling, WrapOfUAndVApart) {
  // u repeats, v clamps: texel (i, j) outside the image reads (i mod W, clamp(j))
  TextureData t = image(WRAP_REPEAT, FILTER_NEAREST);
  t.flags = (t.flags & ~(TEXTURE_WRAP_MASK << TEXTURE_WRAP_V_SHIFT)) | WRAP_CLAMP << TEXTURE_WRAP_V_SHIFT;
  EXPECT_EQ(texture_wrap(t), WRAP_REPEAT);
  EXPECT_EQ(texture_wrap_v(t), WRAP_CLAMP);
  EXPECT_EQ(texel_fetch(texels, t, {5, 7}), texel(1, 1));   // x 5 -> 1, y 7 -> 1
  EXPECT_EQ(texel_fetch(texels, t, {-1, -3}), texel(3, 0)); // x -1 -> 3, y -3 -> 0
  // and the other way round: u clamps, v mirrors
  t.flags = TEXTURE_IMAGE << TEXTURE_KIND_SHIFT | WRAP_CLAMP << TEXTURE_WRAP_SHIFT |
            WRAP_MIRROR << TEXTURE_WRAP_V_SHIFT | FILTER_NEAREST << TEXTURE_FILTER_SHIFT;
  EXPECT_EQ(texel_fetch(texels, t, {9, 2}), texel(3, 1));  // x 9 -> 3, y 2 -> 1 (mirrored)
  EXPECT_EQ(texel_fetch(texels, t, {-4, 3}), texel(0, 0)); // x -4 -> 0, y 3 -> 0
}
