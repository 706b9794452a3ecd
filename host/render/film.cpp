// film.cpp — resolving the accumulated film into an image.
#include "render/film.h"

#include <algorithm>
#include <limits>

#include "shared/scene_layout.h"

namespace vkray {

Film::Film(uint32_t w, uint32_t h, bool aovs)
    : width(w), height(h), sums(size_t(w) * h, glm::vec4(0)),
      aov_sums(aovs ? size_t(w) * h * AOV_FILM_STRIDE : 0, glm::vec4(0)) {}

Image Film::resolve() const {
  Image image(width, height);
  for (size_t i = 0; i < sums.size(); ++i) {
    const glm::vec4& s = sums[i];
    glm::vec3 mean = s.w > 0 ? glm::vec3(s) / s.w : glm::vec3(0);
    image.pixels[i] = glm::vec4(mean, 1.0f);
  }
  return image;
}

AovImages Film::resolve_aovs() const {
  if (!has_aovs()) return {};
  AovImages aovs{Image(width, height), Image(width, height), Image(width, height)};
  for (size_t i = 0; i < sums.size(); ++i) {
    float n = sums[i].w;
    const glm::vec4& albedo_depth = aov_sums[AOV_FILM_STRIDE * i + AOV_FILM_ALBEDO_DEPTH];
    const glm::vec4& normal = aov_sums[AOV_FILM_STRIDE * i + AOV_FILM_NORMAL];
    if (!(n > 0)) continue;
    aovs.albedo.pixels[i] = glm::vec4(glm::vec3(albedo_depth) / n, 1.0f);
    aovs.normal.pixels[i] = glm::vec4(glm::vec3(normal) / n, 1.0f);
    aovs.depth.pixels[i] = glm::vec4(glm::vec3(albedo_depth.w / n), 1.0f);
  }
  return aovs;
}

uint32_t Film::min_samples() const {
  if (sums.empty()) return 0;
  float fewest = std::numeric_limits<float>::max();
  for (const glm::vec4& s : sums) fewest = std::min(fewest, s.w);
  return uint32_t(fewest);
}

} // namespace vkray
