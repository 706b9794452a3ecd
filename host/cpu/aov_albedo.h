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
/// What a Whitted surface adds to the albedo itself: its diffuse colour,
/// plus, when its reflection is a glossy lobe, that lobe's colour at normal
/// incidence (1 in all for a dielectric). A mirror reflection and a
/// refraction add the albedo of what they reach instead, times their
/// weights, as they add radiance (whitted.comp), so a perfect mirror or
/// smooth glass is looked through.
glm::vec3 whitted_albedo(const MaterialData& m, bool glossy);

} // namespace vkray::cpu
