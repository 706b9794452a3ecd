// bsdf.h — STUB (Lambert only) until the BSDF module lands. Twin of shaders/lib/bsdf.glsl.
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

namespace vkray::cpu {

struct Bsdf {
  uint32_t type = 0;
  glm::vec3 albedo{0};
  glm::vec3 specular{0};
  float exponent = 0;
  float alpha = 0;
  float ior = 1.5f;
  glm::vec3 eta{1};
  glm::vec3 k{0};
  float metallic = 0;
  float sigma = 0;
};

struct BsdfSample {
  glm::vec3 wi{0};
  glm::vec3 weight{0};
  float pdf = 0;
  bool delta = false;
};

glm::vec3 bsdf_eval(const Bsdf& b, glm::vec3 wo, glm::vec3 wi);
float bsdf_pdf(const Bsdf& b, glm::vec3 wo, glm::vec3 wi);
BsdfSample bsdf_sample(const Bsdf& b, glm::vec3 wo, float u_lobe, glm::vec2 u);
bool bsdf_is_delta(const Bsdf& b);

} // namespace vkray::cpu
