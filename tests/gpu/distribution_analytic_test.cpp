// distribution_analytic_test.cpp — the distribution effects of the Whitted
// integrator (Cook, Porter and Carpenter 1984) against values known in
// closed form, on lavapipe and on the CPU reference:
//  - a shutter over a static scene renders the still image, bit for bit;
//  - a thin lens of zero aperture (and --no-dof) renders the pinhole image;
//  - a disk light's soft-shadow estimate converges to its irradiance
//    pi L R^2 / (h^2 + R^2) on the axis; without soft shadows it is the
//    point at its centre; a sphere light without them is a point light;
//  - grid anti-aliasing over an edge through a pixel centre gives exact coverage;
//  - a glossy mirror at normal incidence before a constant background is the mirror.
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

Image render(const Scene& scene, const std::string& device) {
  return test::render_scene(scene, test::config_for(scene, Integrator::whitted), device,
                            scene.settings.spp)
      .image();
}

void expect_identical(const Image& a, const Image& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  size_t differing = 0;
  for (uint32_t y = 0; y < a.height; ++y)
    for (uint32_t x = 0; x < a.width; ++x)
      if (a.at(x, y) != b.at(x, y)) ++differing;
  EXPECT_EQ(differing, 0u);
}

/// Spheres on a floor under a point light, a 32x24 image at 4 spp.
Scene small_scene() {
  Scene s;
  s.camera.position = {0, 1.5f, 5};
  s.camera.forward = glm::normalize(glm::vec3(0, -0.3f, -1));
  s.settings.width = 32;
  s.settings.height = 24;
  s.settings.spp = 4;
  s.background.color = {0.2f, 0.3f, 0.5f};
  Material red;
  red.diffuse = {0.8f, 0.2f, 0.1f};
  red.specular = glm::vec3(0.5f);
  Material grey;
  grey.diffuse = glm::vec3(0.6f);
  grey.reflectivity = glm::vec3(0.3f);
  s.materials = {red, grey};
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = {-5, 0, -5};
  floor.edge_u = {0, 0, 10};
  floor.edge_v = {10, 0, 0};
  floor.material = 1;
  Shape ball;
  ball.center = {0, 0.7f, 0};
  ball.radius = 0.7f;
  ball.material = 0;
  s.shapes = {floor, ball};
  s.lights = {{.position = {2, 4, 3}, .intensity = glm::vec3(20)}};
  return s;
}

/// A diffuse floor seen straight down by a 3x3 image whose centre pixel sees the
/// origin, under a disk light of radius 1 at height 2 facing down.
Scene disk_light_scene() {
  Scene s;
  s.camera.position = {0, 1, 0};
  s.camera.forward = {0, -1, 0};
  s.camera.up = {0, 0, -1};
  s.camera.fov_y_degrees = 1;
  s.settings.width = s.settings.height = 3;
  s.ambient_light = glm::vec3(0);
  Material white;
  white.diffuse = glm::vec3(0.5f);
  s.materials = {white};
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = {-5, 0, -5};
  floor.edge_u = {0, 0, 10};
  floor.edge_v = {10, 0, 0};
  floor.material = 0;
  s.shapes = {floor};
  Light disk;
  disk.type = LightType::disk;
  disk.position = {0, 2, 0};
  disk.normal = {0, -1, 0};
  disk.radius = 1;
  disk.intensity = glm::vec3(1);
  s.lights = {disk};
  return s;
}

class DistributionAnalytic : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(DistributionAnalytic, ShutterOverAStaticSceneEqualsAStillRender) {
  Scene open_shutter = small_scene();
  open_shutter.settings.shutter_open = 0;
  open_shutter.settings.shutter_close = 1;
  Scene still = small_scene();
  still.settings.shutter_close = 0;
  expect_identical(render(open_shutter, GetParam()), render(still, GetParam()));
}

TEST_P(DistributionAnalytic, ZeroApertureEqualsThePinhole) {
  Scene pinhole = small_scene();
  Scene lens = small_scene();
  lens.camera.aperture_radius = 0;
  lens.camera.focus_distance = 3;
  Image reference = render(pinhole, GetParam());
  expect_identical(render(lens, GetParam()), reference);
  // --no-dof renders the pinhole whatever the aperture
  lens.camera.aperture_radius = 0.3f;
  lens.settings.depth_of_field = false;
  expect_identical(render(lens, GetParam()), reference);
  // and a real aperture does blur
  lens.settings.depth_of_field = true;
  Image blurred = render(lens, GetParam());
  size_t differing = 0;
  for (uint32_t y = 0; y < blurred.height; ++y)
    for (uint32_t x = 0; x < blurred.width; ++x)
      if (glm::length(blurred.at(x, y) - reference.at(x, y)) > 1e-3f) ++differing;
  EXPECT_GT(differing, blurred.width * blurred.height / 10);
}

