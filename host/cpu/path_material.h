// path_material.h — C++ twin of shaders/lib/path_material.glsl.
#pragma once

#include "cpu/bsdf.h"
#include "shared/scene_layout.h"

namespace vkray::cpu {

/// The BSDF of material m (its textures already applied).
Bsdf make_bsdf(const MaterialData& m);

} // namespace vkray::cpu
