// plane_analytic_test.cpp — the infinite plane (SHAPE_PLANE) in both
// integrators, on lavapipe and on the CPU reference, against values known in
// closed form. A Lambertian plane y = 0 of albedo (diffuse) kd = 0.5, seen at
// single points (a 3x3 image, a narrow field of view, no anti-aliasing: the
// centre pixel's ray runs along the camera's forward):
//  - under a point light of intensity I at height h, a point at distance d
//    from it has radiance rho/pi I cos θ / d^2 in the path tracer and
//    kd I cos θ / d^2 in the Whitted integrator, cos θ = h / d; the scene
//    holds the plane alone, so the TLAS is empty and only the unbounded list
//    is there to hit;
//  - a point 10 km away, seen from 1 unit above the plane along a ray 0.006°
//    below the horizon, far beyond any finite floor, under a directional light
//    of irradiance E at angle θ: rho/pi E cos θ and kd E cos θ; a ray as far
//    above the horizon sees the (black) background;
//  - a plane as an occluder: a vertical plane between a finite floor and a
//    point light puts the floor in shadow, with the BVH and with brute force;
//    moved (a `transform`) behind the light, it does not.
// The path tracer runs at max_depth 2 over a black background: the camera
// hit's next-event estimate is all that arrives, so the delta lights give the
// value exactly at one sample.
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

constexpr float kd = 0.5f;

Shape plane_shape(glm::vec3 point, glm::vec3 normal, int32_t material) {
  Shape plane;
  plane.type = ShapeType::plane;
  plane.point = point;
  plane.normal = normal;
  plane.material = material;
  return plane;
}

/// A camera at `eye` whose centre pixel looks at `target`, over the plane
/// y = 0 (an infinite one: shape 0).
Scene plane_scene(Integrator integrator, glm::vec3 eye, glm::vec3 target) {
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
  s.shapes = {plane_shape({0, 0, 0}, {0, 1, 0}, 0)};
  return s;
}

float centre_red(const Scene& scene, const std::string& device, bool use_bvh = true) {
  RenderConfig config = test::config_for(scene, scene.settings.integrator);
  config.use_bvh = use_bvh;
  return test::render_finite(scene, config, device, 1).image().at(1, 1).x;
}

/// The diffuse reflectance each integrator applies to irradiance.
float brdf_factor(Integrator integrator) { return test::diffuse_factor(integrator, kd); }

struct PlaneCase {
  std::string device;
  Integrator integrator;
};

class PlaneAnalytic : public ::testing::TestWithParam<PlaneCase> {};

} // namespace

TEST_P(PlaneAnalytic, PointLightGivesLambertRadiance) {
  const PlaneCase& c = GetParam();
  const float h = 2, intensity = 10;
  Light light;
  light.type = LightType::point;
  light.position = {0, h, 0};
  light.intensity = glm::vec3(intensity);
  for (glm::vec3 target : {glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(-2, 0, 1.5f), glm::vec3(30, 0, -40)}) {
    SCOPED_TRACE(target.x);
    Scene s = plane_scene(c.integrator, target + glm::vec3(0, 3, 2), target);
    s.lights = {light};
    float d = glm::length(light.position - target), cos_theta = h / d;
    float expected = brdf_factor(c.integrator) * intensity * cos_theta / (d * d);
    for (bool bvh : {true, false}) {
      SCOPED_TRACE(bvh ? "bvh" : "brute force");
      EXPECT_NEAR(centre_red(s, c.device, bvh), expected, 1e-4f * expected);
    }
  }
}

TEST_P(PlaneAnalytic, TheHorizonIsNotCutOff) {
  const PlaneCase& c = GetParam();
  const float irradiance = 3, theta = glm::radians(35.0f), far = 1e4f;
  Light sun;
  sun.type = LightType::directional;
  sun.direction = -glm::vec3(std::sin(theta), std::cos(theta), 0);
  sun.intensity = glm::vec3(irradiance);
  const glm::vec3 eye(0, 1, 0);
  // a sphere and a quad nearby give the TLAS bounds of a few units, which
  // the far ray leaves long before it meets the plane
  Scene below = plane_scene(c.integrator, eye, {0, 0, -far});
  below.lights = {sun};
  Shape ball;
  ball.center = {3, 1, -2};
  ball.radius = 0.5f;
  ball.material = 0;
  Shape tile;
  tile.type = ShapeType::quad;
  tile.corner = {-1, 0.001f, 1};
  tile.edge_u = {2, 0, 0};
  tile.edge_v = {0, 0, 2};
  tile.material = 0;
  below.shapes.push_back(ball);
  below.shapes.push_back(tile);
  float lit = brdf_factor(c.integrator) * irradiance * std::cos(theta);
  for (bool bvh : {true, false}) {
    SCOPED_TRACE(bvh ? "bvh" : "brute force");
    EXPECT_NEAR(centre_red(below, c.device, bvh), lit, 1e-5f) << "the plane 10 km away is hit and lit";
  }
  Scene above = below;
  above.camera.forward = glm::normalize(glm::vec3(0, 1, -far)); // as far above
  EXPECT_EQ(centre_red(above, c.device), 0.0f) << "above the horizon: the background";
}

TEST_P(PlaneAnalytic, APlaneCastsShadows) {
  const PlaneCase& c = GetParam();
  const float intensity = 10;
  Light light;
  light.type = LightType::point;
  light.position = {3, 1, 0};
  light.intensity = glm::vec3(intensity);
  const glm::vec3 target(0);
  Scene s = plane_scene(c.integrator, target + glm::vec3(0, 3, 2), target);
  // the floor a finite quad, the plane the wall x = 1 between it and the light
  Shape floor;
  floor.type = ShapeType::quad;
  floor.corner = {-4, 0, -4};
  floor.edge_u = {0, 0, 8};
  floor.edge_v = {8, 0, 0};
  floor.material = 0;
  s.shapes = {floor, plane_shape({1, 5, 7}, {-2, 0, 0}, 0)};
  s.lights = {light};
  for (bool bvh : {true, false}) {
    SCOPED_TRACE(bvh ? "bvh" : "brute force");
    EXPECT_EQ(centre_red(s, c.device, bvh), 0.0f) << "the wall shadows the floor";
  }
  // the same plane moved past the light (x = 4) by a transform: lit
  s.shapes[1].transform = glm::translate(glm::mat4(1), glm::vec3(3, 0, 0));
  float d = glm::length(light.position - target), cos_theta = light.position.y / d;
  float expected = brdf_factor(c.integrator) * intensity * cos_theta / (d * d);
  EXPECT_NEAR(centre_red(s, c.device), expected, 1e-4f * expected);
}

INSTANTIATE_TEST_SUITE_P(
    Devices, PlaneAnalytic,
    ::testing::Values(PlaneCase{"lavapipe", Integrator::path}, PlaneCase{"cpu", Integrator::path},
                      PlaneCase{"lavapipe", Integrator::whitted}, PlaneCase{"cpu", Integrator::whitted}),
    [](const ::testing::TestParamInfo<PlaneCase>& param_info) {
      return param_info.param.device + "_" + integrator_name(param_info.param.integrator);
    });
