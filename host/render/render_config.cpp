// render_config.cpp — see render_config.h.
#include "render/render_config.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/image_io.h"
#include "render/ineffective_switches.h"

namespace vkray {

namespace {

/// Throws InputError "--NAME and --no-NAME contradict each other" when both are given.
void check_not_both(bool on, bool off, const std::string& name) {
  if (on && off) throw InputError("--" + name + " and --no-" + name + " contradict each other");
}

/// Throws InputError "SWITCH: expected LO to HI, got VALUE" unless lo <= value <= hi.
void check_range(const char* option, uint32_t value, uint32_t lo, uint32_t hi) {
  if (value < lo || value > hi)
    throw InputError(std::string(option) + ": expected " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", got " + std::to_string(value));
}

/// Throws InputError "SWITCH: must be > 0, got VALUE" unless value > 0 (NaN is not).
void check_positive(const char* option, float value) {
  if (!(value > 0))
    throw InputError(std::string(option) + ": must be > 0, got " + std::to_string(value));
}

Integrator integrator_of(const std::string& name) {
  auto integrator = integrator_from_name(name);
  if (!integrator)
    throw InputError("--integrator: unknown integrator '" + name +
                     "' (expected whitted, path, normals, heatmap or bounds)");
  return *integrator;
}

/// --aov's names as AOVs, in the order given, each once.
std::vector<Aov> aovs_of(const std::vector<std::string>& names) {
  std::vector<Aov> aovs;
  for (const std::string& name : names) {
    auto aov = aov_from_name(name);
    if (!aov)
      throw InputError("--aov: unknown AOV '" + name + "' (expected one of: " + aov_names() + ")");
    if (std::find(aovs.begin(), aovs.end(), *aov) != aovs.end())
      throw InputError("--aov: '" + name + "' is given twice");
    aovs.push_back(*aov);
  }
  return aovs;
}

/// AOVs need an integrator that writes them and an OpenEXR writer.
void check_aovs_supported(const std::vector<Aov>& aovs, Integrator integrator) {
  if (aovs.empty()) return;
  if (integrator == Integrator::normals || integrator == Integrator::heatmap)
    throw InputError(std::string("--aov: the ") + integrator_name(integrator) +
                     " integrator writes no AOVs (use whitted, path or bounds)");
  if (!can_write_exr())
    throw RuntimeError("--aov: this OpenImageIO has no OpenEXR writer, and AOVs are written as .exr");
}

/// --nee, --mis, --rr and their --no- forms, --rr-depth, --clamp.
void merge_path(const PathOverrides& o, RenderSettings& s) {
  check_not_both(o.nee, o.no_nee, "nee");
  check_not_both(o.mis, o.no_mis, "mis");
  check_not_both(o.rr, o.no_rr, "rr");
  if (o.nee || o.no_nee) s.nee = o.nee;
  if (o.mis || o.no_mis) s.mis = o.mis;
  if (o.rr || o.no_rr) s.rr = o.rr;
  if (o.rr_depth) {
    check_range("--rr-depth", *o.rr_depth, 1, MAX_RAY_DEPTH);
    s.rr_depth = *o.rr_depth;
  }
  if (o.clamp) {
    check_positive("--clamp", *o.clamp);
    s.clamp = *o.clamp;
  }
}

/// The distribution effects, textures and the lens.
void merge_effects(const EffectOverrides& o, Camera& camera, RenderSettings& s) {
  check_not_both(o.dof, o.no_dof, "dof");
  check_not_both(o.motion_blur, o.no_motion_blur, "motion-blur");
  if (!o.aa.empty() && o.aa != "jitter" && o.aa != "grid" && o.aa != "none")
    throw InputError("--aa: expected jitter, grid or none, got '" + o.aa + "'");
  if (o.no_aa && !o.aa.empty() && o.aa != "none")
    throw InputError("--no-aa and --aa " + o.aa + " contradict each other");
  if (!o.filter.empty() && o.filter != "box" && o.filter != "tent" && o.filter != "gaussian")
    throw InputError("--filter: expected box, tent or gaussian, got '" + o.filter + "'");
  if (o.no_soft_shadows && o.soft_shadows)
    throw InputError("--soft-shadows and --no-soft-shadows contradict each other");
  if (o.no_glossy && o.glossy) throw InputError("--glossy and --no-glossy contradict each other");

  if (!o.aa.empty()) s.aa = o.aa == "grid" ? AaMode::grid : o.aa == "none" ? AaMode::none : AaMode::jitter;
  if (o.no_aa) s.aa = AaMode::none;
  if (!o.filter.empty()) {
    const PixelFilter filter = o.filter == "tent"       ? PixelFilter::tent
                               : o.filter == "gaussian" ? PixelFilter::gaussian
                                                        : PixelFilter::box;
    // a new type takes its own default radius, unless --filter-radius follows
    if (filter != s.filter) s.filter_radius.reset();
    s.filter = filter;
  }
  if (o.filter_radius) {
    check_positive("--filter-radius", *o.filter_radius);
    s.filter_radius = o.filter_radius;
  }
  if (o.soft_shadows) {
    check_range("--soft-shadows", *o.soft_shadows, 1, MAX_LIGHT_SAMPLES);
    s.light_samples = *o.soft_shadows;
  }
  if (o.no_soft_shadows) s.light_samples = 0;
  if (o.glossy) {
    check_range("--glossy", *o.glossy, 1, MAX_GLOSSY_SAMPLES);
    s.glossy_samples = *o.glossy;
  }
  if (o.no_glossy) s.glossy_samples = 0;
  if (!o.depth_of_field.empty()) {
    if (o.depth_of_field.size() > 2)
      throw InputError("--depth-of-field: expected APERTURE [FOCUS]");
    float aperture = o.depth_of_field[0];
    if (!(aperture >= 0)) throw InputError("--depth-of-field: the aperture radius must be >= 0");
    camera.aperture_radius = aperture;
    camera.focus_distance.reset();
    if (o.depth_of_field.size() == 2) {
      if (!(o.depth_of_field[1] > 0))
        throw InputError("--depth-of-field: the focus distance must be > 0 (leave it out to autofocus)");
      camera.focus_distance = o.depth_of_field[1];
    }
  }
  if (o.dof) s.depth_of_field = true;
  if (o.no_dof) s.depth_of_field = false;
  if (!o.shutter.empty()) {
    if (o.shutter.size() != 2) throw InputError("--shutter: expected OPEN CLOSE");
    if (!(o.shutter[1] >= o.shutter[0]))
      throw InputError("--shutter: CLOSE must not be before OPEN");
    s.shutter_open = o.shutter[0];
    s.shutter_close = o.shutter[1];
  }
  if (o.motion_blur) s.motion_blur = true;
  if (o.no_motion_blur) s.motion_blur = false;
  if (o.no_textures) s.textures = false;
}

/// The switches given over the scene's render.tonemap.
void merge_tone_map(const ToneMapOverrides& o, ToneMapSettings& s) {
  if (o.tonemap) {
    if (*o.tonemap == "clamp") s.op = ToneMapOperator::clamp;
    else if (*o.tonemap == "reinhard") s.op = ToneMapOperator::reinhard;
    else if (*o.tonemap == "aces") s.op = ToneMapOperator::aces;
    else throw InputError("--tonemap: expected clamp, reinhard or aces, got '" + *o.tonemap + "'");
  }
  if (s.op != ToneMapOperator::reinhard && (o.key || o.burn))
    throw InputError(std::string(o.key ? "--key" : "--burn") +
                     " applies to --tonemap reinhard only, not " + tone_map_operator_name(s.op));
  if (o.exposure_stops) s.exposure_stops = *o.exposure_stops;
  if (o.key) {
    check_positive("--key", *o.key);
    s.key = *o.key;
  }
  if (o.burn) {
    if (!(*o.burn >= 0 && *o.burn <= 100))
      throw InputError("--burn: must be in [0, 100], got " + std::to_string(*o.burn));
    s.burn_percent = *o.burn;
  }
  if (o.gamma) {
    check_positive("--gamma", *o.gamma);
    s.encoding = DisplayEncoding::gamma;
    s.gamma = *o.gamma;
  }
  validate_tone_map_settings(s);
}

} // namespace

RenderConfig scene_render_config(const Scene& scene) {
  return RenderConfig{.camera = scene.camera, .settings = scene.settings};
}

RenderConfig resolve_render_config(const Scene& scene, const RenderOverrides& o) {
  RenderConfig config = scene_render_config(scene);
  if (o.camera) {
    if (*o.camera == "all")
      throw InputError("--camera all: renders every camera with `vkray render` only; pick one here "
                       "by its index or name");
    // a camera with settings of its own (CENG795) brings its size, samples, tone map, renderer
    if (const NamedCamera* named = chosen_named_camera(scene, *o.camera)) {
      config.camera = named->camera;
      if (named->settings) config.settings = *named->settings;
    }
  }
  RenderSettings& s = config.settings;
  if (o.width) s.width = *o.width;
  if (o.height) s.height = *o.height;
  if (o.spp) s.spp = *o.spp;
  if (o.seed) s.seed = *o.seed;
  if (o.max_depth) {
    check_range("--max-depth", *o.max_depth, 1, MAX_RAY_DEPTH);
    s.max_depth = *o.max_depth;
  }
  if (o.integrator) s.integrator = integrator_of(*o.integrator);
  if (o.aovs) s.aovs = aovs_of(*o.aovs);
  if (s.width == 0 || s.height == 0 || s.spp == 0)
    throw InputError("--width, --height and --spp must be at least 1");
  // before the film is allocated: --width 1000000 --height 1000000 is 16 TB
  check_image_size(s.width, s.height, 4,
                   o.width || o.height ? "--width, --height" : "the scene's render size");
  check_aovs_supported(s.aovs, s.integrator);
  merge_tone_map(o.tone_map, s.tone_map);
  merge_effects(o.effects, config.camera, s);
  merge_path(o.path, s);
  if (o.accel && *o.accel != "bvh" && *o.accel != "none")
    throw InputError("--accel: expected bvh or none, got '" + *o.accel + "'");
  config.use_bvh = !o.accel || *o.accel == "bvh";
  config.denoise = o.denoise;
  config.shadows = !o.no_shadows;
  if (!o.region.empty()) {
    if (o.region.size() != 4) throw InputError("--region: expected X0 Y0 X1 Y1");
    const PixelRegion r{o.region[0], o.region[1], o.region[2], o.region[3]};
    if (r.empty() || r.x1 > s.width || r.y1 > s.height)
      throw InputError("--region " + std::to_string(r.x0) + " " + std::to_string(r.y0) + " " +
                       std::to_string(r.x1) + " " + std::to_string(r.y1) +
                       ": expected 0 <= X0 < X1 <= " + std::to_string(s.width) +
                       " and 0 <= Y0 < Y1 <= " + std::to_string(s.height) + " (the image's size)");
    config.region = r;
  }
  config.warnings = ineffective_switches(scene, o, config);
  return config;
}

PixelRegion render_region(const RenderConfig& config) {
  if (!config.region.empty()) return config.region;
  return {0, 0, config.settings.width, config.settings.height};
}

KernelOptions kernel_options(const RenderConfig& config) {
  const RenderSettings& s = config.settings;
  return KernelOptions{.shadows = config.shadows,
                       .use_bvh = config.use_bvh,
                       .nee = s.nee,
                       .mis = s.mis,
                       .rr = s.rr,
                       .aovs = !s.aovs.empty() || config.denoise,
                       .lane_counters = config.lane_counters};
}

SceneBuffers compile_scene(const Scene& scene, const RenderConfig& config, const AccelOptions& accel) {
  return compile_scene(scene, config.camera, config.settings, accel);
}

} // namespace vkray
