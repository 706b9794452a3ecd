// aov_albedo.h — C++ twin of shaders/lib/aov_albedo.glsl: the reflectance
// a surface gives the albedo AOV (Open Image Denoise's advice: diffuse
// colour, metals' reflectivity at normal incidence, 1 for dielectrics;
// perfect specular surfaces are looked through).
#pragma once

#include <glm/glm.hpp>

#include "cpu/bsdf.h"
#include "shared/scene_layout.h"

namespace vkray::cpu {

/// The path tracer's BSDF (not delta): its lobes' reflectances summed, at
/// normal incidence for the Fresnel ones.
glm::vec3 bsdf_albedo(const Bsdf& b);
/// A Whitted surface the albedo looks through: no diffuse colour and a
/// perfect (not glossy) reflection.
bool whitted_is_specular(const MaterialData& m, bool glossy);
/// A Whitted surface's albedo: its diffuse colour, plus a glossy lobe's
/// colour at normal incidence (1 in all for a dielectric).
glm::vec3 whitted_albedo(const MaterialData& m, bool glossy);

} // namespace vkray::cpu
