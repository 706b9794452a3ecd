// ray.h — C++ twin of shaders/lib/ray.glsl.
// It lives in core/ rather than cpu/ because the host build (render/'s
// compile_scene and environment tables) needs it as well as the CPU
// reference, and imports run only downward (scripts/check_includes.py);
// it keeps the cpu:: namespace of the twins.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace vkray::cpu {

/// A ray; `direction` is always unit length; `time` is when in the
/// shutter interval it travels (moving instances are placed at that time).
struct Ray {
  glm::vec3 origin{0};
  glm::vec3 direction{0, 0, 1};
  float time = 0;
};

/// The nearest hit found so far.
struct Hit {
  float t = 0;            ///< parameter of the world-space ray
  uint32_t instance = 0;  ///< index into SceneBuffers::instances
  uint32_t primitive = 0; ///< index into triangles for a mesh instance; 0 for a shape
};

inline glm::vec3 ray_at(const Ray& ray, float t) { return ray.origin + t * ray.direction; }

} // namespace vkray::cpu
