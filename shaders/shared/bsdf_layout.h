// bsdf_layout.h — the BSDF type tags and thresholds, one home for GLSL
// (shaders/lib/bsdf.glsl) and C++ (host/cpu/bsdf.h).
//
// The Bsdf struct itself is a plain value built per hit, never uploaded, so
// it has no std430 layout; each side declares it (same fields, same order).
#ifndef VKRAY_SHARED_BSDF_LAYOUT_H
#define VKRAY_SHARED_BSDF_LAYOUT_H

#include "glsl_cpp.h"

VKRAY_BEGIN_NAMESPACE

// ---- Type tags (Bsdf.type) --------------------------------------------------

/// albedo / pi.
VKRAY_CONST uint BSDF_LAMBERT = 0u;
/// CSE167's glossy surface: a mirror of colour `specular` with probability
/// sigma, else Lambert of (1 - sigma) albedo.
VKRAY_CONST uint BSDF_GLOSSY = 1u;
/// Modified Phong: Lambert albedo + specular (n + 2) / (2 pi) cos^n(alpha),
/// alpha from the mirror direction, n = exponent.
VKRAY_CONST uint BSDF_PHONG = 2u;
/// Blinn-Phong: Lambert albedo + specular (n + 8) / (8 pi) cos^n(theta_h).
VKRAY_CONST uint BSDF_BLINN_PHONG = 3u;
/// GGX conductor of complex index eta + i k, tinted by specular; alpha below
/// BSDF_SMOOTH_ALPHA is a smooth (delta) mirror.
VKRAY_CONST uint BSDF_CONDUCTOR = 4u;
/// Smooth dielectric of index ior (inside / outside): delta reflection or
/// refraction, chosen by Fresnel.
VKRAY_CONST uint BSDF_DIELECTRIC = 5u;
/// GGX dielectric of index ior; alpha below BSDF_SMOOTH_ALPHA is smooth.
VKRAY_CONST uint BSDF_ROUGH_DIELECTRIC = 6u;
/// glTF metallic-roughness: Lambert albedo (1 - metallic) + GGX with
/// Schlick's F0 = mix(0.04, albedo, metallic); alpha = roughness^2.
VKRAY_CONST uint BSDF_METALLIC_ROUGHNESS = 7u;
VKRAY_CONST uint BSDF_TYPE_COUNT = 8u;

// ---- Thresholds -------------------------------------------------------------

/// A GGX alpha below this is a smooth surface (pbrt-v4's EffectivelySmooth);
/// the metallic-roughness model clamps its alpha up to it instead.
VKRAY_CONST float BSDF_SMOOTH_ALPHA = 1.0e-3f;
/// Schlick's F0 of the metallic-roughness model's dielectric base (ior 1.5).
VKRAY_CONST float BSDF_DIELECTRIC_F0 = 0.04f;

VKRAY_END_NAMESPACE

#endif
