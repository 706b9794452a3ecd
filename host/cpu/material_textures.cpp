// material_textures.cpp — see material_textures.h; the order of operations
// follows shaders/lib/material_textures.glsl line by line.
#include "cpu/material_textures.h"

#include <bit>

#include "cpu/sampling.h"
#include "cpu/textures.h"

namespace vkray::cpu {

glm::vec4 surface_texture(const SceneBuffers& scene, uint32_t index, const SurfaceHit& s) {
  return evaluate_texture(index, s.uv, s.object_point, scene.textures, scene.texels);
}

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

glm::vec3 apply_normal_map(const SceneBuffers& scene, uint32_t index, const SurfaceHit& s) {
  glm::vec3 c = glm::vec3(surface_texture(scene, index, s));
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
  if (texture_kind(t) == TEXTURE_IMAGE && t.info.y > 0 && t.info.z > 0)
    return {1.0f / float(t.info.y), 1.0f / float(t.info.z)};
  return glm::vec2(bump_procedural_step);
}

float bump_height(const SceneBuffers& scene, uint32_t index, const SurfaceHit& s, glm::vec2 duv) {
  glm::vec3 p = s.object_point + duv.x * s.object_dpdu + duv.y * s.object_dpdv;
  glm::vec2 uv = s.uv + duv;
  return evaluate_texture(index, uv, p, scene.textures, scene.texels).x;
}

glm::vec3 apply_bump_map(const SceneBuffers& scene, uint32_t index, float scale,
                         const SurfaceHit& s) {
  glm::vec2 step = bump_step(scene, index);
  float h = bump_height(scene, index, s, glm::vec2(0));
  float h_u = bump_height(scene, index, s, glm::vec2(step.x, 0));
  float h_v = bump_height(scene, index, s, glm::vec2(0, step.y));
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

void apply_textures(const SceneBuffers& scene, MaterialData& m, SurfaceHit& s) {
  if (scene.globals.sampling.z == 0) return;
  glm::uvec4 slots = m.textures;
  auto rgb = [](glm::vec4 c) { return glm::vec3(c); };
  auto set_rgb = [](vec4& to, glm::vec3 c) { to = vec4(c, to.w); };
  if (slots.x != TEXTURE_NONE) set_rgb(m.diffuse, rgb(surface_texture(scene, slots.x, s)));
  if (slots.y != TEXTURE_NONE) set_rgb(m.specular, rgb(surface_texture(scene, slots.y, s)));
  if (slots.z != TEXTURE_NONE)
    set_rgb(m.emission, glm::vec3(m.emission) * rgb(surface_texture(scene, slots.z, s)));
  if (slots.w != TEXTURE_NONE) s.shading_normal = apply_normal_map(scene, slots.w, s);
  if (m.bump.x != TEXTURE_NONE)
    s.shading_normal = apply_bump_map(scene, m.bump.x, std::bit_cast<float>(m.bump.y), s);
}

} // namespace vkray::cpu
