// texture_test.cpp — the GLSL textures (shaders/lib/textures.glsl, run by
// tests/shaders/texture_test.comp on lavapipe) agree with the C++ twin
// (host/core/textures.h): image textures of odd sizes in every wrap mode and
// filter at uv far outside [0, 1], checkerboards and all noise modes in uv
// and object space, raw Perlin noise, turbulence, the fade curve and wrapped
// texel fetches, of float texels and of 8-bit ones (sRGB and linear, every
// code). Prints the largest difference of each group.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "gpu/query_kernel.h"

#include "core/textures.h"
#include "gpu/buffer.h"
#include "gpu/context.h"
#include "render/texture_table.h"
#include "shared/texture_layout.h"

using namespace vkray;
namespace fs = std::filesystem;
using glm::vec2;
using glm::vec3;
using glm::vec4;

namespace {

/// The kernel's std430 query (tests/shaders/texture_test.comp).
struct TextureQuery {
  vec2 uv;
  uint32_t texture; // index in the texture table
  uint32_t query;   // QUERY_*
  vec3 point;       // the object-space point
  int32_t octaves;  // of turbulence
  glm::ivec2 texel; // of texel_fetch
  uint32_t unused0, unused1;
};
static_assert(sizeof(TextureQuery) == 48);

constexpr uint32_t QUERY_EVALUATE = 0, QUERY_NOISE = 1, QUERY_TURBULENCE = 2, QUERY_FADE = 3,
                   QUERY_FETCH = 4;

/// What the C++ twin gives for query q.
vec4 cpu_answer(const TextureQuery& q, const TextureTable& table) {
  const auto& textures = table.textures();
  switch (q.query) {
  case QUERY_EVALUATE: return cpu::evaluate_texture(textures, table.texels(), q.texture, q.uv, q.point);
  case QUERY_NOISE: return vec4(cpu::perlin_noise(q.point), 0, 0, 0);
  case QUERY_TURBULENCE: return vec4(cpu::turbulence(q.point, q.octaves), 0, 0, 0);
  case QUERY_FADE: return vec4(cpu::noise_fade(q.uv.x), 0, 0, 0);
  case QUERY_FETCH: return cpu::texel_fetch(table.texels(), textures[q.texture], q.texel);
  }
  return vec4(0);
}

/// A w x h image of random texels in [0, 1].
Image random_image(uint32_t w, uint32_t h, std::mt19937& rng) {
  std::uniform_real_distribution<float> uni(0, 1);
  Image image(w, h);
  for (vec4& p : image.pixels)
    p = vec4(uni(rng), uni(rng), uni(rng), uni(rng));
  return image;
}

} // namespace

