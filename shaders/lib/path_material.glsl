// path_material.glsl — a vkray material as the path tracer's BSDF
// (lib/bsdf.glsl). C++ twin: host/cpu/path_material.cpp.
#ifndef VKRAY_LIB_PATH_MATERIAL_GLSL
#define VKRAY_LIB_PATH_MATERIAL_GLSL

#include "lib/bsdf.glsl"

/// The BSDF of material m (its textures already applied).
Bsdf make_bsdf(MaterialData m) {
  Bsdf b;
  b.type = 0u;
  b.albedo = m.diffuse.rgb;
  b.specular = m.specular.rgb;
  b.exponent = m.specular.w;
  b.alpha = 0.0;
  b.ior = m.transparency.w;
  b.eta = m.eta.rgb;
  b.k = m.k.rgb;
  b.metallic = 0.0;
  b.sigma = 0.0;
  return b;
}

#endif
