// render_config.h — one render configuration, resolved once from a scene's
// own settings and what the user asked on top of them (the command line
// today; the viewer and a job runner later), by resolve_render_config(), the
// one place that merges and validates. Everything downstream reads the
// result: compile_scene() (the buffers), both renderers (the integrator and
// the kernels' specialization constants, by kernel_options()), the tone
// mapper and the AOV writer. Nothing reads a setting back from a GPU buffer.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/kernel_options.h"
#include "render/scene_buffers.h"
#include "render/tonemap.h"
#include "scene/scene.h"

namespace vkray {

// ---- What the user asks -----------------------------------------------------------

/// The path tracer's switches, named as the CENG795 renderer params name
/// them. A switch and its --no- form together contradict each other.
struct PathOverrides {
  bool nee = false, no_nee = false;
  bool mis = false, no_mis = false;
  bool rr = false, no_rr = false;
  std::optional<uint32_t> rr_depth; ///< 1 .. MAX_RAY_DEPTH
  std::optional<float> clamp;       ///< > 0
};

/// The distribution effects (Cook, Porter and Carpenter 1984) and textures;
/// each --no-X turns just that effect off.
struct EffectOverrides {
  std::string aa;     ///< jitter | grid | none; empty: the scene's
  bool no_aa = false; ///< pixel centres (= aa none)
  std::string filter; ///< box | tent | gaussian; empty: the scene's
  std::optional<float> filter_radius; ///< > 0 pixels
  std::optional<uint32_t> soft_shadows; ///< 1 .. MAX_LIGHT_SAMPLES
  bool no_soft_shadows = false;
  std::optional<uint32_t> glossy; ///< 1 .. MAX_GLOSSY_SAMPLES
  bool no_glossy = false;
  std::vector<float> depth_of_field; ///< APERTURE [FOCUS]; empty: the scene's lens
  bool dof = false, no_dof = false;
  std::vector<float> shutter; ///< OPEN CLOSE; empty: the scene's
  bool motion_blur = false, no_motion_blur = false;
  bool no_textures = false;
};

/// Tone mapping of the 8-bit outputs; each given field overrides that field
/// of the scene's render.tonemap.
struct ToneMapOverrides {
  std::optional<std::string> tonemap; ///< clamp | reinhard | aces
  std::optional<float> exposure_stops;
  std::optional<float> key;   ///< Reinhard only, > 0
  std::optional<float> burn;  ///< Reinhard only, percent in [0, 100]
  std::optional<float> gamma; ///< a 1/gamma curve instead of sRGB, > 0
};

/// Everything a user may set over a scene's settings, as given (names as
/// strings, numbers unchecked); unset fields leave the scene's. The messages
/// of resolve_render_config() name the command line's switches.
struct RenderOverrides {
  std::optional<uint32_t> width, height, spp, seed;
  std::optional<uint32_t> max_depth;    ///< 1 .. MAX_RAY_DEPTH
  std::optional<std::string> integrator; ///< whitted | path | normals | heatmap | bounds
  std::optional<std::string> camera;    ///< one of the scene's cameras, by index or name
  std::optional<std::string> accel;     ///< bvh (the default) | none
  bool no_shadows = false;
  std::optional<std::vector<std::string>> aovs; ///< AOV names; unset: the scene's
  PathOverrides path;
  EffectOverrides effects;
  ToneMapOverrides tone_map;
  bool denoise = false; ///< Open Image Denoise after the render (needs the albedo and normal AOVs)
  std::vector<uint32_t> region; ///< --region X0 Y0 X1 Y1; empty: the whole image
};

// ---- What renders -----------------------------------------------------------------

/// A crop window of the image: pixels x0 <= x < x1, y0 <= y < y1 (pbrt's
/// crop window, in pixels).
struct PixelRegion {
  uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  uint32_t width() const { return x1 - x0; }
  uint32_t height() const { return y1 - y0; }
  bool contains(uint32_t x, uint32_t y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  bool operator==(const PixelRegion&) const = default;
};

/// The resolved configuration: the camera rendered and every setting, merged
/// and valid.
struct RenderConfig {
  Camera camera;           ///< the scene's (or the one chosen), with the lens asked for
  RenderSettings settings; ///< integrator, size, samples, effects, path switches, AOVs, tone map
  bool shadows = true;     ///< false: lights are never blocked (--no-shadows)
  bool use_bvh = true;     ///< false: brute force over every primitive (--accel none)
  bool denoise = false;    ///< the film keeps the albedo and normal AOVs for the denoiser
  PixelRegion region;      ///< the pixels rendered (--region); empty: the whole image
  /// the kernels count active SIMD lanes, nodes and triangles
  /// (SPEC_LANE_COUNTERS, lib/lane_counters.glsl): the benchmark's `lanes` part
  bool lane_counters = false;
  /// the GPU kernels read the scene's arrays through texel buffers
  /// (SPEC_NODE_TEXELS, lib/scene_texels.glsl); false: by device address, as
  /// they do where an array outgrows maxTexelBufferElements (a test renders both)
  bool texel_buffers = true;
  /// The switches given that change nothing here, each named with the reason
  /// (render/ineffective_switches.h); the command line prints them.
  std::vector<std::string> warnings;
};

/// The pixels `config` renders: its region, or the whole image when that is empty.
PixelRegion render_region(const RenderConfig& config);

/// The scene's own configuration, nothing overridden and nothing checked
/// (what a test or a benchmark renders a scene it built with).
RenderConfig scene_render_config(const Scene& scene);

/// The scene's settings with `overrides` merged over them, validated as a
/// whole. Throws InputError naming the switch for a bad or contradictory
/// value (an unknown name, a number out of range, --dof with --no-dof, AOVs
/// from an integrator that writes none ...), RuntimeError for AOVs without an
/// OpenEXR writer. A thin lens without a focus distance stays so: make_renderer
/// autofocuses it on the compiled scene (cpu/autofocus.h). A switch that
/// changes the filter type resets its radius to that type's default unless
/// --filter-radius is given. Switches that have no effect are listed in
/// RenderConfig::warnings.
RenderConfig resolve_render_config(const Scene& scene, const RenderOverrides& overrides);

/// The switches the kernels take as specialization constants, as the
/// configuration sets them (both renderers read these).
KernelOptions kernel_options(const RenderConfig& config);

/// compile_scene() of `scene` with the configuration's camera and settings.
SceneBuffers compile_scene(const Scene& scene, const RenderConfig& config,
                           const AccelOptions& accel = {});

} // namespace vkray
