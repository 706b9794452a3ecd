// path.comp — unidirectional path tracing (Kajiya, "The Rendering
// Equation", SIGGRAPH 1986) in a loop: at each vertex next-event estimation
// towards one emitter picked by power, and a BSDF-sampled continuation;
// the two estimates of emitted light are combined by multiple importance
// sampling with the power heuristic (Veach, "Robust Monte Carlo Methods for
// Light Transport Simulation", 1997, ch. 9); Russian roulette on the
// throughput from globals.rr_depth bounces on (Arvo and Kirk 1990). Samples
// that come out NaN or infinite are dropped and counted. Inside dielectrics
// the throughput follows Beer's law (Material absorption per unit length).
// Each vertex k draws from its own block of RNG dimensions (scene_layout.h
// DIM_PATH_*). With SPEC_AOVS the camera hit gives the normal and depth AOVs,
// and the first vertex whose BSDF is not delta gives the albedo, times the
// throughput of the delta bounces before it (lib/aov.glsl).
// C++ twin: host/cpu/path.cpp.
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

layout(constant_id = SPEC_NEE) const uint nee_enabled = 1u;
layout(constant_id = SPEC_MIS) const uint mis_enabled = 1u;
layout(constant_id = SPEC_RR) const uint rr_enabled = 1u;
layout(constant_id = SPEC_ENVIRONMENT) const uint environment_enabled = 1u;

#include "lib/aov.glsl"
#include "lib/aov_albedo.glsl"
#include "lib/background.glsl"
#include "lib/emitters.glsl"
#include "lib/environment.glsl"
#include "lib/material_textures.glsl"
#include "lib/path_material.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_intersect.glsl"
#include "lib/surface.glsl"

layout(std430, set = 0, binding = BINDING_COUNTERS) buffer CounterBuffer {
  uint counters[];
};

/// Veach's power heuristic (beta = 2) for the strategy with pdf a against b.
float power_heuristic(float a, float b) {
  float a2 = a * a, b2 = b * b;
  return a2 + b2 > 0.0 ? a2 / (a2 + b2) : 0.0;
}

/// Dimension `offset` of path vertex `depth`'s block.
uint path_dimension(uint depth, uint offset) {
  return DIM_CAMERA_COUNT + depth * DIM_PATH_BLOCK + offset;
}

bool positive(vec3 c) { return any(greaterThan(c, vec3(0.0))); }

/// The emitter entry of the surface a ray hit, EMITTER_NONE if it is not one.
uint hit_emitter(Hit hit) {
  uint first = load_instance_emitter(hit.instance);
  if (first == EMITTER_NONE) return first;
  InstanceData inst = load_instance(hit.instance);
  if (inst.type == INSTANCE_MESH) return first + (hit.primitive - load_mesh(inst.index).first_triangle);
  return first;
}

/// The probability that NEE samples the environment rather than an emitter.
float environment_probability() {
  if (environment_enabled == 0u || globals.sample_environment == 0u) return 0.0;
  return globals.emitter_count > 0u ? 0.5 : 1.0;
}

