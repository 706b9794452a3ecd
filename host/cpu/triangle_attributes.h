// triangle_attributes.h — C++ twin of shaders/lib/triangle_attributes.glsl:
// a mesh triangle's uv and vertex colour at barycentrics b (the weights of
// vertices 1 and 2).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The uv of a triangle at barycentrics b (the weights of vertices 1 and 2).
glm::vec2 triangle_uv(const TriangleAttributes& a, glm::vec2 b);
/// The vertex colour at barycentrics b (of c1, c2) of a triangle whose
/// vertices have colours c (linear interpolation, as glTF interpolates COLOR_0).
glm::vec4 triangle_color(const TriangleColors& c, glm::vec2 b);
/// The vertex colour of `mesh` at triangle `primitive` (a global index in
/// leaf order), barycentrics b; 1 when the mesh has none.
glm::vec4 mesh_color(const SceneBuffers& scene, const MeshData& mesh, uint32_t primitive, glm::vec2 b);

} // namespace vkray::cpu
