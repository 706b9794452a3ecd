// render_command.cpp — see render_command.h.
#include "app/denoise_command.h"
#include "app/render_command.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "app/aov_options.h"
#include "app/frame_range.h"
#include "app/heatmap_legend.h"
#include "app/logging.h"
#include "app/make_renderer.h"
#include "app/progress.h"
#include "app/render_cameras.h"
#include "app/render_job.h"
#include "app/render_loop.h"
#include "app/slow_step_notice.h"
#include "core/error.h"
#include "core/file.h"
#include "cpu/autofocus.h"
#include "core/image_codec.h"
#include "core/image_io.h"
#include "io/load_scene.h"
#include "render/film_file.h"
#include "render/job_identity.h"
#include "render/scene_buffers.h"
#include "render/tonemap.h"
#include "scene/animation.h"

namespace vkray::app {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// What the scene file names (CS488's gr.render, the CENG795 camera's
/// ImageName), else the scene's name with .png; both in the working directory.
std::filesystem::path default_output(const std::string& scene_file, const Scene& scene) {
  if (!scene.output.empty()) return scene.output;
  return std::filesystem::path(scene_file).stem().string() + ".png";
}

/// The scene's figures, the heatmap's scale and the lens, as info lines.
void log_scene(const std::string& scene_file, const SceneBuffers& buffers, const RenderSettings& settings) {
  spdlog::info("scene {}: {} instances, {} meshes ({} triangles), {} lights, {} materials; BVH built "
               "in {:.1f} ms",
               scene_file, buffers.instances.size(), buffers.meshes.size(), buffers.triangles.size(),
               buffers.lights.size(), buffers.materials.size(),
               buffers.tlas_stats.build_ms + buffers.blas_stats.build_ms);
  if (settings.integrator == Integrator::heatmap) print_heatmap_legend(buffers);
}

/// The switch audit's rows that depend on the device or the output file
/// (render/ineffective_switches.h has those of the configuration): one
/// warning per switch given that changes nothing there.
std::vector<std::string> ineffective_command_switches(const RenderCommandOptions& o,
                                                      const std::filesystem::path& output,
                                                      ImageFormat format, bool tone_mapped_beside) {
  std::vector<std::string> warnings;
  auto warn = [&](bool given, const std::string& option, const std::string& why) {
    if (given) warnings.push_back(option + " has no effect " + why);
  };
  const std::string cpu = "with --device cpu (the C++ reference tracer uses no Vulkan)";
  warn(o.device == "cpu" && o.validate, "--validate", cpu);
  if (format == ImageFormat::exr && !tone_mapped_beside) {
    const std::string exr = "on " + output.filename().string() + " (EXR holds the linear radiance, never tone mapped)";
    const ToneMapOverrides& t = o.render.tone_map;
    warn(t.tonemap.has_value(), "--tonemap", exr);
    warn(t.exposure_stops.has_value(), "--exposure", exr);
    warn(t.key.has_value(), "--key", exr);
    warn(t.burn.has_value(), "--burn", exr);
    warn(t.gamma.has_value(), "--gamma", exr);
  }
  warn(o.ppm_ascii && format != ImageFormat::ppm_ascii, "--ppm-ascii",
       "on " + output.filename().string() + " (it applies to .ppm outputs only)");
  return warnings;
}

/// One image: the scene posed for it, its output and film file.
struct FrameJob {
  std::filesystem::path output;
  std::filesystem::path tone_mapped_output; ///< beside an EXR output, or empty
  std::filesystem::path film_path;
  std::optional<uint32_t> frame; ///< --frames: the frame number
  double time = 0;               ///< the scene time rendered (seconds)
};

int render_image(const RenderCommandOptions& o, const Scene& scene, const RenderConfig& config,
                 const RenderOverrides& overrides, const FrameJob& frame,
                 std::optional<FilmPart>& checkpoint, Clock::time_point start);

/// Renders the camera `overrides` picks to `output` (and, beside an EXR, to
/// `tone_mapped_output` when not empty), each of `frames` (or one image at
/// --time) posed on the host; returns the exit status.
int render_camera(const RenderCommandOptions& o, Scene& scene, const RenderOverrides& overrides,
                  const std::optional<FrameRange>& frames, const std::filesystem::path& output,
                  const std::filesystem::path& tone_mapped_output, std::optional<FilmPart>& checkpoint,
                  Clock::time_point start) {
  RenderConfig config = resolve_render_config(scene, overrides);
  if (o.fps) config.settings.fps = float(*o.fps);
  const RenderSettings& settings = config.settings;
  if (o.render.denoise && !config.region.empty())
    throw InputError("--denoise and --region: the denoiser needs the whole image (merge the regions, "
                     "then `vkray denoise`)");
  const ImageFormat format = image_format_for(output, o.ppm_ascii);
  check_output_folder(output); // -o into a missing folder is an error, not a new folder
  if (!tone_mapped_output.empty()) check_output_folder(tone_mapped_output);
  const std::filesystem::path film_path =
      !o.film.empty() ? std::filesystem::path(o.film)
                      : (o.checkpoint_s > 0 ? default_film_path(output) : std::filesystem::path());
  if (!film_path.empty()) check_output_folder(film_path);
  for (const std::string& warning : config.warnings)
    spdlog::warn("warning: {}", warning);
  for (const std::string& warning :
       ineffective_command_switches(o, output, format, !tone_mapped_output.empty()))
    spdlog::warn("warning: {}", warning);
  const bool animated = is_animated(scene, config.camera);
  if (!animated) {
    const std::string name = std::filesystem::path(o.scene).filename().string();
    if (frames)
      spdlog::warn("warning: --frames has no effect on {} (it has no keyframes: every frame is the same "
                   "image)", name);
    if (o.time) spdlog::warn("warning: --time has no effect on {} (it has no keyframes)", name);
    if (o.fps) spdlog::warn("warning: --fps has no effect on {} (it has no keyframes)", name);
  }
  if (o.render.denoise) prepare_render_denoise(settings.integrator);

  // each frame posed on the host (scene/animation.h): frame F at time
  // F / fps, shutter time 0 to 1 spanning the frame; a still at --time or 0
  const double duration = 1.0 / double(settings.fps);
  const uint32_t first = frames ? frames->first : 0, count = frames ? frames->count() : 1;
  for (uint32_t i = 0; i < count; ++i) {
    FrameJob frame{output, tone_mapped_output, film_path, std::nullopt, o.time.value_or(0.0)};
    if (frames) {
      frame.frame = first + i;
      frame.time = frame_time(first + i, settings.fps);
      frame.output = frame_path(output, first + i);
      if (!tone_mapped_output.empty()) frame.tone_mapped_output = frame_path(tone_mapped_output, first + i);
      if (!film_path.empty()) frame.film_path = frame_path(film_path, first + i);
      if (interrupt_signal()) return 128 + interrupt_signal();
      spdlog::info("frame {} ({} of {}), time {} s", first + i, i + 1, count, frame.time);
    }
    RenderConfig posed = config;
    if (animated) {
      // without motion blur everything stands where it is when the shutter opens
      if (settings.motion_blur)
        pose_shapes(scene, frame.time, duration);
      else
        pose_shapes(scene, camera_time(settings, frame.time, duration), 0.0);
      posed.camera = camera_at(scene, config.camera, float(camera_time(settings, frame.time, duration)));
    }
    if (int status = render_image(o, scene, posed, overrides, frame, checkpoint, start); status != 0) return status;
  }
  return 0;
}


} // namespace

