// aov_albedo.cpp — see aov_albedo.h.
#include "cpu/aov_albedo.h"

#include "cpu/fresnel.h"
#include "shared/bsdf_layout.h"

namespace vkray::cpu {

glm::vec3 bsdf_albedo(const Bsdf& b) {
  switch (b.type) {
  case BSDF_GLOSSY: return (1.0f - b.sigma) * b.albedo + b.sigma * b.specular;
  case BSDF_PHONG:
  case BSDF_BLINN_PHONG: return b.albedo + b.specular;
  case BSDF_CONDUCTOR: return b.specular * fresnel_conductor(1.0f, b.eta, b.k);
  case BSDF_DIELECTRIC:
  case BSDF_ROUGH_DIELECTRIC: return glm::vec3(1.0f);
  case BSDF_METALLIC_ROUGHNESS: return b.albedo * (1.0f - b.metallic) + bsdf_mr_f0(b);
  default: break;
  }
  return b.albedo; // BSDF_LAMBERT
}

glm::vec3 whitted_albedo(const MaterialData& m, bool glossy) {
  glm::vec3 albedo(m.diffuse);
  if (glossy) {
    auto type = m.material_type;
    if (type == MATERIAL_DIELECTRIC) return glm::vec3(1.0f);
    albedo += type == MATERIAL_CONDUCTOR ? fresnel_conductor(1.0f, m.eta, m.k)
                                         : glm::vec3(m.reflectivity);
  }
  return albedo;
}

} // namespace vkray::cpu
