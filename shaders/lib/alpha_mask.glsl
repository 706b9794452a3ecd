// alpha_mask.glsl — alpha-masked triangles (glTF 2.0 alphaMode MASK, section
// 3.9.4): a triangle hit is a hole when its alpha is below the material's
// cutoff, alpha = MaterialData.alpha.y (the coverage factor) times the alpha
// of the diffuse texture at the hit's uv when that is an image texture and
// textures are on, times the mesh's interpolated vertex colour alpha. The traversal (lib/scene_intersect.glsl) skips holes for
// camera, secondary and shadow rays alike, so a leaf's shadow has its holes.
// Analytic shapes are always opaque. C++ twin: host/cpu/alpha_mask.cpp.
//
// SPEC_ALPHA_MASK is 1 only for scenes with a masked material; with 0 the
// tests compile out and the traversal is as before.
#ifndef VKRAY_LIB_ALPHA_MASK_GLSL
#define VKRAY_LIB_ALPHA_MASK_GLSL

#include "lib/scene_bindings.glsl"
#include "lib/textures.glsl"
#include "lib/triangle_attributes.glsl"

layout(constant_id = SPEC_ALPHA_MASK) const uint alpha_mask_enabled = 0u;

/// The alpha cutoff of a material: 0 when it is opaque (nothing is cut).
float material_alpha_cutoff(uint material) {
  return alpha_mask_enabled != 0u ? materials[material].alpha.x : 0.0;
}

/// Whether triangle `triangle` of mesh `mesh`, drawn with `material` whose
/// cutoff is `cutoff` (> 0), is a hole at barycentrics b.
bool alpha_masked(uint material, float cutoff, uint mesh, uint triangle, vec2 b) {
  float alpha = materials[material].alpha.y * mesh_color(meshes[mesh], triangle, b).w;
  uint index = materials[material].textures.x;
  if (textures_enabled != 0u && globals.sampling.z != 0u && index != TEXTURE_NONE) {
    TextureData t = textures[index];
    if (texture_kind(t) == TEXTURE_IMAGE)
      alpha *= sample_image(t, triangle_uv(load_attributes(triangle), b)).a;
  }
  return alpha < cutoff;
}

#endif
