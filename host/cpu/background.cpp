// background.cpp — see background.h.
#include "cpu/background.h"

namespace vkray::cpu {

glm::vec3 background(const SceneBuffers& scene, glm::vec3 direction, glm::vec2 /*film*/) {
  const SceneGlobals& g = scene.globals;
  if (g.image.z == BACKGROUND_GRADIENT)
    return glm::mix(glm::vec3(g.background_b), glm::vec3(g.background_a),
                    0.5f * direction.y + 0.5f);
  return glm::vec3(g.background_a);
}

} // namespace vkray::cpu
