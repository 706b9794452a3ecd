// whitted.comp — Whitted-style ray tracing, direct lighting for now:
// ambient + Blinn–Phong diffuse and specular from each point light with its
// attenuation, hard shadows, the background for misses.
// (Whitted, "An Improved Illumination Model for Shaded Display", CACM 1980;
// Blinn, "Models of Light Reflection for Computer Synthesized Pictures", 1977.)
// C++ twin: host/cpu/whitted.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

#include "shared/scene_layout.h"

layout(constant_id = SPEC_SHADOWS) const uint shadows_enabled = 1u;

#include "lib/background.glsl"
#include "lib/lights.glsl"
#include "lib/scene_intersect.glsl"
#include "lib/surface.glsl"

vec3 integrate(Ray ray, uint pixel_index, uint sample_index) {
  // intersect next point
  Hit hit;
  if (!intersect_scene(ray, 0.0, 1e30, hit)) return background(ray.direction);

  // shading frame, turned to face the viewer
  SurfaceHit surface = surface_at(ray, hit);
  face_forward(surface, ray.direction);
  vec3 p = surface.position;
  vec3 n = surface.shading_normal;
  MaterialData m = materials[surface.material];

  // ambient, then each visible light
  vec3 radiance = m.ambient.rgb * globals.ambient_light.rgb;
  uint light_count = globals.counts.y;
  for (uint i = 0u; i < light_count; ++i) {
    LightData light = lights[i];
    vec3 to_light = light.position.xyz - p;
    float distance = length(to_light);
    vec3 l = to_light / distance;
    float n_dot_l = dot(n, l);
    if (n_dot_l <= 0.0) continue;
    if (shadows_enabled != 0u && light_occluded(p, surface.normal, light.position.xyz)) continue;
    radiance += light.intensity.rgb * light_attenuation(light, distance) *
                blinn_phong(m, n, l, -ray.direction);
  }
  return radiance;
}

#include "lib/sample_pixel.glsl"
