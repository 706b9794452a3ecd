// material_textures.h — C++ twin of shaders/lib/material_textures.glsl: a
// material's texture slots read at a surface point. The conventions (tangent
// frame, normal maps, Blinn's bump mapping with one-texel differences) are
// documented in the GLSL file.
#pragma once

#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "cpu/surface.h"
#include "cpu/texture_read.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The finite-difference step in u and v of a bump map that is not an image.
inline constexpr float bump_procedural_step = 1.0f / 1024.0f;

/// The texture reads of a hit: emission, diffuse, specular, normal map, and
/// the bump map at s, one step along u, one along v; the path tracer reads
/// the first (the emission) alone at a hit that ends the path.
inline constexpr uint32_t texture_reads = 7;
inline constexpr uint32_t texture_reads_emission = 1;
/// The values of a hit's texture reads, by read.
using TextureValues = std::array<glm::vec4, texture_reads>;

/// Unit tangent t and bitangent b of s's shading normal: dp/du made
/// orthogonal to it, b = n x t on dp/dv's side; make_frame(n) without dp/du.
void tangent_frame(const SurfaceHit& s, glm::vec3& t, glm::vec3& b);

/// The shading normal bent by a normal map's colour c (tangent space, rgb * 2 - 1).
glm::vec3 apply_normal_map(glm::vec3 c, const SurfaceHit& s);

/// The u and v steps of bump map `index`'s finite differences: one texel of
/// an image, bump_procedural_step otherwise.
glm::vec2 bump_step(const SceneBuffers& scene, uint32_t index);

/// The shading normal bent by a bump map of height `scale` (Blinn 1978),
/// from its heights h at s and h_u, h_v one step along u and v.
glm::vec3 apply_bump_map(float h, float h_u, float h_v, glm::vec2 step, float scale,
                         const SurfaceHit& s);

/// The texture of read k (k < texture_reads): m's emission, diffuse,
/// specular, normal map, then the bump map for reads 4 to 6.
uint32_t texture_of_read(const MaterialData& m, uint32_t k);

/// Are textures read at all (not --no-textures)?
bool textures_on(const SceneBuffers& scene);

/// The step of m's bump map's finite differences, 0 without one.
glm::vec2 material_bump_step(const SceneBuffers& scene, const MaterialData& m);

/// Read k of m at s (see texture_reads): its texture at s moved by one bump
/// `step` along u (k = 5) or v (k = 6).
TextureRead material_texture_read(const MaterialData& m, const SurfaceHit& s, uint32_t k,
                                  glm::vec2 step);

/// The first `count` texture reads of a ray's turn into value[k < count]:
/// m's at s where the ray hit a surface, else `light` (count 1), the texture
/// of the light or background it reaches (why one place: the GLSL file).
void read_textures(const SceneBuffers& scene, bool at_surface, const MaterialData& m,
                   const SurfaceHit& s, const TextureRead& light, uint32_t count,
                   TextureValues& value);

/// Every texture read 1: what read_textures fills in.
void unread_textures(TextureValues& value);

/// The emission texture's value from the reads, 1 without one.
glm::vec3 emission_texture_value(const MaterialData& m, const TextureValues& value);

/// Replaces m's textured colours by the read values and bends
/// s.shading_normal by its normal or bump map.
void apply_texture_values(const SceneBuffers& scene, MaterialData& m, SurfaceHit& s,
                          const TextureValues& value);

/// Replaces m's textured colours by the textures' values at s and bends
/// s.shading_normal by its normal or bump map. No-op while the slots are
/// empty or textures are off (globals.textures_on == 0, --no-textures).
void apply_textures(const SceneBuffers& scene, MaterialData& m, SurfaceHit& s);

/// Multiplies m's diffuse (base) colour by the hit's interpolated vertex
/// colour (rgb), as glTF multiplies the base colour by COLOR_0; called after
/// apply_textures, and kept under --no-textures.
void apply_vertex_color(MaterialData& m, const SurfaceHit& s);

} // namespace vkray::cpu
