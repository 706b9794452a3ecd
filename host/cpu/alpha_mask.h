// alpha_mask.h — C++ twin of shaders/lib/alpha_mask.glsl: alpha-masked and
// blended triangles (glTF 2.0 alphaMode MASK and BLEND; blend is stochastic,
// each ray keeping the surface with probability alpha). A triangle hit is a hole when
// MaterialData.alpha_factor times the diffuse image texture's alpha at the hit's
// uv (when textures are on) times the vertex colour's alpha is below the
// material's cutoff MaterialData.alpha_cutoff.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The alpha cutoff of a material: 0 when it is opaque (nothing is cut),
/// ALPHA_BLEND (negative) for stochastic coverage.
float material_alpha_cutoff(const SceneBuffers& scene, uint32_t material);
/// The alpha of `triangle` of mesh `mesh`, drawn with `material`, at barycentrics b.
float surface_alpha(const SceneBuffers& scene, uint32_t material, uint32_t mesh, uint32_t triangle,
                    glm::vec2 b);
/// A ray's uniform number in [0, 1) for `triangle`, from its coverage key
/// (stochastic transparency, Enderton et al. 2010).
float coverage_sample(uint32_t key, uint32_t triangle);
/// Whether `triangle` of mesh `mesh`, drawn with `material` whose cutoff is
/// `cutoff` (!= 0), is a hole at barycentrics b for the ray with coverage key
/// `key`: below the cutoff (mask), or at or past a random threshold (blend).
bool alpha_masked(const SceneBuffers& scene, uint32_t material, float cutoff, uint32_t mesh,
                  uint32_t triangle, glm::vec2 b, uint32_t key);

} // namespace vkray::cpu
