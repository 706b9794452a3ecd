// background.cpp — see background.h; follows shaders/lib/background.glsl.
#include "cpu/background.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"

namespace vkray::cpu {

glm::vec2 latlong_uv(glm::vec3 d) {
  float u = d.x == 0 && d.z == 0 ? 0.5f : 0.5f + std::atan2(d.x, -d.z) / two_pi;
  float v = 0.5f + std::asin(std::clamp(d.y, -1.0f, 1.0f)) / pi;
  return {u, v};
}

bool background_textured(const SceneBuffers& scene) {
  const SceneGlobals& g = scene.globals;
  uint32_t type = g.background_type;
  bool image = type == BACKGROUND_SCREEN || type == BACKGROUND_LATLONG;
  return image && g.textures_on != 0 && g.background_texture != TEXTURE_NONE;
}

glm::vec3 background_base(const SceneBuffers& scene, glm::vec3 direction) {
  const SceneGlobals& g = scene.globals;
  if (g.background_type == BACKGROUND_GRADIENT)
    return glm::mix(glm::vec3(g.background_b), glm::vec3(g.background_a),
                    0.5f * direction.y + 0.5f);
  return background_textured(scene) ? glm::vec3(1) : glm::vec3(g.background_a);
}

TextureRead background_read(const SceneBuffers& scene, glm::vec3 direction, glm::vec2 film) {
  const SceneGlobals& g = scene.globals;
  if (g.background_type == BACKGROUND_GRADIENT || !background_textured(scene))
    return no_texture_read();
  glm::vec2 uv = g.background_type == BACKGROUND_SCREEN ? glm::vec2(film.x, 1.0f - film.y)
                                                       : latlong_uv(direction);
  return texture_read(g.background_texture, uv, direction);
}

glm::vec3 background(const SceneBuffers& scene, glm::vec3 direction, glm::vec2 film) {
  return background_base(scene, direction) *
         read_texture_rgb(scene, background_read(scene, direction, film));
}

} // namespace vkray::cpu
