// phong.h — C++ twin of shaders/lib/phong.glsl: the specular lobes of the
// modified Phong (Lafortune and Willems 1994) and Blinn-Phong (Blinn 1977,
// (n + 8) / (8 pi) normalization) BRDFs, wo above the horizon. Same names and
// order of operations as the GLSL.
#pragma once

#include <glm/glm.hpp>

namespace vkray::cpu {

/// wo mirrored about the normal z.
glm::vec3 phong_mirror(glm::vec3 wo);
/// (n + 2) / (2 pi) cos^n(alpha) about the mirror direction; 0 below the horizon.
float phong_lobe(glm::vec3 wo, glm::vec3 wi, float exponent);
/// (n + 1) / (2 pi) cos^n(alpha); 0 below the horizon.
float phong_lobe_pdf(glm::vec3 wo, glm::vec3 wi, float exponent);
/// cos^n about the mirror direction (may lie below the horizon).
glm::vec3 phong_lobe_sample(glm::vec3 wo, float exponent, glm::vec2 u);
/// (n + 8) / (8 pi) cos^n(theta_h).
float blinn_phong_lobe(glm::vec3 wo, glm::vec3 wi, float exponent);
/// (n + 1) / (2 pi) cos^n(theta_h) / (4 wo . wh).
float blinn_phong_lobe_pdf(glm::vec3 wo, glm::vec3 wi, float exponent);
/// wo reflected about a half vector drawn from cos^n(theta_h).
glm::vec3 blinn_phong_lobe_sample(glm::vec3 wo, float exponent, glm::vec2 u);

} // namespace vkray::cpu
