// film.h — linear float RGBA accumulation, the same on both back ends.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "core/image.h"

namespace vkray {

/// Per pixel: rgb = sum of sample radiance, a = number of samples taken.
/// This is the layout of the GPU's film buffer (BINDING_FILM).
struct Film {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<glm::vec4> sums;

  Film() = default;
  Film(uint32_t w, uint32_t h) : width(w), height(h), sums(size_t(w) * h, glm::vec4(0)) {}

  /// Mean radiance per pixel (alpha 1); pixels with no sample are black.
  Image resolve() const;
  /// Fewest samples any pixel has.
  uint32_t min_samples() const;
};

} // namespace vkray
