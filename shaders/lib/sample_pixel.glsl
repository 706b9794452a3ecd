// sample_pixel.glsl — the main() every integrator kernel shares: where in
// the pixel, on the lens and in the shutter interval each camera sample lies.
//
// The kernel defines `vec3 integrate(Ray ray, vec2 film_point, uint
// pixel_index, uint sample_index, inout AovSample aov)` (lib/aov.glsl: it
// fills `aov` in when aovs_enabled) and then includes this file. One
// invocation is one pixel of the dispatch's tile; it traces samples [first,
// first + count) and adds their sum to the film, and their AOVs to the AOV
// film. C++ twin: host/cpu/sample_pixel.cpp.
#ifndef VKRAY_LIB_SAMPLE_PIXEL_GLSL
#define VKRAY_LIB_SAMPLE_PIXEL_GLSL

#include "lib/aov.glsl"
#include "lib/camera.glsl"
#include "lib/rng.glsl"
#include "lib/sampling.glsl"
#include "lib/scene_bindings.glsl"

layout(local_size_x = WORKGROUP_SIZE, local_size_y = WORKGROUP_SIZE, local_size_z = 1) in;

/// Film position of a sample in [0, 1]^2. One sample per pixel, or --aa
/// none, takes the pixel centre; else sample_index picks a stratum of the
/// spp strata (jittered or its centre, Cook 1986), and the reconstruction
/// filter is importance sampled from it (Ernst et al. 2006), so every
/// sample weighs the same.
vec2 film_sample(uvec2 pixel, uint pixel_index, uint sample_index) {
  uint spp = globals.settings.x;
  uint aa = globals.settings.z;
  vec2 offset = vec2(0.0);
  if (spp > 1u && aa != AA_NONE) {
    vec2 u;
    if (aa == AA_GRID) {
      u = grid_sample(sample_index, spp);
    } else {
      uint seed = globals.image.w;
      u = stratified_sample(sample_index, spp,
                            vec2(rng(pixel_index, sample_index, DIM_FILM_X, seed),
                                 rng(pixel_index, sample_index, DIM_FILM_Y, seed)));
    }
    float radius = globals.params.z;
    uint filter_type = globals.settings.w;
    if (filter_type == PIXEL_FILTER_TENT) offset = sample_tent_filter(u, radius);
    else if (filter_type == PIXEL_FILTER_GAUSSIAN)
      offset = sample_gaussian_filter(u, globals.params.w, radius);
    else offset = sample_box_filter(u, radius);
  }
  return (vec2(pixel) + 0.5 + offset) / vec2(globals.image.xy);
}

/// The sample's time: uniform in the shutter interval, its opening when it is empty.
float time_sample(uint pixel_index, uint sample_index) {
  vec4 shutter = globals.shutter;
  if (!(shutter.y > shutter.x)) return shutter.x;
  float u = rng(pixel_index, sample_index, DIM_TIME, globals.image.w);
  return min(mix(shutter.x, shutter.y, u), shutter.y);
}

void main() {
  uvec2 local = gl_GlobalInvocationID.xy;
  if (local.x >= push.tile.z || local.y >= push.tile.w) return;
  uvec2 pixel = push.tile.xy + local;
  uint pixel_index = pixel.y * globals.image.x + pixel.x;
  CameraData camera = globals.camera;
  float focus = camera.lens.y; // autofocus was resolved on the host (cpu::resolve_autofocus)

  // trace this invocation's samples, adding each onto the pixel's running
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
  for (uint k = 0u; k < push.samples.y; ++k) {
    uint sample_index = push.samples.x + k;
    vec2 film_point = film_sample(pixel, pixel_index, sample_index);
    vec2 lens = vec2(0.0);
    if (camera.lens.x > 0.0) {
      uint seed = globals.image.w;
      vec2 u = vec2(rng(pixel_index, sample_index, DIM_LENS_U, seed),
                    rng(pixel_index, sample_index, DIM_LENS_V, seed));
      lens = sample_thin_lens(u, camera.lens.x);
    }
    Ray ray = camera_ray(camera, film_point, lens, focus, time_sample(pixel_index, sample_index));
    AovSample aov = aov_miss();
    sum += integrate(ray, film_point, pixel_index, sample_index, aov);
    if (aovs_enabled != 0u) {
      albedo_depth_sum += vec4(clamp(aov.albedo, vec3(0.0), vec3(1.0)), aov.depth);
      normal_sum += vec4(aov.normal, 0.0);
    }
  }
  film[pixel_index] = vec4(sum, film_sum.a + float(push.samples.y));
  if (aovs_enabled != 0u) {
    aov_film[aov_index + AOV_FILM_ALBEDO_DEPTH] = albedo_depth_sum;
    aov_film[aov_index + AOV_FILM_NORMAL] = normal_sum;
  }
}

#endif
