// surface.h — C++ twin of shaders/lib/surface.glsl.
#pragma once

#include "core/ray.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The surface at a hit, in world space unless named object_.
struct SurfaceHit {
  glm::vec3 position{0};
  glm::vec3 normal{0};         ///< unit geometric normal, outward (not yet facing the ray)
  glm::vec3 shading_normal{0}; ///< unit; interpolated vertex normals on smooth meshes
  glm::vec2 uv{0};
  uint32_t material = 0;
  glm::vec3 object_point{0};   ///< the hit in the instance's object space (procedural textures)
  glm::vec3 dpdu{0};           ///< dp/du: zero where there is no parameterisation (mesh boxes,
  glm::vec3 dpdv{0};           ///< degenerate uvs, a sphere's poles)
  glm::vec3 object_dpdu{0};    ///< the same in object space
  glm::vec3 object_dpdv{0};
  glm::vec4 color{1};          ///< linear RGBA vertex colour, interpolated; 1 without one
};

/// Barycentric coordinates (of v1, v2) of point p in triangle (v0, v1, v2).
glm::vec2 triangle_barycentrics(glm::vec3 p, glm::vec3 v0, glm::vec3 v1, glm::vec3 v2);
/// dp/du and dp/dv of triangle (p0, p1, p2) with uvs (uv0, uv1, uv2), as
/// pbrt-v4's Triangle::InteractionFromIntersection solves them; zero when the
/// uvs are degenerate (|determinant| < 1e-9).
void triangle_derivatives(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec2 uv0, glm::vec2 uv1,
                          glm::vec2 uv2, glm::vec3& dpdu, glm::vec3& dpdv);
/// The surface at a hit: position, normals, uv, material, object-space point,
/// the derivatives dp/du, dp/dv (object and world space) and the vertex colour.
SurfaceHit surface_at(const SceneBuffers& scene, bool mesh_bounds, const Ray& ray, const Hit& hit);
/// Turns both normals to the side the ray came from.
void face_forward(SurfaceHit& s, glm::vec3 direction);

} // namespace vkray::cpu
