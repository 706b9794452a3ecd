// path_material.glsl — a vkray material as the path tracer's BSDF
// (lib/bsdf.glsl): the type, GGX alpha, metallic and sigma the host packed
// into MaterialData's spare w components (scene_layout.h), the colours and
// indices the Whitted integrator reads too. C++ twin: host/cpu/path_material.cpp.
#ifndef VKRAY_LIB_PATH_MATERIAL_GLSL
#define VKRAY_LIB_PATH_MATERIAL_GLSL

#include "lib/bsdf.glsl"
#include "lib/scene_types.glsl"

/// The BSDF of material m (its textures already applied).
Bsdf make_bsdf(MaterialData m) {
  Bsdf b;
  b.type = live_type(bsdf_types, uint(m.ambient.w));
  b.albedo = m.diffuse.rgb;
  // the glossy model's mirror colour is the reflectivity, Phong's ks the specular
  b.specular = b.type == BSDF_GLOSSY ? m.reflectivity.rgb : m.specular.rgb;
  b.exponent = m.specular.w;
  b.alpha = m.diffuse.w;
  b.ior = m.transparency.w;
  b.eta = m.eta.rgb;
  b.k = m.k.rgb;
  b.metallic = m.eta.w;
  b.sigma = m.k.w;
  // a conductor's tint: white unless the material gives a specular colour
  if (b.type == BSDF_CONDUCTOR && !any(greaterThan(b.specular, vec3(0.0)))) b.specular = vec3(1.0);
  return b;
}

#endif
