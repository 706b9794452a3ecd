// heatmap.h — C++ twin of shaders/lib/heatmap.glsl.
#pragma once

#include <glm/glm.hpp>

namespace vkray::cpu {

/// Black, blue, cyan, green, yellow, red, white for x = 0, 1/6, ... 1 (clamped).
inline glm::vec3 heatmap(float x) {
  x = glm::clamp(x, 0.0f, 1.0f) * 6.0f;
  if (x < 1.0f) return {0.0f, 0.0f, x};
  if (x < 2.0f) return {0.0f, x - 1.0f, 1.0f};
  if (x < 3.0f) return {0.0f, 1.0f, 3.0f - x};
  if (x < 4.0f) return {x - 3.0f, 1.0f, 0.0f};
  if (x < 5.0f) return {1.0f, 5.0f - x, 0.0f};
  return {1.0f, x - 5.0f, x - 5.0f};
}

} // namespace vkray::cpu
