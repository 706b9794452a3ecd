// whitted_analytic_test.cpp — Whitted reflection and refraction against
// values known in closed form, on lavapipe and on the CPU reference:
//  - a perfect mirror before a constant background returns background x mirror colour;
//  - a glass slab of index 1.5 at normal incidence transmits (1 - R)^2, R = 0.04;
//  - Beer's law: with absorption a through thickness d, (1 - R)^2 exp(-a d);
//  - past the critical angle a ray inside glass is wholly reflected.
// The camera looks straight up through the slab into a gradient background
// that is white straight up and black straight down, so only the transmitted
// path reaches white.
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "cpu/fresnel.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// A 3x3 image whose centre pixel's ray runs along `forward`.
Scene base_scene(glm::vec3 forward, glm::vec3 up) {
  Scene s = test::camera_scene(3, {0, 0, 0}, forward, 10, up);
  s.ambient_light = glm::vec3(0);
  return s;
}

Material black_material() {
  Material m;
  m.diffuse = glm::vec3(0);
  return m;
}

glm::vec3 centre_pixel(const Scene& scene, const std::string& device) {
  Image image = test::render_scene(scene, test::config_for(scene, Integrator::whitted), device, 1).image();
  return glm::vec3(image.at(1, 1));
}

/// A slab y in [1, 1 + thickness], wide, of the given glass, above the camera.
Scene slab_scene(float absorption, float thickness, uint32_t max_depth) {
  Scene s = base_scene({0, 1, 0}, {0, 0, 1});
  s.background.type = BackgroundType::gradient;
  s.background.top = glm::vec3(1);
  s.background.bottom = glm::vec3(0);
  Material glass = black_material();
  glass.type = MaterialType::dielectric;
  glass.ior = 1.5f;
  glass.absorption = glm::vec3(absorption);
  s.materials = {glass};
  Shape slab;
  slab.type = ShapeType::box;
  slab.min = {-50, 1, -50};
  slab.max = {50, 1 + thickness, 50};
  slab.material = 0;
  s.shapes = {slab};
  s.settings.max_depth = max_depth;
  return s;
}

class WhittedAnalytic : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST_P(WhittedAnalytic, MirrorReturnsBackgroundTimesMirrorColour) {
  Scene s = base_scene({0, 0, -1}, {0, 1, 0});
  s.background.color = {0.2f, 0.5f, 0.8f};
  Material mirror = black_material();
  mirror.reflectivity = {0.9f, 0.6f, 0.3f};
  s.materials = {mirror};
  Shape quad;
  quad.type = ShapeType::quad;
  quad.corner = {-5, -5, -3};
  quad.edge_u = {10, 0, 0};
  quad.edge_v = {0, 10, 0};
  quad.material = 0;
  s.shapes = {quad};
  glm::vec3 c = centre_pixel(s, GetParam());
  EXPECT_NEAR(c.x, 0.2f * 0.9f, 1e-6f);
  EXPECT_NEAR(c.y, 0.5f * 0.6f, 1e-6f);
  EXPECT_NEAR(c.z, 0.8f * 0.3f, 1e-6f);
}

TEST_P(WhittedAnalytic, GlassSlabAtNormalIncidenceTransmitsOneMinusRSquared) {
  // depth 3: camera ray, the ray inside, the ray out; inner reflections end there
  glm::vec3 c = centre_pixel(slab_scene(0, 0.1f, 3), GetParam());
  const float r = 0.04f; // ((1.5 - 1) / (1.5 + 1))^2
  EXPECT_NEAR(cpu::fresnel_dielectric(1, 1.5f), r, 1e-7f);
  EXPECT_NEAR(c.x, (1 - r) * (1 - r), 1e-5f);
  EXPECT_NEAR(c.z, (1 - r) * (1 - r), 1e-5f);
}

TEST_P(WhittedAnalytic, BeersLawThroughAKnownThickness) {
  const float a = 2.0f, d = 0.25f, r = 0.04f;
  glm::vec3 c = centre_pixel(slab_scene(a, d, 3), GetParam());
  EXPECT_NEAR(c.y, (1 - r) * (1 - r) * std::exp(-a * d), 1e-5f);
}

TEST_P(WhittedAnalytic, TotalInternalReflectionPastTheCriticalAngle) {
  // the camera inside a glass block looks up at its top face 60 degrees from
  // the normal (critical angle asin(1/1.5) = 41.8): nothing leaves upwards, so
  // with no absorption, depth 2 (the ray to the face, its reflection) and a
  // background white only above the horizon... the reflected ray goes down
  // and leaves through the bottom face, which depth 2 does not trace: black.
  const float angle = glm::radians(60.0f);
  Scene s = base_scene({std::sin(angle), std::cos(angle), 0}, {0, 0, 1});
  s.background.type = BackgroundType::gradient;
  s.background.top = glm::vec3(1);
  s.background.bottom = glm::vec3(1);
  Material glass = black_material();
  glass.type = MaterialType::dielectric;
  s.materials = {glass};
  Shape block;
  block.type = ShapeType::box;
  block.min = {-50, -1, -50};
  block.max = {50, 1, 50};
  block.material = 0;
  s.shapes = {block};
  s.settings.max_depth = 2;
  EXPECT_EQ(centre_pixel(s, GetParam()), glm::vec3(0)) << "no light may pass the top face";
  // at 30 degrees (below critical) some does: the refracted ray reaches the white sky
  const float below = glm::radians(30.0f);
  s.camera.forward = {std::sin(below), std::cos(below), 0};
  float transmitted = 1 - cpu::fresnel_dielectric(std::cos(below), 1 / 1.5f);
  EXPECT_NEAR(centre_pixel(s, GetParam()).x, transmitted, 1e-4f);
  EXPECT_EQ(cpu::fresnel_dielectric(std::cos(angle), 1 / 1.5f), 1.0f);
}

INSTANTIATE_TEST_SUITE_P(Devices, WhittedAnalytic, ::testing::Values("lavapipe", "cpu"));

TEST(Fresnel, ConductorAndSchlick) {
  // normal incidence: ((eta - 1)^2 + k^2) / ((eta + 1)^2 + k^2)
  glm::vec3 eta(0.2f, 1.0f, 2.5f), k(3.9f, 0.0f, 1.0f);
  glm::vec3 f = cpu::fresnel_conductor(1, eta, k);
  for (int i = 0; i < 3; ++i) {
    float expected = ((eta[i] - 1) * (eta[i] - 1) + k[i] * k[i]) /
                     ((eta[i] + 1) * (eta[i] + 1) + k[i] * k[i]);
    EXPECT_NEAR(f[i], expected, 1e-6f);
  }
  EXPECT_NEAR(cpu::fresnel_conductor(1e-4f, eta, k).x, 1.0f, 1e-3f) << "grazing";
  // k = 0 is a dielectric
  EXPECT_NEAR(cpu::fresnel_conductor(0.6f, glm::vec3(1.5f), glm::vec3(0)).x,
              cpu::fresnel_dielectric(0.6f, 1.5f), 1e-6f);
  EXPECT_NEAR(cpu::fresnel_schlick(1, 1.5f), 0.04f, 1e-7f);
  EXPECT_NEAR(cpu::fresnel_schlick(0.5f, 1.5f), cpu::fresnel_dielectric(0.5f, 1.5f), 0.02f);
  EXPECT_EQ(cpu::fresnel_schlick(0.5f, 1 / 1.5f), 1.0f) << "total internal reflection";
}
