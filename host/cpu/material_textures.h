// material_textures.h — C++ twin of shaders/lib/material_textures.glsl.
#pragma once

#include "cpu/surface.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// Replaces m's textured colours by the textures' values at s and bends
/// s.shading_normal by its normal or bump map. No-op while the slots are empty.
void apply_textures(const SceneBuffers& scene, MaterialData& m, SurfaceHit& s);

} // namespace vkray::cpu
