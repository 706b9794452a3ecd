// ceng795_parity_test.cpp — the two CENG795 course scenes on lavapipe (the
// validation layer on): against the course's reference PNGs (PSNR >= 40 dB,
// >= 99% of pixels within 2/255) and against the CPU reference from the same
// samples (DESIGN.md parity rule 1); and the asymmetric, mirrored camera
// window of CENG795's NearPlane, GPU against CPU.
#include <cstdio>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "io/ceng795_reference.h"
#include "io/load_scene.h"
#include "parity/image_compare.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

struct Renders {
  Image gpu, cpu;
  uint32_t validation_messages = 0;
};

Renders render_both(const Scene& scene, const RenderSettings& settings) {
  RenderConfig config = scene_render_config(scene);
  config.settings = settings;
  SceneBuffers buffers = compile_scene(scene, config);
  auto gpu = app::make_renderer(buffers, config, {"lavapipe", true, false});
  auto cpu = app::make_renderer(buffers, config, {"cpu", false, false});
  gpu->render_samples(settings.spp);
  cpu->render_samples(settings.spp);
  return {gpu->film().resolve(), cpu->film().resolve(), gpu->stats().validation_messages};
}

class Ceng795Gpu : public ::testing::TestWithParam<const char*> {};

TEST_P(Ceng795Gpu, MatchesTheCoursePngAndTheCpu) {
  std::filesystem::path dir = test::ceng795_dir();
  std::string name = GetParam();
  VKRAY_REQUIRE_EXTERNAL(dir / (name + ".xml"));
  Scene scene = load_scene(dir / (name + ".xml"));
  Renders r = render_both(scene, scene.settings);
  EXPECT_EQ(r.validation_messages, 0u);

  test::Bytes ours = test::display_bytes(r.gpu, scene);
  test::Bytes reference = test::read_png8(dir / (name + ".png"));
  test::ReferenceMatch match = test::compare_with_reference(ours, reference);
  std::string written = test::write_bytes_png(name + "-gpu", ours);
  std::printf("%s (lavapipe): %s; render written to %s\n", name.c_str(), match.summary().c_str(),
              written.c_str());
  EXPECT_TRUE(match.passes()) << match.summary();

  test::SameSamplesResult same = test::compare_same_samples(r.gpu, r.cpu, 1e-3f * 255);
  if (!same.passes()) test::write_parity_artifacts("ceng795-" + name, r.gpu, r.cpu);
  // the film holds the course's 0-255 radiance: the tolerance is 1e-3 of display white
  EXPECT_TRUE(same.passes()) << same.summary();
}

INSTANTIATE_TEST_SUITE_P(CourseScenes, Ceng795Gpu, ::testing::Values("simple", "cornellbox"),
                         [](const auto& param_info) { return std::string(param_info.param); });

TEST(Ceng795Gpu, AsymmetricMirroredWindowMatchesTheCpu) {
  std::filesystem::path file = test::ceng795_dir() / "cornellbox.xml";
  VKRAY_REQUIRE_EXTERNAL(file);
  Scene scene = load_scene(file);
  scene.camera.window = {0.9f, -0.3f, -0.8f, 0.4f}; // off-centre, left > right: mirrored
  RenderSettings settings = scene.settings;
  settings.width = 96;
  settings.height = 64;
  Renders r = render_both(scene, settings);
  EXPECT_EQ(r.validation_messages, 0u);
  EXPECT_GT(test::mean_value(r.cpu), 1.0) << "the render is black: the test would prove nothing";
  test::SameSamplesResult same = test::compare_same_samples(r.gpu, r.cpu, 1e-3f * 255);
  if (!same.passes()) test::write_parity_artifacts("ceng795-window", r.gpu, r.cpu);
  EXPECT_TRUE(same.passes()) << same.summary();
}

} // namespace
