// path_options.h — the path tracer's switches, named as the CENG795
// renderer params name them: --nee/--no-nee, --mis/--no-mis, --rr/--no-rr,
// and --rr-depth, --clamp.
#pragma once

#include <optional>

#include <CLI/CLI.hpp>

#include "render/kernel_options.h"
#include "scene/scene.h"

namespace vkray::app {

struct PathOptions {
  bool nee = false, no_nee = false;
  bool mis = false, no_mis = false;
  bool rr = false, no_rr = false;
  std::optional<uint32_t> rr_depth;
  std::optional<float> clamp;
};

/// Adds the switches to `render`, writing into `options`.
void add_path_options(CLI::App& render, PathOptions& options);
/// --rr-depth and --clamp onto the render settings.
void apply_path_options(const PathOptions& options, RenderSettings& settings);
/// --nee, --mis, --rr onto the kernel's specialization constants (which the
/// caller first sets from RenderSettings::nee, mis, rr: the scene's). Throws
/// InputError for contradictory switches.
void apply_path_switches(const PathOptions& options, KernelOptions& kernel);

} // namespace vkray::app
