// sample_pixel.glsl — the main() every integrator kernel shares.
//
// The kernel defines `vec3 integrate(Ray ray, uint pixel_index, uint
// sample_index)` and then includes this file. One invocation is one pixel of
// the dispatch's tile; it traces samples [first, first + count) and adds
// their sum to the film. C++ twin: host/cpu/sample_pixel.cpp.
#ifndef VKRAY_LIB_SAMPLE_PIXEL_GLSL
#define VKRAY_LIB_SAMPLE_PIXEL_GLSL

#include "lib/camera.glsl"
#include "lib/rng.glsl"
#include "lib/scene_bindings.glsl"

layout(local_size_x = WORKGROUP_SIZE, local_size_y = WORKGROUP_SIZE, local_size_z = 1) in;

/// Film position of a sample: the pixel centre when the render takes one
/// sample per pixel, else a uniform jitter inside the pixel.
vec2 film_sample(uvec2 pixel, uint pixel_index, uint sample_index) {
  vec2 jitter = vec2(0.5);
  if (globals.settings.x > 1u) {
    uint seed = globals.image.w;
    jitter = vec2(rng(pixel_index, sample_index, DIM_FILM_X, seed),
                  rng(pixel_index, sample_index, DIM_FILM_Y, seed));
  }
  return (vec2(pixel) + jitter) / vec2(globals.image.xy);
}

void main() {
  uvec2 local = gl_GlobalInvocationID.xy;
  if (local.x >= push.tile.z || local.y >= push.tile.w) return;
  uvec2 pixel = push.tile.xy + local;
  uint pixel_index = pixel.y * globals.image.x + pixel.x;

  // trace this invocation's samples
  vec3 sum = vec3(0.0);
  for (uint k = 0u; k < push.samples.y; ++k) {
    uint sample_index = push.samples.x + k;
    Ray ray = camera_ray(globals.camera, film_sample(pixel, pixel_index, sample_index));
    sum += integrate(ray, pixel_index, sample_index);
  }
  film[pixel_index] += vec4(sum, float(push.samples.y));
}

#endif
