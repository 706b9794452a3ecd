// triangle_attributes.glsl — a mesh triangle's interpolated attributes at
// barycentrics b (the weights of vertices 1 and 2): its uv and its vertex
// colour, for the surface at a hit and for the alpha test inside traversal.
// C++ twin: host/cpu/triangle_attributes.cpp.
#ifndef VKRAY_LIB_TRIANGLE_ATTRIBUTES_GLSL
#define VKRAY_LIB_TRIANGLE_ATTRIBUTES_GLSL

#include "lib/scene_bindings.glsl"

/// The uv of a triangle at barycentrics b (the weights of vertices 1 and 2),
/// interpolated from its attributes (scene_layout.h TriangleAttributes).
vec2 triangle_uv(TriangleAttributes a, vec2 b) {
  vec2 uv0 = vec2(a.u0, a.v0), uv1 = vec2(a.u1, a.v1), uv2 = vec2(a.u2, a.v2);
  precise vec2 uv = (1.0 - b.x - b.y) * uv0 + b.x * uv1 + b.y * uv2;
  return uv;
}

/// The vertex colour at barycentrics b (of c1, c2) of a triangle whose
/// vertices have colours c (Gouraud's linear interpolation, as glTF 2.0
/// section 3.7.2.1 interpolates COLOR_0).
vec4 triangle_color(TriangleColors c, vec2 b) {
  return (1.0 - b.x - b.y) * c.c0 + b.x * c.c1 + b.y * c.c2;
}

/// The vertex colour of mesh `mesh` at triangle `primitive` (a global index
/// in leaf order), barycentrics b; 1 when the mesh has none.
vec4 mesh_color(MeshData mesh, uint primitive, vec2 b) {
  if (vertex_colors_enabled == 0u || mesh.first_color == VERTEX_COLORS_NONE) return vec4(1.0);
  return triangle_color(load_colors(mesh.first_color + (primitive - mesh.first_triangle)), b);
}

#endif
