// whitted_emitters.glsl — the Whitted integrator's direct light from
// emissive surfaces (LightSphere/LightMesh objects, emissive shapes and
// meshes), as the course's ray tracer lights with its light objects: each of
// `count` stratified samples picks one emitter by power and a point on it
// (lib/emitters.glsl, the path tracer's next-event estimation sampling),
// traces a shadow ray, and adds Le f / pdf with f the Whitted material's
// Blinn–Phong term (kd cos θ + ks (n·h)^p, no 1/π: the convention of the
// point and area lights, whose Le A cos θ_l / d² is Le / pdf by area). The
// Monte Carlo estimator of direct lighting (Cook, Porter and Carpenter,
// "Distributed Ray Tracing", SIGGRAPH 1984; Shirley, Wang and Zimmerman,
// "Monte Carlo Techniques for Direct Lighting Calculations", TOG 1996).
// Compiled out when the scene has no emissive surface (SPEC_EMITTER_TYPES).
// C++ twin: host/cpu/whitted_emitters.cpp.
#ifndef VKRAY_LIB_WHITTED_EMITTERS_GLSL
#define VKRAY_LIB_WHITTED_EMITTERS_GLSL

#include "lib/emitters.glsl"
#include "lib/lights.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_types.glsl"

/// Whether the scene has emissive surfaces to sample: a constant after
/// specialization (the Whitted table holds no EMITTER_LIGHT).
bool whitted_emitters_present() {
  return type_present(emitter_types, EMITTER_SHAPE) || type_present(emitter_types, EMITTER_TRIANGLE);
}

/// The sub-seed of emitter sample k: the block of a light after the scene's
/// last, so that no light's shadow samples (sub-seeds 1 .. light_count x
/// MAX_LIGHT_SAMPLES) and no ray's coverage key (sub-seed 1) share it.
uint emitter_sub_seed(uint seed, uint light_count, uint k) {
  return sub_seed(seed, (light_count + 1u) * MAX_LIGHT_SAMPLES + k + 1u);
}

/// Blinn–Phong light from the scene's emitters at p (shading normal n,
/// geometric normal ng, both facing `view`): `count` samples, stratified in
/// the point (DIM_LIGHT_U/V of ray `key`), the emitter picked with
/// DIM_GLOSSY_U, the shadow ray's coverage key DIM_GLOSSY_V (all under the
/// sample's sub-seed); `shadows` false (--no-shadows) traces no shadow ray.
vec3 emitter_shading(MaterialData m, vec3 p, vec3 n, vec3 ng, vec3 view, float time, uint key,
                     uint count, bool shadows, uint pixel_index, uint sample_index) {
  if (!whitted_emitters_present() || globals.emitter_count == 0u) return vec3(0.0);
  uint seed = globals.seed;
  uint light_count = globals.light_count;
  uint dim_u = ray_dimension(key, DIM_LIGHT_U), dim_v = ray_dimension(key, DIM_LIGHT_V);
  vec3 sum = vec3(0.0);
  for (uint k = 0u; k < count; ++k) {
    uint s = emitter_sub_seed(seed, light_count, k);
    vec2 u = stratified_sample(k, count, vec2(rng(pixel_index, sample_index, dim_u, s),
                                              rng(pixel_index, sample_index, dim_v, s)));
    float u_pick = rng(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_U), s);
    EmitterSample es = sample_emitter(pick_emitter(u_pick), p, u);
    vec3 radiance = emitter_sample_radiance(es);
    if (!(es.pdf > 0.0) || !any(greaterThan(radiance, vec3(0.0)))) continue;
    // a point of the surface's own emitter at p itself (a sphere sampled from
    // its surface): no direction; NaN fails the test too
    vec3 to_light = es.position - p;
    float distance = length(to_light);
    if (!(distance > 0.0)) continue;
    vec3 l = to_light / distance;
    if (!(dot(n, l) > 0.0)) continue;
    if (shadows &&
        emitter_occluded(p, ng, es.position, time,
                         rng_bits(pixel_index, sample_index, ray_dimension(key, DIM_GLOSSY_V), s)))
      continue;
    sum += radiance * blinn_phong(m, n, l, view) / es.pdf;
  }
  return sum / float(count);
}

#endif
