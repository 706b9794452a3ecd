// fresnel.h — C++ twin of shaders/lib/fresnel.glsl.
#pragma once

#include <glm/glm.hpp>

namespace vkray::cpu {

/// Dielectric reflectance; eta = n_transmitted / n_incident; 1 on total internal reflection.
float fresnel_dielectric(float cos_i, float eta);
/// Schlick's approximation of fresnel_dielectric.
float fresnel_schlick(float cos_i, float eta);
/// Schlick's approximation from the reflectance f0 at normal incidence, per channel.
glm::vec3 fresnel_schlick_rgb(float cos_i, glm::vec3 f0);
/// Conductor reflectance for the complex index eta + i k, per channel.
glm::vec3 fresnel_conductor(float cos_i, glm::vec3 eta, glm::vec3 k);
/// Refraction with eta = n_incident / n_transmitted; false on total internal reflection.
bool refract_direction(glm::vec3 d, glm::vec3 n, float eta, glm::vec3& refracted);

} // namespace vkray::cpu
