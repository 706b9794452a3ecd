// orthographic_test.cpp — the orthographic camera (CameraModel::orthographic,
// shaders/lib/camera.glsl) against answers known exactly, on lavapipe and on
// the CPU reference, with both integrators:
//  - a sphere of radius r covers exactly the pixels whose centres' film
//    points lie within r of the axis through its centre along the view:
//    parallel rays see its outline at its true size, wherever the
//    off-centre window puts it;
//  - a plane facing the camera has one depth everywhere, the film's distance
//    to it; a plane tilted about x has a depth linear in the film's y and
//    constant along x.
#include <cmath>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "gpu/render_util.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

struct OrthoCase {
  std::string device;
  Integrator integrator;
};

std::string case_name(const ::testing::TestParamInfo<OrthoCase>& info) {
  return info.param.device + "_" + integrator_name(info.param.integrator);
}

// A 40 x 30 image of the window [-1.7, 2.3] x [-1.2, 1.8]: pixels 0.1 wide,
// the film's centre 0.3 right of and 0.3 above the camera's position.
constexpr uint32_t width = 40, height = 30;
const glm::vec4 window(-1.7f, 2.3f, -1.2f, 1.8f);
const glm::vec3 eye(0.3f, -0.2f, 10);

/// An emissive white material: radiance 1 where a camera ray hits, in both integrators.
Material glowing() {
  Material m;
  m.diffuse = glm::vec3(0);
  m.specular = glm::vec3(0);
  m.ambient = glm::vec3(0);
  m.emission = glm::vec3(1);
  m.bsdf = PathBsdf::lambert;
  return m;
}

Scene base_scene() {
  Scene s;
  s.camera.position = eye;
  s.camera.forward = {0, 0, -1};
  s.camera.up = {0, 1, 0};
  s.camera.model = CameraModel::orthographic;
  s.camera.window = window;
  s.settings.width = width;
  s.settings.height = height;
  s.settings.spp = 1; // pixel centres
  s.settings.max_depth = 2;
  s.ambient_light = glm::vec3(0);
  s.background.color = glm::vec3(0);
  s.materials = {glowing()};
  return s;
}

/// The world point on the film that pixel (x, y)'s centre sees, in double.
glm::dvec2 film_point(uint32_t x, uint32_t y) {
  return {double(eye.x) + window.x + (window.y - window.x) * (x + 0.5) / width,
          double(eye.y) + window.w - (window.w - window.z) * (y + 0.5) / height};
}

std::unique_ptr<Renderer> render(const Scene& scene, const OrthoCase& c, bool aovs) {
  SceneBuffers b = compile_scene(scene, scene.settings);
  auto renderer = app::make_renderer(b, test::config_for(scene, c.integrator, aovs), {c.device, true, false});
  renderer->render_samples(1);
  EXPECT_EQ(renderer->stats().validation_messages, 0u);
  return renderer;
}

class Orthographic : public ::testing::TestWithParam<OrthoCase> {};

} // namespace

TEST_P(Orthographic, SphereCoversThePixelsWithinItsRadiusOfItsAxis) {
  const glm::dvec2 centre(0.337, 0.011);
  const double radius = 1.234;
  Scene s = base_scene();
  Shape sphere;
  sphere.center = glm::vec3(float(centre.x), float(centre.y), -2);
  sphere.radius = float(radius);
  sphere.material = 0;
  s.shapes = {sphere};
  Image image = render(s, GetParam(), false)->film().resolve();
  ASSERT_EQ(image.width, width);

  uint32_t inside = 0, wrong = 0;
  double margin = 1;
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      const double d = glm::length(film_point(x, y) - centre);
      margin = std::min(margin, std::abs(d - radius));
      const bool expected = d < radius;
      inside += expected;
      const float got = image.at(x, y).x;
      EXPECT_EQ(got, expected ? 1.0f : 0.0f) << "pixel " << x << "," << y << " at distance " << d;
      wrong += (got > 0.5f) != expected;
    }
  }
  EXPECT_GT(margin, 1e-4) << "a pixel centre lies on the outline: the test cannot decide it";
  EXPECT_EQ(inside, 475u); // of pi r^2 / 0.1^2 = 478.4 on average

  EXPECT_EQ(wrong, 0u);
}

TEST_P(Orthographic, PlaneDepthIsTheFilmsDistance) {
  // facing the camera, 3 ahead of the film
  Scene s = base_scene();
  Shape facing;
  facing.type = ShapeType::quad;
  facing.corner = {-10, -10, 7};
  facing.edge_u = {20, 0, 0};
  facing.edge_v = {0, 20, 0};
  facing.material = 0;
  s.shapes = {facing};
  AovImages a = render(s, GetParam(), true)->film().resolve_aovs();
  ASSERT_EQ(a.depth.width, width);
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      EXPECT_NEAR(a.depth.at(x, y).x, 3.0f, 1e-6f) << "pixel " << x << "," << y;
      EXPECT_NEAR(a.normal.at(x, y).z, 1.0f, 1e-6f) << "pixel " << x << "," << y;
    }

  // tilted about x: z = 7 - 0.5 (y - eye.y), so depth = 3 + 0.5 (y - eye.y)
  Shape tilted = facing;
  tilted.corner = {-10, eye.y - 10, 7 + 5};
  tilted.edge_v = {0, 20, -10};
  s.shapes = {tilted};
  a = render(s, GetParam(), true)->film().resolve_aovs();
  for (uint32_t y = 0; y < height; ++y)
    for (uint32_t x = 0; x < width; ++x) {
      const double want = 3 + 0.5 * (film_point(x, y).y - eye.y);
      EXPECT_NEAR(a.depth.at(x, y).x, want, 2e-6) << "pixel " << x << "," << y;
    }
}

INSTANTIATE_TEST_SUITE_P(DevicesAndIntegrators, Orthographic,
                         ::testing::Values(OrthoCase{"lavapipe", Integrator::whitted},
                                           OrthoCase{"lavapipe", Integrator::path},
                                           OrthoCase{"cpu", Integrator::whitted},
                                           OrthoCase{"cpu", Integrator::path}),
                         case_name);
