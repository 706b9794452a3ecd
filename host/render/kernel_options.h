// kernel_options.h — which kernel runs an integrator, and the switches it
// takes as specialization constants, given the same way to the GPU and to
// the CPU reference.
#pragma once

#include <cstdint>

#include "scene/scene.h"
#include "shared/scene_layout.h"

namespace vkray {

/// Switches a user sets.
struct KernelOptions {
  bool shadows = true; ///< whitted.comp SPEC_SHADOWS (--no-shadows)
  bool use_bvh = true; ///< SPEC_USE_BVH (--accel bvh | none)
  bool nee = true;     ///< path.comp SPEC_NEE (--no-nee)
  bool mis = true;     ///< path.comp SPEC_MIS (--no-mis)
  bool rr = true;      ///< path.comp SPEC_RR (--no-rr)
  bool aovs = false;   ///< SPEC_AOVS: also accumulate the albedo, normal and depth AOVs (--aov)
  bool lane_counters = false; ///< SPEC_LANE_COUNTERS (RenderConfig::lane_counters)
};

/// The kernel of an integrator and its mode constants.
struct KernelSpec {
  const char* kernel;    ///< "whitted" or "debug" (shaders/NAME.comp)
  uint32_t debug_mode;   ///< SPEC_DEBUG_MODE (debug.comp)
  bool mesh_bounds;      ///< SPEC_MESH_BOUNDS: meshes drawn as their bounding boxes
};

inline KernelSpec kernel_spec(Integrator integrator) {
  switch (integrator) {
  case Integrator::whitted: return {"whitted", DEBUG_NORMALS, false};
  case Integrator::bounds: return {"whitted", DEBUG_NORMALS, true};
  case Integrator::normals: return {"debug", DEBUG_NORMALS, false};
  case Integrator::heatmap: return {"debug", DEBUG_HEATMAP, false};
  case Integrator::path: return {"path", DEBUG_NORMALS, false};
  }
  return {"whitted", DEBUG_NORMALS, false};
}

} // namespace vkray
