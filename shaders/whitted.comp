// whitted.comp — Whitted ray tracing (Whitted, "An Improved Illumination
// Model for Shaded Display", CACM 1980) with the distribution effects of
// Cook, Porter and Carpenter ("Distributed Ray Tracing", SIGGRAPH 1984): at
// each hit, local Blinn–Phong shading (Blinn 1977) from every light with
// shadows (soft from lights with an extent), plus a reflected ray (a lobe
// of them on glossy surfaces) and a refracted one, weighted by the
// material's colours (phong), by the Fresnel equations (dielectric) or by
// conductor Fresnel. GLSL has no recursion: the ray tree is walked with an
// explicit stack, its rays numbered as a binary heap (root 1, reflection 2i,
// refraction 2i + 1) for the RNG. Emissive surfaces light the others as area
// lights, as the course's ray tracer's light objects (lib/whitted_emitters.glsl). Beer's law attenuates rays travelling
// inside a material; points inside a medium get no direct shading (unless
// globals.shade_exits). With
// SPEC_AOVS the camera hit gives the normal and depth AOVs, and the rays
// that descend from the camera ray by mirror reflections and refractions
// only (RayTask.aov) add the albedo of the surfaces or background they
// reach, weighted by their throughput (lib/aov_albedo.glsl).
// C++ twin: host/cpu/whitted.cpp.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_samplerless_texture_functions : require
#extension GL_EXT_buffer_reference_uvec2 : require
#extension GL_KHR_shader_subgroup_ballot : require // lib/lane_counters.glsl
#extension GL_EXT_control_flow_attributes : require

// the BVH nodes and triangles through texel buffers (lib/scene_bindings.glsl)
#define VKRAY_NODE_TEXELS 1
#include "shared/scene_layout.h"

layout(constant_id = SPEC_SHADOWS) const uint shadows_enabled = 1u;

#include "lib/aov.glsl"
#include "lib/aov_albedo.glsl"
#include "lib/background.glsl"
#include "lib/fresnel.glsl"
#include "lib/lights.glsl"
#include "lib/material_textures.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_intersect.glsl"
#include "lib/surface.glsl"
#include "lib/whitted_emitters.glsl"

/// One ray of the tree still to trace.
struct RayTask {
  Ray ray;
  vec3 start;      ///< the surface point it leaves (its origin before the epsilon offset)
  vec3 throughput; ///< what its radiance is worth at the camera
  uint depth;      ///< 1 for the camera ray
  uint heap;       ///< its number in the ray tree
  uint branch;     ///< which glossy sample of the camera hit it descends from
  bool aov;        ///< no glossy bounce before it: it adds to the albedo AOV
};

/// The ray's RNG key (scene_layout.h "RNG dimensions").
uint ray_key(uint heap, uint branch) { return branch * 65536u + heap; }

/// Ambient + Blinn–Phong from each light at a surface facing `view`, each
/// light's shadow samples stratified over its extent, and from the emissive
/// surfaces, sampled as area lights (lib/whitted_emitters.glsl) with as many
/// samples as a light with an extent (at least one).
vec3 local_shading(SurfaceHit surface, MaterialData m, vec3 view, float time, uint key,
                   uint pixel_index, uint sample_index) {
  vec3 p = surface.position;
  vec3 n = surface.shading_normal;
  vec3 radiance = m.ambient.rgb * globals.ambient_light.rgb;
  uint light_count = globals.light_count;
  uint samples = globals.light_samples;
  uint seed = globals.seed;
  uint dim_u = ray_dimension(key, DIM_LIGHT_U), dim_v = ray_dimension(key, DIM_LIGHT_V);
  for (uint i = 0u; i < light_count; ++i) {
    LightData light = load_light(i);
    uint count = light_sample_count(light, samples);
    bool soft = samples > 0u;
    vec3 sum = vec3(0.0);
    for (uint k = 0u; k < count; ++k) {
      uint s = sub_seed(seed, i * MAX_LIGHT_SAMPLES + k + 1u);
      vec2 u = stratified_sample(k, count, vec2(rng(pixel_index, sample_index, dim_u, s),
                                                rng(pixel_index, sample_index, dim_v, s)));
      LightSample ls = sample_light(light, p, u, soft);
      vec3 to_light = ls.position - p;
      vec3 l = to_light / length(to_light);
      if (dot(n, l) <= 0.0) continue;
      if (shadows_enabled != 0u &&
          light_occluded(p, surface.normal, ls.position, time,
                         rng_bits(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_V), s)))
        continue;
      sum += ls.radiance * blinn_phong(m, n, l, view);
    }
    radiance += sum / float(count);
  }
  if (whitted_emitters_present())
    radiance += emitter_shading(m, p, n, surface.normal, view, time, key, max(samples, 1u),
                                shadows_enabled != 0u, pixel_index, sample_index);
  return radiance;
}

bool positive(vec3 c) { return any(greaterThan(c, vec3(0.0))); }

