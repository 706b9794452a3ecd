// material_textures.glsl — a material as seen at one surface point: its
// texture slots (diffuse, specular, emission, normal map, bump map) read at
// the hit. C++ twin: host/cpu/material_textures.cpp (same names, same order
// of operations).
//
// Colour slots: the diffuse and specular textures replace kd and ks (rgb; the
// shininess stays), the emission texture multiplies the
// emitted radiance. A BSDF_METALLIC_ROUGHNESS material reads them as glTF 2.0
// does (section 3.9.2): the diffuse texture multiplies the base colour, and
// the specular slot holds the metallic-roughness texture, whose green channel
// multiplies the roughness r (so GGX alpha = r^2 by its square) and whose
// blue channel multiplies the metallic. Textures are read at the hit's uv, procedural textures in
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
//
// Vertex colours (apply_vertex_color, after apply_textures) multiply the
// diffuse colour as glTF 2.0 multiplies the base colour by COLOR_0 (section
// 3.9.2: baseColorFactor x texture x COLOR_0): the textured kd, or the
// factor times the texture of a BSDF_METALLIC_ROUGHNESS material. They are
// not textures: --no-textures keeps them.
//
// lavapipe compiles a kernel with LLVM, which inlines evaluate_texture (with
// its noise and turbulence) at every call: the seven reads a hit may need
// are therefore one loop over a single call, kept rolled ([[dont_unroll]]),
// and the path tracer reads the emission in that loop too (read_textures,
// then apply_texture_values).
// With seven inlined calls a cold compile of whitted.comp took 71 s on this
// project's 2-core machine, with the loop 41 s; SPEC_TEXTURES then compiles
// the texture code only into pipelines for scenes that read textures.
#ifndef VKRAY_LIB_MATERIAL_TEXTURES_GLSL
#define VKRAY_LIB_MATERIAL_TEXTURES_GLSL

#include "lib/sampling.glsl"
#include "lib/scene_bindings.glsl"
#include "lib/surface.glsl"
#include "lib/texture_read.glsl"
#include "lib/textures.glsl"
#include "shared/bsdf_layout.h"

/// The finite-difference step in u and v of a bump map that is not an image.
const float BUMP_PROCEDURAL_STEP = 1.0 / 1024.0;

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

/// The shading normal bent by a normal map's colour c; unchanged where the
/// map's normal is zero or points below the surface.
vec3 apply_normal_map(vec3 c, SurfaceHit s) {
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
  if (texture_kind(t) == TEXTURE_IMAGE && t.width > 0u && t.height > 0u)
    return vec2(1.0 / float(t.width), 1.0 / float(t.height));
  return vec2(BUMP_PROCEDURAL_STEP);
}

