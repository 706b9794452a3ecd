// lights_analytic_test.cpp — spot, directional and area lights of `lights`
// in both integrators, on lavapipe and on the CPU reference, against values
// known in closed form. A Lambertian plane y = 0 of albedo (diffuse) 0.5,
// seen at single points (a 3x3 image, a narrow field of view, no
// anti-aliasing: the centre pixel's ray runs along the camera's forward):
//  - under a spot light at height h pointing down, a point at angle θ from
//    the axis (d = h / cos θ) has radiance rho/pi I s(θ) cos θ / d^2 in the
//    path tracer and kd I s(θ) cos θ / d^2 in the Whitted integrator, with
//    s = 1 inside the inner cone, t^exponent in the band, 0 outside;
//  - under a directional light at angle θ: rho/pi E cos θ and kd E cos θ;
//    a sphere between the light and a point shadows it, to infinity;
//  - under a disk light of radiance L and radius r at height h facing down,
//    the point below receives E = pi L r^2 / (h^2 + r^2): the path tracer's
//    mean is rho/pi E.
// The path tracer runs at max_depth 2 over a black background: the camera
// hit's next-event estimate is all that arrives, so delta lights give the
// value exactly at one sample.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

constexpr float kd = 0.5f;

/// The plane y = 0 and a camera above it whose centre pixel looks at `target`.
Scene plane_scene(Integrator integrator, glm::vec3 target) {
  glm::vec3 eye = target + glm::vec3(0, 3, 2);
  Scene s = test::camera_scene(3, eye, glm::normalize(target - eye), 1);
  s.settings.integrator = integrator;
  s.settings.aa = AaMode::none;
  s.settings.max_depth = 2;
  s.ambient_light = glm::vec3(0);
  s.background.color = glm::vec3(0);
  Material m;
  m.diffuse = glm::vec3(kd);
  m.specular = glm::vec3(0);
  s.materials = {m};
  Shape plane;
  plane.type = ShapeType::quad;
  plane.corner = {-20, 0, -20};
  plane.edge_u = {0, 0, 40};
  plane.edge_v = {40, 0, 0};
  plane.material = 0;
  s.shapes = {plane};
  return s;
}

Image render(const Scene& scene, const std::string& device, uint32_t spp = 1) {
  return test::render_finite(scene, test::config_for(scene, scene.settings.integrator), device, spp)
      .image();
}

float centre_red(const Scene& scene, const std::string& device) {
  return render(scene, device).at(1, 1).x;
}

/// The diffuse reflectance each integrator applies to irradiance.
float brdf_factor(Integrator integrator) { return test::diffuse_factor(integrator, kd); }

struct LightCase {
  std::string device;
  Integrator integrator;
};

class LightsAnalytic : public ::testing::TestWithParam<LightCase> {};

} // namespace

TEST_P(LightsAnalytic, SpotLightInsideTheBandAndOutsideItsCone) {
  const LightCase& c = GetParam();
  const float h = 2, intensity = 8;
  const float inner = glm::radians(20.0f), outer = glm::radians(40.0f), exponent = 3;
  Light spot;
  spot.type = LightType::spot;
  spot.position = {0, h, 0};
  spot.direction = {0, -1, 0};
  spot.intensity = glm::vec3(intensity);
  spot.cos_inner = std::cos(inner);
  spot.cos_outer = std::cos(outer);
  spot.spot_exponent = exponent;
  for (float degrees : {0.0f, 12.0f, 25.0f, 33.0f, 45.0f, 60.0f}) {
    SCOPED_TRACE(degrees);
    float theta = glm::radians(degrees);
    Scene s = plane_scene(c.integrator, {h * std::tan(theta), 0, 0});
    s.lights = {spot};
    float cos_theta = std::cos(theta), d = h / cos_theta;
    float t = std::clamp((cos_theta - spot.cos_outer) / (spot.cos_inner - spot.cos_outer), 0.0f, 1.0f);
    float falloff = std::pow(t, exponent);
    float expected = brdf_factor(c.integrator) * intensity * falloff * cos_theta / (d * d);
    float got = centre_red(s, c.device);
    EXPECT_NEAR(got, expected, 2e-4f * intensity);
    if (theta <= inner) {
      EXPECT_GT(got, 0.1f) << "inside the inner cone: full intensity";
    }
    if (theta >= outer) {
      EXPECT_EQ(got, 0.0f) << "outside the outer cone: dark";
    }
  }
}