vec3 integrate(Ray camera_ray, vec2 film_point, uint pixel_index, uint sample_index,
               inout AovSample aov) {
  uint seed = globals.seed;
  float p_env = environment_probability();
  uint max_depth = globals.max_depth;
  float epsilon = globals.shadow_epsilon;
  vec3 radiance = vec3(0.0);
  vec3 beta = vec3(1.0);
  bool specular = true; // the camera ray counts as specular: emission seen directly is not MIS-weighted
  float previous_pdf = 0.0;
  vec3 previous_point = camera_ray.origin;
  Ray ray = camera_ray;
  bool aov_albedo_pending = aovs_enabled != 0u; // only delta bounces so far
  // One traversal per turn of the loop, of the shadow ray that next-event
  // estimation left pending or else of the path's next ray: lavapipe inlines
  // each call of the traversal, and runs a vector's lanes through both kinds
  // of ray together instead of one after the other.
  bool shadow_pending = false;
  Ray shadow;
  float shadow_t_max = 0.0;
  uint shadow_key = 0u;
  // what reaches the vertex if the shadow ray is clear:
  // (shadow_throughput * light) * shadow_weight, light = (radiance * texture) * coverage
  vec3 shadow_throughput = vec3(0.0); // beta f cos
  float shadow_weight = 0.0;          // MIS weight / pdf
  vec3 shadow_light = vec3(0.0);      // the light's radiance without its texture
  TextureRead shadow_texture = no_texture_read();
  float shadow_coverage = 1.0;
  bool path_ended = false;          // no further ray after the pending shadow ray
  uint depth = 0u;
  while (true) {
    bool tracing_shadow = shadow_pending;
    if (!tracing_shadow && (path_ended || depth >= max_depth)) break;
    count_lanes(COUNTER_LANES_PATH);
    uint alpha_key = tracing_shadow
                         ? shadow_key
                         : rng_bits(pixel_index, sample_index, path_dimension(depth, DIM_PATH_ALPHA), seed);
    Hit hit;
    bool found = trace_scene(tracing_shadow ? shadow : ray, 0.0, tracing_shadow ? shadow_t_max : 1e30,
                             tracing_shadow, alpha_key, !tracing_shadow && depth == 0u, hit);
    // The turn's texture reads, in one loop over one evaluate_texture
    // (lavapipe inlines each read, and the lanes read together): the texture
    // of the light that a clear shadow ray or a leaving ray reaches, or the
    // material's at a hit (the emission alone where the path ends there).
    bool at_surface = found && !tracing_shadow;
    SurfaceHit s;
    MaterialData m;
    if (at_surface) {
      s = surface_at(ray, hit);
      read_material(s.material, m);
    }
    bool path_goes_on = depth + 1u < max_depth || aovs_enabled != 0u;
    bool textured = textures_on();
    uint reads = !textured ? 0u
                 : !found  ? 1u
                 : !at_surface ? 0u
                 : path_goes_on ? TEXTURE_READS : TEXTURE_READS_EMISSION;
    TextureRead light_texture =
        tracing_shadow ? shadow_texture : background_read(ray.direction, film_point);
    vec4 texture_value[TEXTURE_READS];
    unread_textures(texture_value);
    if (textured) read_textures(at_surface, m, s, light_texture, reads, texture_value);

    if (!found) {
      vec3 light = tracing_shadow ? shadow_light : background_base(ray.direction);
      float coverage = tracing_shadow ? shadow_coverage : 1.0;
      precise vec3 le = light * texture_value[0].rgb * coverage;
      if (tracing_shadow) {
        precise vec3 arriving = shadow_throughput * le * shadow_weight;
        radiance += arriving;
        shadow_pending = false;
        continue;
      }
      float w = 1.0;
      if (!specular && nee_enabled != 0u && p_env > 0.0)
        w = mis_enabled != 0u ? power_heuristic(previous_pdf, p_env * environment_pdf(ray.direction))
                              : 0.0;
      radiance += beta * le * w;
      if (aov_albedo_pending) aov.albedo = beta * aov_background_albedo(le);
      break;
    }
    if (tracing_shadow) {
      shadow_pending = false;
      continue;
    }
    uint model = live_type(bsdf_types, m.bsdf_type);
    bool dielectric = model == BSDF_DIELECTRIC || model == BSDF_ROUGH_DIELECTRIC;

    // Beer's law (Bouguer-Lambert-Beer): a segment that ends on a dielectric's
    // inner side ran inside it, and is attenuated by exp(-sigma_a t), t from
    // the vertex it left (not the offset origin)
    if (dielectric && dot(ray.direction, s.normal) > 0.0)
      beta *= exp(-m.absorption.rgb * distance(s.position, previous_point));

    // emission reached by this ray, weighted against having sampled it by NEE
    vec3 emission = emission_texture_value(m, texture_value);
    vec3 le = emitted(m.emission.rgb * emission, s.normal, -ray.direction);
    if (positive(le)) {
      float w = 1.0;
      uint e = hit_emitter(hit);
      if (!specular && nee_enabled != 0u && e != EMITTER_NONE) {
        w = mis_enabled != 0u
                ? power_heuristic(previous_pdf, (1.0 - p_env) *
                                                    emitter_pdf(e, previous_point, s.position, s.normal))
                : 0.0;
      }
      radiance += beta * le * w;
    }
    if (!path_goes_on) break;

    // reflection models are two-sided; dielectrics read the side from the
    // outward frame (wo.z < 0: inside), so only they keep it
    if (!dielectric) face_forward(s, ray.direction);
    if (textured) apply_texture_values(m, s, texture_value);
    apply_vertex_color(m, s);
    Bsdf bsdf = make_bsdf(m);
    vec3 n = s.shading_normal;
    vec3 t, b;
    make_frame(n, t, b);
    vec3 wo_world = -ray.direction;
    vec3 wo = vec3(dot(wo_world, t), dot(wo_world, b), dot(wo_world, n));

    // AOVs: normal and depth at the camera hit, albedo at the first non-delta BSDF
    if (aovs_enabled != 0u) {
      if (depth == 0u) {
        aov.normal = dot(s.normal, ray.direction) > 0.0 ? -n : n; // dielectrics keep the outward frame
        aov.depth = hit.t;
      }
      if (aov_albedo_pending && !bsdf_is_delta(bsdf)) {
        aov.albedo = beta * bsdf_albedo(bsdf);
        aov_albedo_pending = false;
      }
      if (depth + 1u >= max_depth) break;
    }

    // next-event estimation: the environment (its importance-sampled
    // distribution) or one emitter and one point on it; its shadow ray is
    // traced at the next turn of the loop
    if (nee_enabled != 0u && (globals.emitter_count > 0u || p_env > 0.0) && !bsdf_is_delta(bsdf)) {
      float u_pick = rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LIGHT), seed);
      vec2 u = vec2(rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LIGHT_U), seed),
                    rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LIGHT_U + 1u), seed));
      EmitterSample es;
      if (u_pick < p_env) {
        EnvironmentSample env = sample_environment(u);
        es.position = s.position + 1e18 * env.direction; // far, yet |d|^2 fits a float
        es.normal = vec3(0.0);
        es.radiance = env.pdf > 0.0 ? background_base(env.direction) : vec3(0.0);
        es.pdf = p_env * env.pdf;
        es.delta = false;
        es.texture = background_read(env.direction, film_point);
        es.coverage = 1.0;
      } else {
        es = sample_emitter(pick_emitter((u_pick - p_env) / (1.0 - p_env)), s.position, u);
        es.pdf *= 1.0 - p_env;
      }
      if (es.pdf > 0.0 && positive(es.radiance)) {
        vec3 to_light = es.position - s.position;
        float distance = length(to_light);
        vec3 wi_world = to_light / distance;
        vec3 wi = vec3(dot(wi_world, t), dot(wi_world, b), dot(wi_world, n));
        vec3 f = bsdf_eval(bsdf, wo, wi) * abs(wi.z);
        float side = dot(wi_world, s.normal) >= 0.0 ? 1.0 : -1.0;
        if (positive(f)) {
          // from the offset origin to the light point, stopping short of the
          // emitter's own surface by a relative margin
          vec3 origin = s.position + side * epsilon * s.normal;
          vec3 to_point = es.position - origin;
          float length_to_point = length(to_point);
          shadow = Ray(origin, to_point / length_to_point, ray.time);
          shadow_t_max = length_to_point * (1.0 - 1e-4);
          shadow_key = rng_bits(pixel_index, sample_index, path_dimension(depth, DIM_PATH_ALPHA),
                                sub_seed(seed, 1u));
          float w = es.delta || mis_enabled == 0u ? 1.0
                                                  : power_heuristic(es.pdf, bsdf_pdf(bsdf, wo, wi));
          shadow_throughput = beta * f;
          shadow_weight = w / es.pdf;
          shadow_light = es.radiance;
          shadow_texture = es.texture;
          shadow_coverage = es.coverage;
          shadow_pending = true;
        }
      }
    }

    // continue along a BSDF sample
    float u_lobe = rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_LOBE), seed);
    vec2 u = vec2(rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_BSDF_U), seed),
                  rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_BSDF_U + 1u), seed));
    BsdfSample bs = bsdf_sample(bsdf, wo, u_lobe, u);
    if (!positive(bs.weight) || (!bs.delta && !(bs.pdf > 0.0))) {
      path_ended = true;
      continue;
    }
    beta *= bs.weight;
    specular = bs.delta;
    previous_pdf = bs.pdf;
    previous_point = s.position;
    vec3 wi_world = bs.wi.x * t + bs.wi.y * b + bs.wi.z * n;
    float side = dot(wi_world, s.normal) >= 0.0 ? 1.0 : -1.0;
    ray = Ray(s.position + side * epsilon * s.normal, wi_world, ray.time);

    // Russian roulette
    if (rr_enabled != 0u && depth + 1u >= globals.rr_depth) {
      float q = max(0.05, 1.0 - max(beta.r, max(beta.g, beta.b)));
      if (rng(pixel_index, sample_index, path_dimension(depth, DIM_PATH_ROULETTE), seed) < q) {
        path_ended = true;
        continue;
      }
      beta /= 1.0 - q;
    }
    ++depth;
  }

  // clamp, then drop what is not finite, counting it
  if (globals.radiance_clamp > 0.0) radiance = min(radiance, vec3(globals.radiance_clamp));
  if (any(isnan(radiance)) || any(isinf(radiance))) {
    atomicAdd(counters[COUNTER_NONFINITE], 1u);
    radiance = vec3(0.0);
  }
  return radiance;
}

#include "lib/sample_pixel.glsl"
