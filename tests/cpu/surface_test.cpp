// surface_test.cpp — surface_at() on mesh triangles: face normals without
// vertex normals, interpolated ones with them, the winding yielding to the
// vertex normals when the two disagree, and interpolated uvs.
#include <gtest/gtest.h>

#include "cpu/scene_intersect.h"
#include "cpu/surface.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// One triangle in the plane z = 0, wound so its face normal is -z when
/// `reversed`, else +z, optionally with vertex normals (all +z, tilted at v2).
SceneBuffers one_triangle(bool reversed, bool vertex_normals) {
  Scene s;
  s.materials.push_back({});
  Mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {reversed ? glm::uvec3(0, 2, 1) : glm::uvec3(0, 1, 2)};
  if (vertex_normals) m.normals = {{0, 0, 1}, {0, 0, 1}, glm::normalize(glm::vec3(0, 1, 1))};
  m.uvs = {{0, 0}, {1, 0}, {0, 1}};
  s.meshes = {m};
  Shape shape;
  shape.type = ShapeType::mesh;
  shape.mesh = 0;
  shape.material = 0;
  s.shapes = {shape};
  return compile_scene(s, s.settings);
}

cpu::SurfaceHit hit_from_above(const SceneBuffers& b, glm::vec2 at) {
  cpu::Ray ray{glm::vec3(at, 2), glm::vec3(0, 0, -1)};
  cpu::Hit hit;
  EXPECT_TRUE(cpu::intersect_scene(b, {}, ray, 0, 1e30f, hit));
  cpu::SurfaceHit s = cpu::surface_at(b, false, ray, hit);
  cpu::face_forward(s, ray.direction);
  return s;
}

} // namespace

TEST(Surface, FaceNormalWithoutVertexNormals) {
  for (bool reversed : {false, true}) {
    cpu::SurfaceHit s = hit_from_above(one_triangle(reversed, false), {0.25f, 0.25f});
    EXPECT_NEAR(s.normal.z, 1.0f, 1e-6f) << "faces the viewer";
    EXPECT_EQ(s.normal, s.shading_normal);
  }
}

TEST(Surface, VertexNormalsInterpolateAndOutvoteTheWinding) {
  for (bool reversed : {false, true}) {
    cpu::SurfaceHit s = hit_from_above(one_triangle(reversed, true), {0.0f, 0.5f});
    // halfway from v0 (+z) to v2 (tilted towards +y)
    glm::vec3 expected = glm::normalize(0.5f * glm::vec3(0, 0, 1) +
                                        0.5f * glm::normalize(glm::vec3(0, 1, 1)));
    EXPECT_NEAR(glm::length(s.shading_normal - expected), 0.0f, 1e-5f) << "reversed " << reversed;
    EXPECT_GT(glm::dot(s.shading_normal, s.normal), 0.0f);
  }
}

TEST(Surface, UvsInterpolate) {
  cpu::SurfaceHit s = hit_from_above(one_triangle(false, false), {0.25f, 0.5f});
  EXPECT_NEAR(s.uv.x, 0.25f, 1e-6f);
  EXPECT_NEAR(s.uv.y, 0.5f, 1e-6f);
}