TEST_P(LightsAnalytic, DirectionalLightAtAnAngleLightsWithCosine) {
  const LightCase& c = GetParam();
  const float irradiance = 3;
  for (float degrees : {0.0f, 30.0f, 60.0f}) {
    SCOPED_TRACE(degrees);
    float theta = glm::radians(degrees);
    Scene s = plane_scene(c.integrator, {0.5f, 0, -0.25f});
    Light sun;
    sun.type = LightType::directional;
    sun.direction = -glm::vec3(std::sin(theta), std::cos(theta), 0);
    sun.intensity = glm::vec3(irradiance);
    s.lights = {sun};
    EXPECT_NEAR(centre_red(s, c.device), brdf_factor(c.integrator) * irradiance * std::cos(theta),
                1e-5f);
  }
  // from below the plane: unlit
  Scene s = plane_scene(c.integrator, {0, 0, 0});
  Light sun;
  sun.type = LightType::directional;
  sun.direction = {0, 1, 0};
  sun.intensity = glm::vec3(irradiance);
  s.lights = {sun};
  EXPECT_EQ(centre_red(s, c.device), 0.0f);
}

TEST_P(LightsAnalytic, DirectionalLightCastsShadows) {
  // a sphere far along the light's reverse direction from the target point
  // (its shadow ray runs to infinity); a point beside the shadow stays lit
  const LightCase& c = GetParam();
  const float theta = glm::radians(40.0f), irradiance = 2;
  glm::vec3 towards_light(std::sin(theta), std::cos(theta), 0);
  for (bool shadowed : {true, false}) {
    SCOPED_TRACE(shadowed);
    glm::vec3 target = shadowed ? glm::vec3(0) : glm::vec3(0, 0, 2);
    Scene s = plane_scene(c.integrator, target);
    Material black;
    black.diffuse = glm::vec3(0);
    s.materials.push_back(black);
    Shape ball;
    ball.center = 6.0f * towards_light;
    ball.radius = 0.5f;
    ball.material = 1;
    s.shapes.push_back(ball);
    Light sun;
    sun.type = LightType::directional;
    sun.direction = -towards_light;
    sun.intensity = glm::vec3(irradiance);
    s.lights = {sun};
    float lit = brdf_factor(c.integrator) * irradiance * std::cos(theta);
    EXPECT_NEAR(centre_red(s, c.device), shadowed ? 0.0f : lit, 1e-5f);
  }
}

TEST_P(LightsAnalytic, DiskLightIrradianceBelowItsCentre) {
  // E = pi L r^2 / (h^2 + r^2) below a disk of radiance L facing the point;
  // the Whitted integrator averages its soft-shadow samples, the path tracer
  // its NEE samples: a mean over many pixels and samples
  const LightCase& c = GetParam();
  const float h = 1.5f, r = 0.75f, radiance = 4;
  Scene s = plane_scene(c.integrator, {0, 0, 0});
  s.camera.fov_y_degrees = 0.5f;
  s.settings.width = s.settings.height = 8;
  s.settings.aa = AaMode::jitter;
  s.settings.spp = 64;
  s.settings.light_samples = 4;
  Light disk;
  disk.type = LightType::disk;
  disk.position = {0, h, 0};
  disk.normal = {0, -1, 0};
  disk.radius = r;
  disk.intensity = glm::vec3(radiance);
  s.lights = {disk};
  Image image = render(s, c.device, 64);
  double mean = 0;
  for (const glm::vec4& p : image.pixels) mean += p.x;
  mean /= double(image.pixels.size());
  float irradiance = float(M_PI) * radiance * r * r / (h * h + r * r);
  EXPECT_NEAR(mean, brdf_factor(c.integrator) * irradiance, 0.01 * brdf_factor(c.integrator) * irradiance);
}

INSTANTIATE_TEST_SUITE_P(
    Devices, LightsAnalytic,
    ::testing::Values(LightCase{"lavapipe", Integrator::path}, LightCase{"cpu", Integrator::path},
                      LightCase{"lavapipe", Integrator::whitted}, LightCase{"cpu", Integrator::whitted}),
    [](const ::testing::TestParamInfo<LightCase>& param_info) {
      return param_info.param.device + "_" + integrator_name(param_info.param.integrator);
    });
