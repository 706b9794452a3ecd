// scene_types.cpp — see scene_types.h.
#include "gpu/scene_types.h"

namespace vkray::gpu {

SceneTypes scene_types(const SceneBuffers& scene) {
  SceneTypes types;
  for (const InstanceData& instance : scene.instances) {
    if (instance.info.x == INSTANCE_SHAPE)
      types.shapes |= 1u << scene.shapes[instance.info.y].info.x;
    else
      types.meshes = true;
  }
  for (const MaterialData& material : scene.materials) types.bsdfs |= 1u << uint32_t(material.ambient.w);
  for (const LightData& light : scene.lights) types.lights |= 1u << uint32_t(light.position.w);
  for (const EmitterData& emitter : scene.emitters) types.emitters |= 1u << emitter.info.x;
  return types;
}

} // namespace vkray::gpu
