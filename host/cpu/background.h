// background.h — C++ twin of shaders/lib/background.glsl (conventions there).
#pragma once

#include "cpu/texture_read.h"
#include "render/scene_buffers.h"

namespace vkray::cpu {

/// The latitude-longitude uv of unit direction d: u = 0.5 + atan(d.x, -d.z) /
/// 2 pi, v = 0.5 + asin(d.y) / pi (0.5 for u straight up and down).
glm::vec2 latlong_uv(glm::vec3 d);

/// Does the background read its texture (an image background with textures on)?
bool background_textured(const SceneBuffers& scene);

/// The background by direction without its texture: the gradient or the
/// constant colour, and 1 where the texture is the colour.
glm::vec3 background_base(const SceneBuffers& scene, glm::vec3 direction);

/// The read of the background's texture by direction (or at the film
/// position, BACKGROUND_SCREEN); no read where it has none.
TextureRead background_read(const SceneBuffers& scene, glm::vec3 direction, glm::vec2 film);

/// Constant colour, a gradient from bottom (-y) to top (+y), or an image in
/// screen space (uv = (film.x, 1 - film.y)) or by direction (latlong_uv);
/// `film` in [0, 1]^2, x right, y down. Exactly the base times the read.
glm::vec3 background(const SceneBuffers& scene, glm::vec3 direction, glm::vec2 film);

} // namespace vkray::cpu
