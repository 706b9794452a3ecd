// progressive_test.cpp — the film is progressive: N samples now and M more
// later give the same image, bit for bit, as N + M at once, on lavapipe and
// on the CPU reference. Samples are numbered on from the last call, and each
// one is added onto the pixel's running sum in sample order, so the float
// additions are the same however the samples are batched. And a renderer
// moved to a new camera (Renderer::set_camera, the viewer's moves) and reset
// renders what a renderer made for that camera renders.
#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "app/make_renderer.h"
#include "gpu/gpu_renderer.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// A glossy and a diffuse sphere on a floor under a disk light: jittered
/// anti-aliasing, soft shadows and glossy rays all draw random numbers.
Scene progressive_scene(uint32_t spp) {
  Scene s;
  s.camera.position = {0, 1.5f, 5};
  s.camera.forward = glm::normalize(glm::vec3(0, -0.3f, -1));
  s.settings.width = 24;
  s.settings.height = 16;
  s.settings.spp = spp;
  s.settings.aa = AaMode::jitter;
  s.settings.light_samples = 2;
  s.background.color = {0.2f, 0.3f, 0.5f};
  Material red;
  red.diffuse = {0.8f, 0.2f, 0.1f};
  red.specular = glm::vec3(0.5f);
  Material glossy;
  glossy.diffuse = glm::vec3(0.3f);
  glossy.reflectivity = glm::vec3(0.6f);
  glossy.glossiness = 50;
  s.materials = {red, glossy};
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = {-5, 0, -5};
  floor.edge_u = {0, 0, 10};
  floor.edge_v = {10, 0, 0};
  floor.material = 1;
  Shape ball;
  ball.center = {-0.8f, 0.7f, 0};
  ball.radius = 0.7f;
  ball.material = 0;
  Shape mirror_ball = ball;
  mirror_ball.center = {0.9f, 0.6f, -0.5f};
  mirror_ball.radius = 0.6f;
  mirror_ball.material = 1;
  s.shapes = {floor, ball, mirror_ball};
  Light disk;
  disk.type = LightType::disk;
  disk.position = {0, 4, 1};
  disk.normal = {0, -1, 0};
  disk.radius = 1;
  disk.intensity = glm::vec3(8);
  s.lights = {disk};
  return s;
}

/// The film after rendering `batches` one after the other.
Film render_in_batches(const std::string& device, const std::vector<uint32_t>& batches) {
  uint32_t total = 0;
  for (uint32_t n : batches) total += n;
  Scene scene = progressive_scene(total);
  SceneBuffers b = compile_scene(scene, scene.settings);
  auto renderer = app::make_renderer(b, test::config_for(scene, Integrator::whitted), {device, true, false});
  for (uint32_t n : batches) renderer->render_samples(n);
  EXPECT_EQ(renderer->stats().validation_messages, 0u);
  return renderer->film();
}

size_t differing_pixels(const Film& a, const Film& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.sums.size(); ++i)
    if (a.sums[i] != b.sums[i]) ++n;
  return n;
}

class Progressive : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(Progressive, NThenMEqualsNPlusMAtOnce) {
  Film at_once = render_in_batches(GetParam(), {8});
  ASSERT_EQ(at_once.sums.size(), 24u * 16u);
  EXPECT_EQ(at_once.min_samples(), 8u);
  for (const std::vector<uint32_t>& batches :
       {std::vector<uint32_t>{3, 5}, std::vector<uint32_t>{1, 7}, std::vector<uint32_t>{1, 1, 2, 4}}) {
    Film split = render_in_batches(GetParam(), batches);
    EXPECT_EQ(split.min_samples(), 8u);
    EXPECT_EQ(differing_pixels(split, at_once), 0u) << batches.size() << " batches, first " << batches[0];
  }
  // and the samples do differ from one another: the image is not trivially the same
  Film fewer = render_in_batches(GetParam(), {3});
  Image a = at_once.resolve(), b = fewer.resolve();
  size_t changed = 0;
  for (size_t i = 0; i < a.pixels.size(); ++i)
    if (glm::length(a.pixels[i] - b.pixels[i]) > 1e-4f) ++changed;
  EXPECT_GT(changed, a.pixels.size() / 10);
}

