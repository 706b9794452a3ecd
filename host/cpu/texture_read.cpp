// texture_read.cpp — see texture_read.h; follows shaders/lib/texture_read.glsl.
#include "cpu/texture_read.h"

#include "core/textures.h"

namespace vkray::cpu {

TextureRead texture_read(uint32_t texture, glm::vec2 uv, glm::vec3 point) {
  return TextureRead{texture, uv, point};
}

TextureRead no_texture_read() { return texture_read(TEXTURE_NONE, glm::vec2(0), glm::vec3(0)); }

glm::vec4 texture_read_value(const SceneBuffers& scene, const TextureRead& r) {
  return r.texture == TEXTURE_NONE
             ? glm::vec4(1)
             : evaluate_texture(scene.textures, scene.texels, r.texture, r.uv, r.point);
}

glm::vec3 read_texture_rgb(const SceneBuffers& scene, const TextureRead& r) {
  if (scene.globals.textures_on == 0) return glm::vec3(1);
  return glm::vec3(texture_read_value(scene, r));
}

} // namespace vkray::cpu
