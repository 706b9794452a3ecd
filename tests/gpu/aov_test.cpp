// aov_test.cpp — the albedo, normal and depth AOVs (shaders/lib/aov.glsl)
// against values known exactly, on lavapipe and on the CPU reference, with
// both integrators that write them:
//  - a plane at distance 2 straight ahead: depth 2 / cos of the ray's angle,
//    normal (0, 0, 1), albedo its diffuse colour, or the checker texel;
//  - a half-silvered mirror before the camera, a diffuse wall behind it:
//    albedo = mirror colour x wall colour, normal and depth of the mirror;
//  - rays that hit nothing: albedo = the background clamped to [0, 1],
//    normal 0, depth 0;
//  - the radiance is the same bit for bit with AOVs on or off, and AOVs
//    are progressive (N then M samples == N + M at once).
// GPU vs CPU parity of the AOVs of the Cornell box: tests/parity/aov_parity_test.cpp.
#include <cmath>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

struct AovCase {
  std::string device;
  Integrator integrator;
};

std::string case_name(const ::testing::TestParamInfo<AovCase>& info) {
  return info.param.device + "_" + integrator_name(info.param.integrator);
}

/// A 3x3 image, 90 degrees across, looking down -z from the origin.
Scene base_scene() {
  Scene s;
  s.camera.fov_y_degrees = 90;
  s.settings.width = s.settings.height = 3;
  s.settings.spp = 1;
  s.settings.max_depth = 4;
  s.ambient_light = glm::vec3(0);
  s.background.color = {0.25f, 0.5f, 3.0f};
  Light light;
  light.position = {0, 0, 1};
  light.intensity = glm::vec3(1);
  s.lights = {light};
  return s;
}

/// A square [-half, half]^2 in the plane z = `z`, facing +z (towards the
/// origin) or -z.
Shape plane(float z, bool facing_plus_z, int32_t material, float half = 3) {
  Shape q;
  q.type = ShapeType::quad;
  q.corner = {-half, -half, z};
  q.edge_u = {2 * half, 0, 0};
  q.edge_v = {0, 2 * half, 0};
  if (!facing_plus_z) std::swap(q.edge_u, q.edge_v);
  q.material = material;
  return q;
}

Material diffuse(glm::vec3 colour) {
  Material m;
  m.diffuse = colour;
  m.specular = glm::vec3(0);
  m.bsdf = PathBsdf::lambert;
  return m;
}

std::unique_ptr<Renderer> render(const Scene& scene, const AovCase& c, bool aovs = true,
                                 uint32_t spp = 1) {
  SceneBuffers b = compile_scene(scene, scene.settings);
  auto renderer = app::make_renderer(b, test::config_for(scene, c.integrator, aovs), {c.device, true, false});
  renderer->render_samples(spp);
  EXPECT_EQ(renderer->stats().validation_messages, 0u);
  return renderer;
}

/// The camera ray's distance to the plane z = -2 through pixel (x, y) of
/// the 3x3 image: 2 |d| / |d.z| for d = forward + sx right + sy up.
float plane_depth(uint32_t x, uint32_t y) {
  float sx = (float(x) + 0.5f) / 3 * 2 - 1, sy = (float(y) + 0.5f) / 3 * 2 - 1;
  return 2 * std::sqrt(1 + sx * sx + sy * sy);
}

void expect_near(glm::vec3 got, glm::vec3 want, float tolerance, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << what << " channel " << i;
}

class AovTest : public ::testing::TestWithParam<AovCase> {};

} // namespace

TEST_P(AovTest, DiffusePlaneGivesDepthNormalAndColour) {
  Scene s = base_scene();
  s.materials = {diffuse({0.2f, 0.4f, 0.6f})};
  s.shapes = {plane(-2, true, 0)};
  AovImages a = render(s, GetParam())->film().resolve_aovs();
  ASSERT_EQ(a.depth.width, 3u);
  for (uint32_t y = 0; y < 3; ++y) {
    for (uint32_t x = 0; x < 3; ++x) {
      std::string where = "pixel " + std::to_string(x) + "," + std::to_string(y);
      EXPECT_NEAR(a.depth.at(x, y).x, plane_depth(x, y), 2e-6f) << where;
      expect_near(a.normal.at(x, y), {0, 0, 1}, 1e-6f, where + " normal");
      expect_near(a.albedo.at(x, y), {0.2f, 0.4f, 0.6f}, 0, where + " albedo");
    }
  }
  EXPECT_EQ(a.depth.at(1, 1).x, 2.0f) << "straight ahead";
}

TEST_P(AovTest, TexturedPlaneGivesTheTexel) {
  Scene s = base_scene();
  Texture checker;
  checker.type = TextureType::checker;
  checker.scale = 3; // cells a third of the quad's uv: (1, 1) under the centre, (0, 1) and (2, 1) beside
  checker.color_a = {0.1f, 0.7f, 0.3f};
  checker.color_b = {0.9f, 0.5f, 0.2f};
  s.textures = {checker};
  Material m = diffuse(glm::vec3(1));
  m.diffuse_texture = 0;
  s.materials = {m};
  s.shapes = {plane(-2, true, 0)};
  AovImages a = render(s, GetParam())->film().resolve_aovs();
  expect_near(a.albedo.at(1, 1), checker.color_a, 0, "centre");
  expect_near(a.albedo.at(0, 1), checker.color_b, 0, "left");
  expect_near(a.albedo.at(2, 1), checker.color_b, 0, "right");
}

