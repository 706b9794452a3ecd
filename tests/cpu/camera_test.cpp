// camera_test.cpp — primary rays (host/cpu/camera.cpp, the twin of
// shaders/lib/camera.glsl) from the camera compile_camera() resolves:
//  - orthographic: origins on the film rectangle exactly where the window
//    puts each film point (centred, off-centre and mirrored windows), every
//    direction the view direction itself, and the telecentric thin lens
//    meeting the pinhole ray on the plane of focus;
//  - perspective: the pinhole rays as before (the eye point, the frustum);
//  - autofocus measures from the orthographic film's centre, and turning
//    depth of field off keeps the projection.
#include <random>

#include <gtest/gtest.h>

#include "cpu/autofocus.h"
#include "cpu/camera.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// An orthographic camera at `position` looking down -z with +y up.
Camera orthographic(glm::vec3 position, glm::vec4 window) {
  Camera c;
  c.position = position;
  c.forward = {0, 0, -1};
  c.up = {0, 1, 0};
  c.model = CameraModel::orthographic;
  c.window = window;
  return c;
}

void expect_vec3(glm::vec3 got, glm::vec3 want, float tolerance, const std::string& what) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], tolerance) << what << " [" << i << "]";
}

} // namespace

TEST(OrthographicCamera, CompilesTheWindowIntoHalfExtentsAndShift) {
  // the film 4 wide and 2 tall, centred; the image's shape does not matter
  CameraData d = compile_camera(orthographic({1, 2, 3}, {-2, 2, -1, 1}), 64, 16);
  EXPECT_EQ(glm::vec3(d.origin), glm::vec3(1, 2, 3));
  EXPECT_EQ(glm::vec3(d.forward), glm::vec3(0, 0, -1));
  EXPECT_EQ(glm::vec3(d.right), glm::vec3(2, 0, 0));
  EXPECT_EQ(glm::vec3(d.up), glm::vec3(0, 1, 0));
  EXPECT_EQ(d.shift_right, 0.0f);
  EXPECT_EQ(d.shift_up, 0.0f);
  EXPECT_EQ(d.aperture_radius, 0.0f);
  EXPECT_EQ(d.focus_distance, 0.0f);
  EXPECT_EQ(d.projection, CAMERA_ORTHOGRAPHIC);
  EXPECT_TRUE(cpu::camera_orthographic(d));
  // an off-centre window [0, 4] x [-1, 3]: half-size (2, 2), shifted by one half-size each way
  d = compile_camera(orthographic({0, 0, 0}, {0, 4, -1, 3}), 8, 8);
  EXPECT_EQ(d.right, glm::vec3(2, 0, 0));
  EXPECT_EQ(d.shift_right, 1.0f);
  EXPECT_EQ(d.up, glm::vec3(0, 2, 0));
  EXPECT_EQ(d.shift_up, 0.5f);
  // a perspective camera keeps its tag, 0
  Camera pinhole;
  EXPECT_EQ(compile_camera(pinhole, 8, 8).projection, CAMERA_PERSPECTIVE);
  EXPECT_FALSE(cpu::camera_orthographic(compile_camera(pinhole, 8, 8)));
}

TEST(OrthographicCamera, FilmCornersAndCentreMapToTheWindow) {
  const glm::vec3 p(1, 2, 3);
  CameraData d = compile_camera(orthographic(p, {-2, 2, -1, 1}), 64, 16);
  // film (0, 0) is the image's top left: (left, top); y grows down the image
  const struct {
    glm::vec2 film;
    glm::vec3 origin;
  } cases[] = {{{0, 0}, p + glm::vec3(-2, 1, 0)},     {{1, 0}, p + glm::vec3(2, 1, 0)},
               {{0, 1}, p + glm::vec3(-2, -1, 0)},    {{1, 1}, p + glm::vec3(2, -1, 0)},
               {{0.5f, 0.5f}, p},                      {{0.75f, 0.25f}, p + glm::vec3(1, 0.5f, 0)}};
  for (const auto& c : cases) {
    cpu::Ray ray = cpu::camera_ray(d, c.film, {0, 0}, 0, 0.25f);
    EXPECT_EQ(ray.origin, c.origin) << "film " << c.film.x << ", " << c.film.y;
    EXPECT_EQ(ray.direction, glm::vec3(0, 0, -1));
    EXPECT_EQ(ray.time, 0.25f);
  }
}

TEST(OrthographicCamera, OffCentreAndMirroredWindows) {
  // [0, 4] x [-1, 3]: the film centre is 2 right of and 1 above the position
  CameraData d = compile_camera(orthographic({0, 0, 5}, {0, 4, -1, 3}), 8, 8);
  EXPECT_EQ(cpu::camera_origin(d, {0.5f, 0.5f}), glm::vec3(2, 1, 5));
  EXPECT_EQ(cpu::camera_origin(d, {0, 1}), glm::vec3(0, -1, 5));
  EXPECT_EQ(cpu::camera_origin(d, {1, 0}), glm::vec3(4, 3, 5));
  // left > right: the image's left edge is at +1 (mirrored)
  d = compile_camera(orthographic({0, 0, 0}, {1, -1, -1, 1}), 8, 8);
  EXPECT_EQ(cpu::camera_origin(d, {0, 0.5f}), glm::vec3(1, 0, 0));
  EXPECT_EQ(cpu::camera_origin(d, {1, 0.5f}), glm::vec3(-1, 0, 0));
}