/// The shading normal bent by a bump map of height `scale` (Blinn 1978),
/// from its heights h at s and h_u, h_v one step along u and v.
vec3 apply_bump_map(float h, float h_u, float h_v, vec2 step, float scale, SurfaceHit s) {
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

/// The texture reads of a hit, in this order: emission, diffuse, specular,
/// normal map, then the bump map at s, one step along u, one along v. The
/// emission comes first: the path tracer reads it alone at a hit that ends
/// the path (TEXTURE_READS_EMISSION).
const uint TEXTURE_READS = 7u;
const uint TEXTURE_READS_EMISSION = 1u;

/// The texture of read k (k < TEXTURE_READS): m's emission, diffuse,
/// specular, normal map, then the bump map for reads 4 to 6.
uint texture_of_read(MaterialData m, uint k) {
  if (k == 0u) return m.emission_texture;
  if (k == 1u) return m.diffuse_texture;
  if (k == 2u) return m.specular_texture;
  if (k == 3u) return m.normal_texture;
  return m.bump_texture;
}

/// Are textures read at all (SPEC_TEXTURES, and not --no-textures)?
bool textures_on() { return textures_enabled != 0u && globals.textures_on != 0u; }

/// The step of m's bump map's finite differences, 0 without one.
vec2 material_bump_step(MaterialData m) {
  return m.bump_texture != TEXTURE_NONE ? bump_step(m.bump_texture) : vec2(0.0);
}

/// Read k of m at s (see TEXTURE_READS): its texture at s moved by one bump
/// `step` along u (k = 5) or v (k = 6), as surface_texture reads it.
TextureRead material_texture_read(MaterialData m, SurfaceHit s, uint k, vec2 step) {
  vec2 duv = k == 5u ? vec2(step.x, 0.0) : (k == 6u ? vec2(0.0, step.y) : vec2(0.0));
  precise vec3 p = s.object_point + duv.x * s.object_dpdu + duv.y * s.object_dpdv;
  precise vec2 uv = s.uv + duv;
  return texture_read(texture_of_read(m, k), uv, p);
}

/// The first `count` texture reads of a ray's turn into value[k < count],
/// in one loop over a single evaluate_texture, kept rolled: m's at s where
/// the ray hit a surface (at_surface), else `light`, the texture of the
/// light or background it reaches (count 1). An integrator makes all its
/// reads of a turn here: lavapipe inlines each place that reads a texture.
void read_textures(bool at_surface, MaterialData m, SurfaceHit s, TextureRead light, uint count,
                   inout vec4 value[TEXTURE_READS]) {
  vec2 step = at_surface && count > 1u ? material_bump_step(m) : vec2(0.0);
  [[dont_unroll]] for (uint k = 0u; k < count; ++k)
    value[k] = texture_read_value(at_surface ? material_texture_read(m, s, k, step) : light);
}

/// Every texture read 1: what read_textures fills in.
void unread_textures(out vec4 value[TEXTURE_READS]) {
  value = vec4[](vec4(1.0), vec4(1.0), vec4(1.0), vec4(1.0), vec4(1.0), vec4(1.0), vec4(1.0));
}

/// The emission texture's value from the reads, 1 without one.
vec3 emission_texture_value(MaterialData m, vec4 value[TEXTURE_READS]) {
  return m.emission_texture != TEXTURE_NONE ? value[0].rgb : vec3(1.0);
}

/// Replaces m's textured colours by the read values and bends
/// s.shading_normal by its normal or bump map.
void apply_texture_values(inout MaterialData m, inout SurfaceHit s, vec4 value[TEXTURE_READS]) {
  uint bump = m.bump_texture;
  bool metallic_roughness = m.bsdf_type == BSDF_METALLIC_ROUGHNESS;
  if (m.emission_texture != TEXTURE_NONE) m.emission.rgb *= value[0].rgb;
  if (m.diffuse_texture != TEXTURE_NONE)
    m.diffuse.rgb = metallic_roughness ? m.diffuse.rgb * value[1].rgb : value[1].rgb;
  if (m.specular_texture != TEXTURE_NONE) {
    if (metallic_roughness) {
      m.ggx_alpha *= value[2].g * value[2].g;
      m.metallic *= value[2].b;
    } else {
      m.specular.rgb = value[2].rgb;
    }
  }
  if (m.normal_texture != TEXTURE_NONE) s.shading_normal = apply_normal_map(value[3].rgb, s);
  if (bump != TEXTURE_NONE)
    s.shading_normal = apply_bump_map(value[4].r, value[5].r, value[6].r, material_bump_step(m),
                                      m.bump_scale, s);
}

/// Replaces m's textured colours by the textures' values at s and bends
/// s.shading_normal by its normal or bump map. No-op while the slots are
/// empty or textures are off (globals.textures_on == 0, --no-textures).
void apply_textures(inout MaterialData m, inout SurfaceHit s) {
  if (!textures_on()) return;
  vec4 value[TEXTURE_READS];
  unread_textures(value);
  read_textures(true, m, s, no_texture_read(), TEXTURE_READS, value);
  apply_texture_values(m, s, value);
}

/// Multiplies m's diffuse (base) colour by the hit's interpolated vertex
/// colour (rgb; the alpha is not used here).
void apply_vertex_color(inout MaterialData m, SurfaceHit s) {
  m.diffuse.rgb *= s.color.rgb;
}

#endif
