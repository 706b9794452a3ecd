// lights.glsl — point lights and the Blinn–Phong reflection of the Whitted
// integrator. C++ twin: host/cpu/lights.cpp.
#ifndef VKRAY_LIB_LIGHTS_GLSL
#define VKRAY_LIB_LIGHTS_GLSL

#include "lib/scene_intersect.glsl"

/// 1 / (c0 + c1 d + c2 d^2); the default (0, 0, 1) is the inverse square law.
float light_attenuation(LightData light, float distance) {
  vec3 c = light.attenuation.xyz;
  return 1.0 / (c.x + c.y * distance + c.z * distance * distance);
}

/// Blinn–Phong reflection towards `v` of light arriving from `l` (all unit,
/// n facing the viewer, n.l > 0): kd (n.l) + ks (n.h)^shininess.
vec3 blinn_phong(MaterialData m, vec3 n, vec3 l, vec3 v) {
  vec3 h = normalize(l + v);
  float n_dot_h = max(dot(n, h), 0.0);
  float specular = n_dot_h > 0.0 ? pow(n_dot_h, m.specular.w) : 0.0;
  return m.diffuse.rgb * dot(n, l) + m.specular.rgb * specular;
}

/// Is the segment from p (offset along n by the shadow epsilon) to the light blocked?
bool light_occluded(vec3 p, vec3 n, vec3 light_position) {
  Ray shadow;
  shadow.origin = p + globals.params.x * n;
  vec3 to_light = light_position - shadow.origin;
  float distance = length(to_light);
  shadow.direction = to_light / distance;
  return occluded(shadow, 0.0, distance);
}

#endif
