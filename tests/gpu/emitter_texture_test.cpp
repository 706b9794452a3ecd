// emitter_texture_test.cpp — next-event estimation sees an emitter's
// emission texture as a ray hitting it does (lavapipe and the CPU
// reference). A Lambertian floor under an emissive disk, sphere or triangle
// mesh, path traced with NEE and MIS: emission 4 times a texture whose value
// is 0.25 everywhere must render the very same image as emission 1 without a
// texture, sample for sample, with and without NEE; with the texture
// ignored (by the light samples, or by BSDF rays that hit the emitter) the
// floor would be up to 4 times brighter. Then a checker whose squares
// are 0 and 0.5 under emission 2 must agree with emission 0.5 in the mean
// (the half of the light that is dark does not light the floor).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

enum class EmitterShape { disk, sphere, mesh };

Scene emitter_scene(EmitterShape shape, float emission, bool textured, glm::vec3 a = glm::vec3(0.25f),
                    glm::vec3 b = glm::vec3(0.25f)) {
  Scene s;
  s.settings.integrator = Integrator::path;
  s.settings.width = s.settings.height = 8;
  s.settings.spp = 16;
  s.settings.max_depth = 2;
  s.background.color = glm::vec3(0);
  s.camera.position = {0, 0.5f, 3};
  s.camera.forward = glm::normalize(glm::vec3(0, -0.5f, -3));
  s.camera.fov_y_degrees = 20;
  Material floor;
  floor.name = "floor";
  floor.diffuse = glm::vec3(0.5f);
  Material lamp;
  lamp.name = "lamp";
  lamp.diffuse = glm::vec3(0);
  lamp.emission = glm::vec3(emission);
  if (textured) {
    Texture t;
    t.name = "checker";
    t.type = TextureType::checker;
    t.scale = 4;
    t.color_a = a;
    t.color_b = b;
    t.space = TextureSpace::uv;
    s.textures = {t};
    lamp.emission_texture = 0;
  }
  s.materials = {floor, lamp};
  Shape ground;
  ground.type = ShapeType::quad;
  ground.corner = {-5, 0, -5};
  ground.edge_u = {0, 0, 10};
  ground.edge_v = {10, 0, 0};
  ground.material = 0;
  Shape light;
  light.material = 1;
  switch (shape) {
  case EmitterShape::disk: // facing down: the disk's +y turned to -y
    light.type = ShapeType::disk;
    light.radius = 0.8f;
    light.transform = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, -1, 0, 0),
                                glm::vec4(0, 0, -1, 0), glm::vec4(0, 1.5f, 0, 1));
    break;
  case EmitterShape::sphere:
    light.type = ShapeType::sphere;
    light.center = {0, 1.5f, 0};
    light.radius = 0.4f;
    break;
  case EmitterShape::mesh: {
    Mesh m;
    m.positions = {{-0.8f, 1.5f, -0.8f}, {0.8f, 1.5f, -0.8f}, {0.8f, 1.5f, 0.8f}, {-0.8f, 1.5f, 0.8f}};
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.triangles = {{0, 1, 2}, {0, 2, 3}}; // normal -y: towards the floor
    s.meshes = {m};
    light.type = ShapeType::mesh;
    light.mesh = 0;
    break;
  }
  }
  s.shapes = {ground, light};
  return s;
}

/// With `nee` false, next-event estimation off (--no-nee).
Image render(const Scene& scene, const std::string& device, bool nee = true) {
  RenderConfig config = test::config_for(scene, Integrator::path);
  config.settings.nee = nee;
  return test::render_scene(scene, config, device, scene.settings.spp).image();
}

double mean_red(const Image& image) {
  double sum = 0;
  for (const glm::vec4& p : image.pixels) sum += p.x;
  return sum / double(image.pixels.size());
}

struct Case {
  std::string device;
  EmitterShape shape;
};

class EmitterTexture : public ::testing::TestWithParam<Case> {};

} // namespace

TEST_P(EmitterTexture, LightSamplesReadTheTexture) {
  const Case& c = GetParam();
  for (bool nee : {true, false}) { // light samples and BSDF hits; BSDF hits alone
    Image textured = render(emitter_scene(c.shape, 4, true), c.device, nee);
    Image plain = render(emitter_scene(c.shape, 1, false), c.device, nee);
    ASSERT_GT(mean_red(plain), 0.01) << "the floor must be lit";
    int differing = 0;
    for (std::size_t i = 0; i < plain.pixels.size(); ++i)
      differing += textured.pixels[i] != plain.pixels[i];
    EXPECT_EQ(differing, 0) << (nee ? "NEE: " : "no NEE: ") << "emission 4 x texture 0.25 vs emission 1: "
                            << mean_red(textured) << " vs " << mean_red(plain);
  }
}

TEST_P(EmitterTexture, DarkSquaresLightNothing) {
  const Case& c = GetParam();
  Scene checker = emitter_scene(c.shape, 2, true, glm::vec3(0), glm::vec3(0.5f));
  Scene half = emitter_scene(c.shape, 0.5f, false);
  checker.settings.spp = half.settings.spp = 1024;
  double a = mean_red(render(checker, c.device)), b = mean_red(render(half, c.device));
  // 64 pixels x 1024 samples: the checker's mean within 3% of the half-bright light's
  EXPECT_NEAR(a / b, 1.0, 0.03) << a << " vs " << b;
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, EmitterTexture,
    ::testing::Values(Case{"cpu", EmitterShape::disk}, Case{"lavapipe", EmitterShape::disk},
                      Case{"cpu", EmitterShape::sphere}, Case{"lavapipe", EmitterShape::sphere},
                      Case{"cpu", EmitterShape::mesh}, Case{"lavapipe", EmitterShape::mesh}),
    [](const ::testing::TestParamInfo<Case>& param_info) {
      const char* shape = param_info.param.shape == EmitterShape::disk     ? "disk"
                          : param_info.param.shape == EmitterShape::sphere ? "sphere"
                                                                     : "mesh";
      return param_info.param.device + "_" + shape;
    });
