// aov_options.h — `--aov albedo,normal,depth`: the auxiliary images for
// denoisers (shaders/lib/aov.glsl) written beside the render, each as
// STEM.NAME.exr (linear float: albedo and normal as R, G, B; depth as Z),
// whatever the format of the main image.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "render/film.h"
#include "scene/scene.h"

namespace vkray::app {

/// Adds --aov to `render`, writing the names given (comma separated, or
/// the option repeated) into `names`; unset leaves the scene's `aovs`.
/// resolve_render_config() checks them.
void add_aov_option(CLI::App& render, std::optional<std::vector<std::string>>& names);

/// Where an AOV of the image `output` goes: beside it, STEM.NAME.exr
/// (out/box.png -> out/box.albedo.exr).
std::filesystem::path aov_output_path(const std::filesystem::path& output, Aov aov);

/// Writes each AOV of `film` to aov_output_path(output, aov) (temporary
/// file, then rename); returns the paths written, in the order of `aovs`.
std::vector<std::filesystem::path> write_aovs(const std::filesystem::path& output,
                                              const Film& film, const std::vector<Aov>& aovs);

} // namespace vkray::app
