// alpha_mask.cpp — see alpha_mask.h; follows shaders/lib/alpha_mask.glsl.
#include "cpu/alpha_mask.h"

#include "cpu/rng.h"
#include "core/textures.h"
#include "cpu/triangle_attributes.h"

namespace vkray::cpu {

float material_alpha_cutoff(const SceneBuffers& scene, uint32_t material) {
  return scene.materials[material].alpha_cutoff;
}

float surface_alpha(const SceneBuffers& scene, uint32_t material, uint32_t mesh, uint32_t triangle,
                    glm::vec2 b) {
  const MaterialData& m = scene.materials[material];
  float alpha = m.alpha_factor * mesh_color(scene, scene.meshes[mesh], triangle, b).w;
  uint32_t index = m.diffuse_texture;
  if (scene.globals.textures_on != 0 && index != TEXTURE_NONE) {
    const TextureData& t = scene.textures[index];
    if (texture_kind(t) == TEXTURE_IMAGE)
      alpha *= sample_image(scene.texels, t, triangle_uv(scene.attributes[triangle], b)).w;
  }
  return alpha;
}

float coverage_sample(uint32_t key, uint32_t triangle) {
  return float(pcg4d(glm::uvec4(key, triangle, 0x2545f491u, 0u)).x >> 8u) * (1.0f / 16777216.0f);
}

bool alpha_masked(const SceneBuffers& scene, uint32_t material, float cutoff, uint32_t mesh,
                  uint32_t triangle, glm::vec2 b, uint32_t key) {
  float alpha = surface_alpha(scene, material, mesh, triangle, b);
  if (cutoff > 0) return alpha < cutoff;
  return alpha <= coverage_sample(key, triangle);
}

} // namespace vkray::cpu
