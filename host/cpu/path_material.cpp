// path_material.cpp — see path_material.h; the steps of shaders/lib/path_material.glsl.
#include "cpu/path_material.h"

#include "shared/bsdf_layout.h"

namespace vkray::cpu {

Bsdf make_bsdf(const MaterialData& m) {
  Bsdf b;
  b.type = uint32_t(m.ambient.w);
  b.albedo = m.diffuse;
  b.specular = b.type == BSDF_GLOSSY ? glm::vec3(m.reflectivity) : glm::vec3(m.specular);
  b.exponent = m.specular.w;
  b.alpha = m.diffuse.w;
  b.ior = m.transparency.w;
  b.eta = m.eta;
  b.k = m.k;
  b.metallic = m.eta.w;
  b.sigma = m.k.w;
  if (b.type == BSDF_CONDUCTOR && !(b.specular.x > 0 || b.specular.y > 0 || b.specular.z > 0))
    b.specular = glm::vec3(1);
  return b;
}

} // namespace vkray::cpu
