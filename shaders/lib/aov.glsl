// aov.glsl — the auxiliary images a denoiser takes beside the radiance
// (Intel Open Image Denoise's "albedo" and "normal" inputs, and a depth),
// written by the integrators when the SPEC_AOVS specialization constant is
// on. Per camera sample:
//  - albedo: the reflectance at the first hit that is not perfect specular,
//    times the weights of the mirror and smooth-glass bounces that led there
//    (so smooth glass gives OIDN's Fresnel blend of what it reflects and
//    transmits); a ray that escapes first gives the background's radiance
//    clamped to [0, 1]; the sum is clamped to [0, 1] per sample;
//  - normal: the world-space shading normal at the camera ray's hit, facing
//    the camera (normal and bump maps applied); (0, 0, 0) for a miss;
//  - depth: the camera ray's distance t to its hit (rays are unit length);
//    0 for a miss.
// lib/sample_pixel.glsl averages them over the pixel's samples, as it does
// the radiance. C++ twin: host/cpu/aov.h.
#ifndef VKRAY_LIB_AOV_GLSL
#define VKRAY_LIB_AOV_GLSL

#include "shared/scene_layout.h"

layout(constant_id = SPEC_AOVS) const uint aovs_enabled = 0u;

layout(std430, set = 0, binding = BINDING_AOV_FILM) buffer AovFilmBuffer {
  vec4 aov_film[]; // AOV_FILM_STRIDE sums per pixel (scene_layout.h)
};

/// One camera sample's AOVs.
struct AovSample {
  vec3 albedo;
  vec3 normal;
  float depth;
};

/// What a sample that hits nothing has before the integrator fills it in.
AovSample aov_miss() {
  return AovSample(vec3(0.0), vec3(0.0), 0.0);
}

/// The albedo of an escaped ray: the background radiance, clamped to [0, 1].
vec3 aov_background_albedo(vec3 background_radiance) {
  return clamp(background_radiance, vec3(0.0), vec3(1.0));
}

#endif
