// alpha_mask.h — C++ twin of shaders/lib/alpha_mask.glsl: alpha-masked
// triangles (glTF 2.0 alphaMode MASK). A triangle hit is a hole when
// MaterialData.alpha.y times the diffuse image texture's alpha at the hit's
// uv (when textures are on) times the vertex colour's alpha is below the
// material's cutoff MaterialData.alpha.x.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The alpha cutoff of a material: 0 when it is opaque (nothing is cut).
float material_alpha_cutoff(const SceneBuffers& scene, uint32_t material);
/// Whether `triangle` of mesh `mesh`, drawn with `material` whose cutoff is
/// `cutoff` (> 0), is a hole at barycentrics b.
bool alpha_masked(const SceneBuffers& scene, uint32_t material, float cutoff, uint32_t mesh,
                  uint32_t triangle, glm::vec2 b);

} // namespace vkray::cpu
