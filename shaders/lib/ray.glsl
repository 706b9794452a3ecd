// ray.glsl — the ray and hit records. C++ twin: host/core/ray.h.
#ifndef VKRAY_LIB_RAY_GLSL
#define VKRAY_LIB_RAY_GLSL

/// A ray; `direction` is always unit length; `time` is when in the
/// shutter interval it travels (moving instances are placed at that time).
struct Ray {
  vec3 origin;
  vec3 direction;
  float time;
};

/// The nearest hit found so far.
struct Hit {
  float t;         ///< parameter of the world-space ray
  uint instance;   ///< index into instances[]
  uint primitive;  ///< index into triangles[] for a mesh instance; 0 for a shape
};

vec3 ray_at(Ray ray, float t) { return ray.origin + t * ray.direction; }

#endif
