// bsdf.cpp — STUB (Lambert only); see bsdf.h.
#include "cpu/bsdf.h"

#include <cmath>

#include "cpu/constants.h"
#include "cpu/sampling.h"

namespace vkray::cpu {

glm::vec3 bsdf_eval(const Bsdf& b, glm::vec3 wo, glm::vec3 wi) {
  if (wo.z * wi.z <= 0) return glm::vec3(0);
  return b.albedo / pi;
}

float bsdf_pdf(const Bsdf&, glm::vec3 wo, glm::vec3 wi) {
  if (wo.z * wi.z <= 0) return 0;
  return cosine_hemisphere_pdf(std::fabs(wi.z));
}

BsdfSample bsdf_sample(const Bsdf& b, glm::vec3 wo, float, glm::vec2 u) {
  BsdfSample s;
  s.wi = sample_cosine_hemisphere(u);
  if (wo.z < 0) s.wi.z = -s.wi.z;
  s.pdf = cosine_hemisphere_pdf(std::fabs(s.wi.z));
  s.weight = s.pdf > 0 ? b.albedo : glm::vec3(0);
  return s;
}

bool bsdf_is_delta(const Bsdf&) { return false; }

} // namespace vkray::cpu
