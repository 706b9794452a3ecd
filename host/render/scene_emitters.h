// scene_emitters.h — the emitters table: for the path tracer every light of
// the scene's `lights` and every emissive quad, disk, sphere and mesh
// triangle, for the Whitted integrator the emissive surfaces alone (it
// shades with `lights` itself), with the CDF that picks one in proportion to
// its power (shaders/lib/emitters.glsl).
#pragma once

#include "render/scene_buffers.h"

namespace vkray {

/// The power of a light of `lights` in luminance, for picking it:
/// 4 pi I for point and sphere lights; 2 pi I ((1 - cos_inner) +
/// (cos_inner - cos_outer) / (exponent + 1)) for a spot light (its falloff
/// integrated over the sphere); pi R^2 E for a directional light, R the
/// scene's bounding-sphere radius (pbrt-v4 DistantLight::Phi); 2 pi L A for
/// the two-sided quad and disk lights.
float light_power(const Light& light, float scene_radius);

/// Which integrator the table is for.
enum class EmitterTable {
  path,    ///< the lights of `lights` and the emissive surfaces
  whitted, ///< the emissive surfaces only
};

/// Fills out.emitters, out.instance_emitters and out.globals.emitter_count from the
/// scene's lights and the instances (already in TLAS order) whose material
/// emits. Power: pi x luminance(emission) x world area for surfaces,
/// light_power() for lights. Emissive boxes, cylinders, cones, tori and
/// moving instances still emit where rays hit them, but are not sampled.
/// A sphere scaled non-uniformly (an ellipsoid), which the cone sampling of
/// spheres cannot take, is sampled by area (EmitterData.by_area), its world
/// area integrated numerically. `scene_radius` bounds the scene (directional
/// lights' power).
void compile_emitters(const Scene& scene, SceneBuffers& out, float scene_radius,
                      EmitterTable table = EmitterTable::path);

} // namespace vkray