TEST_P(AovTest, MirrorShowsTheWallBehindTheCamera) {
  Scene s = base_scene();
  Material mirror;
  mirror.diffuse = glm::vec3(0);
  mirror.specular = glm::vec3(0);
  mirror.reflectivity = glm::vec3(0.5f);
  mirror.bsdf = PathBsdf::glossy; // the path tracer's mirror of colour `reflectivity`
  mirror.sigma = 1;
  s.materials = {mirror, diffuse({0.2f, 0.4f, 0.6f})};
  s.shapes = {plane(-2, true, 0), plane(3, false, 1, 10)};
  AovImages a = render(s, GetParam())->film().resolve_aovs();
  for (uint32_t y = 0; y < 3; ++y) {
    for (uint32_t x = 0; x < 3; ++x) {
      std::string where = "pixel " + std::to_string(x) + "," + std::to_string(y);
      expect_near(a.albedo.at(x, y), {0.1f, 0.2f, 0.3f}, 1e-7f, where + " albedo");
      expect_near(a.normal.at(x, y), {0, 0, 1}, 1e-6f, where + " normal: the mirror's");
      EXPECT_NEAR(a.depth.at(x, y).x, plane_depth(x, y), 2e-6f) << where << ": the mirror's";
    }
  }
}

TEST_P(AovTest, MissesGiveTheClampedBackgroundAndZeros) {
  Scene s = base_scene();
  s.materials = {diffuse(glm::vec3(0.5f))};
  s.shapes = {plane(2, false, 0)}; // behind the camera
  AovImages a = render(s, GetParam())->film().resolve_aovs();
  for (uint32_t y = 0; y < 3; ++y) {
    for (uint32_t x = 0; x < 3; ++x) {
      expect_near(a.albedo.at(x, y), {0.25f, 0.5f, 1.0f}, 0, "albedo");
      expect_near(a.normal.at(x, y), glm::vec3(0), 0, "normal");
      EXPECT_EQ(a.depth.at(x, y).x, 0.0f);
    }
  }
}

TEST_P(AovTest, RadianceIsTheSameWithAovsOnOrOff) {
  Scene s = base_scene();
  s.settings.width = 12;
  s.settings.height = 8;
  Material mirror = diffuse(glm::vec3(0));
  mirror.reflectivity = glm::vec3(0.5f);
  mirror.bsdf = PathBsdf::glossy;
  mirror.sigma = 0.5f;
  s.materials = {diffuse({0.2f, 0.4f, 0.6f}), mirror};
  Shape ball;
  ball.center = {0.5f, 0, -1.5f};
  ball.radius = 0.5f;
  ball.material = 1;
  s.shapes = {plane(-2, true, 0), ball};
  Film on_copy = render(s, GetParam(), true, 4)->film();
  Film off = render(s, GetParam(), false, 4)->film();
  EXPECT_FALSE(off.has_aovs());
  ASSERT_TRUE(on_copy.has_aovs());
  ASSERT_EQ(on_copy.sums.size(), off.sums.size());
  size_t differing = 0;
  for (size_t i = 0; i < off.sums.size(); ++i)
    if (on_copy.sums[i] != off.sums[i]) ++differing;
  EXPECT_EQ(differing, 0u);
}

TEST_P(AovTest, AovsAreProgressive) {
  Scene s = base_scene();
  s.settings.width = 12;
  s.settings.height = 8;
  s.settings.spp = 5;
  Material glossy = diffuse(glm::vec3(0));
  glossy.reflectivity = glm::vec3(0.5f);
  glossy.bsdf = PathBsdf::glossy;
  glossy.sigma = 0.5f;
  s.materials = {diffuse({0.2f, 0.4f, 0.6f}), glossy};
  Shape ball;
  ball.center = {0.5f, 0, -1.5f};
  ball.radius = 0.5f;
  ball.material = 1;
  s.shapes = {plane(-2, true, 0), ball};
  SceneBuffers b = compile_scene(s, s.settings);
  RenderConfig config = test::config_for(s, GetParam().integrator, /*aovs=*/true);
  auto whole = app::make_renderer(b, config, {GetParam().device, true, false});
  auto split = app::make_renderer(b, config, {GetParam().device, true, false});
  whole->render_samples(5);
  split->render_samples(2);
  split->render_samples(3);
  Film w = whole->film(), p = split->film();
  ASSERT_EQ(w.aov_sums.size(), size_t(12 * 8 * AOV_FILM_STRIDE));
  size_t differing = 0;
  for (size_t i = 0; i < w.aov_sums.size(); ++i)
    if (w.aov_sums[i] != p.aov_sums[i]) ++differing;
  EXPECT_EQ(differing, 0u);
  EXPECT_EQ(whole->stats().validation_messages + split->stats().validation_messages, 0u);
}

INSTANTIATE_TEST_SUITE_P(DevicesAndIntegrators, AovTest,
                         ::testing::Values(AovCase{"lavapipe", Integrator::whitted},
                                           AovCase{"lavapipe", Integrator::path},
                                           AovCase{"cpu", Integrator::whitted},
                                           AovCase{"cpu", Integrator::path}),
                         case_name);
