// path_analytic_test.cpp — the path tracer against values known in closed
// form, on lavapipe and on the CPU reference:
//  - furnace: a white Lambertian sphere in a uniform white environment has
//    radiance 1 (every ray leaving a convex object escapes);
//  - pbrt-v4's analytic scene: inside a unit sphere with Kd = 0.5 and a point
//    light of intensity pi at its centre, radiance is 1 (direct 0.5, and the
//    interreflections sum the geometric series 0.5 / (1 - 0.5));
//  - an emissive quad seen directly has its radiance; with NEE and MIS the
//    emission of the box's light comes out the same as without NEE (in expectation).
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// With `nee` or `rr` false, that switch off (--no-nee, --no-rr).
Image render(const Scene& scene, const std::string& device, bool nee = true, bool rr = true) {
  RenderConfig config = test::config_for(scene, Integrator::path);
  config.settings.nee = nee;
  config.settings.rr = rr;
  return test::render_finite(scene, config, device, scene.settings.spp).image();
}

double mean_red(const Image& image) {
  double sum = 0;
  for (const glm::vec4& p : image.pixels) sum += p.x;
  return sum / double(image.pixels.size());
}

Scene sphere_scene(float kd) {
  Scene s;
  s.camera.fov_y_degrees = 20;
  s.settings.integrator = Integrator::path;
  s.settings.width = s.settings.height = 8;
  s.settings.max_depth = 16;
  Material white;
  white.diffuse = glm::vec3(kd);
  s.materials = {white};
  Shape ball;
  ball.center = {0, 0, 0};
  ball.radius = 1;
  ball.material = 0;
  s.shapes = {ball};
  return s;
}

class PathAnalytic : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(PathAnalytic, FurnaceWhiteSphereInWhiteEnvironmentIsOne) {
  Scene s = sphere_scene(1.0f);
  s.camera.position = {0, 0, 4};
  s.background.color = glm::vec3(1);
  s.settings.spp = 4;
  // by BSDF sampling alone every path is worth exactly 1
  for (const glm::vec4& p : render(s, GetParam(), /*nee=*/false).pixels) EXPECT_NEAR(p.x, 1.0f, 1e-5f);
  // with the environment sampled by NEE and MIS, 1 in expectation
  s.settings.spp = 256;
  Image image = render(s, GetParam());
  EXPECT_NEAR(mean_red(image), 1.0, 0.005);
  for (const glm::vec4& p : image.pixels) EXPECT_NEAR(p.x, 1.0f, 0.05f);
}

TEST_P(PathAnalytic, SkyLightWithAndWithoutNeeAgree) {
  // a diffuse floor under a gradient sky, bright at the zenith: the sky
  // sampled by its distribution (NEE + MIS) and by BSDF sampling alone
  Scene s = sphere_scene(0.7f);
  s.camera.position = {0, 2, 4};
  s.camera.forward = glm::normalize(glm::vec3(0, -0.5f, -1));
  s.background.type = BackgroundType::gradient;
  s.background.top = {3, 3, 3};
  s.background.bottom = {0, 0, 0};
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = {-4, -1, -4};
  floor.edge_u = {0, 0, 8};
  floor.edge_v = {8, 0, 0};
  floor.material = 0;
  s.shapes.push_back(floor);
  s.settings.width = 16;
  s.settings.height = 12;
  s.settings.spp = 256;
  s.settings.max_depth = 3;
  double with_nee = mean_red(render(s, GetParam()));
  double without = mean_red(render(s, GetParam(), /*nee=*/false));
  EXPECT_GT(with_nee, 0.3);
  EXPECT_NEAR(with_nee, without, 0.02 * with_nee);
}

TEST_P(PathAnalytic, InsideADiffuseSphereWithAPointLightRadianceIsOne) {
  Scene s = sphere_scene(0.5f);
  s.camera.position = {0, 0, 0.5f};
  s.camera.forward = {0, 0, -1};
  s.lights = {{.position = {0, 0, 0}, .intensity = glm::vec3(float(M_PI))}};
  s.settings.spp = 256;
  // Russian roulette off: depth 16 truncates the series at 1 - 0.5^15: 3e-5 low
  double mean = mean_red(render(s, GetParam(), /*nee=*/true, /*rr=*/false));
  EXPECT_NEAR(mean, 1.0, 0.01);
  // Russian roulette keeps it unbiased
  EXPECT_NEAR(mean_red(render(s, GetParam())), 1.0, 0.015);
}

TEST_P(PathAnalytic, EmissionSeenDirectlyAndThroughNeeAgree) {
  // a diffuse floor under an emissive quad: NEE + MIS, and BSDF sampling alone,
  // estimate the same image
  Scene s;
  s.camera.position = {0, 1.5f, 2.5f};
  s.camera.forward = glm::normalize(glm::vec3(0, -0.6f, -1));
  s.settings.integrator = Integrator::path;
  s.settings.width = 16;
  s.settings.height = 12;
  s.settings.spp = 256;
  s.settings.max_depth = 2;
  Material grey;
  grey.diffuse = glm::vec3(0.5f);
  Material lamp;
  lamp.diffuse = glm::vec3(0);
  lamp.emission = glm::vec3(4);
  s.materials = {grey, lamp};
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = {-2, 0, -2};
  floor.edge_u = {0, 0, 4};
  floor.edge_v = {4, 0, 0};
  floor.material = 0;
  Shape light;
  light.type = ShapeType::quad;
  light.corner = {-0.5f, 1, -0.5f};
  light.edge_u = {1, 0, 0};
  light.edge_v = {0, 0, 1}; // normal -y: facing the floor
  light.material = 1;
  s.shapes = {floor, light};
  double with_nee = mean_red(render(s, GetParam()));
  double without = mean_red(render(s, GetParam(), /*nee=*/false));
  EXPECT_GT(with_nee, 0.05);
  EXPECT_NEAR(with_nee, without, 0.03 * with_nee);
}

INSTANTIATE_TEST_SUITE_P(Devices, PathAnalytic, ::testing::Values("lavapipe", "cpu"));
