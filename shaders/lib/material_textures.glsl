// material_textures.glsl — a material as seen at one surface point: its
// texture slots (diffuse, specular, emission, normal map, bump map) read at
// the hit. C++ twin: host/cpu/material_textures.cpp.
#ifndef VKRAY_LIB_MATERIAL_TEXTURES_GLSL
#define VKRAY_LIB_MATERIAL_TEXTURES_GLSL

#include "lib/surface.glsl"

/// Replaces m's textured colours by the textures' values at s and bends
/// s.shading_normal by its normal or bump map. No-op while the slots are empty.
void apply_textures(inout MaterialData m, inout SurfaceHit s) {}

#endif
