// surface.h — C++ twin of shaders/lib/surface.glsl.
#pragma once

#include "cpu/ray.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The surface at a hit, in world space.
struct SurfaceHit {
  glm::vec3 position{0};
  glm::vec3 normal{0};         ///< unit geometric normal, outward (not yet facing the ray)
  glm::vec3 shading_normal{0}; ///< unit; interpolated vertex normals on smooth meshes
  glm::vec2 uv{0};
  uint32_t material = 0;
};

/// Barycentric coordinates (of v1, v2) of point p in triangle (v0, v1, v2).
glm::vec2 triangle_barycentrics(glm::vec3 p, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2);
SurfaceHit surface_at(const SceneBuffers& scene, bool mesh_bounds, const Ray& ray, const Hit& hit);
/// Turns both normals to the side the ray came from.
void face_forward(SurfaceHit& s, glm::vec3 direction);

} // namespace vkray::cpu
