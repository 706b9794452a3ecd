// analytic_test.cpp — a diffuse sphere under one point light: at chosen
// pixels, the radiance a hand calculation gives, on lavapipe and on the CPU
// reference.
//
// Whitted's direct term with no specular and no ambient is
//   L = kd * I * max(0, n.l) / d^2
// (inverse-square attenuation, the format's default). The expected value is
// computed here in double from the camera's definition (docs/scene-format.md):
// a ray through film point (sx, sy) has direction forward + sx right + sy up.
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

constexpr uint32_t size = 65;
const glm::dvec3 light_position(3, 4, 5);
constexpr double intensity = 10, kd = 0.5;
const glm::vec3 background_color(0.1f, 0.2f, 0.3f);

Scene diffuse_sphere_scene() {
  Scene s;
  s.camera.position = {0, 0, 5};
  s.camera.forward = {0, 0, -1};
  s.camera.fov_y_degrees = 30;
  s.background.color = background_color;
  Material m;
  m.diffuse = glm::vec3(float(kd));
  m.ambient = glm::vec3(0);
  s.materials = {m};
  s.lights = {{.position = glm::vec3(light_position), .intensity = glm::vec3(float(intensity))}};
  Shape sphere;
  sphere.center = {0, 0, 0};
  sphere.radius = 1;
  sphere.material = 0;
  s.shapes = {sphere};
  s.settings.width = s.settings.height = size;
  s.settings.spp = 1; // pixel centres
  return s;
}

/// The hand calculation for pixel (x, y); background when the ray misses.
glm::dvec3 expected_radiance(uint32_t x, uint32_t y) {
  double t = std::tan(glm::radians(15.0));
  double sx = 2 * (x + 0.5) / size - 1, sy = 1 - 2 * (y + 0.5) / size;
  glm::dvec3 o(0, 0, 5), d = glm::normalize(glm::dvec3(sx * t, sy * t, -1));
  // |o + t d|^2 = 1
  double b = glm::dot(o, d), c = glm::dot(o, o) - 1, disc = b * b - c;
  if (disc < 0) return glm::dvec3(background_color);
  glm::dvec3 p = o + (-b - std::sqrt(disc)) * d, n = p; // unit sphere: n = p
  glm::dvec3 to_light = light_position - p;
  double dist2 = glm::dot(to_light, to_light);
  double n_dot_l = glm::dot(n, glm::normalize(to_light));
  return glm::dvec3(kd * intensity * std::max(0.0, n_dot_l) / dist2);
}

void check_device(const std::string& device) {
  Scene scene = diffuse_sphere_scene();
  test::Rendered rendered =
      test::render_scene(scene, test::config_for(scene, Integrator::whitted), device, 1);
  Image image = rendered.image();

  // the centre, lit points towards the light, the terminator's dark side, a miss
  const glm::uvec2 pixels[] = {{32, 32}, {40, 25}, {45, 20}, {36, 30}, {20, 44}, {28, 36}, {16, 48}, {2, 2}};
  for (glm::uvec2 p : pixels) {
    glm::dvec3 expected = expected_radiance(p.x, p.y);
    glm::vec3 got = image.at(p.x, p.y);
    for (int ch = 0; ch < 3; ++ch)
      EXPECT_NEAR(got[ch], expected[ch], 1e-5 + 1e-4 * expected[ch])
          << device << " pixel (" << p.x << "," << p.y << ") channel " << ch;
  }
  // the centre pixel's value, worked by hand: p = (0,0,1), l = (3,4,4)/sqrt(41)
  EXPECT_NEAR(image.at(32, 32).x, 0.5 * 10 * 4 / std::pow(41.0, 1.5), 1e-5);
  EXPECT_EQ(image.at(16, 48).x, 0.0f) << "a point facing away from the light is black";
  EXPECT_EQ(rendered.stats.validation_messages, 0u);
}

} // namespace

TEST(GpuAnalytic, DiffuseSphereUnderPointLightOnLavapipe) { check_device("lavapipe"); }
TEST(GpuAnalytic, DiffuseSphereUnderPointLightOnCpuReference) { check_device("cpu"); }