TEST_P(DistributionAnalytic, DiskLightConvergesToItsIrradiance) {
  // kd (n.l) L A |cos_l| / d^2 averaged over the disk: kd pi L R^2 / (h^2 + R^2)
  Scene s = disk_light_scene();
  s.settings.spp = 4;
  s.settings.light_samples = 256;
  float expected = 0.5f * float(M_PI) * 1 / (4 + 1);
  glm::vec4 c = render(s, GetParam()).at(1, 1);
  EXPECT_NEAR(c.x, expected, 2e-3f * expected);
  // without soft shadows the disk is a point at its centre: kd L (pi R^2) / h^2
  s.settings.light_samples = 0;
  s.settings.spp = 1;
  EXPECT_NEAR(render(s, GetParam()).at(1, 1).x, 0.5f * float(M_PI) / 4, 1e-5f);
}

TEST_P(DistributionAnalytic, SphereLightWithoutSoftShadowsIsAPointLight) {
  Scene point = small_scene();
  Scene sphere = small_scene();
  sphere.lights[0].type = LightType::sphere;
  sphere.lights[0].radius = 0.5f;
  sphere.settings.light_samples = 0;
  expect_identical(render(sphere, GetParam()), render(point, GetParam()));
}

TEST_P(DistributionAnalytic, GridAntiAliasingCoversAnEdgeExactly) {
  // an ambient-white plane covering x >= 0 at z = -5: its edge runs through
  // the centres of the middle column of a 3x3 image
  Scene s;
  s.camera.fov_y_degrees = 30;
  s.settings.width = s.settings.height = 3;
  s.settings.spp = 16;
  s.settings.aa = AaMode::grid;
  Material white;
  white.ambient = glm::vec3(1);
  white.diffuse = glm::vec3(0);
  s.materials = {white};
  Shape plane;
  plane.type = ShapeType::quad;
  plane.corner = {0, -10, -5};
  plane.edge_u = {10, 0, 0};
  plane.edge_v = {0, 20, 0};
  plane.material = 0;
  s.shapes = {plane};
  Image grid = render(s, GetParam());
  EXPECT_NEAR(grid.at(1, 1).x, 0.5f, 1e-6f) << "8 of the 4x4 strata centres lie right of the edge";
  EXPECT_EQ(grid.at(0, 1).x, 0.0f);
  EXPECT_EQ(grid.at(2, 1).x, 1.0f);
  // a tent filter wider than a pixel reaches past the neighbours' centres:
  // the left pixel now sees some white, the right some black
  s.settings.aa = AaMode::jitter;
  s.settings.filter = PixelFilter::tent;
  s.settings.filter_radius = 1.6f;
  s.settings.spp = 64;
  Image tent = render(s, GetParam());
  EXPECT_GT(tent.at(0, 1).x, 0.0f);
  EXPECT_LT(tent.at(2, 1).x, 1.0f);
}

TEST_P(DistributionAnalytic, GlossyMirrorBeforeAConstantBackgroundIsTheMirror) {
  Scene s;
  s.camera.fov_y_degrees = 1;
  s.settings.width = s.settings.height = 3;
  s.settings.glossy_samples = 8;
  s.ambient_light = glm::vec3(0);
  s.background.color = {0.2f, 0.5f, 0.8f};
  Material glossy;
  glossy.diffuse = glm::vec3(0);
  glossy.reflectivity = {0.9f, 0.6f, 0.3f};
  glossy.glossiness = 200;
  s.materials = {glossy};
  Shape quad;
  quad.type = ShapeType::quad;
  quad.corner = {-5, -5, -3};
  quad.edge_u = {10, 0, 0};
  quad.edge_v = {0, 10, 0};
  quad.material = 0;
  s.shapes = {quad};
  glm::vec4 c = render(s, GetParam()).at(1, 1);
  EXPECT_NEAR(c.x, 0.2f * 0.9f, 1e-6f);
  EXPECT_NEAR(c.y, 0.5f * 0.6f, 1e-6f);
  EXPECT_NEAR(c.z, 0.8f * 0.3f, 1e-6f);
}

INSTANTIATE_TEST_SUITE_P(Devices, DistributionAnalytic, ::testing::Values("lavapipe", "cpu"));
