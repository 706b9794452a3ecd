// alpha_mask.glsl — alpha-masked and blended triangles (glTF 2.0 alphaMode
// MASK and BLEND, section 3.9.4). A triangle's alpha is MaterialData.alpha_factor
// (the coverage factor) times the alpha of the diffuse texture at the hit's
// uv (when that is an image texture and textures are on) times the mesh's
// interpolated vertex colour alpha.
//  - MASK: a hit is a hole where alpha is below the material's cutoff.
//  - BLEND: a hit is a hole with probability 1 - alpha, decided by the ray's
//    coverage key (stochastic transparency), so that averaged over samples a
//    surface of alpha a covers a of what is behind it, and a shadow ray
//    passes it 1 - a of the time.
// The traversal (lib/scene_intersect.glsl) skips holes for camera, secondary
// and shadow rays alike, so a leaf's shadow has its holes. Analytic shapes
// are always opaque. C++ twin: host/cpu/alpha_mask.cpp.
//
// SPEC_ALPHA_MASK is 1 only for scenes with a masked or blended material;
// with 0 the tests compile out and the traversal is as before.
#ifndef VKRAY_LIB_ALPHA_MASK_GLSL
#define VKRAY_LIB_ALPHA_MASK_GLSL

#include "lib/rng.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/textures.glsl"
#include "lib/triangle_attributes.glsl"

layout(constant_id = SPEC_ALPHA_MASK) const uint alpha_mask_enabled = 0u;

/// The alpha cutoff of a material: 0 when it is opaque (nothing is cut),
/// negative for stochastic coverage (blend).
float material_alpha_cutoff(uint material) {
  return alpha_mask_enabled != 0u ? load_material(material).alpha_cutoff : 0.0;
}

/// The alpha of triangle `triangle` of mesh `mesh`, drawn with `material`,
/// at barycentrics b.
float surface_alpha(uint material, uint mesh, uint triangle, vec2 b) {
  MaterialData m = load_material(material);
  float alpha = m.alpha_factor * mesh_color(load_mesh(mesh), triangle, b).w;
  uint index = m.diffuse_texture;
  if (textures_enabled != 0u && globals.textures_on != 0u && index != TEXTURE_NONE) {
    TextureData t = textures[index];
    if (texture_kind(t) == TEXTURE_IMAGE)
      alpha *= sample_image(t, triangle_uv(load_attributes(triangle), b)).a;
  }
  return alpha;
}

/// A ray's uniform number in [0, 1) for triangle `triangle`, from the ray's
/// coverage key: stochastic transparency (Enderton et al., "Stochastic
/// Transparency", I3D 2010) keeps a blended surface with probability alpha.
float coverage_sample(uint key, uint triangle) {
  return float(pcg4d(uvec4(key, triangle, 0x2545f491u, 0u)).x >> 8u) * (1.0 / 16777216.0);
}

/// Whether triangle `triangle` of mesh `mesh`, drawn with `material` whose
/// cutoff is `cutoff` (!= 0), is a hole at barycentrics b for the ray with
/// coverage key `key`: below the cutoff (mask), or past a random threshold
/// (blend).
bool alpha_masked(uint material, float cutoff, uint mesh, uint triangle, vec2 b, uint key) {
  float alpha = surface_alpha(material, mesh, triangle, b);
  if (cutoff > 0.0) return alpha < cutoff;
  return alpha <= coverage_sample(key, triangle);
}

#endif