int run_render(const RenderCommandOptions& o) {
  auto start = Clock::now();
  configure_logging(o.log_level, o.verbose, o.quiet);
  // a bad -o extension fails before the scene loads
  if (!o.output.empty() && !is_output_folder(o.output)) image_format_for(o.output, o.ppm_ascii);
  if (!o.film.empty() && image_format_for(o.film) != ImageFormat::exr)
    throw InputError("--film " + o.film + ": a film file is an OpenEXR file (.exr)");
  // -o or --film in a format of OpenImageIO's module (all but PNG): a module
  // that cannot load fails the run before the render, not after it
  if ((!o.output.empty() && !is_output_folder(o.output) &&
       image_format_for(o.output, o.ppm_ascii) != ImageFormat::png) ||
      !o.film.empty())
    image_codec();
  std::optional<FrameRange> frames;
  if (!o.frames.empty()) frames = parse_frame_range(o.frames);
  if (frames && o.time) throw InputError("--frames and --time: give one (frame F is at time F / fps)");
  if (o.fps) check_fps(*o.fps);
  if (o.time && !std::isfinite(*o.time))
    throw InputError("--time: expected a finite number of seconds, got " + fmt::format("{}", *o.time));
  if (frames && frames->count() > 1 && !o.resume.empty())
    throw InputError("--resume with --frames " + o.frames +
                     ": a film file is one frame's; resume it with --frames N..N");

  // a checkpoint that cannot be read fails before the scene loads
  std::optional<FilmPart> checkpoint;
  if (!o.resume.empty()) checkpoint = read_film_part(o.resume);

  Scene scene = load_scene(o.scene);
  // the cameras: one (the scene's, or --camera's), or each (CENG795, --camera all)
  std::vector<std::string> skipped;
  const std::vector<size_t> cameras = cameras_to_render(scene, o.render.camera, skipped);
  for (const std::string& s : skipped) spdlog::warn("warning: --camera all: {}: skipped", s);
  if (o.render.camera == "all" && (scene.cameras.empty() || scene.render_all_cameras))
    spdlog::warn("warning: --camera all has no effect on {} ({})", o.scene,
                 scene.cameras.empty() ? "it defines one camera" : "its cameras are all rendered without it");
  if (cameras.size() <= 1) {
    RenderOverrides overrides = o.render;
    if (cameras.size() == 1) overrides.camera = std::to_string(cameras[0]);
    else if (overrides.camera == "all") overrides.camera.reset(); // the one camera
    // -o a file; else the camera's own image (an ImageName, with the PNG
    // beside an HDR EXR), else the scene's; into -o's folder
    std::filesystem::path output, tone_mapped;
    const NamedCamera* camera = cameras.empty() ? nullptr : &scene.cameras[cameras[0]];
    if (!o.output.empty() && !is_output_folder(o.output)) {
      output = o.output;
    } else if (camera && !camera->output.empty()) {
      output = in_output_folder(o, camera->output);
      if (!camera->tone_mapped_output.empty()) tone_mapped = in_output_folder(o, camera->tone_mapped_output);
    } else {
      output = in_output_folder(o, default_output(o.scene, scene));
      if (!camera && !scene.tone_mapped_output.empty())
        tone_mapped = in_output_folder(o, scene.tone_mapped_output);
    }
    return render_camera(o, scene, overrides, frames, output, tone_mapped, checkpoint, start);
  }
  check_several_cameras(o, scene, cameras);
  spdlog::info("{} cameras to render: {}", cameras.size(), camera_names(scene, cameras));
  for (size_t index : cameras) {
    RenderOverrides overrides = o.render;
    overrides.camera = std::to_string(index);
    const std::filesystem::path output = camera_output(o, scene, index);
    const std::string& beside = scene.cameras[index].tone_mapped_output;
    const std::filesystem::path tone_mapped = beside.empty() ? std::filesystem::path() : in_output_folder(o, beside);
    spdlog::info("camera {}{}: {}", index,
                 scene.cameras[index].name.empty() ? "" : " '" + scene.cameras[index].name + "'",
                 output.string());
    std::optional<FilmPart> none;
    const int status = render_camera(o, scene, overrides, frames, output, tone_mapped, none, Clock::now());
    if (status != 0) return status; // a signal or validation messages end the run
  }
  spdlog::info("{} cameras rendered in {:.3f} s", cameras.size(), seconds_since(start));
  return 0;
}

