// denoise_command.cpp — see denoise_command.h.
#include "app/denoise_command.h"

#include <chrono>
#include <cstdio>

#include "core/error.h"
#include "core/image_io.h"
#include "render/denoise.h"

namespace vkray::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// The denoised image, timed and reported on stderr.
Image run_filter(const Denoiser& denoiser, const Image& color, const Image* albedo,
                 const Image* normal) {
  auto start = Clock::now();
  Image out = denoiser.denoise(color, albedo, normal);
  std::fprintf(stderr, "vkray: denoised %ux%u%s in %.3f s (%s)\n", color.width, color.height,
               albedo ? (normal ? " with albedo and normal" : " with albedo") : "",
               seconds_since(start), denoiser.description().c_str());
  return out;
}

/// Reads an auxiliary image, InputError naming `path` and `option` when
/// its size is not `like`'s.
Image read_aux(const std::string& path, const char* option, const Image& like) {
  Image image = read_image(path);
  if (image.width != like.width || image.height != like.height)
    throw InputError(std::string(option) + " " + path + ": the image is " +
                     std::to_string(image.width) + "x" + std::to_string(image.height) +
                     " but the image to denoise is " + std::to_string(like.width) + "x" +
                     std::to_string(like.height));
  return image;
}

/// Loads OIDN (RuntimeError saying how to install it when absent) and says
/// which library it is.
void print_library() {
  const OidnLibrary& lib = load_oidn();
  std::fprintf(stderr, "vkray: denoiser: %s, from %s\n", lib.path.c_str(), lib.source.c_str());
}

} // namespace

CLI::App* add_denoise_command(CLI::App& app, DenoiseCommandOptions& o) {
  CLI::App* denoise = app.add_subcommand(
      "denoise", "Denoise a rendered image with Intel Open Image Denoise (its RT filter, HDR)");
  denoise->add_option("input", o.input, "The noisy image: linear radiance (.exr)")->required();
  denoise->add_option("--albedo", o.albedo,
                      "Its albedo AOV (vkray render --aov albedo: STEM.albedo.exr)");
  denoise->add_option("--normal", o.normal,
                      "Its normal AOV (vkray render --aov normal: STEM.normal.exr); needs --albedo");
  denoise->add_option("-o,--output", o.output,
                      "The image to write: .exr (linear), .png, .jpg or .ppm (clamped, sRGB)")
      ->required();
  return denoise;
}

void add_denoise_flag(CLI::App& render, bool& denoise) {
  render.add_flag("--denoise", denoise,
                  "Denoise the radiance with Intel Open Image Denoise (RT filter, HDR, with the\n"
                  "albedo and normal AOVs) before tone mapping; with --aov the raw radiance\n"
                  "also goes beside OUT as STEM.noisy.exr");
}

int run_denoise(const DenoiseCommandOptions& o) {
  // bad input fails before OIDN loads
  image_format_for(o.output);
  if (!o.normal.empty() && o.albedo.empty())
    throw InputError("--normal " + o.normal +
                     ": needs --albedo too (OIDN takes the normal only with the albedo)");
  Image color = read_image(o.input);
  std::optional<Image> albedo, normal;
  if (!o.albedo.empty()) albedo = read_aux(o.albedo, "--albedo", color);
  if (!o.normal.empty()) normal = read_aux(o.normal, "--normal", color);

  print_library();
  Denoiser denoiser;
  Image out = run_filter(denoiser, color, albedo ? &*albedo : nullptr, normal ? &*normal : nullptr);
  write_image(o.output, out);
  std::fprintf(stderr, "vkray: wrote %s\n", o.output.c_str());
  return 0;
}

void prepare_render_denoise(Integrator integrator) {
  if (integrator == Integrator::normals || integrator == Integrator::heatmap)
    throw InputError(std::string("--denoise: the ") + integrator_name(integrator) +
                     " integrator writes no AOVs to denoise with (use whitted, path or bounds)");
  print_library();
}

Image denoise_render(const Film& film, const Image& radiance, const fs::path& output,
                     bool write_noisy, std::vector<fs::path>& written) {
  Denoiser denoiser;
  AovImages aovs = film.resolve_aovs();
  const bool have_aovs = !aovs.albedo.empty();
  Image out = run_filter(denoiser, radiance, have_aovs ? &aovs.albedo : nullptr,
                         have_aovs ? &aovs.normal : nullptr);
  if (write_noisy) {
    fs::path noisy = noisy_output_path(output);
    write_image(noisy, radiance);
    written.push_back(noisy);
  }
  return out;
}

fs::path noisy_output_path(const fs::path& output) {
  return output.parent_path() / (output.stem().string() + ".noisy.exr");
}

} // namespace vkray::app
