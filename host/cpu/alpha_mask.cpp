// alpha_mask.cpp — see alpha_mask.h; follows shaders/lib/alpha_mask.glsl.
#include "cpu/alpha_mask.h"

#include "cpu/textures.h"

namespace vkray::cpu {

glm::vec2 triangle_uv(const TriangleAttributes& a, glm::vec2 b) {
  glm::vec2 uv0(a.n0.w, a.n1.w), uv1(a.n2.w, a.uv.x), uv2(a.uv.y, a.uv.z);
  return (1.0f - b.x - b.y) * uv0 + b.x * uv1 + b.y * uv2;
}

float material_alpha_cutoff(const SceneBuffers& scene, uint32_t material) {
  return scene.materials[material].alpha.x;
}

bool alpha_masked(const SceneBuffers& scene, uint32_t material, float cutoff, uint32_t triangle,
                  glm::vec2 b) {
  const MaterialData& m = scene.materials[material];
  float alpha = m.alpha.y;
  uint32_t index = m.textures.x;
  if (scene.globals.sampling.z != 0 && index != TEXTURE_NONE) {
    const TextureData& t = scene.textures[index];
    if (texture_kind(t) == TEXTURE_IMAGE)
      alpha *= sample_image(t, triangle_uv(scene.attributes[triangle], b), scene.texels).w;
  }
  return alpha < cutoff;
}

} // namespace vkray::cpu
