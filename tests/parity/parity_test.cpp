// parity_test.cpp — every scene in scenes/ rendered on lavapipe and by the
// CPU reference from the same samples (DESIGN.md, parity rule 1): at 1 and
// 16 spp with the scene's integrator, and at 1 spp with each debug view; the
// brute-force kernels (--accel none) against their CPU twins; and on the CPU
// reference, whose arithmetic does not change between variants, BVH
// traversal against brute force. A failure
// prints how many pixels differ and where, and writes both images and their
// difference into the build folder.
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "external_scenes.h"
#include "io/load_scene.h"
#include "parity/image_compare.h"
#include "render/scene_buffers.h"

#ifndef VKRAY_SOURCE_DIR
#error "VKRAY_SOURCE_DIR must name the source tree"
#endif

using namespace vkray;

namespace {

struct ParityCase {
  std::string scene;            ///< file name under scenes/
  uint32_t spp;
  std::optional<Integrator> integrator; ///< instead of the scene's
  bool brute_force = false;             ///< --accel none on lavapipe vs the CPU, and CPU BVH vs CPU none
  std::string name() const {
    std::string n = std::filesystem::path(scene).stem().string() + "_spp" + std::to_string(spp) +
                    (integrator ? std::string("_") + integrator_name(*integrator) : "") +
                    (brute_force ? "_brute_force" : "");
    std::replace_if(n.begin(), n.end(), [](char c) { return !std::isalnum((unsigned char)c); }, '_');
    return n;
  }
};

std::vector<ParityCase> parity_cases() {
  std::vector<std::string> scenes;
  for (const char* folder : {"", "features/", "parity/", "lua/", "gltf/"})
    for (const auto& entry :
         std::filesystem::directory_iterator(std::string(VKRAY_SOURCE_DIR "/scenes/") + folder))
      if ((entry.path().extension() == ".json" && entry.path().filename() != "schema.json") ||
          entry.path().extension() == ".lua" || entry.path().extension() == ".gltf")
        scenes.push_back(folder + entry.path().filename().string());
  std::sort(scenes.begin(), scenes.end());
  std::vector<ParityCase> cases;
  for (const std::string& s : scenes) {
    cases.push_back({s, 1, std::nullopt});
    cases.push_back({s, 16, std::nullopt});
    // scenes/parity/ holds one scene per BSDF and light type: their own
    // integrator is what they are there for.
    // so are the glTF scenes of scenes/gltf/ (their materials are the path tracer's).
    if (s.rfind("parity/", 0) == 0 || s.rfind("gltf/", 0) == 0) continue;
    for (Integrator i : {Integrator::normals, Integrator::heatmap, Integrator::bounds})
      cases.push_back({s, 1, i});
    cases.push_back({s, 2, std::nullopt, true});
  }
  // Whitted scenes under the path tracer, their mirrors, glass and lobes
  // mapped onto its BSDFs when the scene is compiled (render/path_bsdf_mapping.h)
  for (const char* s : {"features/reflection-refraction.json", "features/glossy.json", "spheres.json",
                        "features/plane.json"})
    cases.push_back({s, 4, Integrator::path});
  // Each scene's 1 spp case first, the cases that reuse its kernels after
  // them: CTest runs neighbours side by side, and two processes that need the
  // same kernel before either has cached it both wait for its JIT.
  std::stable_partition(cases.begin(), cases.end(), [](const ParityCase& c) {
    return c.spp == 1 && !c.integrator && !c.brute_force;
  });
  return cases;
}

/// The scene's own settings, scaled to at most 128 pixels on a side (64 for
/// brute force, which tests every primitive).
RenderSettings test_settings(const Scene& scene, const ParityCase& c) {
  RenderSettings s = scene.settings;
  float side = c.brute_force ? 64.0f : 128.0f;
  float scale = std::min(1.0f, side / float(std::max(s.width, s.height)));
  s.width = std::max(1u, uint32_t(float(s.width) * scale));
  s.height = std::max(1u, uint32_t(float(s.height) * scale));
  s.spp = c.spp;
  if (c.integrator) s.integrator = *c.integrator;
  return s;
}

class Parity : public ::testing::TestWithParam<ParityCase> {};

} // namespace

TEST_P(Parity, SameSamples) {
  const ParityCase& c = GetParam();
  VKRAY_REQUIRE_SCENE_FILES("scenes/" + c.scene);
  Scene scene = load_scene(std::string(VKRAY_SOURCE_DIR "/scenes/") + c.scene);
  RenderConfig config = scene_render_config(scene);
  config.settings = test_settings(scene, c);
  SceneBuffers buffers = compile_scene(scene, config);

  RenderConfig brute = config;
  brute.use_bvh = !c.brute_force;
  auto gpu = app::make_renderer(buffers, brute, {"lavapipe", true, false});
  auto cpu = app::make_renderer(buffers, brute, {"cpu", false, false});
  // the GPU in two batches, the CPU in one: counter-based samples make them equal
  gpu->render_samples(c.spp / 2 + c.spp % 2);
  if (c.spp > 1) gpu->render_samples(c.spp / 2);
  cpu->render_samples(c.spp);
  Image gi = gpu->film().resolve(), ci = cpu->film().resolve();

  EXPECT_EQ(gpu->film().min_samples(), c.spp);
  EXPECT_GT(test::mean_value(ci), 0.01) << "the reference image is black: the test would prove nothing";
  EXPECT_EQ(cpu->stats().validation_messages, 0u);
  test::SameSamplesResult result = test::compare_same_samples(gi, ci);
  if (!result.passes()) {
    std::string dir = test::write_parity_artifacts(c.name(), gi, ci);
    ADD_FAILURE() << c.scene << " at " << c.spp << " spp: " << result.summary()
                  << "\n  images and difference written to " << dir;
  } else if (result.differing > 0) {
    std::printf("%s: %s (within the 0.5%% allowed)\n", c.name().c_str(), result.summary().c_str());
  }
  EXPECT_EQ(gpu->stats().validation_messages, 0u);

  if (c.brute_force) {
    // the same samples through the CPU reference's BVH
    auto cpu_bvh = app::make_renderer(buffers, config, {"cpu", false, false});
    cpu_bvh->render_samples(c.spp);
    Image bi = cpu_bvh->film().resolve();
    test::SameSamplesResult bvh = test::compare_same_samples(bi, ci);
    if (!bvh.passes()) test::write_parity_artifacts(c.name() + "-cpu-bvh", bi, ci);
    EXPECT_TRUE(bvh.passes()) << "CPU BVH vs CPU brute force: " << bvh.summary();
  }
}

INSTANTIATE_TEST_SUITE_P(Scenes, Parity, ::testing::ValuesIn(parity_cases()),
                         [](const ::testing::TestParamInfo<ParityCase>& param_info) {
                           return param_info.param.name();
                         });