vec3 integrate(Ray camera_ray, vec2 film_point, uint pixel_index, uint sample_index,
               inout AovSample aov) {
  RayTask stack[MAX_RAY_DEPTH + MAX_GLOSSY_SAMPLES + 2u];
  uint sp = 0u;
  stack[sp++] = RayTask(camera_ray, camera_ray.origin, vec3(1.0), 1u, 1u, 0u, aovs_enabled != 0u);
  vec3 radiance = vec3(0.0);
  uint max_depth = globals.max_depth;
  float epsilon = globals.shadow_epsilon;
  uint seed = globals.seed;
  while (sp > 0u) {
    RayTask task = stack[--sp];
    vec3 d = task.ray.direction;
    float time = task.ray.time;

    // intersect next point
    Hit hit;
    // the ray's coverage key: its glossy dimension under sub-seed 1 (glossy
    // samples use sub-seed 0; its shadow rays take DIM_GLOSSY_V under theirs)
    uint alpha_key = rng_bits(pixel_index, sample_index,
                              ray_dimension(ray_key(task.heap, task.branch), DIM_GLOSSY_U),
                              sub_seed(seed, 1u));
    if (!intersect_scene(task.ray, 0.0, 1e30, alpha_key, task.depth == 1u, hit)) {
      vec3 le = background(d, film_point);
      radiance += task.throughput * le;
      if (aovs_enabled != 0u && task.aov) aov.albedo += task.throughput * aov_background_albedo(le);
      continue;
    }
    SurfaceHit surface = surface_at(task.ray, hit);
    bool entering = dot(surface.normal, d) < 0.0;
    face_forward(surface, d);
    MaterialData m = load_material(surface.material);
    apply_textures(m, surface);
    apply_vertex_color(m, surface);
    uint type = m.material_type;
    bool transmissive = type == MATERIAL_DIELECTRIC || positive(m.transparency.rgb);

    // Beer's law over the segment just travelled inside this material
    vec3 throughput = task.throughput;
    if (!entering) throughput *= exp(-m.absorption.rgb * distance(surface.position, task.start));

    // AOVs: normal and depth at the camera hit; the albedo of this surface,
    // and, through its mirror reflection and refraction, of what they reach
    bool glossy = m.glossy_exponent > 0.0 && globals.glossy_samples > 0u;
    bool aov_chain = false;
    if (aovs_enabled != 0u && task.aov) {
      if (task.depth == 1u) {
        aov.normal = surface.shading_normal;
        aov.depth = hit.t;
      }
      aov.albedo += throughput * whitted_albedo(m, glossy);
      aov_chain = !glossy;
    }
    // points inside a medium get no direct shading, unless the scene asks
    // for it (globals.shade_exits: the CENG795 ray tracer shades every hit)
    if (entering || !transmissive || globals.shade_exits != 0u) {
      uint key = ray_key(task.heap, task.branch);
      radiance += throughput * (m.emission.rgb + local_shading(surface, m, -d, time, key,
                                                               pixel_index, sample_index));
    }
    if (task.depth >= max_depth) continue;

    // how much goes to the reflected and the refracted ray
    float cos_i = dot(surface.normal, -d);
    float eta = entering ? m.ior : 1.0 / m.ior; // n_t / n_i
    vec3 kr, kt;
    if (type == MATERIAL_DIELECTRIC) {
      float f = m.fresnel == FRESNEL_SCHLICK ? fresnel_schlick(cos_i, eta)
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
      Ray r = Ray(surface.position - epsilon * surface.normal, refracted, time);
      stack[sp++] = RayTask(r, surface.position, throughput * kt, task.depth + 1u,
                            2u * task.heap + 1u, task.branch, aov_chain);
    }
    if (!positive(kr)) continue;
    vec3 mirror = reflect(d, surface.normal);
    vec3 origin = surface.position + epsilon * surface.normal;
    float exponent = m.glossy_exponent;
    uint glossy_samples = globals.glossy_samples;
    if (exponent <= 0.0 || glossy_samples == 0u) {
      stack[sp++] = RayTask(Ray(origin, mirror, time), surface.position, throughput * kr,
                            task.depth + 1u, 2u * task.heap, task.branch, aov_chain);
      continue;
    }
    // glossy: directions about the mirror one, importance sampled from the
    // Phong lobe cos^n (Lafortune and Willems 1994), stratified; the camera
    // hit spawns glossy_samples of them, deeper hits one; below the surface: absorbed
    uint count = task.depth == 1u ? glossy_samples : 1u;
    for (uint j = count; j-- > 0u;) {
      uint branch = task.depth == 1u ? j : task.branch;
      uint key = ray_key(2u * task.heap, branch);
      vec2 u = stratified_sample(j, count,
                                 vec2(rng(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_U), seed),
                                      rng(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_V), seed)));
      vec3 direction = to_world(sample_power_cosine(u, exponent), mirror);
      if (dot(direction, surface.normal) <= 0.0) continue;
      stack[sp++] = RayTask(Ray(origin, direction, time), surface.position,
                            throughput * kr / float(count), task.depth + 1u, 2u * task.heap, branch,
                            false);
    }
  }
  return radiance;
}

#include "lib/sample_pixel.glsl"
