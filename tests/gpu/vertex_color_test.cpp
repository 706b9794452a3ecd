// vertex_color_test.cpp — interpolated vertex colours (Mesh::colors) in both
// integrators, on lavapipe and on the CPU reference, against the barycentric
// expectation. A square of two triangles in the plane y = 0, corners red,
// green, blue and white, Lambertian kd 0.5, under a directional light of
// irradiance E straight down, seen from straight above (16 x 16 pixel
// centres, no anti-aliasing). The colour at a point p of triangle (a, b, c)
// is the barycentric blend of its corners' colours, so the pixel is
//   Whitted:      kd c(p) E        path tracer:  kd / pi c(p) E
// (the path tracer at max depth 2 over a black background: the camera hit's
// next-event estimate is all that arrives, exact at one sample), and the
// albedo AOV is kd c(p) in both. A second mesh without colours beside it
// stays plain kd.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

constexpr float kd = 0.5f;
constexpr float irradiance = 2;
constexpr uint32_t side = 16;
/// Half the width of the square the camera sees (the quad spans [-1, 1]).
constexpr float view = 0.9f;

/// Corners (x, z) of the coloured square and their colours; triangles (0, 2, 1)
/// and (0, 3, 2) face +y and share the diagonal from corner 0 to corner 2.
const glm::vec2 corners[4] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
const glm::vec4 corner_colors[4] = {{1, 0, 0, 1}, {0, 1, 0, 1}, {0, 0, 1, 0.5f}, {1, 1, 1, 0.25f}};

Scene coloured_square(Integrator integrator) {
  Scene s;
  s.camera.position = {0, 2, 0};
  s.camera.forward = {0, -1, 0};
  s.camera.up = {0, 0, -1}; // image right is +x, image up is -z
  s.camera.fov_y_degrees = glm::degrees(2 * std::atan(view / 2));
  s.settings.integrator = integrator;
  s.settings.width = s.settings.height = side;
  s.settings.spp = 1;
  s.settings.aa = AaMode::none;
  s.settings.max_depth = 2;
  s.ambient_light = glm::vec3(0);
  s.background.color = glm::vec3(0);
  Material m;
  m.diffuse = glm::vec3(kd);
  m.specular = glm::vec3(0);
  m.bsdf = PathBsdf::lambert;
  s.materials = {m};
  Mesh square;
  square.name = "square";
  for (int k = 0; k < 4; ++k) {
    square.positions.emplace_back(corners[k].x, 0.0f, corners[k].y);
    square.colors.push_back(corner_colors[k]);
  }
  square.triangles = {{0, 2, 1}, {0, 3, 2}};
  Mesh plain; // a colourless mesh drawn first, out of view
  plain.name = "plain";
  plain.positions = {{5, 0, 5}, {6, 0, 5}, {5, 0, 6}};
  plain.triangles = {{0, 2, 1}};
  s.meshes = {plain, square};
  for (int32_t mesh : {0, 1}) {
    Shape shape;
    shape.type = ShapeType::mesh;
    shape.mesh = mesh;
    shape.material = 0;
    s.shapes.push_back(shape);
  }
  Light sun;
  sun.type = LightType::directional;
  sun.direction = {0, -1, 0};
  sun.intensity = glm::vec3(irradiance);
  s.lights = {sun};
  return s;
}

/// Where pixel (i, j)'s centre ray meets y = 0: (x, z).
glm::vec2 pixel_point(uint32_t i, uint32_t j) {
  float sx = 2 * (float(i) + 0.5f) / side - 1, sy = 1 - 2 * (float(j) + 0.5f) / side;
  return {view * sx, -view * sy};
}

