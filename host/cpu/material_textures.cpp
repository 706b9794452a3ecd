// material_textures.cpp — see material_textures.h; the order of operations
// follows shaders/lib/material_textures.glsl line by line.
#include "cpu/material_textures.h"

#include <bit>

#include "cpu/sampling.h"
#include "core/textures.h"
#include "shared/bsdf_layout.h"

namespace vkray::cpu {

void tangent_frame(const SurfaceHit& s, glm::vec3& t, glm::vec3& b) {
  glm::vec3 n = s.shading_normal;
  glm::vec3 tangent = s.dpdu - n * glm::dot(n, s.dpdu);
  float length2 = glm::dot(tangent, tangent);
  if (!(length2 > 1e-6f * glm::dot(s.dpdu, s.dpdu))) {
    make_frame(n, t, b);
    return;
  }
  t = glm::normalize(tangent);
  b = glm::cross(n, t);
  if (glm::dot(b, s.dpdv) < 0) b = -b;
}

glm::vec3 apply_normal_map(glm::vec3 c, const SurfaceHit& s) {
  glm::vec3 local = c * 2.0f - 1.0f;
  glm::vec3 t, b;
  tangent_frame(s, t, b);
  glm::vec3 n = local.x * t + local.y * b + local.z * s.shading_normal;
  if (!(glm::dot(n, s.shading_normal) > 0)) return s.shading_normal;
  return glm::normalize(n);
}

glm::vec2 bump_step(const SceneBuffers& scene, uint32_t index) {
  if (index >= scene.textures.size()) return glm::vec2(bump_procedural_step);
  const TextureData& t = scene.textures[index];
  if (texture_kind(t) == TEXTURE_IMAGE && t.width > 0 && t.height > 0)
    return {1.0f / float(t.width), 1.0f / float(t.height)};
  return glm::vec2(bump_procedural_step);
}

glm::vec3 apply_bump_map(float h, float h_u, float h_v, glm::vec2 step, float scale,
                         const SurfaceHit& s) {
  float dhdu = scale * (h_u - h) / step.x;
  float dhdv = scale * (h_v - h) / step.y;
  glm::vec3 n = s.shading_normal;
  glm::vec3 pu = s.dpdu, pv = s.dpdv;
  glm::vec3 c = glm::cross(pu, pv);
  if (!(glm::dot(c, c) > 0)) make_frame(n, pu, pv); // no parameterisation: unit axes
  glm::vec3 bent_u = pu + dhdu * n;
  glm::vec3 bent_v = pv + dhdv * n;
  glm::vec3 bent = glm::cross(bent_u, bent_v);
  if (glm::dot(bent, n) < 0) bent = -bent;
  if (!(glm::dot(bent, bent) > 0)) return n;
  return glm::normalize(bent);
}

uint32_t texture_of_read(const MaterialData& m, uint32_t k) {
  if (k == 0) return m.emission_texture;
  if (k == 1) return m.diffuse_texture;
  if (k == 2) return m.specular_texture;
  if (k == 3) return m.normal_texture;
  return m.bump_texture;
}

bool textures_on(const SceneBuffers& scene) { return scene.globals.textures_on != 0; }

glm::vec2 material_bump_step(const SceneBuffers& scene, const MaterialData& m) {
  return m.bump_texture != TEXTURE_NONE ? bump_step(scene, m.bump_texture) : glm::vec2(0);
}

TextureRead material_texture_read(const MaterialData& m, const SurfaceHit& s, uint32_t k,
                                  glm::vec2 step) {
  glm::vec2 duv = k == 5 ? glm::vec2(step.x, 0) : (k == 6 ? glm::vec2(0, step.y) : glm::vec2(0));
  glm::vec3 p = s.object_point + duv.x * s.object_dpdu + duv.y * s.object_dpdv;
  glm::vec2 uv = s.uv + duv;
  return texture_read(texture_of_read(m, k), uv, p);
}

void read_textures(const SceneBuffers& scene, bool at_surface, const MaterialData& m,
                   const SurfaceHit& s, const TextureRead& light, uint32_t count,
                   TextureValues& value) {
  glm::vec2 step = at_surface && count > 1 ? material_bump_step(scene, m) : glm::vec2(0);
  for (uint32_t k = 0; k < count; ++k)
    value[k] = texture_read_value(scene, at_surface ? material_texture_read(m, s, k, step) : light);
}

void unread_textures(TextureValues& value) { value.fill(glm::vec4(1)); }

glm::vec3 emission_texture_value(const MaterialData& m, const TextureValues& value) {
  return m.emission_texture != TEXTURE_NONE ? glm::vec3(value[0]) : glm::vec3(1);
}

void apply_texture_values(const SceneBuffers& scene, MaterialData& m, SurfaceHit& s,
                          const TextureValues& value) {
  uint32_t bump = m.bump_texture;
  bool metallic_roughness = m.bsdf_type == BSDF_METALLIC_ROUGHNESS;
  if (m.emission_texture != TEXTURE_NONE) m.emission *= glm::vec3(value[0]);
  if (m.diffuse_texture != TEXTURE_NONE)
    m.diffuse = metallic_roughness ? m.diffuse * glm::vec3(value[1]) : glm::vec3(value[1]);
  if (m.specular_texture != TEXTURE_NONE) {
    if (metallic_roughness) {
      m.ggx_alpha *= value[2].y * value[2].y;
      m.metallic *= value[2].z;
    } else {
      m.specular = glm::vec3(value[2]);
    }
  }
  if (m.normal_texture != TEXTURE_NONE) s.shading_normal = apply_normal_map(glm::vec3(value[3]), s);
  if (bump != TEXTURE_NONE)
    s.shading_normal = apply_bump_map(value[4].x, value[5].x, value[6].x, material_bump_step(scene, m),
                                      m.bump_scale, s);
}

void apply_textures(const SceneBuffers& scene, MaterialData& m, SurfaceHit& s) {
  if (!textures_on(scene)) return;
  TextureValues value;
  unread_textures(value);
  read_textures(scene, true, m, s, no_texture_read(), texture_reads, value);
  apply_texture_values(scene, m, s, value);
}

void apply_vertex_color(MaterialData& m, const SurfaceHit& s) {
  m.diffuse *= glm::vec3(s.color);
}

} // namespace vkray::cpu
