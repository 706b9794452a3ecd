// whitted_emitters_test.cpp — the Whitted integrator samples emissive
// surfaces as area lights (shaders/lib/whitted_emitters.glsl, its twin
// host/cpu/whitted_emitters.cpp), on lavapipe and on the CPU reference,
// against closed forms. A Lambertian plane y = 0 of diffuse kd, seen at single
// points (a 3x3 image, a narrow field of view, no anti-aliasing), ambient 0,
// black background, max_depth 1; the Whitted convention is Lo = kd E (the
// diffuse term kd I cos θ / d² of a point light, with no 1/π):
//  - an emissive sphere of radiance L and radius R, its centre at distance d
//    and angle θ from the normal, wholly above the horizon: E = π L (R/d)² cos θ
//    (the irradiance of a uniform sphere equals a point source of intensity
//    π R² L at its centre);
//  - an emissive disk of radius r at height h, facing down, over the point
//    below its centre: E = π L r² / (h² + r²);
//  - an emissive spheroid (a sphere scaled (a, c, a), sampled by area) at
//    height d over the point below its centre: the cone tangent to it from
//    there has sin² of its half-angle a² / (d² - c² + a²), so
//    E = π L a² / (d² - c² + a²);
//  - an opaque sphere that hides the whole emitter from the point: 0.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

constexpr float kd = 0.5f, radiance = 10;

/// The plane y = 0 and a camera above it whose centre pixel looks at `target`;
/// materials: 0 the plane, 1 an emitter of `radiance`, 2 black.
Scene plane_scene(glm::vec3 target) {
  glm::vec3 eye = target + glm::vec3(0, 3, 2);
  Scene s = test::camera_scene(3, eye, glm::normalize(target - eye), 1);
  s.settings.integrator = Integrator::whitted;
  s.settings.aa = AaMode::none;
  s.settings.max_depth = 1;
  s.settings.light_samples = 64; // stratified emitter samples per shading point
  s.ambient_light = glm::vec3(0);
  s.background.color = glm::vec3(0);
  Material plane_material, lamp, black;
  plane_material.diffuse = glm::vec3(kd);
  plane_material.specular = glm::vec3(0);
  lamp.diffuse = black.diffuse = glm::vec3(0);
  lamp.specular = black.specular = glm::vec3(0);
  lamp.emission = glm::vec3(radiance);
  s.materials = {plane_material, lamp, black};
  Shape plane;
  plane.type = ShapeType::quad;
  plane.corner = {-20, 0, -20};
  plane.edge_u = {0, 0, 40};
  plane.edge_v = {40, 0, 0};
  plane.material = 0;
  s.shapes = {plane};
  return s;
}

Shape sphere(glm::vec3 centre, float r, int32_t material) {
  Shape s;
  s.type = ShapeType::sphere;
  s.center = centre;
  s.radius = r;
  s.material = material;
  return s;
}

float centre_red(const Scene& scene, const std::string& device, uint32_t spp) {
  Image image = test::render_finite(scene, test::config_for(scene, Integrator::whitted), device, spp).image();
  return image.at(1, 1).x;
}

class WhittedEmitters : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(WhittedEmitters, EmissiveSphereLightsThePlaneAsAPointSourceOfItsPower) {
  const glm::vec3 centre(0, 2, 0);
  const float r = 0.5f;
  for (float x : {0.0f, 1.0f, -1.5f}) {
    SCOPED_TRACE(x);
    Scene s = plane_scene({x, 0, 0});
    s.shapes.push_back(sphere(centre, r, 1));
    glm::vec3 to = centre - glm::vec3(x, 0, 0);
    float d = glm::length(to);
    float expected = kd * float(M_PI) * radiance * (r * r) / (d * d) * (to.y / d);
    float got = centre_red(s, GetParam(), 16);
    std::printf("sphere emitter, x = %.1f: %.6f, closed form %.6f (%+.4f%%)\n", x, got, expected,
                100 * (got / expected - 1));
    EXPECT_NEAR(got, expected, 2e-3f * expected);
  }
}

TEST_P(WhittedEmitters, EmissiveDiskFacingDownLightsThePointBelow) {
  const float h = 1.5f, r = 0.6f;
  Scene s = plane_scene({0, 0, 0});
  Shape disk;
  disk.type = ShapeType::disk;
  disk.radius = r;
  disk.material = 1;
  disk.transform = glm::rotate(glm::translate(glm::mat4(1), {0, h, 0}), float(M_PI), {1, 0, 0});
  s.shapes.push_back(disk);
  float expected = kd * float(M_PI) * radiance * r * r / (h * h + r * r);
  float got = centre_red(s, GetParam(), 16);
  std::printf("disk emitter: %.6f, closed form %.6f (%+.4f%%)\n", got, expected, 100 * (got / expected - 1));
  EXPECT_NEAR(got, expected, 5e-3f * expected);

  // facing up, away from the plane: emission is one-sided, the plane stays dark
  s.shapes.back().transform = glm::translate(glm::mat4(1), {0, h, 0});
  EXPECT_EQ(centre_red(s, GetParam(), 1), 0.0f);
}

TEST_P(WhittedEmitters, EmissiveSpheroidLightsThePointBelowAsItsTangentCone) {
  const float a = 0.4f, c = 0.8f, d = 2;
  Scene s = plane_scene({0, 0, 0});
  Shape spheroid = sphere({0, 0, 0}, 1, 1);
  spheroid.transform = glm::scale(glm::translate(glm::mat4(1), {0, d, 0}), {a, c, a});
  s.shapes.push_back(spheroid);
  float expected = kd * float(M_PI) * radiance * a * a / (d * d - c * c + a * a);
  float got = centre_red(s, GetParam(), 64);
  std::printf("spheroid emitter: %.6f, closed form %.6f (%+.4f%%)\n", got, expected,
              100 * (got / expected - 1));
  // sampled by area, half the samples fall on its far side: 1.5% is 3 sigma
  // of 64 x 64 stratified samples (+0.06% at 4096 spp)
  EXPECT_NEAR(got, expected, 1.5e-2f * expected);
}

TEST_P(WhittedEmitters, AnOccluderHidingTheEmitterShadowsIt) {
  // the emitter subtends asin(0.25) = 14.5 degrees from the origin, the
  // blocker at half the height asin(0.3) = 17.5 degrees
  Scene s = plane_scene({0, 0, 0});
  s.shapes.push_back(sphere({0, 2, 0}, 0.5f, 1));
  s.shapes.push_back(sphere({0, 1, 0}, 0.3f, 2));
  EXPECT_EQ(centre_red(s, GetParam(), 4), 0.0f);
}

INSTANTIATE_TEST_SUITE_P(Devices, WhittedEmitters, ::testing::Values("lavapipe", "cpu"));
