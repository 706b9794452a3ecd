// denoise_command.h — denoising with Intel Open Image Denoise
// (render/denoise.h): `vkray denoise IN.exr [--albedo A.exr] [--normal N.exr]
// -o OUT`, and what `vkray render --denoise` does after the render.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/image.h"
#include "render/film.h"
#include "scene/scene.h"

namespace vkray::app {

/// What `vkray denoise` takes on the command line.
struct DenoiseCommandOptions {
  std::string input;  ///< the noisy linear radiance (an .exr, or any image OpenImageIO reads)
  std::string albedo; ///< empty: none
  std::string normal; ///< empty: none (needs an albedo)
  std::string output; ///< .exr: linear; .png, .jpg, .ppm: clamped and sRGB-encoded
};

/// Adds the `denoise` subcommand to `app`, filling `options`.
CLI::App* add_denoise_command(CLI::App& app, DenoiseCommandOptions& options);

/// Adds --denoise to `render`.
void add_denoise_flag(CLI::App& render, bool& denoise);

/// `vkray denoise`: reads the files, denoises, writes OUT (temporary file,
/// then rename). Bad input (a file that is missing or unreadable, sizes that
/// differ, a normal without an albedo, OUT's extension) throws InputError
/// naming the file; no OIDN throws RuntimeError. Returns the exit status.
int run_denoise(const DenoiseCommandOptions& options);

/// For `vkray render --denoise`, before the render: loads OIDN (throws
/// RuntimeError saying how to install it when it is absent), prints which
/// library it uses, and throws InputError for an integrator that writes no
/// AOVs. The film must then accumulate the AOVs (KernelOptions::aovs).
void prepare_render_denoise(Integrator integrator);

/// For `vkray render --denoise`, after the render: `radiance` (film.resolve())
/// denoised with the film's albedo and normal AOVs. With `write_noisy`
/// (--aov given) the raw radiance also goes beside `output` as
/// STEM.noisy.exr, its path appended to `written`.
Image denoise_render(const Film& film, const Image& radiance, const std::filesystem::path& output,
                     bool write_noisy, std::vector<std::filesystem::path>& written);

/// Where the raw radiance of a denoised render goes: STEM.noisy.exr beside
/// `output`.
std::filesystem::path noisy_output_path(const std::filesystem::path& output);

} // namespace vkray::app
