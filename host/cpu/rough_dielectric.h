// rough_dielectric.h — C++ twin of shaders/lib/rough_dielectric.glsl: the GGX
// dielectric of Walter et al., "Microfacet Models for Refraction through Rough
// Surfaces", EGSR 2007 (pbrt-v4's DielectricBxDF form). wo.z > 0, eta =
// n_transmitted / n_incident as seen from wo; transmitted radiance scaled by
// 1 / eta^2. Same names and order of operations as the GLSL.
#pragma once

#include <glm/glm.hpp>

namespace vkray::cpu {

/// normalize(wo + etap wi) turned to z >= 0 (etap = 1 reflecting, eta
/// transmitting); vec3(0) where undefined or back-facing.
glm::vec3 rough_dielectric_half_vector(glm::vec3 wo, glm::vec3 wi, float eta);
/// The BSDF without the cosine (reflection: eq. 20, transmission: eq. 21).
float rough_dielectric_eval(glm::vec3 wo, glm::vec3 wi, float alpha, float eta);
/// The density of rough_dielectric_sample.
float rough_dielectric_pdf(glm::vec3 wo, glm::vec3 wi, float alpha, float eta);
/// A visible normal, then reflection if u_lobe < F else refraction; vec3(0) for no sample.
glm::vec3 rough_dielectric_sample(glm::vec3 wo, float alpha, float eta, float u_lobe,
                                  glm::vec2 u);

} // namespace vkray::cpu
