// scene_emitters.h — the emitters table of the path tracer: every point
// light and every emissive quad, disk, sphere and mesh triangle, with the
// CDF that picks one in proportion to its power (shaders/lib/emitters.glsl).
#pragma once

#include "render/scene_buffers.h"

namespace vkray {

/// Fills out.emitters, out.instance_emitters and out.globals.path.x from the
/// scene's lights and the instances (already in TLAS order) whose material
/// emits. Power: pi x luminance(emission) x world area for surfaces,
/// 4 pi x luminance(intensity) for point lights. Emissive boxes, cylinders,
/// cones, tori and moving instances still emit where rays hit them, but are
/// not sampled. Throws InputError for a Whitted area light (square,
/// rectangle, disk: make it an emissive shape) and for an emissive sphere
/// scaled non-uniformly, which the cone sampling cannot take.
void compile_emitters(const Scene& scene, SceneBuffers& out);

} // namespace vkray
