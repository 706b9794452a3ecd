// scene_types.cpp — see scene_types.h.
#include "gpu/scene_types.h"

namespace vkray::gpu {

SceneTypes scene_types(const SceneBuffers& scene) {
  SceneTypes types;
  for (const InstanceData& instance : scene.instances) {
    if (instance.type == INSTANCE_SHAPE)
      types.shapes |= 1u << scene.shapes[instance.index].type;
    else
      types.meshes = true;
  }
  for (const MaterialData& material : scene.materials) types.bsdfs |= 1u << material.bsdf_type;
  for (const LightData& light : scene.lights) types.lights |= 1u << light.type;
  for (const EmitterData& emitter : scene.emitters) types.emitters |= 1u << emitter.type;
  return types;
}

} // namespace vkray::gpu