namespace {

int render_image(const RenderCommandOptions& o, const Scene& scene, const RenderConfig& config,
                 const RenderOverrides& overrides, const FrameJob& frame,
                 std::optional<FilmPart>& checkpoint, Clock::time_point start) {
  const RenderSettings& settings = config.settings;
  const ToneMapSettings& tone = settings.tone_map;
  const std::filesystem::path& output = frame.output;
  const std::filesystem::path& film_path = frame.film_path;
  const ImageFormat format = image_format_for(output, o.ppm_ascii);
  const bool linear_output = format == ImageFormat::exr;
  SceneBuffers buffers = compile_scene(scene, config);
  log_scene(o.scene, buffers, settings);

  const bool autofocus = cpu::needs_autofocus(buffers);
  std::unique_ptr<Renderer> renderer;
  {
    // lavapipe compiles the kernel with LLVM once; Mesa's shader cache
    // keeps it for later runs (MESA_SHADER_CACHE_DIR, ~/.cache/mesa_shader_cache)
    SlowStepNotice notice("compiling the kernels (a first run only: vkray's kernel cache and Mesa's shader cache keep them)",
                          "kernels ready", std::chrono::milliseconds(700));
    renderer = make_renderer(buffers, config, {o.device, o.validate, o.verbose});
  }
  if (buffers.globals.camera.aperture_radius > 0)
    spdlog::info("thin lens, aperture radius {}, {} {}", buffers.globals.camera.aperture_radius,
                 autofocus ? "autofocus at distance" : "focus distance",
                 buffers.globals.camera.focus_distance);
  spdlog::info("device {} (set up in {:.0f} ms)", renderer->device_description(),
               renderer->stats().setup_ms);

  // where the samples start: 0, --samples FIRST, or past a checkpoint's
  RenderJob job = make_render_job(o.scene, scene_hash(buffers), config, o.samples);
  if (checkpoint) {
    job = resume_job(job, *checkpoint, o.resume);
    renderer->restore(checkpoint->film, job.start_sample);
    spdlog::info("resuming {}: {} spp done of {}", o.resume, job.start_sample - job.first_sample,
                 job.end_sample - job.first_sample);
    checkpoint.reset();
  } else if (job.first_sample > 0) {
    renderer->restore(Film(settings.width, settings.height, renderer->film().has_aovs()), job.first_sample);
  }
  // from here on a signal stops the render loop (until here it ends vkray)
  install_interrupt_handler();
  spdlog::info("{}x{}, {} spp, {} integrator", settings.width, settings.height, settings.spp,
               integrator_name(settings.integrator));
  if (!config.region.empty() || !o.samples.empty())
    spdlog::info("region {} {} {} {}, samples {} to {}", job.region.x0, job.region.y0, job.region.x1,
                 job.region.y1, job.first_sample, job.end_sample - 1);

  // render in batches sized by measured time: progress, Ctrl-C, --time-limit
  // and --checkpoint are honoured between them
  RenderLoopOptions loop{.first_sample = job.start_sample,
                         .end_sample = job.end_sample,
                         .time_limit_s = o.time_limit_s,
                         .checkpoint_s = o.checkpoint_s,
                         .checkpoint = {},
                         .progress = progress_style(o.quiet),
                         .keep_pass_film = !film_path.empty(),
                         .region = job.region};
  loop.checkpoint = [&](uint32_t reached) {
    write_film_part(film_path, film_part(job, renderer->film(), reached));
    spdlog::debug("checkpoint {} at {} spp", film_path.string(), reached - job.first_sample);
  };
  const RenderLoopResult result =
      run_render_loop(*renderer, loop, uint64_t(job.region.width()) * job.region.height());
  const uint32_t spp_reached = result.reached - job.first_sample;
  const uint32_t spp_asked = job.end_sample - job.first_sample;
  const bool stopped = result.signal != 0 || result.time_limit;
  if (stopped)
    spdlog::info("{} after {} of {} spp{}; writing the image so far",
                 result.signal ? "interrupted" : "time limit reached", spp_reached, spp_asked,
                 result.partial_pixels
                     ? fmt::format(" (and {} pixels of the next)", result.partial_pixels)
                     : "");

  // the film file first: an interrupted render is resumable from it (from
  // the last whole spp when a pass was cut short)
  const Film& full_film = renderer->film();
  if (!film_path.empty())
    write_film_part(film_path, film_part(job, result.pass_start_film ? *result.pass_start_film : full_film,
                                         result.reached));

  // EXR gets the linear radiance; 8-bit formats the tone-mapped, encoded image;
  // a --region render writes its crop window
  const Film film = config.region.empty() ? full_film : crop_film(full_film, job.region);
  Image image = film.resolve();
  std::vector<std::filesystem::path> noisy_paths;
  if (o.render.denoise) image = denoise_render(film, image, output, !settings.aovs.empty(), noisy_paths);
  if (linear_output) {
    write_image(output, image, o.ppm_ascii,
                {{"vkray:spp", std::to_string(spp_reached)},
                 {"vkray:spp_requested", std::to_string(spp_asked)},
                 {"vkray:first_sample", std::to_string(job.first_sample)},
                 {"vkray:interrupted", stopped ? "1" : "0"},
                 {"vkray:partial_pixels", std::to_string(result.partial_pixels)},
                 {"vkray:scene_hash", job.scene_hash}});
  }
  const std::filesystem::path display_path = linear_output ? frame.tone_mapped_output : output;
  if (!display_path.empty()) {
    if (tone.op == ToneMapOperator::reinhard) {
      Image exposed = image;
      for (glm::vec4& p : exposed.pixels) p *= std::exp2(tone.exposure_stops);
      ReinhardStats r = reinhard_stats(exposed, tone.key, tone.burn_percent, tone.delta);
      spdlog::info("tone mapping: reinhard, log-average luminance {}, L_white {}", r.log_average, r.white);
    }
    write_display_image(display_path, tone_map(image, tone), o.ppm_ascii);
  }

  RenderStats stats = renderer->stats();
  const double render_s = result.seconds;
  const double msamples = render_s > 0 ? double(stats.samples) / render_s / 1e6 : 0;
  spdlog::info("rendered {} spp in {:.3f} s ({:.2f} Msamples/s{}), {:.3f} s in all", spp_reached, render_s,
               msamples, stats.kernel_ms ? fmt::format(", kernel {:.3f} s", *stats.kernel_ms / 1000) : "",
               seconds_since(start));
  spdlog::info("wrote {}", output.string());
  if (linear_output && !frame.tone_mapped_output.empty())
    spdlog::info("wrote {} (tone mapped)", frame.tone_mapped_output.string());
  if (!film_path.empty()) spdlog::info("wrote {} (film: {} spp)", film_path.string(), spp_reached);
  std::vector<std::filesystem::path> aov_paths = write_aovs(output, film, settings.aovs);
  nlohmann::json aov_summary = nlohmann::json::object();
  for (size_t i = 0; i < aov_paths.size(); ++i) {
    spdlog::info("wrote {}", aov_paths[i].string());
    aov_summary[aov_name(settings.aovs[i])] = aov_paths[i].string();
  }
  for (const std::filesystem::path& p : noisy_paths) {
    spdlog::info("wrote {}", p.string());
    aov_summary["noisy"] = p.string();
  }

  if (o.json) {
    nlohmann::json summary = {
        {"output", output.string()},
        {"tone_mapped_output", linear_output && !frame.tone_mapped_output.empty()
                                   ? nlohmann::json(frame.tone_mapped_output.string())
                                   : nlohmann::json(nullptr)},
        {"scene", o.scene},
        {"scene_hash", job.scene_hash},
        {"camera", overrides.camera ? nlohmann::json(*overrides.camera) : nlohmann::json(nullptr)},
        {"device", renderer->device_description()},
        {"integrator", integrator_name(settings.integrator)},
        {"width", settings.width},
        {"height", settings.height},
        {"region", {job.region.x0, job.region.y0, job.region.x1, job.region.y1}},
        {"first_sample", job.first_sample},
        {"spp", spp_reached},
        {"spp_requested", spp_asked},
        {"spp_total", settings.spp},
        {"interrupted", stopped},
        {"signal", result.signal},
        {"time_limit_reached", result.time_limit},
        {"batches", result.batches},
        {"partial_pixels", result.partial_pixels},
        {"pieces", result.pieces},
        {"longest_piece_seconds", result.longest_piece_s},
        {"first_batch_seconds", result.first_batch_s},
        {"film", film_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(film_path.string())},
        {"render_seconds", render_s},
        {"samples_per_second", render_s > 0 ? double(stats.samples) / render_s : 0.0},
        {"kernel_seconds", stats.kernel_ms ? nlohmann::json(*stats.kernel_ms / 1000) : nullptr},
        {"validation_messages", stats.validation_messages},
        {"nonfinite_samples", stats.nonfinite_samples},
        {"aovs", aov_summary},
    };
    if (frame.frame) summary["frame"] = *frame.frame;
    if (frame.frame || o.time) summary["time"] = frame.time;
    std::printf("%s\n", summary.dump().c_str());
    std::fflush(stdout);
  }
  if (stats.nonfinite_samples > 0)
    spdlog::warn("warning: {} samples came out NaN or infinite and were dropped", stats.nonfinite_samples);
  if (stats.validation_messages > 0) {
    spdlog::error("error: {} Vulkan validation messages (see above)", stats.validation_messages);
    return exit_runtime_failure;
  }
  return result.signal ? 128 + result.signal : 0;
}

} // namespace

} // namespace vkray::app
