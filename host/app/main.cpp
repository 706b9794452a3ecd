// main.cpp — the `vkray` executable: the command line (CLI11) and exit codes.
//   0 success, 1 runtime failure (no device, I/O), 2 bad input, 130 / 143 stopped by
//   SIGINT / SIGTERM (the image reached written).
#include <csignal>
#include <cstdio>
#include <exception>
#include <new>

#include <CLI/CLI.hpp>

#include "app/aov_options.h"
#include "app/convert_command.h"
#include "app/denoise_command.h"
#include "app/finite_number.h"
#include "app/merge_command.h"
#include "app/render_options.h"
#include "app/render_command.h"
#include "app/view_command.h"
#include "core/error.h"
#include "shared/scene_layout.h"

using namespace vkray;

int main(int argc, char** argv) {
  // past a file-size limit (ulimit -f), write(2) fails with EFBIG, which the
  // writers report, rather than the process dying with a half-written file
  std::signal(SIGXFSZ, SIG_IGN);
  CLI::App app{"vkray: a ray tracer whose kernels are Vulkan compute shaders.\n"
               "Renders on any Vulkan device, by default the best one found (lavapipe on a\n"
               "machine without a GPU), or with the C++ reference tracer (--device cpu).",
               "vkray"};
  app.set_version_flag("--version", "vkray " VKRAY_VERSION);
  app.require_subcommand(1);

  // vkray render
  app::RenderCommandOptions r;
  CLI::App* render = app.add_subcommand("render", "Render a scene to an image file");
  app::add_shared_render_options(*render,
                                 {r.scene, r.device, r.validate, r.verbose, r.render, r.optional_words});
  render->add_option("-o,--output", r.output,
                     "Output image: .png, .jpg, .exr (linear float radiance, never tone mapped) or\n.ppm; default: the name a .lua script gives gr.render, else SCENE-NAME.png");
  render->add_option("--time-limit", r.time_limit_s,
                     "Stop after this many seconds (within 5% or one batch) and write the\n"
                     "samples reached; Ctrl-C or SIGTERM do too (exit 130 or 143), a second\n"
                     "Ctrl-C exits at once without writing")
      ->check(app::non_negative_number());
  render->add_flag("--ppm-ascii", r.ppm_ascii, "Write a .ppm output as ASCII P3 instead of binary P6");
  render->add_flag("--json", r.json, "Print a one-line JSON summary on stdout");
  render->add_flag("-q,--quiet", r.quiet, "No progress bar and no info lines: warnings and errors only");
  render->add_option("--log-level", r.log_level,
                     "trace | debug | info (the default) | warn | error: the least severe lines\n"
                     "printed on stderr (-v is debug, --quiet warn)");
  render->add_option("--checkpoint", r.checkpoint_s,
                     "Every SECONDS, write the film file (--film, default OUT-STEM.film.exr\n"
                     "beside OUT): radiance sums, sample counts, scene hash and settings, for\n"
                     "--resume")
      ->check(app::non_negative_number());
  render->add_option("--film", r.film,
                     "At the end (also when stopped), write the film file FILE.exr: what\n"
                     "--resume continues and `vkray merge` combines");
  render->add_option("--resume", r.resume,
                     "Continue the film file FILE (a --checkpoint or --film of the same scene and\n"
                     "settings): the result equals one uninterrupted render bit for bit");
  render->add_option("--region", r.render.region,
                     "Render only the crop window X0 <= x < X1, Y0 <= y < Y1 of the image (its\n"
                     "pixels are those of the whole render); OUT holds the window")
      ->expected(4);
  render->add_option("--samples", r.samples,
                     "Render only the sample indices FIRST .. FIRST+COUNT-1 of the --spp; film\n"
                     "files of sample ranges and regions combine with `vkray merge`")
      ->expected(2);
  render->add_option("--frames", r.frames,
                     "Render frames A..B of the scene's animation (keyframes, glTF animations),\n"
                     "one image each, OUT-STEM.NNNN.EXT (4 digits: box.0001.png); frame F is at\n"
                     "time F / fps, and the shutter (0 to 1) spans one frame; --film and\n"
                     "--checkpoint write one film file per frame, --time-limit is per frame")
      ->type_name("A..B");
  render->add_option("--fps", r.fps,
                     "Frames per second of --frames and of the shutter's span (default: the\n"
                     "scene's render.fps, else 24)")
      ->type_name("F");
  render->add_option("--time", r.time,
                     "Render the one image at scene time SECONDS of the animation (default 0):\n"
                     "what --frames gives for the frame at that time")
      ->type_name("SECONDS");
  app::add_aov_option(*render, r.render.aovs);
  app::add_denoise_flag(*render, r.render.denoise);

  // vkray view
  app::ViewCommandOptions view_options;
  CLI::App* view = app::add_view_command(app, view_options);

  // vkray devices
  bool devices_json = false;
  CLI::App* devices = app.add_subcommand("devices", "List the Vulkan devices and which one auto picks");
  devices->add_flag("--json", devices_json, "Print the list as JSON on stdout");

  // vkray info
  std::string info_scene;
  uint32_t info_leaf_size = 4;
  bool info_json = false;
  CLI::App* info = app.add_subcommand("info", "Print what a scene holds and what its BVHs look like");
  info->add_option("scene", info_scene, "Scene file: .json, .gltf, .glb, .lua or .xml")->required();
  info->add_option("--leaf-size", info_leaf_size,
                   "Most triangles per BLAS leaf (a BVH4 leaf ref holds up to 63)")
      ->check(CLI::Range(1u, BVH4_COUNT_MASK))
      ->capture_default_str();
  info->add_flag("--json", info_json, "Print the figures as JSON on stdout");

  // vkray convert
  std::string convert_input, convert_output, convert_camera;
  CLI::App* convert = app.add_subcommand(
      "convert", "Write a scene in vkray's JSON format, its meshes as PLY files beside it");
  convert->add_option("scene", convert_input, "Scene file to read: .json, .gltf, .glb, .lua or .xml")
      ->required();
  convert->add_option("-o,--output", convert_output,
                      "The JSON scene to write (OUT.json); its meshes go beside it as OUT-meshN.ply")
      ->required();
  convert->add_option("--camera", convert_camera,
                      "The scene file's camera to write, by index or name (glTF; a scene of one\n"
                      "camera has index 0); default: the first camera a node places");

  // vkray merge
  app::MergeCommandOptions merge_options;
  CLI::App* merge = app::add_merge_command(app, merge_options);

  // vkray denoise
  app::DenoiseCommandOptions denoise_options;
  CLI::App* denoise = app::add_denoise_command(app, denoise_options);

  try {
    app.parse(argc, argv);
    if (*render) app::settle_optional_values(r.optional_words, r.render.effects, r.scene);
    if (*view)
      app::settle_optional_values(view_options.optional_words, view_options.render.effects,
                                  view_options.scene);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? 0 : exit_bad_input;
  }

  try {
    if (*render) return app::run_render(r);
    if (*view) return app::run_view(view_options);
    if (*devices) return app::run_devices(devices_json);
    if (*info) return app::run_info(info_scene, info_leaf_size, info_json);
    if (*convert) return app::run_convert(convert_input, convert_output, convert_camera);
    if (*denoise) return app::run_denoise(denoise_options);
    if (*merge) return app::run_merge(merge_options);
  } catch (const InputError& e) {
    std::fprintf(stderr, "vkray: error: %s\n", e.what());
    return exit_bad_input;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "vkray: error: out of memory (a limit in docs/limits.md may let the input "
                         "through: lower VKRAY_MAX_MEMORY to refuse it early)\n");
    return exit_runtime_failure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkray: error: %s\n", e.what());
    return exit_runtime_failure;
  }
  return 0;
}
