// background.cpp — see background.h; follows shaders/lib/background.glsl.
#include "cpu/background.h"

#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "core/textures.h"

namespace vkray::cpu {

glm::vec2 latlong_uv(glm::vec3 d) {
  float u = d.x == 0 && d.z == 0 ? 0.5f : 0.5f + std::atan2(d.x, -d.z) / two_pi;
  float v = 0.5f + std::asin(std::clamp(d.y, -1.0f, 1.0f)) / pi;
  return {u, v};
}

glm::vec3 background(const SceneBuffers& scene, glm::vec3 direction, glm::vec2 film) {
  const SceneGlobals& g = scene.globals;
  uint32_t type = g.background_type;
  if (type == BACKGROUND_GRADIENT)
    return glm::mix(glm::vec3(g.background_b), glm::vec3(g.background_a),
                    0.5f * direction.y + 0.5f);
  bool image = type == BACKGROUND_SCREEN || type == BACKGROUND_LATLONG;
  if (image && g.textures_on != 0 && g.background_texture != TEXTURE_NONE) {
    glm::vec2 uv = type == BACKGROUND_SCREEN ? glm::vec2(film.x, 1.0f - film.y) : latlong_uv(direction);
    return glm::vec3(
        evaluate_texture(scene.textures, scene.texels, g.background_texture, uv, direction));
  }
  return glm::vec3(g.background_a);
}

} // namespace vkray::cpu
