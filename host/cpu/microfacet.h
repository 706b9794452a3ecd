// microfacet.h — C++ twin of shaders/lib/microfacet.glsl: the isotropic GGX
// distribution (Walter et al., EGSR 2007), Smith masking (Heitz, JCGT 3(2),
// 2014) and visible-normal sampling (Heitz, JCGT 7(4), 2018). Local shading
// frame, z = the macro normal; same names and order of operations as the GLSL.
#pragma once

#include <glm/glm.hpp>

namespace vkray::cpu {

/// GGX D(wm) = alpha^2 / (pi (x^2 + y^2 + alpha^2 z^2)^2); 0 below the horizon.
float ggx_d(glm::vec3 wm, float alpha);
/// Smith's Lambda, a / (2 (sqrt(1 + a) + 1)) with a = alpha^2 tan^2(theta).
float ggx_lambda(glm::vec3 w, float alpha);
/// 1 / (1 + Lambda(w)).
float ggx_g1(glm::vec3 w, float alpha);
/// Height-correlated 1 / (1 + Lambda(wo) + Lambda(wi)).
float ggx_g(glm::vec3 wo, glm::vec3 wi, float alpha);
/// A microfacet normal visible from wo (wo.z > 0), Heitz 2018 listing 1.
glm::vec3 ggx_sample_visible_normal(glm::vec3 wo, float alpha, glm::vec2 u);
/// G1(wo) max(0, wo . wm) D(wm) / wo.z.
float ggx_visible_normal_pdf(glm::vec3 wo, glm::vec3 wm, float alpha);
/// 2 (wo . wm) wm - wo.
glm::vec3 reflect_about(glm::vec3 wo, glm::vec3 wm);
/// The pdf of wi reflected about a visible normal: G1(wo) D(wm) / (4 wo.z).
float ggx_reflection_pdf(glm::vec3 wo, glm::vec3 wi, float alpha);
/// D(wm) G(wo, wi) / (4 wo.z wi.z); 0 unless both lie above the horizon.
float ggx_reflection(glm::vec3 wo, glm::vec3 wi, float alpha);

} // namespace vkray::cpu
