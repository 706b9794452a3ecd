// scene_bindings.glsl — the scene's storage buffers, as laid out in
// shaders/shared/scene_layout.h. Kernels include this once.
#ifndef VKRAY_LIB_SCENE_BINDINGS_GLSL
#define VKRAY_LIB_SCENE_BINDINGS_GLSL

#include "shared/scene_layout.h"

layout(std430, set = 0, binding = BINDING_GLOBALS) readonly buffer GlobalsBuffer {
  SceneGlobals globals;
};
// by buffer device address (kernels enable GL_EXT_buffer_reference and
// GL_EXT_buffer_reference_uvec2): no binding size limit
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer BvhNodes {
  BvhNode nodes[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Bvh4Nodes {
  Bvh4Node nodes[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Instances {
  InstanceData items[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Shapes {
  ShapeData items[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Meshes {
  MeshData items[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Materials {
  MaterialData items[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Lights {
  LightData items[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Motions {
  MotionData items[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Triangles {
  TriangleData triangles[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Attributes {
  TriangleAttributes attributes[];
};
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Colors {
  TriangleColors colors[];
};
// The small arrays by the same device addresses (SceneGlobals), under the
// names their bindings had: lavapipe loads a storage buffer's element lane by
// lane, each behind a bounds check and a branch, and a device address with
// one gather per component (bench/README.md, issue 13). The bindings stay in
// the descriptor set for the kernels that read them still (tests, bench).
#define tlas (BvhNodes(globals.tlas_address).nodes)
#define instances (Instances(globals.instances_address).items)
#define shapes (Shapes(globals.shapes_address).items)
#define meshes (Meshes(globals.meshes_address).items)
#define materials (Materials(globals.materials_address).items)
#define lights (Lights(globals.lights_address).items)
#define motions (Motions(globals.motions_address).items)

layout(std430, set = 0, binding = BINDING_FILM) buffer FilmBuffer {
  vec4 film[];  // rgb = sum of radiance, a = number of samples
};

layout(constant_id = SPEC_MOTION) const uint motion_enabled = 1u;
layout(constant_id = SPEC_TEXTURES) const uint textures_enabled = 1u;
layout(constant_id = SPEC_VERTEX_COLORS) const uint vertex_colors_enabled = 1u;

#define TEXTURE_TABLE_ADDRESS (globals.textures_address)
#define TEXEL_ADDRESS (globals.texels_address)
#include "lib/texture_bindings.glsl"

layout(push_constant) uniform Push {
  PushConstants push;
};

Bvh4Node load_blas_node_by_address(uint i) { return Bvh4Nodes(globals.blas_address).nodes[i]; }
TriangleData load_triangle_by_address(uint i) {
  return Triangles(globals.triangles_address).triangles[i];
}
#ifdef VKRAY_NODE_TEXELS
// (the kernel enables GL_EXT_samplerless_texture_functions: texelFetch on a
// texture buffer without a sampler)
layout(constant_id = SPEC_NODE_TEXELS) const uint node_texels = 1u;
layout(set = 0, binding = BINDING_BLAS_TEXELS) uniform utextureBuffer blas_texels;
layout(set = 0, binding = BINDING_TLAS_TEXELS) uniform utextureBuffer tlas_texels;
layout(set = 0, binding = BINDING_TRIANGLE_TEXELS) uniform utextureBuffer triangle_texels;
/// A BvhNode from its four texels, field by field as scene_layout.h lays it out.
BvhNode node_from_texels(uvec4 a, uvec4 b, uvec4 c, uvec4 d) {
  BvhNode n;
  n.left_min = uintBitsToFloat(a.xyz);
  n.left_index = a.w;
  n.left_max = uintBitsToFloat(b.xyz);
  n.left_count = b.w;
  n.right_min = uintBitsToFloat(c.xyz);
  n.right_index = c.w;
  n.right_max = uintBitsToFloat(d.xyz);
  n.right_count = d.w;
  return n;
}
/// A Bvh4Node from its seven texels.
Bvh4Node load_blas_node(uint i) {
  if (node_texels == 0u) return load_blas_node_by_address(i);
  int k = int(BVH4_NODE_TEXELS * i);
  Bvh4Node n;
  n.min_x = uintBitsToFloat(texelFetch(blas_texels, k));
  n.max_x = uintBitsToFloat(texelFetch(blas_texels, k + 1));
  n.min_y = uintBitsToFloat(texelFetch(blas_texels, k + 2));
  n.max_y = uintBitsToFloat(texelFetch(blas_texels, k + 3));
  n.min_z = uintBitsToFloat(texelFetch(blas_texels, k + 4));
  n.max_z = uintBitsToFloat(texelFetch(blas_texels, k + 5));
  uvec4 refs = texelFetch(blas_texels, k + 6);
  n.child = uint[4](refs.x, refs.y, refs.z, refs.w);
  return n;
}
BvhNode load_tlas_node(uint i) {
  if (node_texels == 0u) return tlas[i];
  int k = int(4u * i);
  return node_from_texels(texelFetch(tlas_texels, k), texelFetch(tlas_texels, k + 1),
                          texelFetch(tlas_texels, k + 2), texelFetch(tlas_texels, k + 3));
}
TriangleData load_triangle(uint i) {
  if (node_texels == 0u) return load_triangle_by_address(i);
  int k = int(3u * i);
  TriangleData t;
  t.v0 = uintBitsToFloat(texelFetch(triangle_texels, k));
  t.v1 = uintBitsToFloat(texelFetch(triangle_texels, k + 1));
  t.v2 = uintBitsToFloat(texelFetch(triangle_texels, k + 2));
  return t;
}
#else
Bvh4Node load_blas_node(uint i) { return load_blas_node_by_address(i); }
BvhNode load_tlas_node(uint i) { return tlas[i]; }
TriangleData load_triangle(uint i) { return load_triangle_by_address(i); }
#endif
TriangleAttributes load_attributes(uint i) {
  return Attributes(globals.attributes_address).attributes[i];
}
TriangleColors load_colors(uint i) { return Colors(globals.colors_address).colors[i]; }

#endif
