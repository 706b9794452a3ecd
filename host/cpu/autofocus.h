// autofocus.h — the thin lens's focus distance when the scene gives none:
// how far along the view the surface under the image centre lies (from the
// eye point, or from the orthographic film's centre). Done once on the host,
// with the CPU reference's traversal, so the kernels read a plain distance
// (CameraData.focus_distance) and carry no extra traversal.
#pragma once

#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The distance along the view direction to the surface under the image
/// centre at shutter open, from the eye point (perspective) or the film
/// centre (orthographic); 1000 when the centre sees nothing.
float autofocus_distance(const SceneBuffers& scene);

/// True when the camera has a lens but no focus distance yet.
inline bool needs_autofocus(const SceneBuffers& scene) {
  return scene.globals.camera.aperture_radius > 0 && !(scene.globals.camera.focus_distance > 0);
}

/// Sets CameraData.focus_distance to autofocus_distance() where needs_autofocus().
void resolve_autofocus(SceneBuffers& scene);

} // namespace vkray::cpu