TEST_P(Progressive, SetCameraThenResetEqualsARendererMadeForTheCamera) {
  Camera there;
  there.position = {3, 2, 3};
  there.forward = glm::normalize(glm::vec3(-3, -1.5f, -3));
  there.fov_y_degrees = 30;
  Scene scene = progressive_scene(4);
  const RenderConfig config = test::config_for(scene, Integrator::whitted);

  // made for the scene's camera, 2 samples, then moved and reset
  SceneBuffers buffers = compile_scene(scene, scene.settings);
  auto moved = app::make_renderer(buffers, config, {GetParam(), true, false});
  moved->render_samples(2);
  const Image before = moved->film().resolve();
  moved->set_camera(compile_camera(there, scene.settings.width, scene.settings.height));
  moved->reset();
  moved->render_samples(4);
  // made for the new camera
  Scene moved_scene = scene;
  moved_scene.camera = there;
  SceneBuffers there_buffers = compile_scene(moved_scene, moved_scene.settings);
  auto made = app::make_renderer(there_buffers, config, {GetParam(), true, false});
  made->render_samples(4);

  const Film& a = moved->film();
  EXPECT_EQ(a.min_samples(), 4u); // the reset dropped the first 2
  EXPECT_EQ(differing_pixels(a, made->film()), 0u);
  const Image after = a.resolve(); // and the view did change
  size_t changed = 0;
  for (size_t i = 0; i < after.pixels.size(); ++i)
    if (glm::length(after.pixels[i] - before.pixels[i]) > 1e-3f) ++changed;
  EXPECT_GT(changed, after.pixels.size() / 4);
  EXPECT_EQ(moved->stats().validation_messages, 0u);
  EXPECT_EQ(made->stats().validation_messages, 0u);
}

// render_bands: each pixel of the bands gets the samples once, other pixels
// none, and the sums are those of the whole frame rendered at once (on
// lavapipe each dispatch hands out its pixels in runs from an atomic
// counter, lib/sample_pixel.glsl; the CPU in row segments). Bands of one row,
// of one pixel, empty, and more bands than a submit has run counters.
TEST_P(Progressive, BandsGetTheirSamplesOnceAndOtherPixelsNone) {
  Scene scene = progressive_scene(3);
  SceneBuffers buffers = compile_scene(scene, scene.settings);
  const RenderConfig config = test::config_for(scene, Integrator::whitted);
  auto whole = app::make_renderer(buffers, config, {GetParam(), true, false});
  whole->render_samples(3);
  const Film& at_once = whole->film();

  std::vector<PixelRegion> bands = {{5, 2, 19, 3}, {0, 0, 1, 1}, {3, 10, 24, 16}, {7, 7, 7, 7}};
  for (uint32_t x = 0; x < 24; ++x)
    for (uint32_t y = 4; y < 8; ++y) bands.push_back({x, y, x + 1, y + 1}); // 96 one-pixel bands
  auto banded = app::make_renderer(buffers, config, {GetParam(), true, false});
  banded->render_bands(3, bands);
  const Film& film = banded->film();
  size_t in_bands = 0, wrong = 0;
  for (uint32_t y = 0; y < 16; ++y) {
    for (uint32_t x = 0; x < 24; ++x) {
      bool inside = false;
      for (const PixelRegion& b : bands) inside |= b.contains(x, y);
      const size_t i = size_t(y) * 24 + x;
      const glm::vec4 want = inside ? at_once.sums[i] : glm::vec4(0);
      in_bands += inside;
      if (film.sums[i] != want) {
        if (++wrong <= 5)
          ADD_FAILURE() << "pixel (" << x << ", " << y << ") " << (inside ? "in" : "outside")
                        << " the bands: samples " << film.sums[i].w << ", want " << want.w;
      }
    }
  }
  EXPECT_EQ(in_bands, 14u + 1u + 21u * 6u + 96u);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(banded->stats().samples, 3u * in_bands);
  EXPECT_EQ(banded->stats().validation_messages, 0u);
}

// A frame of more pixels than one submit may trace samples
// (GpuRenderer::max_samples_per_submit): its one band goes in pixel ranges,
// and every pixel gets its sample once.
TEST_P(Progressive, AFrameOverASubmitsBudgetGetsEverySampleOnce) {
  Scene scene = test::camera_scene(2100, {0, 0, 0}, {0, 0, -1}, 40);
  scene.settings.height = 2000; // 4.2M pixels, over the 4,194,304 of a submit
  scene.background.color = {0.25f, 0.5f, 1};
  static_assert(gpu::GpuRenderer::max_samples_per_submit < 2100u * 2000u);
  SceneBuffers buffers = compile_scene(scene, scene.settings);
  auto renderer =
      app::make_renderer(buffers, test::config_for(scene, Integrator::whitted), {GetParam(), true, false});
  renderer->render_samples(1);
  const Film& film = renderer->film();
  ASSERT_EQ(film.sums.size(), 2100u * 2000u);
  size_t wrong = 0;
  for (const glm::vec4& s : film.sums) wrong += s != glm::vec4(0.25f, 0.5f, 1, 1);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(renderer->stats().validation_messages, 0u);
}

INSTANTIATE_TEST_SUITE_P(Devices, Progressive, ::testing::Values("lavapipe", "cpu"));
