// effect_options.h — the command line's switches for the distribution
// effects of the Whitted integrator (anti-aliasing, soft shadows, glossy
// reflection, depth of field, motion blur) and for textures: each overrides
// the scene file's setting, and each --no-X turns just that effect off.
// CLI11 parses them into EffectOverrides; resolve_render_config()
// (render/render_config.h) merges and validates.
#pragma once

#include <CLI/CLI.hpp>

#include "render/render_config.h"

namespace vkray::app {

/// Adds the switches to `render`, writing into `options`.
void add_effect_options(CLI::App& render, EffectOverrides& options);

} // namespace vkray::app
