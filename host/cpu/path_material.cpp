// path_material.cpp — see path_material.h; the steps of shaders/lib/path_material.glsl.
#include "cpu/path_material.h"

#include "shared/bsdf_layout.h"

namespace vkray::cpu {

Bsdf make_bsdf(const MaterialData& m) {
  Bsdf b;
  b.type = m.bsdf_type;
  b.albedo = m.diffuse;
  b.specular = b.type == BSDF_GLOSSY ? glm::vec3(m.reflectivity) : glm::vec3(m.specular);
  b.exponent = m.shininess;
  b.alpha = m.ggx_alpha;
  b.ior = m.ior;
  b.eta = m.eta;
  b.k = m.k;
  b.metallic = m.metallic;
  b.sigma = m.glossy_sigma;
  if (b.type == BSDF_CONDUCTOR && !(b.specular.x > 0 || b.specular.y > 0 || b.specular.z > 0))
    b.specular = glm::vec3(1);
  return b;
}

} // namespace vkray::cpu
