// whitted.comp — Whitted ray tracing (Whitted, "An Improved Illumination
// Model for Shaded Display", CACM 1980): at each hit, local Blinn–Phong
// shading (Blinn 1977) from every point light with hard shadows, plus a
// mirror-reflected and a refracted ray, weighted by the material's colours
// (phong), by the Fresnel equations (dielectric) or by conductor Fresnel.
// GLSL has no recursion: the ray tree is walked with an explicit stack, its
// rays numbered as a binary heap (root 1, reflection 2i, refraction 2i + 1).
// Beer's law attenuates rays travelling inside a material; points inside a
// medium get no direct shading. C++ twin: host/cpu/whitted.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

#include "shared/scene_layout.h"

layout(constant_id = SPEC_SHADOWS) const uint shadows_enabled = 1u;

#include "lib/background.glsl"
#include "lib/fresnel.glsl"
#include "lib/lights.glsl"
#include "lib/scene_intersect.glsl"
#include "lib/surface.glsl"

/// One ray of the tree still to trace.
struct RayTask {
  Ray ray;
  vec3 start;      ///< the surface point it leaves (its origin before the epsilon offset)
  vec3 throughput; ///< what its radiance is worth at the camera
  uint depth;      ///< 1 for the camera ray
  uint heap;       ///< its number in the ray tree
};

/// Ambient + Blinn–Phong from each visible light at a surface facing `view`.
vec3 local_shading(SurfaceHit surface, MaterialData m, vec3 view) {
  vec3 p = surface.position;
  vec3 n = surface.shading_normal;
  vec3 radiance = m.ambient.rgb * globals.ambient_light.rgb;
  uint light_count = globals.counts.y;
  for (uint i = 0u; i < light_count; ++i) {
    LightData light = lights[i];
    vec3 to_light = light.position.xyz - p;
    float distance = length(to_light);
    vec3 l = to_light / distance;
    if (dot(n, l) <= 0.0) continue;
    if (shadows_enabled != 0u && light_occluded(p, surface.normal, light.position.xyz)) continue;
    radiance += light.intensity.rgb * light_attenuation(light, distance) * blinn_phong(m, n, l, view);
  }
  return radiance;
}

bool positive(vec3 c) { return any(greaterThan(c, vec3(0.0))); }

vec3 integrate(Ray camera_ray, vec2 film_point, uint pixel_index, uint sample_index) {
  RayTask stack[MAX_RAY_DEPTH + 1u];
  uint sp = 0u;
  stack[sp++] = RayTask(camera_ray, camera_ray.origin, vec3(1.0), 1u, 1u);
  vec3 radiance = vec3(0.0);
  uint max_depth = globals.settings.y;
  float epsilon = globals.params.x;
  while (sp > 0u) {
    RayTask task = stack[--sp];
    vec3 d = task.ray.direction;

    // intersect next point
    Hit hit;
    if (!intersect_scene(task.ray, 0.0, 1e30, hit)) {
      radiance += task.throughput * background(d, film_point);
      continue;
    }
    SurfaceHit surface = surface_at(task.ray, hit);
    bool entering = dot(surface.normal, d) < 0.0;
    face_forward(surface, d);
    MaterialData m = materials[surface.material];
    uint type = uint(m.reflectivity.w);
    bool transmissive = type == MATERIAL_DIELECTRIC || positive(m.transparency.rgb);

    // Beer's law over the segment just travelled inside this material
    vec3 throughput = task.throughput;
    if (!entering) throughput *= exp(-m.absorption.rgb * distance(surface.position, task.start));
    if (entering || !transmissive) radiance += throughput * local_shading(surface, m, -d);
    if (task.depth >= max_depth) continue;

    // how much goes to the reflected and the refracted ray
    float cos_i = dot(surface.normal, -d);
    float eta = entering ? m.transparency.w : 1.0 / m.transparency.w; // n_t / n_i
    vec3 kr, kt;
    if (type == MATERIAL_DIELECTRIC) {
      float f = uint(m.absorption.w) == FRESNEL_SCHLICK ? fresnel_schlick(cos_i, eta)
                                                        : fresnel_dielectric(cos_i, eta);
      kr = vec3(f);
      kt = vec3(1.0 - f);
    } else if (type == MATERIAL_CONDUCTOR) {
      kr = fresnel_conductor(cos_i, m.eta.rgb, m.k.rgb);
      kt = vec3(0.0);
    } else {
      kr = m.reflectivity.rgb;
      kt = m.transparency.rgb;
    }
    vec3 refracted = vec3(0.0);
    bool refracts = positive(kt) && refract_direction(d, surface.normal, 1.0 / eta, refracted);
    if (positive(kt) && !refracts) {
      kr += kt; // total internal reflection: what would pass is reflected
      kt = vec3(0.0);
    }

    // spawn: refraction below reflection, so reflection is traced first
    if (refracts) {
      Ray r = Ray(surface.position - epsilon * surface.normal, refracted, task.ray.time);
      stack[sp++] = RayTask(r, surface.position, throughput * kt, task.depth + 1u, 2u * task.heap + 1u);
    }
    if (positive(kr)) {
      Ray r = Ray(surface.position + epsilon * surface.normal, reflect(d, surface.normal), task.ray.time);
      stack[sp++] = RayTask(r, surface.position, throughput * kr, task.depth + 1u, 2u * task.heap);
    }
  }
  return radiance;
}

#include "lib/sample_pixel.glsl"
