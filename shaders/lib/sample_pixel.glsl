// sample_pixel.glsl — the main() every integrator kernel shares: where in
// the pixel, on the lens and in the shutter interval each camera sample lies.
//
// The kernel defines `vec3 integrate(Ray ray, vec2 film_point, uint
// pixel_index, uint sample_index, inout AovSample aov)` (lib/aov.glsl: it
// fills `aov` in when aovs_enabled) and then includes this file. A lane
// takes one pixel of the dispatch at a time (main(), below); it traces
// samples [first, first + count) and adds their sum to the film, and their
// AOVs to the AOV film. C++ twin: host/cpu/sample_pixel.cpp (the CPU renderer
// hands out row segments from an atomic counter as main() hands out runs).
#ifndef VKRAY_LIB_SAMPLE_PIXEL_GLSL
#define VKRAY_LIB_SAMPLE_PIXEL_GLSL

#include "lib/aov.glsl"
#include "lib/camera.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/work_runs.glsl"

layout(local_size_x = WORKGROUP_SIZE, local_size_y = WORKGROUP_SIZE, local_size_z = 1) in;

/// Film position of a sample in [0, 1]^2. One sample per pixel, or --aa
/// none, takes the pixel centre; else sample_index picks a stratum of the
/// spp strata (jittered or its centre, Cook 1986), and the reconstruction
/// filter is importance sampled from it (Ernst et al. 2006), so every
/// sample weighs the same.
vec2 film_sample(uvec2 pixel, uint pixel_index, uint sample_index) {
  uint spp = globals.spp;
  uint aa = globals.aa;
  vec2 offset = vec2(0.0);
  if (spp > 1u && aa != AA_NONE) {
    vec2 u;
    if (aa == AA_GRID) {
      u = grid_sample(sample_index, spp);
    } else {
      uint seed = globals.seed;
      u = stratified_sample(sample_index, spp,
                            vec2(rng(pixel_index, sample_index, DIM_FILM_X, seed),
                                 rng(pixel_index, sample_index, DIM_FILM_Y, seed)));
    }
    float radius = globals.filter_radius;
    uint filter_type = globals.pixel_filter;
    if (filter_type == PIXEL_FILTER_TENT) offset = sample_tent_filter(u, radius);
    else if (filter_type == PIXEL_FILTER_GAUSSIAN)
      offset = sample_gaussian_filter(u, globals.filter_sigma, radius);
    else offset = sample_box_filter(u, radius);
  }
  return (vec2(pixel) + 0.5 + offset) / vec2(globals.width, globals.height);
}

/// The sample's time: uniform in the shutter interval, its opening when it is empty.
float time_sample(uint pixel_index, uint sample_index) {
  float t_open = globals.shutter_open, t_close = globals.shutter_close;
  if (!(t_close > t_open)) return t_open;
  float u = rng(pixel_index, sample_index, DIM_TIME, globals.seed);
  return min(mix(t_open, t_close, u), t_close);
}

/// Traces the dispatch's samples of one pixel onto the film.
void sample_pixel(uvec2 pixel) {
  uint pixel_index = pixel.y * globals.width + pixel.x;
  CameraData camera = globals.camera;
  float focus = camera.focus_distance; // autofocus was resolved on the host (cpu::resolve_autofocus)

  // trace the pixel's samples, adding each onto the pixel's running
  // sum in sample order: N samples now and M later then give the same float
  // sums, bit for bit, as N + M at once, however the samples are batched
  vec4 film_sum = film[pixel_index];
  vec3 sum = film_sum.rgb;
  uint aov_index = AOV_FILM_STRIDE * pixel_index;
  vec4 albedo_depth_sum = vec4(0.0), normal_sum = vec4(0.0);
  if (aovs_enabled != 0u) {
    albedo_depth_sum = aov_film[aov_index + AOV_FILM_ALBEDO_DEPTH];
    normal_sum = aov_film[aov_index + AOV_FILM_NORMAL];
  }
  for (uint k = 0u; k < push.sample_count; ++k) {
    uint sample_index = push.first_sample + k;
    vec2 film_point = film_sample(pixel, pixel_index, sample_index);
    vec2 lens = vec2(0.0);
    if (camera.aperture_radius > 0.0) {
      uint seed = globals.seed;
      vec2 u = vec2(rng(pixel_index, sample_index, DIM_LENS_U, seed),
                    rng(pixel_index, sample_index, DIM_LENS_V, seed));
      lens = sample_thin_lens(u, camera.aperture_radius);
    }
    Ray ray = camera_ray(camera, film_point, lens, focus, time_sample(pixel_index, sample_index));
    AovSample aov = aov_miss();
    sum += integrate(ray, film_point, pixel_index, sample_index, aov);
    if (aovs_enabled != 0u) {
      albedo_depth_sum += vec4(clamp(aov.albedo, vec3(0.0), vec3(1.0)), aov.depth);
      normal_sum += vec4(aov.normal, 0.0);
    }
  }
  film[pixel_index] = vec4(sum, film_sum.a + float(push.sample_count));
  if (aovs_enabled != 0u) {
    aov_film[aov_index + AOV_FILM_ALBEDO_DEPTH] = albedo_depth_sum;
    aov_film[aov_index + AOV_FILM_NORMAL] = normal_sum;
  }
}

/// One lane a pixel: the dispatch's pixels go out in runs (lib/work_runs.glsl),
/// each pixel to one lane, its samples in order, so the film is the same bit
/// for bit in any schedule.
void main() {
  for (;;) {
    uint first = take_run();
    if (first >= push.pixel_count) break;
    uint k = first + gl_SubgroupInvocationID;
    if (k < push.pixel_count) {
      uint i = push.pixel_begin + k;
      sample_pixel(push.region_origin + uvec2(i % push.region_width, i / push.region_width));
    }
  }
}

#endif
