// material_textures.glsl — a material as seen at one surface point: its
// texture slots (diffuse, specular, emission, normal map, bump map) read at
// the hit. C++ twin: host/cpu/material_textures.cpp (same names, same order
// of operations).
//
// Colour slots: the diffuse and specular textures replace kd and ks (rgb; the
// shininess in specular.w stays), the emission texture multiplies the
// emitted radiance. Textures are read at the hit's uv, procedural textures in
// object space at its object-space point.
//
// Normal maps are tangent space: rgb * 2 - 1 in the frame (t, b, n) of the
// shading normal n, t = dp/du made orthogonal to n (Gram-Schmidt), b = n x t
// turned to the side of dp/dv (so that mirrored uvs mirror the frame, as
// MikkTSpace's sign does). Where dp/du is zero or parallel to n the frame is
// make_frame(n) of sampling.glsl.
//
// Bump maps (Blinn, "Simulation of Wrinkled Surfaces", SIGGRAPH 1978; as
// pbrt-v4's BumpMap, without the dn/du term): the height h is the texture's
// red channel times bump_scale; its derivatives along u and v are forward
// differences over one texel (1 / width, 1 / height) of an image, or
// BUMP_PROCEDURAL_STEP of a procedural texture (whose object-space point
// moves by the step times dp/du, dp/dv). The bent normal is
// cross(dp/du + h_u n, dp/dv + h_v n) turned to n's side: on a plane with
// |dp/du| = L a slope h_u tilts the normal by atan(h_u / L) away from uphill.
// The normal map applies first, the bump map on top of it.
#ifndef VKRAY_LIB_MATERIAL_TEXTURES_GLSL
#define VKRAY_LIB_MATERIAL_TEXTURES_GLSL

#include "lib/sampling.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/surface.glsl"
#include "lib/textures.glsl"

/// The finite-difference step in u and v of a bump map that is not an image.
const float BUMP_PROCEDURAL_STEP = 1.0 / 1024.0;

/// Texture `index` at the surface point s.
vec4 surface_texture(uint index, SurfaceHit s) {
  return evaluate_texture(index, s.uv, s.object_point);
}

/// Unit tangent t and bitangent b of s's shading normal (see the file comment).
void tangent_frame(SurfaceHit s, out vec3 t, out vec3 b) {
  vec3 n = s.shading_normal;
  precise vec3 tangent = s.dpdu - n * dot(n, s.dpdu);
  float length2 = dot(tangent, tangent);
  if (!(length2 > 1e-6 * dot(s.dpdu, s.dpdu))) {
    make_frame(n, t, b);
    return;
  }
  t = normalize(tangent);
  b = cross(n, t);
  if (dot(b, s.dpdv) < 0.0) b = -b;
}

/// The shading normal bent by normal map `index`; unchanged where the map's
/// normal is zero or points below the surface.
vec3 apply_normal_map(uint index, SurfaceHit s) {
  vec3 c = surface_texture(index, s).rgb;
  precise vec3 local = c * 2.0 - 1.0;
  vec3 t, b;
  tangent_frame(s, t, b);
  precise vec3 n = local.x * t + local.y * b + local.z * s.shading_normal;
  if (!(dot(n, s.shading_normal) > 0.0)) return s.shading_normal;
  return normalize(n);
}

/// The u and v steps of bump map `index`'s finite differences.
vec2 bump_step(uint index) {
  TextureData t = textures[index];
  if (texture_kind(t) == TEXTURE_IMAGE && t.info.y > 0u && t.info.z > 0u)
    return vec2(1.0 / float(t.info.y), 1.0 / float(t.info.z));
  return vec2(BUMP_PROCEDURAL_STEP);
}

/// The bump map's red channel at s moved by duv in uv (and by duv times
/// dp/du, dp/dv in object space).
float bump_height(uint index, SurfaceHit s, vec2 duv) {
  precise vec3 p = s.object_point + duv.x * s.object_dpdu + duv.y * s.object_dpdv;
  precise vec2 uv = s.uv + duv;
  return evaluate_texture(index, uv, p).r;
}

/// The shading normal bent by bump map `index` of height `scale` (Blinn 1978).
vec3 apply_bump_map(uint index, float scale, SurfaceHit s) {
  vec2 step = bump_step(index);
  float h = bump_height(index, s, vec2(0.0));
  float h_u = bump_height(index, s, vec2(step.x, 0.0));
  float h_v = bump_height(index, s, vec2(0.0, step.y));
  precise float dhdu = scale * (h_u - h) / step.x;
  precise float dhdv = scale * (h_v - h) / step.y;
  vec3 n = s.shading_normal;
  vec3 pu = s.dpdu, pv = s.dpdv;
  vec3 c = cross(pu, pv);
  if (!(dot(c, c) > 0.0)) make_frame(n, pu, pv);  // no parameterisation: unit axes
  precise vec3 bent_u = pu + dhdu * n;
  precise vec3 bent_v = pv + dhdv * n;
  vec3 bent = cross(bent_u, bent_v);
  if (dot(bent, n) < 0.0) bent = -bent;
  if (!(dot(bent, bent) > 0.0)) return n;
  return normalize(bent);
}

/// Replaces m's textured colours by the textures' values at s and bends
/// s.shading_normal by its normal or bump map. No-op while the slots are
/// empty or textures are off (globals.sampling.z == 0, --no-textures).
void apply_textures(inout MaterialData m, inout SurfaceHit s) {
  if (globals.sampling.z == 0u) return;
  uvec4 slots = m.textures;
  if (slots.x != TEXTURE_NONE) m.diffuse.rgb = surface_texture(slots.x, s).rgb;
  if (slots.y != TEXTURE_NONE) m.specular.rgb = surface_texture(slots.y, s).rgb;
  if (slots.z != TEXTURE_NONE) m.emission.rgb *= surface_texture(slots.z, s).rgb;
  if (slots.w != TEXTURE_NONE) s.shading_normal = apply_normal_map(slots.w, s);
  if (m.bump.x != TEXTURE_NONE)
    s.shading_normal = apply_bump_map(m.bump.x, uintBitsToFloat(m.bump.y), s);
}

#endif
