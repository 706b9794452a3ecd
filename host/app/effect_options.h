// effect_options.h — the command line's switches for the distribution
// effects of the Whitted integrator (anti-aliasing, soft shadows, glossy
// reflection, depth of field, motion blur) and for textures: each overrides
// the scene file's setting, and each --no-X turns just that effect off.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "scene/scene.h"

namespace vkray::app {

/// What the switches asked for; unset ones leave the scene's settings.
struct EffectOptions {
  std::string aa;     ///< jitter | grid | none; empty: the scene's
  bool no_aa = false; ///< --no-aa: pixel centres
  std::string filter; ///< box | tent | gaussian
  std::optional<float> filter_radius;
  std::optional<uint32_t> soft_shadows;
  bool no_soft_shadows = false;
  std::optional<uint32_t> glossy;
  bool no_glossy = false;
  std::vector<float> depth_of_field; ///< APERTURE [FOCUS]
  bool dof = false, no_dof = false;
  std::vector<float> shutter; ///< OPEN CLOSE
  bool motion_blur = false, no_motion_blur = false;
  bool no_textures = false;
};

/// Adds the switches to `render`, writing into `options`.
void add_effect_options(CLI::App& render, EffectOptions& options);

/// Applies them to the scene's camera and render settings. Throws
/// InputError for contradictory switches (--dof with --no-dof).
void apply_effect_options(const EffectOptions& options, Camera& camera, RenderSettings& settings);

} // namespace vkray::app
