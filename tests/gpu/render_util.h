// render_util.h — what the GPU tests share: render a scene on a device
// (compile, make_renderer, render, check the validation layer) and build the
// small scenes of the analytic tests.
#pragma once

#include <cmath>
#include <string>

#include "render/film.h"
#include "render/render_config.h"
#include "render/renderer.h"
#include "render/scene_buffers.h"
#include "scene/scene.h"

namespace vkray::test {

// ---- Rendering --------------------------------------------------------------------

/// The configuration a test renders `scene` with: the scene's own
/// (scene_render_config), with `integrator`, and with `aovs` every AOV
/// (albedo, normal, depth: SPEC_AOVS and the AOV film).
RenderConfig config_for(const Scene& scene, Integrator integrator, bool aovs = false);

/// What a render gave.
struct Rendered {
  Film film;
  CameraData camera; ///< the compiled camera (its lens autofocused)
  RenderStats stats;
  Image image() const { return film.resolve(); }
};

/// Compiles `scene` with `config`, renders `spp` samples on `device` (the
/// Vulkan validation layer on), and EXPECTs that no validation message came.
Rendered render_scene(const Scene& scene, const RenderConfig& config, const std::string& device,
                      uint32_t spp);

/// render_scene(), and EXPECTs that no sample came out NaN or infinite.
Rendered render_finite(const Scene& scene, const RenderConfig& config, const std::string& device,
                       uint32_t spp);

/// What a diffuse surface of reflectance `kd` applies to irradiance: kd / pi
/// under the path tracer, kd under Whitted (the convention of its lights).
inline float diffuse_factor(Integrator integrator, float kd) {
  return integrator == Integrator::path ? kd * float(1.0 / M_PI) : kd;
}

// ---- Scenes -----------------------------------------------------------------------

/// The analytic tests' starting point: a square image of `size` x `size`
/// pixels at one sample each, seen by a camera at `position` looking along
/// `forward` (with `up`) with a vertical field of view of `fov_y_degrees`;
/// everything else as a Scene starts (no shapes, materials or lights).
Scene camera_scene(uint32_t size, glm::vec3 position, glm::vec3 forward, float fov_y_degrees,
                   glm::vec3 up = {0, 1, 0});

/// The white furnace: a unit sphere of `material` at the origin in a uniform
/// white environment (a constant background of radiance 1), seen from
/// (0, 0, 4) with a 30 degree field of view by the path tracer at `size` x
/// `size` pixels, every sample at its pixel's centre (one view angle a pixel).
Scene furnace_scene(uint32_t size, const Material& material, uint32_t spp, uint32_t max_depth);

} // namespace vkray::test
