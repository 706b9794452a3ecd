// scene_buffers_test.cpp — compile_scene() and camera rays for both camera
// models (vertical fov; focal length + sensor width as Blender exports).
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/constants.hpp>

#include "cpu/camera.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {
float angle_between(glm::vec3 a, glm::vec3 b) {
  return std::acos(glm::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0f, 1.0f));
}
} // namespace

TEST(CameraRay, CentreLooksForward) {
  Camera c;
  c.position = {1, 2, 3};
  c.forward = glm::normalize(glm::vec3(0, 0, -1));
  CameraData data = compile_camera(c, 640, 480);
  cpu::Ray r = cpu::camera_ray(data, {0.5f, 0.5f}, {0, 0}, 1, 0);
  EXPECT_EQ(r.origin, glm::vec3(1, 2, 3));
  EXPECT_NEAR(r.direction.z, -1.0f, 1e-6f);
}

TEST(CameraRay, VerticalFovSpansTopToBottom) {
  Camera c;
  c.fov_y_degrees = 60;
  CameraData data = compile_camera(c, 400, 200);
  glm::vec3 top = cpu::camera_direction(data, {0.5f, 0.0f});
  glm::vec3 bottom = cpu::camera_direction(data, {0.5f, 1.0f});
  EXPECT_NEAR(glm::degrees(angle_between(top, bottom)), 60.0f, 1e-3f);
  EXPECT_GT(top.y, 0); // film y runs down
  // horizontal: tan(h/2) = aspect * tan(v/2)
  glm::vec3 left = cpu::camera_direction(data, {0.0f, 0.5f});
  EXPECT_LT(left.x, 0);
  float expected_h = 2 * std::atan(2 * std::tan(glm::radians(30.0f)));
  glm::vec3 right = cpu::camera_direction(data, {1.0f, 0.5f});
  EXPECT_NEAR(angle_between(left, right), expected_h, 1e-5f);
}

TEST(CameraRay, FocalLengthMatchesBlenderHorizontalFit) {
  // 50 mm on a 36 mm sensor: horizontal fov = 2 atan(18 / 50) = 39.5978 degrees
  Camera c;
  c.model = CameraModel::focal_length;
  c.focal_length_mm = 50;
  c.sensor_width_mm = 36;
  CameraData data = compile_camera(c, 1920, 1080);
  glm::vec3 left = cpu::camera_direction(data, {0.0f, 0.5f});
  glm::vec3 right = cpu::camera_direction(data, {1.0f, 0.5f});
  EXPECT_NEAR(glm::degrees(angle_between(left, right)), 39.5978f, 1e-3f);
  // portrait with auto fit: the sensor spans the vertical axis
  CameraData portrait = compile_camera(c, 1080, 1920);
  glm::vec3 top = cpu::camera_direction(portrait, {0.5f, 0.0f});
  glm::vec3 bottom = cpu::camera_direction(portrait, {0.5f, 1.0f});
  EXPECT_NEAR(glm::degrees(angle_between(top, bottom)), 39.5978f, 1e-3f);
}

TEST(CameraRay, FocalLengthEqualsEquivalentFov) {
  Camera a;
  a.model = CameraModel::focal_length;
  a.focal_length_mm = 35;
  a.sensor_width_mm = 36;
  a.sensor_fit = SensorFit::vertical;
  Camera b;
  b.fov_y_degrees = glm::degrees(2 * std::atan(18.0f / 35.0f));
  CameraData da = compile_camera(a, 300, 200), db = compile_camera(b, 300, 200);
  for (glm::vec2 film : {glm::vec2(0, 0), glm::vec2(0.3f, 0.8f), glm::vec2(1, 1)}) {
    glm::vec3 ra = cpu::camera_direction(da, film), rb = cpu::camera_direction(db, film);
    EXPECT_NEAR(glm::length(ra - rb), 0.0f, 1e-5f);
  }
}

TEST(CompileScene, InstancesMeshesAndTrees) {
  Scene s;
  s.materials.push_back({});
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  s.meshes.push_back(m);
  Shape mesh;
  mesh.type = ShapeType::mesh;
  mesh.mesh = 0;
  mesh.material = 0;
  Shape sphere;
  sphere.material = 0;
  sphere.center = {0, 0, -3};
  sphere.radius = 0.5f;
  Shape moved = mesh;
  moved.transform = glm::mat4(1);
  moved.transform[3] = glm::vec4(5, 0, 0, 1); // translate x by 5
  s.shapes = {sphere, mesh, moved};
  SceneBuffers b = compile_scene(s, s.settings);
  EXPECT_EQ(b.instances.size(), 3u);
  EXPECT_EQ(b.globals.instance_count, 3u);
  ASSERT_EQ(b.shapes.size(), 1u);
  EXPECT_EQ(b.shapes[0].p0, glm::vec4(0, 0, -3, 0.5f));
  ASSERT_EQ(b.meshes.size(), 1u) << "a mesh used twice is stored once";
  EXPECT_EQ(b.triangles.size(), 2u);
  EXPECT_EQ(b.meshes[0].triangle_count, 2u);
  EXPECT_EQ(b.meshes[0].bounds_max, glm::vec4(1, 1, 0, 0));
  // the translated instance's world_to_object undoes the translation
  int translated = 0;
  for (const InstanceData& inst : b.instances)
    if (inst.object_to_world[0].w == 5) {
      EXPECT_EQ(inst.world_to_object[0].w, -5);
      ++translated;
    }
  EXPECT_EQ(translated, 1);
  EXPECT_FALSE(b.tlas.empty());
  EXPECT_FALSE(b.blas.empty());
  EXPECT_GE(b.stack_size, 4u);
  EXPECT_LE(b.stack_size, MAX_STACK_SIZE);
}
