// scene_types.h — which types of each family a scene holds, for the
// SPEC_*_TYPES specialization constants (shaders/lib/scene_types.glsl):
// a kernel compiles only the code of the types the scene uses.
#ifndef VKRAY_GPU_SCENE_TYPES_H
#define VKRAY_GPU_SCENE_TYPES_H

#include <cstdint>

#include "render/scene_buffers.h"

namespace vkray::gpu {

/// One bit per tag present, 1u << SHAPE_* etc.
struct SceneTypes {
  uint32_t shapes = 0;   ///< analytic shapes that instances place
  uint32_t bsdfs = 0;    ///< the materials' BSDF_* types
  uint32_t lights = 0;   ///< LIGHT_* of the scene's lights
  uint32_t emitters = 0; ///< EMITTER_* that next-event estimation samples
  bool meshes = false;   ///< some instance places a mesh
};

/// The types `scene` holds.
SceneTypes scene_types(const SceneBuffers& scene);

} // namespace vkray::gpu

#endif
