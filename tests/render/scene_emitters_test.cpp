// scene_emitters_test.cpp — the path tracer's emitters table: every kind of
// light in `lights` gets an entry, picked in proportion to its power; a spot
// light's power is its falloff integrated over the sphere, a directional
// light's its irradiance over the disk of the scene's bounding sphere
// (pbrt-v4 DistantLight::Phi). The Whitted integrator's table holds the
// emissive surfaces alone.
#include <cmath>
#include <tuple>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "core/error.h"
#include "render/scene_buffers.h"
#include "render/scene_emitters.h"

using namespace vkray;

namespace {

Light spot_light(float inner_degrees, float outer_degrees, float exponent) {
  Light l;
  l.type = LightType::spot;
  l.intensity = glm::vec3(1);
  l.cos_inner = std::cos(glm::radians(inner_degrees));
  l.cos_outer = std::cos(glm::radians(outer_degrees));
  l.spot_exponent = exponent;
  return l;
}

/// 2 pi x the integral over cos θ in [-1, 1] of the falloff, by the midpoint rule.
double numeric_spot_power(const Light& l) {
  const int n = 200000;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    double c = -1 + (i + 0.5) * 2.0 / n;
    double s = c >= l.cos_inner ? 1
               : c <= l.cos_outer
                   ? 0
                   : std::pow((c - l.cos_outer) / (l.cos_inner - l.cos_outer), l.spot_exponent);
    sum += s * 2.0 / n;
  }
  return 2 * M_PI * sum;
}

} // namespace

TEST(SceneEmitters, SpotPowerIsItsFalloffIntegrated) {
  for (auto [inner, outer, exponent] :
       {std::tuple{20.0f, 40.0f, 2.0f}, std::tuple{0.0f, 60.0f, 4.0f}, std::tuple{30.0f, 30.0f, 2.0f},
        std::tuple{10.0f, 90.0f, 1.0f}}) {
    SCOPED_TRACE(testing::Message() << inner << " " << outer << " " << exponent);
    Light l = spot_light(inner, outer, exponent);
    EXPECT_NEAR(light_power(l, 1), numeric_spot_power(l), 1e-4);
  }
  Light point;
  EXPECT_NEAR(light_power(point, 1), 4 * M_PI, 1e-5);
}

TEST(SceneEmitters, EveryLightTypeGetsAnEntryByPower) {
  Scene s;
  s.settings.integrator = Integrator::path;
  Shape ball; // bounds [-1, 1]^3: bounding-sphere radius sqrt(3)
  ball.radius = 1;
  s.materials = {Material{}};
  ball.material = 0;
  s.shapes = {ball};
  Light point;
  point.intensity = glm::vec3(1);
  Light sphere = point;
  sphere.type = LightType::sphere;
  sphere.radius = 0.5f;
  Light quad = point;
  quad.type = LightType::quad;
  quad.edge_u = {2, 0, 0};
  quad.edge_v = {0, 0, 1};
  Light disk = point;
  disk.type = LightType::disk;
  disk.radius = 1;
  Light sun = point;
  sun.type = LightType::directional;
  sun.intensity = glm::vec3(2);
  s.lights = {point, sphere, quad, disk, spot_light(20, 40, 2), sun};
  SceneBuffers b = compile_scene(s, s.settings);
  ASSERT_EQ(b.emitters.size(), s.lights.size());
  const float pi = float(M_PI);
  float r = std::sqrt(3.0f);
  std::vector<float> power = {4 * pi, 4 * pi, 2 * pi * 2, 2 * pi * pi, light_power(s.lights[4], r),
                              pi * r * r * 2};
  float total = 0;
  for (float p : power) total += p;
  for (size_t i = 0; i < power.size(); ++i) {
    EXPECT_EQ(b.emitters[i].type, EMITTER_LIGHT);
    EXPECT_EQ(b.emitters[i].index, uint32_t(i));
    EXPECT_NEAR(b.emitters[i].probability, power[i] / total, 1e-4f) << i;
  }
  EXPECT_EQ(b.emitters.back().cdf, 1.0f);
  EXPECT_EQ(b.globals.emitter_count, uint32_t(s.lights.size()));
}

TEST(SceneEmitters, WhittedTableHoldsTheEmissiveSurfacesAlone) {
  // the Whitted integrator shades with `lights` itself: its table has no
  // EMITTER_LIGHT, and a scene without emissive surfaces has no table at all
  Scene s;
  s.settings.integrator = Integrator::whitted;
  Material plain, lamp;
  lamp.emission = glm::vec3(2);
  s.materials = {plain, lamp};
  Shape ball;
  ball.material = 0;
  s.shapes = {ball};
  Light point;
  point.intensity = glm::vec3(1);
  s.lights = {point, point};
  SceneBuffers none = compile_scene(s, s.settings);
  EXPECT_TRUE(none.emitters.empty());
  EXPECT_EQ(none.globals.emitter_count, 0u);
  for (uint32_t e : none.instance_emitters) EXPECT_EQ(e, EMITTER_NONE);

  Shape glowing = ball;
  glowing.material = 1;
  glowing.center = {3, 0, 0};
  glowing.radius = 0.5f;
  s.shapes = {ball, glowing};
  SceneBuffers b = compile_scene(s, s.settings);
  ASSERT_EQ(b.emitters.size(), 1u);
  EXPECT_EQ(b.emitters[0].type, EMITTER_SHAPE);
  EXPECT_EQ(b.emitters[0].by_area, 0u); // a sphere: sampled by its cone
  EXPECT_EQ(b.emitters[0].probability, 1.0f);
  EXPECT_NEAR(b.emitters[0].area, 4 * M_PI * 0.25, 1e-5);
  EXPECT_EQ(b.globals.emitter_count, 1u);
}

TEST(SceneEmitters, AnEllipsoidIsSampledByAreaWithItsWorldArea) {
  // a sphere of radius 0.5 scaled (1, 2, 1): the prolate spheroid of
  // semi-axes a = 0.5, c = 1, area 2 pi a^2 (1 + c / (a e) asin e), e^2 = 1 - a^2 / c^2
  for (Integrator integrator : {Integrator::whitted, Integrator::path}) {
    SCOPED_TRACE(int(integrator));
    Scene s;
    s.settings.integrator = integrator;
    Material lamp;
    lamp.emission = glm::vec3(2);
    s.materials = {lamp};
    Shape ellipsoid;
    ellipsoid.material = 0;
    ellipsoid.radius = 0.5f;
    ellipsoid.transform = glm::scale(glm::translate(glm::mat4(1), {-3, 0, 0}), {1, 2, 1});
    s.shapes = {ellipsoid};
    SceneBuffers b = compile_scene(s, s.settings);
    ASSERT_EQ(b.emitters.size(), 1u);
    const double a = 0.5, c = 1, e = std::sqrt(1 - a * a / (c * c));
    const double area = 2 * M_PI * a * a * (1 + c / (a * e) * std::asin(e));
    EXPECT_EQ(b.emitters[0].type, EMITTER_SHAPE);
    EXPECT_EQ(b.emitters[0].by_area, 1u);
    EXPECT_NEAR(b.emitters[0].area, area, 1e-4 * area);
    EXPECT_EQ(b.emitters[0].probability, 1.0f);
  }
}
