// path_absorption_test.cpp — Beer's law inside the path tracer's
// dielectrics (smooth and rough), against the closed form, on lavapipe and
// on the CPU reference. The camera looks straight up through a glass slab
// of index 1.5 and thickness d into a gradient sky, white straight up and
// black straight down (the set-up of whitted_analytic_test.cpp). With depth
// 3 (the camera ray, the ray inside, the ray out) the only light is what is
// transmitted twice: (1 - R)^2 exp(-sigma_a d), R = 0.04. Each sample picks
// reflection or refraction by Fresnel, so the mean estimates it with noise;
// but with Russian roulette off the same samples are drawn with and without
// absorption, so their ratio is exp(-sigma_a d) to float rounding.
#include <cmath>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

constexpr float thickness = 0.25f;
constexpr float transmitted = (1 - 0.04f) * (1 - 0.04f);

/// A 3x3 image of the slab y in [1, 1 + thickness]; every sample of the
/// centre pixel runs straight up (anti-aliasing off).
Scene slab_scene(glm::vec3 absorption, PathBsdf bsdf, float roughness) {
  Scene s;
  s.camera.forward = {0, 1, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_y_degrees = 10;
  s.settings.integrator = Integrator::path;
  s.settings.width = s.settings.height = 3;
  s.settings.spp = 4096;
  s.settings.max_depth = 3;
  s.settings.aa = AaMode::none;
  s.background.type = BackgroundType::gradient;
  s.background.top = glm::vec3(1);
  s.background.bottom = glm::vec3(0);
  Material glass;
  glass.type = MaterialType::dielectric;
  glass.bsdf = bsdf;
  glass.roughness = roughness;
  glass.diffuse = glm::vec3(0);
  glass.ior = 1.5f;
  glass.absorption = absorption;
  s.materials = {glass};
  Shape slab;
  slab.type = ShapeType::box;
  slab.min = {-50, 1, -50};
  slab.max = {50, 1 + thickness, 50};
  slab.material = 0;
  s.shapes = {slab};
  return s;
}

glm::vec3 centre_pixel(const Scene& scene, const std::string& device) {
  RenderConfig config = test::config_for(scene, Integrator::path);
  config.settings.rr = false;
  return glm::vec3(test::render_finite(scene, config, device, scene.settings.spp).image().at(1, 1));
}

struct SlabCase {
  std::string device;
  PathBsdf bsdf;
  float roughness;
};

class PathAbsorption : public ::testing::TestWithParam<SlabCase> {};

} // namespace

TEST_P(PathAbsorption, SlabTransmitsOneMinusRSquaredTimesBeer) {
  const SlabCase& c = GetParam();
  const glm::vec3 sigma{0.5f, 2.0f, 4.0f};
  glm::vec3 clear = centre_pixel(slab_scene(glm::vec3(0), c.bsdf, c.roughness), c.device);
  glm::vec3 tinted = centre_pixel(slab_scene(sigma, c.bsdf, c.roughness), c.device);
  // 4096 samples of a Bernoulli(0.92) have a standard error of 0.0042
  for (int i = 0; i < 3; ++i) {
    float beer = std::exp(-sigma[i] * thickness);
    EXPECT_NEAR(clear[i], transmitted, 0.02f) << "channel " << i;
    EXPECT_NEAR(tinted[i], transmitted * beer, 0.02f * beer) << "channel " << i;
    // the same samples: the Beer factor, to the film's float sums (the rough
    // slab's paths bend by ~1e-3 rad, which lengthens them by ~1e-6)
    EXPECT_NEAR(tinted[i] / clear[i], beer, 1e-4f) << "channel " << i;
  }
}

TEST_P(PathAbsorption, SphereThroughItsCentreIsAttenuatedOverTheDiameter) {
  // a glass ball of radius 0.5 on the camera's axis: the centre ray crosses
  // 2r = 1 of glass at normal incidence, twice refracted
  const SlabCase& c = GetParam();
  Scene s = slab_scene(glm::vec3(1.5f), c.bsdf, c.roughness);
  s.shapes[0].type = ShapeType::sphere;
  s.shapes[0].center = {0, 2, 0};
  s.shapes[0].radius = 0.5f;
  glm::vec3 tinted = centre_pixel(s, c.device);
  s.materials[0].absorption = glm::vec3(0);
  glm::vec3 clear = centre_pixel(s, c.device);
  EXPECT_NEAR(clear.x, transmitted, 0.02f);
  EXPECT_NEAR(tinted.x / clear.x, std::exp(-1.5f), 1e-4f);
}

INSTANTIATE_TEST_SUITE_P(
    Devices, PathAbsorption,
    ::testing::Values(SlabCase{"lavapipe", PathBsdf::dielectric, 0},
                      SlabCase{"cpu", PathBsdf::dielectric, 0},
                      SlabCase{"lavapipe", PathBsdf::rough_dielectric, 0.04f},
                      SlabCase{"cpu", PathBsdf::rough_dielectric, 0.04f}),
    [](const auto& param_info) {
      return param_info.param.device + (param_info.param.bsdf == PathBsdf::dielectric ? "Smooth" : "Rough");
    });
