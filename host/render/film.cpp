// film.cpp — resolving the accumulated film into an image.
#include "render/film.h"

#include <algorithm>
#include <limits>

namespace vkray {

Image Film::resolve() const {
  Image image(width, height);
  for (size_t i = 0; i < sums.size(); ++i) {
    const glm::vec4& s = sums[i];
    glm::vec3 mean = s.w > 0 ? glm::vec3(s) / s.w : glm::vec3(0);
    image.pixels[i] = glm::vec4(mean, 1.0f);
  }
  return image;
}

uint32_t Film::min_samples() const {
  if (sums.empty()) return 0;
  float fewest = std::numeric_limits<float>::max();
  for (const glm::vec4& s : sums) fewest = std::min(fewest, s.w);
  return uint32_t(fewest);
}

} // namespace vkray