TEST(GpuTexture, MatchesCppTwin) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> uni(0, 1);
  TextureTable table;
  std::vector<std::string> group_of; // per texture: the group its queries report to
  const uint32_t sizes[][2] = {{7, 5}, {16, 9}, {1, 1}, {3, 64}};
  for (const auto& size : sizes)
    for (uint32_t wrap : {WRAP_REPEAT, WRAP_CLAMP, WRAP_MIRROR})
      for (uint32_t filter : {FILTER_NEAREST, FILTER_BILINEAR}) {
        table.add_image_pixels("random", random_image(size[0], size[1], rng), wrap, filter);
        group_of.push_back(filter == FILTER_NEAREST ? "image nearest" : "image bilinear");
      }
  // 8-bit files, sRGB and linear (one word a texel): every code in each
  // channel, so that unpackUnorm4x8 and the decode table are checked whole
  const fs::path dir = fs::temp_directory_path() / ("vkray_gpu_texture_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::vector<uint8_t> codes(16 * 16 * 4);
  for (size_t i = 0; i < 256; ++i)
    for (size_t k = 0; k < 4; ++k) codes[4 * i + k] = uint8_t((i * (2 * k + 1) + 17 * k) % 256);
  const fs::path png = dir / "codes.png";
  {
    auto out = OIIO::ImageOutput::create(png.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(16, 16, 4, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:UnassociatedAlpha", 1);
    ASSERT_TRUE(out->open(png.string(), spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, codes.data()));
    out->close();
  }
  // v wrapping as u, and apart from it (glTF wrapT other than wrapS)
  for (bool srgb : {true, false})
    for (uint32_t wrap : {WRAP_REPEAT, WRAP_MIRROR})
      for (uint32_t wrap_v : {WRAP_AS_U, WRAP_CLAMP})
      for (uint32_t filter : {FILTER_NEAREST, FILTER_BILINEAR}) {
        table.add_image(png, wrap, filter, srgb, wrap_v);
        group_of.push_back(filter == FILTER_NEAREST ? "8-bit nearest" : "8-bit bilinear");
      }
  fs::remove_all(dir);
  for (uint32_t space : {TEXTURE_SPACE_UV, TEXTURE_SPACE_OBJECT}) {
    table.add_checker({.scale = 3.5f,
                       .color_a = vec4(1, 0.5f, 0, 1),
                       .color_b = vec4(0, 0, 1, 1),
                       .space = space});
    group_of.push_back("checker");
    for (uint32_t mode : {NOISE_PERLIN, NOISE_TURBULENCE, NOISE_VEIN}) {
      table.add_noise({.mode = mode,
                       .scale = 1.7f,
                       .octaves = 6,
                       .vein_strength = 8,
                       .color_a = vec4(0.1f, 0.2f, 0.3f, 1),
                       .color_b = vec4(0.9f, 0.8f, 0.7f, 1),
                       .space = space});
      group_of.push_back(mode == NOISE_PERLIN       ? "noise perlin"
                         : mode == NOISE_TURBULENCE ? "noise turbulence"
                                                    : "noise vein");
    }
  }

  std::vector<TextureQuery> queries;
  std::vector<std::string> groups;
  auto add = [&](const TextureQuery& q, const std::string& group) {
    queries.push_back(q);
    groups.push_back(group);
  };
  auto coordinate = [&](float lo, float hi) { return lo + (hi - lo) * uni(rng); };
  for (uint32_t t = 0; t < table.size(); ++t)
    for (int i = 0; i < 4000; ++i) {
      vec2 uv(coordinate(-2.5f, 3.5f), coordinate(-2.5f, 3.5f));
      vec3 p(coordinate(-20, 20), coordinate(-20, 20), coordinate(-20, 20));
      add({uv, t, QUERY_EVALUATE, p}, group_of[t]);
    }
  for (int i = 0; i < 20000; ++i) {
    vec3 p(coordinate(-300, 300), coordinate(-300, 300), coordinate(-300, 300));
    add({vec2(0), 0, QUERY_NOISE, p}, "perlin_noise");
    add({vec2(0), 0, QUERY_TURBULENCE, p / 30.0f, 1 + i % 8}, "turbulence");
  }
  for (int i = 0; i <= 4096; ++i)
    add({vec2(float(i) / 4096, 0), 0, QUERY_FADE}, "noise_fade");
  for (uint32_t t = 0; t < table.size(); ++t) // the image textures
    for (int i = 0; i < 200 && cpu::texture_kind(table.textures()[t]) == TEXTURE_IMAGE; ++i) {
      int x = int(coordinate(-70, 70)), y = int(coordinate(-70, 70));
      add({vec2(0), t, QUERY_FETCH, vec3(0), 0, {x, y}}, "texel_fetch");
    }

  gpu::Context ctx({.device = "lavapipe", .validate = true});
  gpu::Buffer textures = gpu::Buffer::from_vector(ctx, "textures", table.textures());
  gpu::Buffer texels = gpu::Buffer::from_vector_with_device_address(ctx, "texels", table.texels());
  const VkDeviceAddress address = texels.device_address();
  const std::vector<vec4> answers = test::run_query_kernel<vec4>(
      ctx, "texture_test", queries, {&textures},
      glm::uvec2(uint32_t(address), uint32_t(address >> 32)));
  ASSERT_EQ(answers.size(), queries.size());

  std::map<std::string, float> max_difference;
  std::map<std::string, size_t> count;
  for (size_t i = 0; i < queries.size(); ++i) {
    const vec4 want = cpu_answer(queries[i], table);
    const vec4 d = glm::abs(want - answers[i]);
    const float diff = std::max(std::max(d.x, d.y), std::max(d.z, d.w));
    ASSERT_FALSE(std::isnan(diff)) << "NaN at query " << i << " (" << groups[i] << ")";
    float& m = max_difference[groups[i]];
    m = std::max(m, diff);
    ++count[groups[i]];
  }
  const std::map<std::string, float> tolerance = {
      {"image nearest", 0},  {"image bilinear", 1e-6f}, {"texel_fetch", 0},
      {"8-bit nearest", 0},  {"8-bit bilinear", 1e-6f},
      {"checker", 0},        {"noise perlin", 1e-5f},   {"noise turbulence", 1e-5f},
      {"noise vein", 1e-5f}, {"perlin_noise", 1e-5f},   {"turbulence", 1e-5f},
      {"noise_fade", 1e-6f}};
  for (const auto& [group, m] : max_difference) {
    std::printf("[ gpu tex  ] %-16s %6zu queries, max |gpu - cpu| %.3g\n", group.c_str(),
                count[group], double(m));
    EXPECT_LE(m, tolerance.at(group)) << group;
  }
  EXPECT_EQ(ctx.validation_message_count(), 0u);
}
