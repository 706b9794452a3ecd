// render_command.h — `vkray render`: load, render with progress, write.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "app/effect_options.h"
#include "app/path_options.h"
#include "app/tonemap_options.h"

namespace vkray::app {

/// Everything `vkray render` takes on the command line. Unset overrides
/// (has_* false) leave the scene file's render settings alone.
struct RenderCommandOptions {
  std::string scene;
  std::string output; ///< default: the scene's name with .png, in the working directory
  uint32_t width = 0, height = 0, spp = 0, seed = 0, max_depth = 0;
  bool has_width = false, has_height = false, has_spp = false, has_seed = false,
       has_max_depth = false;
  std::string integrator; ///< empty: the scene's
  std::string camera;     ///< --camera NAME|INDEX; empty: the scene's default camera
  std::string accel = "bvh"; ///< bvh | none
  std::string device = "auto";
  bool validate = false;
  bool json = false;
  bool ppm_ascii = false;
  bool no_shadows = false;
  bool verbose = false;
  bool denoise = false; ///< --denoise: OIDN on the radiance, with the albedo and normal AOVs
  double time_limit_s = 0; ///< 0: none
  std::optional<std::vector<std::string>> aovs; ///< --aov names; unset: the scene's
  PathOptions path;         ///< --nee, --mis, --rr, --rr-depth, --clamp
  EffectOptions effects;    ///< --aa, --soft-shadows, --glossy, --depth-of-field, --shutter ...
  ToneMapOptions tone_map;  ///< --tonemap, --exposure, --key, --burn, --gamma
};

/// Runs the command; returns the exit status. Throws InputError for bad
/// input and RuntimeError (or any std::exception) for runtime failures.
int run_render(const RenderCommandOptions& options);

/// `vkray devices`: lists the Vulkan devices and which `--device auto` picks.
int run_devices(bool json);

/// `vkray info`: what a scene holds and what its BVHs look like.
int run_info(const std::string& scene, uint32_t leaf_size, bool json);

} // namespace vkray::app
