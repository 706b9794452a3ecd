// aov_parity_test.cpp — the albedo, normal and depth AOVs of lavapipe and of
// the CPU reference, same samples, under DESIGN.md's parity rule (per pixel
// |gpu - cpu| <= 1e-3 on >= 99.5% of pixels, nothing non-finite): the path
// tracer's Cornell box and every BSDF (path-materials), and the Whitted
// integrator's textures and its mirrors, glass, conductors (reflection-refraction).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "gpu/render_util.h"
#include "io/load_scene.h"
#include "parity/image_compare.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// Mean of |r| + |g| + |b| over the image (normals average to about 0).
double mean_magnitude(const Image& image) {
  double sum = 0;
  for (const glm::vec4& p : image.pixels) sum += std::abs(p.x) + std::abs(p.y) + std::abs(p.z);
  return image.pixels.empty() ? 0 : sum / double(image.pixels.size());
}

class AovParity : public ::testing::TestWithParam<std::string> {};

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string n = info.param.substr(0, info.param.rfind('.'));
  std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum((unsigned char)c); }, '_');
  return n;
}

} // namespace

TEST_P(AovParity, SameSamples) {
  Scene scene = load_scene(std::string(VKRAY_SOURCE_DIR "/scenes/") + GetParam());
  RenderConfig config = test::config_for(scene, scene.settings.integrator, /*aovs=*/true);
  RenderSettings& settings = config.settings;
  float scale = std::min(1.0f, 64.0f / float(std::max(settings.width, settings.height)));
  settings.width = std::max(1u, uint32_t(float(settings.width) * scale));
  settings.height = std::max(1u, uint32_t(float(settings.height) * scale));
  settings.spp = 4;
  SceneBuffers buffers = compile_scene(scene, config);
  auto gpu = app::make_renderer(buffers, config, {"lavapipe", true, false});
  auto cpu = app::make_renderer(buffers, config, {"cpu", false, false});
  gpu->render_samples(settings.spp);
  cpu->render_samples(settings.spp);
  AovImages g = gpu->film().resolve_aovs(), c = cpu->film().resolve_aovs();
  EXPECT_EQ(gpu->stats().validation_messages, 0u);

  const std::pair<const char*, const Image*> aovs[] = {
      {"albedo", &g.albedo}, {"normal", &g.normal}, {"depth", &g.depth}};
  const Image* references[] = {&c.albedo, &c.normal, &c.depth};
  for (size_t i = 0; i < 3; ++i) {
    const auto& [name, image] = aovs[i];
    EXPECT_GT(mean_magnitude(*references[i]), 0.01) << name << " is all zero: the test would prove nothing";
    test::SameSamplesResult result = test::compare_same_samples(*image, *references[i]);
    std::string label = test_name({GetParam(), 0}) + "_" + name;
    if (!result.passes()) {
      std::string dir = test::write_parity_artifacts(label, *image, *references[i]);
      ADD_FAILURE() << GetParam() << " " << name << ": " << result.summary() << "\n  written to " << dir;
    } else if (result.differing > 0) {
      std::printf("%s: %s (within the 0.5%% allowed)\n", label.c_str(), result.summary().c_str());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, AovParity,
                         ::testing::Values("cornell-box.json", "features/path-materials.json",
                                           "features/textures.json", "features/reflection-refraction.json"),
                         test_name);