/// The barycentric blend of the colours of the triangle of the square that holds p.
glm::vec3 expected_color(glm::vec2 p) {
  // triangle (0, 1, 2) where z <= x, else (0, 2, 3); both share corners 0 and 2
  int a = 0, b = p.y <= p.x ? 1 : 2, c = p.y <= p.x ? 2 : 3;
  glm::vec2 e1 = corners[b] - corners[a], e2 = corners[c] - corners[a], d = p - corners[a];
  float det = e1.x * e2.y - e1.y * e2.x;
  float wb = (d.x * e2.y - d.y * e2.x) / det, wc = (e1.x * d.y - e1.y * d.x) / det;
  return glm::vec3((1 - wb - wc) * corner_colors[a] + wb * corner_colors[b] + wc * corner_colors[c]);
}

struct ColorCase {
  std::string device;
  Integrator integrator;
};

class VertexColors : public ::testing::TestWithParam<ColorCase> {};

} // namespace

TEST_P(VertexColors, PixelsAreTheBarycentricBlendOfTheCorners) {
  const ColorCase& c = GetParam();
  Scene scene = coloured_square(c.integrator);
  SceneBuffers b = compile_scene(scene, scene.settings);
  ASSERT_EQ(b.colors.size(), 2u) << "entries for the coloured mesh's triangles only";
  auto renderer = app::make_renderer(b, test::config_for(scene, c.integrator, /*aovs=*/true),
                                     {c.device, true, false});
  renderer->render_samples(1);
  EXPECT_EQ(renderer->stats().validation_messages, 0u);
  EXPECT_EQ(renderer->stats().nonfinite_samples, 0u);
  Image image = renderer->film().resolve();
  AovImages aovs = renderer->film().resolve_aovs();
  const float brdf = c.integrator == Integrator::path ? kd / float(M_PI) : kd;
  for (uint32_t j = 0; j < side; ++j)
    for (uint32_t i = 0; i < side; ++i) {
      glm::vec2 p = pixel_point(i, j);
      glm::vec3 color = expected_color(p);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(image.at(i, j)[k], brdf * irradiance * color[k], 2e-5f)
            << "pixel " << i << ", " << j << " at (" << p.x << ", " << p.y << ") channel " << k;
        EXPECT_NEAR(aovs.albedo.at(i, j)[k], kd * color[k], 1e-5f)
            << "albedo, pixel " << i << ", " << j << " channel " << k;
      }
    }
  // the corners' own colours appear near them: top left (x, z) = (-0.84, -0.84) is mostly red
  EXPECT_GT(image.at(0, 0).x, 4 * image.at(0, 0).y);
  EXPECT_GT(image.at(side - 1, side - 1).z, 0.25f * brdf * irradiance) << "bottom right: blue";
}

TEST_P(VertexColors, TheColourlessMeshKeepsItsMaterial) {
  const ColorCase& c = GetParam();
  Scene scene = coloured_square(c.integrator);
  scene.camera.position = {5.25f, 2, 5.25f}; // above the plain triangle
  scene.camera.fov_y_degrees = 1;
  SceneBuffers b = compile_scene(scene, scene.settings);
  // AOVs on: the first test's pipeline, compiled once
  auto renderer = app::make_renderer(b, test::config_for(scene, c.integrator, /*aovs=*/true),
                                     {c.device, true, false});
  renderer->render_samples(1);
  const float brdf = c.integrator == Integrator::path ? kd / float(M_PI) : kd;
  glm::vec4 centre = renderer->film().resolve().at(side / 2, side / 2);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(centre[k], brdf * irradiance, 1e-5f) << "channel " << k;
  EXPECT_EQ(renderer->stats().validation_messages, 0u);
}

INSTANTIATE_TEST_SUITE_P(DevicesAndIntegrators, VertexColors,
                         ::testing::Values(ColorCase{"lavapipe", Integrator::whitted},
                                           ColorCase{"lavapipe", Integrator::path},
                                           ColorCase{"cpu", Integrator::whitted},
                                           ColorCase{"cpu", Integrator::path}),
                         [](const ::testing::TestParamInfo<ColorCase>& param_info) {
                           return param_info.param.device + "_" + integrator_name(param_info.param.integrator);
                         });
