// tonemap_options.h — the command line's switches for tone mapping the
// 8-bit outputs (PNG, JPEG, PPM): --tonemap, --exposure, --key, --burn,
// --gamma. Each switch given overrides that field of the scene's
// render.tonemap (RenderSettings::tone_map); CLI11 parses them into
// ToneMapOverrides, resolve_render_config() (render/render_config.h) merges
// and validates. EXR output is linear radiance and is never tone mapped.
#pragma once

#include <CLI/CLI.hpp>

#include "render/render_config.h"

namespace vkray::app {

/// Adds the switches to `render`, writing into `options`.
void add_tone_map_options(CLI::App& render, ToneMapOverrides& options);

} // namespace vkray::app
