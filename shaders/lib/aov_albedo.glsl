// aov_albedo.glsl — the reflectance a surface gives the albedo AOV
// (lib/aov.glsl), following Open Image Denoise's advice for its albedo
// input: the diffuse colour of matte surfaces, the reflectivity at normal
// incidence of metals, 1 for rough dielectrics; perfect specular surfaces
// (mirrors, smooth glass) are looked through instead. C++ twin:
// host/cpu/aov_albedo.cpp.
#ifndef VKRAY_LIB_AOV_ALBEDO_GLSL
#define VKRAY_LIB_AOV_ALBEDO_GLSL

#include "shared/scene_layout.h"
#include "lib/bsdf.glsl"
#include "lib/fresnel.glsl"

/// The path tracer's BSDF (not delta: bsdf_is_delta() is false): its
/// lobes' reflectances summed, at normal incidence for the Fresnel ones.
vec3 bsdf_albedo(Bsdf b) {
  switch (b.type) {
  case BSDF_GLOSSY: return (1.0 - b.sigma) * b.albedo + b.sigma * b.specular;
  case BSDF_PHONG:
  case BSDF_BLINN_PHONG: return b.albedo + b.specular;
  case BSDF_CONDUCTOR: return b.specular * fresnel_conductor(1.0, b.eta, b.k);
  case BSDF_DIELECTRIC:
  case BSDF_ROUGH_DIELECTRIC: return vec3(1.0);
  case BSDF_METALLIC_ROUGHNESS: return b.albedo * (1.0 - b.metallic) + bsdf_mr_f0(b);
  }
  return b.albedo; // BSDF_LAMBERT
}

/// What a Whitted surface adds to the albedo itself: its diffuse colour,
/// plus, when its reflection is a glossy lobe, that lobe's colour at normal
/// incidence (1 in all for a dielectric). A mirror reflection and a
/// refraction add the albedo of what they reach instead, times their
/// weights, as they add radiance (whitted.comp), so a perfect mirror or
/// smooth glass is looked through.
vec3 whitted_albedo(MaterialData m, bool glossy) {
  vec3 albedo = m.diffuse.rgb;
  if (glossy) {
    uint type = m.material_type;
    if (type == MATERIAL_DIELECTRIC) return vec3(1.0);
    albedo += type == MATERIAL_CONDUCTOR ? fresnel_conductor(1.0, m.eta.rgb, m.k.rgb)
                                         : m.reflectivity.rgb;
  }
  return albedo;
}

#endif
