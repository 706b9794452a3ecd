// film.h — linear float RGBA accumulation, the same on both back ends.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/image.h"

namespace vkray {

/// The AOV images of a film, each the mean over its pixels' samples
/// (definitions: shaders/lib/aov.glsl).
struct AovImages {
  Image albedo; ///< rgb in [0, 1], alpha 1
  Image normal; ///< rgb = world-space shading normal (0 for misses), alpha 1
  Image depth;  ///< rgb = camera-ray distance (0 for misses), alpha 1
};

/// Per pixel: rgb = sum of sample radiance, a = number of samples taken.
/// This is the layout of the GPU's film buffer (BINDING_FILM). With AOVs,
/// aov_sums holds AOV_FILM_STRIDE sums per pixel over the same samples, the
/// layout of BINDING_AOV_FILM (scene_layout.h); without, it is empty.
struct Film {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec4> sums;
  std::vector<glm::vec4> aov_sums;

  Film() = default;
  Film(uint32_t w, uint32_t h, bool aovs = false);

  /// Mean radiance per pixel (alpha 1); pixels with no sample are black.
  Image resolve() const;
  /// Whether the film accumulates AOVs.
  bool has_aovs() const { return !aov_sums.empty(); }
  /// Mean albedo, normal and depth per pixel; pixels with no sample are 0.
  /// Empty images when the film has no AOVs.
  AovImages resolve_aovs() const;
  /// Fewest samples any pixel has.
  uint32_t min_samples() const;
};

} // namespace vkray
