// path_material.cpp — see path_material.h.
#include "cpu/path_material.h"

namespace vkray::cpu {

Bsdf make_bsdf(const MaterialData& m) {
  Bsdf b;
  b.type = 0;
  b.albedo = m.diffuse;
  b.specular = m.specular;
  b.exponent = m.specular.w;
  b.alpha = 0;
  b.ior = m.transparency.w;
  b.eta = m.eta;
  b.k = m.k;
  b.metallic = 0;
  b.sigma = 0;
  return b;
}

} // namespace vkray::cpu
