// lights.glsl — the lights of the scene's `lights` array, which both
// integrators sample (the path tracer through emitters.glsl), and the
// Blinn–Phong reflection the Whitted integrator shades with. Point lights;
// spot lights, point lights whose intensity falls off about an axis (the
// smooth cone of glTF's KHR_lights_punctual and CENG795); directional
// lights, at infinity (pbrt-v4 DistantLight); sphere lights, which are point
// lights whose shadow rays aim at points of the sphere (soft shadows); and
// quad and disk area lights, sampled by area (Cook, Porter and Carpenter,
// "Distributed Ray Tracing", SIGGRAPH 1984). C++ twin: host/cpu/lights.cpp.
#ifndef VKRAY_LIB_LIGHTS_GLSL
#define VKRAY_LIB_LIGHTS_GLSL

#include "lib/sampling.glsl"
#include "lib/scene_intersect.glsl"
#include "lib/scene_types.glsl"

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
  float specular = n_dot_h > 0.0 ? pow(n_dot_h, m.shininess) : 0.0;
  return m.diffuse.rgb * dot(n, l) + m.specular.rgb * specular;
}

/// A spot light's falloff towards unit direction w (leaving the light):
/// t^exponent, t = clamp((cos θ - cos_outer) / (cos_inner - cos_outer), 0, 1)
/// with θ the angle from the axis: 1 inside the inner cone, 0 outside the
/// outer one, a hard edge when the two are equal.
float spot_falloff(LightData light, vec3 w) {
  float cos_theta = dot(w, light.edge_u.xyz);
  float cos_inner = light.cos_inner, cos_outer = light.cos_outer;
  if (cos_theta >= cos_inner) return 1.0;
  if (cos_theta <= cos_outer) return 0.0;
  return pow((cos_theta - cos_outer) / (cos_inner - cos_outer), light.falloff_exponent);
}

/// How many shadow samples a light takes at each shading point: `samples`
/// (--soft-shadows) for lights with an extent, 1 for point lights and when
/// samples is 0 (--no-soft-shadows: every light is a point at its centre);
/// spot and directional lights are delta lights: 1.
uint light_sample_count(LightData light, uint samples) {
  uint type = live_type(light_types, light.type);
  bool extent = type == LIGHT_QUAD || type == LIGHT_DISK ||
                (type == LIGHT_SPHERE && light.radius > 0.0);
  return extent && samples > 0u ? samples : 1u;
}

/// A point of the light seen from p, and the light arriving at p from it
/// (before the BRDF and p's cosine).
struct LightSample {
  vec3 position;
  vec3 radiance;
};

/// The light's point for u in [0, 1)^2; with `soft` false, its centre.
/// Quads and disks: uniform by area, radiance x area x |cos| x attenuation.
/// Spheres: a direction uniform in the cone the sphere subtends from p
/// (pbrt-v4 SphereShape::Sample), the point where it meets the sphere, and
/// the point light's intensity x attenuation at the centre's distance.
/// Spot lights: their centre, intensity x attenuation x spot_falloff.
/// Directional lights: a point 1e18 back along the direction (far, yet its
/// squared distance fits a float), the irradiance unattenuated.
LightSample sample_light(LightData light, vec3 p, vec2 u, bool soft) {
  uint type = live_type(light_types, light.type);
  vec3 centre = light.position.xyz;
  LightSample s;
  if (type == LIGHT_DIRECTIONAL) {
    s.position = p - 1e18 * light.edge_u.xyz;
    s.radiance = light.intensity.rgb;
    return s;
  }
  s.position = centre;
  if (type == LIGHT_QUAD || type == LIGHT_DISK) {
    if (soft) {
      if (type == LIGHT_QUAD) {
        s.position += (u.x - 0.5) * light.edge_u.xyz + (u.y - 0.5) * light.edge_v.xyz;
      } else {
        vec2 d = sample_uniform_disk_concentric(u);
        s.position += d.x * light.edge_u.xyz + d.y * light.edge_v.xyz;
      }
    }
    vec3 n = normalize(cross(light.edge_u.xyz, light.edge_v.xyz));
    vec3 to_p = p - s.position;
    float distance = length(to_p);
    float cos_light = abs(dot(n, to_p)) / distance;
    s.radiance = light.intensity.rgb *
                 (light.area * cos_light * light_attenuation(light, distance));
    return s;
  }
  vec3 to_centre = centre - p;
  float d2 = dot(to_centre, to_centre);
  float r = light.radius;
  if (type == LIGHT_SPHERE && soft && d2 > r * r) {
    float d = sqrt(d2);
    float cos_max = sqrt(max(0.0, 1.0 - r * r / d2));
    vec3 dir = to_world(sample_uniform_cone(u, cos_max), to_centre / d);
    float b = dot(dir, to_centre);
    float t = b - sqrt(max(b * b - (d2 - r * r), 0.0));
    s.position = p + t * dir;
  }
  float d = sqrt(d2);
  s.radiance = light.intensity.rgb * light_attenuation(light, d);
  if (type == LIGHT_SPOT) s.radiance *= spot_falloff(light, -to_centre / d);
  return s;
}

/// Is the segment from p (offset along n by the shadow epsilon) to q blocked
/// at `time` within `reach` of its length (1: up to q)? `alpha_key` is the
/// shadow ray's coverage key.
bool segment_occluded(vec3 p, vec3 n, vec3 q, float time, uint alpha_key, float reach) {
  Ray shadow;
  shadow.origin = p + globals.shadow_epsilon * n;
  vec3 to_q = q - shadow.origin;
  float distance = length(to_q);
  shadow.direction = to_q / distance;
  shadow.time = time;
  // occluders closer than the epsilon are ignored as well: a point on a
  // concave edge (two walls meeting) may round to just outside the other wall
  return occluded(shadow, globals.shadow_epsilon, distance * reach, alpha_key);
}

/// Is the segment from p to the light blocked at `time` (segment_occluded)?
bool light_occluded(vec3 p, vec3 n, vec3 light_position, float time, uint alpha_key) {
  return segment_occluded(p, n, light_position, time, alpha_key, 1.0);
}

#endif
