// aov.h — C++ twin of shaders/lib/aov.glsl: one camera sample's auxiliary
// images for denoisers (albedo, normal, depth; definitions there).
#pragma once

#include <glm/glm.hpp>

namespace vkray::cpu {

/// One camera sample's AOVs.
struct AovSample {
  glm::vec3 albedo{0.0f};
  glm::vec3 normal{0.0f};
  float depth = 0.0f;
};

/// What a sample that hits nothing has before the integrator fills it in.
inline AovSample aov_miss() { return {}; }

/// The albedo of an escaped ray: the background radiance, clamped to [0, 1].
inline glm::vec3 aov_background_albedo(glm::vec3 background_radiance) {
  return glm::clamp(background_radiance, glm::vec3(0.0f), glm::vec3(1.0f));
}

} // namespace vkray::cpu
