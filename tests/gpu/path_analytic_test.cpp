// path_analytic_test.cpp — the path tracer against values known in closed
// form, on lavapipe and on the CPU reference:
//  - furnace: a white Lambertian sphere in a uniform white environment has
//    radiance 1 (every ray leaving a convex object escapes);
//  - pbrt-v4's analytic scene: inside a unit sphere with Kd = 0.5 and a point
//    light of intensity pi at its centre, radiance is 1 (direct 0.5, and the
//    interreflections sum the geometric series 0.5 / (1 - 0.5));
//  - an emissive quad seen directly has its radiance; with NEE and MIS the
//    emission of the box's light comes out the same as without NEE (in expectation);
//  - an emissive spheroid (a sphere scaled (a, c, a), sampled by area) at
//    height d over a Lambertian point: E = π L a² / (d² - c² + a²) (the cone
//    tangent to it has sin² of its half-angle a² / (d² - c² + a²)), with NEE
//    and MIS and with BSDF sampling alone.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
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

TEST_P(PathAnalytic, EmissiveSpheroidLightsThePointBelowAsItsTangentCone) {
  const float a = 0.4f, c = 0.8f, d = 2, kd = 0.5f, radiance = 10;
  Scene s = test::camera_scene(3, {0, 3, 2}, glm::normalize(glm::vec3(0, -3, -2)), 1);
  s.settings.integrator = Integrator::path;
  s.settings.aa = AaMode::none;
  s.settings.max_depth = 2; // the camera's hit and one bounce: direct light only
  s.background.color = glm::vec3(0);
  Material floor_material, lamp;
  floor_material.diffuse = glm::vec3(kd);
  lamp.diffuse = glm::vec3(0);
  lamp.emission = glm::vec3(radiance);
  s.materials = {floor_material, lamp};
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = {-20, 0, -20};
  floor.edge_u = {0, 0, 40};
  floor.edge_v = {40, 0, 0};
  floor.material = 0;
  Shape spheroid;
  spheroid.radius = 1;
  spheroid.material = 1;
  spheroid.transform = glm::scale(glm::translate(glm::mat4(1), {0, d, 0}), {a, c, a});
  s.shapes = {floor, spheroid};
  const float expected = kd / float(M_PI) * float(M_PI) * radiance * a * a / (d * d - c * c + a * a);
  // one point, so many samples: an area sample's relative deviation is 2.1
  // (half fall on the far side), a BSDF ray's 4.6 (4.5% of them hit it);
  // the bounds are 3 sigma
  s.settings.spp = 65536;
  float with_nee = render(s, GetParam()).at(1, 1).x;
  s.settings.spp = 131072;
  float without = render(s, GetParam(), /*nee=*/false).at(1, 1).x;
  std::printf("spheroid emitter: NEE + MIS %.6f, BSDF sampling %.6f, closed form %.6f\n", with_nee,
              without, expected);
  EXPECT_NEAR(with_nee, expected, 0.025f * expected);
  EXPECT_NEAR(without, expected, 0.04f * expected);
}

INSTANTIATE_TEST_SUITE_P(Devices, PathAnalytic, ::testing::Values("lavapipe", "cpu"));