TEST(OrthographicCamera, RaysAreParallelAndStartOnTheFilmPlane) {
  // an oblique view: forward (1, -1, -2) normalised, up +y
  Camera c = orthographic({3, 4, 5}, {-1.5f, 2.5f, -0.75f, 1.25f});
  c.forward = glm::normalize(glm::vec3(1, -1, -2));
  CameraData d = compile_camera(c, 40, 20);
  const glm::vec3 forward(d.forward), right = glm::normalize(glm::vec3(d.right)),
                  up = glm::normalize(glm::vec3(d.up));
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  for (int i = 0; i < 1000; ++i) {
    glm::vec2 film(u(rng), u(rng));
    cpu::Ray ray = cpu::camera_ray(d, film, {0, 0}, 0, 0);
    EXPECT_EQ(ray.direction, forward) << "every ray runs along the view direction";
    // in the film plane, at window coordinates (lerp(left, right, x), lerp(top, bottom, y))
    glm::vec3 offset = ray.origin - c.position;
    EXPECT_NEAR(glm::dot(offset, forward), 0, 1e-5f);
    EXPECT_NEAR(glm::dot(offset, right), -1.5f + 4.0f * film.x, 1e-5f);
    EXPECT_NEAR(glm::dot(offset, up), 1.25f - 2.0f * film.y, 1e-5f);
  }
}

TEST(OrthographicCamera, TelecentricLensMeetsThePinholeRayInFocus) {
  Camera c = orthographic({0, 0, 0}, {-2, 2, -2, 2});
  c.aperture_radius = 0.5f;
  c.focus_distance = 4;
  CameraData d = compile_camera(c, 8, 8);
  const glm::vec2 films[] = {{0.5f, 0.5f}, {0.1f, 0.9f}, {0.8f, 0.3f}};
  const glm::vec2 lens_points[] = {{0.3f, 0}, {0, -0.4f}, {-0.2f, 0.25f}};
  for (glm::vec2 film : films) {
    glm::vec3 pinhole = cpu::camera_origin(d, film);
    glm::vec3 focus = pinhole + glm::vec3(0, 0, -4); // 4 along forward, from the film plane
    for (glm::vec2 l : lens_points) {
      cpu::Ray ray = cpu::camera_ray(d, film, l, 4, 0);
      expect_vec3(ray.origin, pinhole + glm::vec3(l.x, l.y, 0), 1e-6f, "origin: the lens point");
      EXPECT_NEAR(glm::length(ray.direction), 1, 1e-6f);
      // it crosses the plane of focus at the pinhole ray's point
      float t = -4 / ray.direction.z;
      expect_vec3(ray.origin + t * ray.direction, focus, 1e-5f, "on the plane of focus");
    }
  }
}

TEST(PerspectiveCamera, PinholeRaysLeaveTheEyePoint) {
  Camera c;
  c.position = {1, 2, 3};
  c.fov_y_degrees = 90; // tan 45° = 1
  CameraData d = compile_camera(c, 8, 4);
  cpu::Ray centre = cpu::camera_ray(d, {0.5f, 0.5f}, {0, 0}, 0, 0);
  EXPECT_EQ(centre.origin, c.position);
  EXPECT_EQ(centre.direction, glm::vec3(0, 0, -1));
  cpu::Ray corner = cpu::camera_ray(d, {1, 0}, {0, 0}, 0, 0);
  EXPECT_EQ(corner.origin, c.position);
  expect_vec3(corner.direction, glm::normalize(glm::vec3(2, 1, -1)), 1e-6f, "top right");
}

TEST(OrthographicCamera, AutofocusMeasuresFromTheFilmCentre) {
  // the film's centre is at (2, 0, 2), 2 right of the position: straight
  // ahead of it, 2 away, a sphere's near side at z = 0; straight ahead of the
  // position itself there is nothing
  Scene s;
  s.camera = orthographic({0, 0, 2}, {1, 3, -1, 1});
  s.camera.aperture_radius = 0.1f;
  s.materials.push_back({});
  Shape sphere;
  sphere.center = {2, 0, -1};
  sphere.radius = 1;
  sphere.material = 0;
  s.shapes = {sphere};
  s.settings.width = s.settings.height = 8;
  SceneBuffers b = compile_scene(s, s.settings);
  ASSERT_TRUE(cpu::needs_autofocus(b));
  EXPECT_NEAR(cpu::autofocus_distance(b), 2.0f, 1e-5f);
  cpu::resolve_autofocus(b);
  EXPECT_NEAR(b.globals.camera.focus_distance, 2.0f, 1e-5f);

  // depth of field off: a pinhole, still orthographic
  s.settings.depth_of_field = false;
  b = compile_scene(s, s.settings);
  EXPECT_EQ(b.globals.camera.aperture_radius, 0.0f);
  EXPECT_EQ(b.globals.camera.focus_distance, 0.0f);
  EXPECT_EQ(b.globals.camera.projection, CAMERA_ORTHOGRAPHIC);
}
