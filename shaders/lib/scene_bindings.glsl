// scene_bindings.glsl — the scene's storage buffers, as laid out in
// shaders/shared/scene_layout.h. Kernels include this once.
#ifndef VKRAY_LIB_SCENE_BINDINGS_GLSL
#define VKRAY_LIB_SCENE_BINDINGS_GLSL

#include "shared/scene_layout.h"

layout(std430, set = 0, binding = BINDING_GLOBALS) readonly buffer GlobalsBuffer {
  SceneGlobals globals;
};
layout(std430, set = 0, binding = BINDING_MATERIALS) readonly buffer MaterialBuffer {
  MaterialData materials[];
};
layout(std430, set = 0, binding = BINDING_LIGHTS) readonly buffer LightBuffer {
  LightData lights[];
};
layout(std430, set = 0, binding = BINDING_INSTANCES) readonly buffer InstanceBuffer {
  InstanceData instances[];
};
layout(std430, set = 0, binding = BINDING_SHAPES) readonly buffer ShapeBuffer {
  ShapeData shapes[];
};
layout(std430, set = 0, binding = BINDING_MESHES) readonly buffer MeshBuffer {
  MeshData meshes[];
};
layout(std430, set = 0, binding = BINDING_TLAS) readonly buffer TlasBuffer {
  BvhNode tlas[];
};
layout(std430, set = 0, binding = BINDING_BLAS) readonly buffer BlasBuffer {
  BvhNode blas[];
};
layout(std430, set = 0, binding = BINDING_TRIANGLES) readonly buffer TriangleBuffer {
  TriangleData triangles[];
};
layout(std430, set = 0, binding = BINDING_ATTRIBUTES) readonly buffer AttributeBuffer {
  TriangleAttributes attributes[];
};
layout(std430, set = 0, binding = BINDING_FILM) buffer FilmBuffer {
  vec4 film[];  // rgb = sum of radiance, a = number of samples
};

layout(push_constant) uniform Push {
  PushConstants push;
};

#endif
