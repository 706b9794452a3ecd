// material_textures.cpp — see material_textures.h.
#include "cpu/material_textures.h"

namespace vkray::cpu {

void apply_textures(const SceneBuffers& /*scene*/, MaterialData& /*m*/, SurfaceHit& /*s*/) {}

} // namespace vkray::cpu
