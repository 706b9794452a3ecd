// alpha_mask.glsl — alpha-masked triangles (glTF 2.0 alphaMode MASK, section
// 3.9.4): a triangle hit is a hole when its alpha is below the material's
// cutoff, alpha = MaterialData.alpha.y (the coverage factor) times the alpha
// of the diffuse texture at the hit's uv when that is an image texture and
// textures are on. The traversal (lib/scene_intersect.glsl) skips holes for
// camera, secondary and shadow rays alike, so a leaf's shadow has its holes.
// Analytic shapes are always opaque. C++ twin: host/cpu/alpha_mask.cpp.
//
// SPEC_ALPHA_MASK is 1 only for scenes with a masked material; with 0 the
// tests compile out and the traversal is as before.
#ifndef VKRAY_LIB_ALPHA_MASK_GLSL
#define VKRAY_LIB_ALPHA_MASK_GLSL

#include "lib/scene_bindings.glsl"
#include "lib/textures.glsl"

layout(constant_id = SPEC_ALPHA_MASK) const uint alpha_mask_enabled = 0u;

/// The uv of a triangle at barycentrics b (the weights of vertices 1 and 2),
/// interpolated from its attributes (scene_layout.h TriangleAttributes).
vec2 triangle_uv(TriangleAttributes a, vec2 b) {
  vec2 uv0 = vec2(a.n0.w, a.n1.w), uv1 = vec2(a.n2.w, a.uv.x), uv2 = a.uv.yz;
  precise vec2 uv = (1.0 - b.x - b.y) * uv0 + b.x * uv1 + b.y * uv2;
  return uv;
}

/// The alpha cutoff of a material: 0 when it is opaque (nothing is cut).
float material_alpha_cutoff(uint material) {
  return alpha_mask_enabled != 0u ? materials[material].alpha.x : 0.0;
}

/// Whether triangle `triangle`, of a mesh with `material` whose cutoff is
/// `cutoff` (> 0), is a hole at barycentrics b.
bool alpha_masked(uint material, float cutoff, uint triangle, vec2 b) {
  float alpha = materials[material].alpha.y;
  uint index = materials[material].textures.x;
  if (textures_enabled != 0u && globals.sampling.z != 0u && index != TEXTURE_NONE) {
    TextureData t = textures[index];
    if (texture_kind(t) == TEXTURE_IMAGE)
      alpha *= sample_image(t, triangle_uv(load_attributes(triangle), b)).a;
  }
  return alpha < cutoff;
}

#endif
