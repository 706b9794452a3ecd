// triangle_attributes.cpp — see triangle_attributes.h; follows
// shaders/lib/triangle_attributes.glsl.
#include "cpu/triangle_attributes.h"

namespace vkray::cpu {

glm::vec2 triangle_uv(const TriangleAttributes& a, glm::vec2 b) {
  glm::vec2 uv0(a.u0, a.v0), uv1(a.u1, a.v1), uv2(a.u2, a.v2);
  return (1.0f - b.x - b.y) * uv0 + b.x * uv1 + b.y * uv2;
}

glm::vec4 triangle_color(const TriangleColors& c, glm::vec2 b) {
  return (1.0f - b.x - b.y) * c.c0 + b.x * c.c1 + b.y * c.c2;
}

glm::vec4 mesh_color(const SceneBuffers& scene, const MeshData& mesh, uint32_t primitive, glm::vec2 b) {
  if (mesh.first_color == VERTEX_COLORS_NONE) return glm::vec4(1);
  return triangle_color(scene.colors[mesh.first_color + (primitive - mesh.first_triangle)], b);
}

} // namespace vkray::cpu
