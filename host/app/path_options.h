// path_options.h — the path tracer's switches, named as the CENG795
// renderer params name them: --nee/--no-nee, --mis/--no-mis, --rr/--no-rr,
// and --rr-depth, --clamp. CLI11 parses them into PathOverrides;
// resolve_render_config() (render/render_config.h) merges and validates.
#pragma once

#include <CLI/CLI.hpp>

#include "render/render_config.h"

namespace vkray::app {

/// Adds the switches to `render`, writing into `options`.
void add_path_options(CLI::App& render, PathOverrides& options);

} // namespace vkray::app
