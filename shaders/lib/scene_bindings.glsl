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
layout(buffer_reference, std430, buffer_reference_align = 16) readonly buffer Emitters {
  EmitterData items[];
};
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer InstanceEmitters {
  uint items[];
};
// The small arrays by the same device addresses (SceneGlobals), under the
// names their bindings had; the renderer's kernels read them through texel
// buffers instead (lib/scene_texels.glsl), and by these where SPEC_NODE_TEXELS
// is 0. The bindings stay in the descriptor set for the kernels that read them
// still (tests, bench).
#define tlas (BvhNodes(globals.tlas_address).nodes)
#define instances (Instances(globals.instances_address).items)
#define shapes (Shapes(globals.shapes_address).items)
#define meshes (Meshes(globals.meshes_address).items)
#define materials (Materials(globals.materials_address).items)
#define lights (Lights(globals.lights_address).items)
#define motions (Motions(globals.motions_address).items)
#define emitters (Emitters(globals.emitters_address).items)
#define instance_emitters (InstanceEmitters(globals.instance_emitters_address).items)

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

TriangleAttributes load_attributes(uint i) {
  return Attributes(globals.attributes_address).attributes[i];
}
TriangleColors load_colors(uint i) { return Colors(globals.colors_address).colors[i]; }

// load_instance(), load_material(), load_blas_node(), ...: each array's
// element through its texel buffer or by device address
#include "lib/scene_texels.glsl"

#endif
