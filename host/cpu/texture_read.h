// texture_read.h — C++ twin of shaders/lib/texture_read.glsl: a texture read
// named before it is made (why: the GLSL file).
#pragma once

#include <cstdint>

#include <glm/glm.hpp>

#include "render/scene_buffers.h"

namespace vkray::cpu {

/// Texture `texture` (TEXTURE_NONE: no read) at uv, procedural textures at
/// the object-space point.
struct TextureRead {
  uint32_t texture = TEXTURE_NONE;
  glm::vec2 uv{0};
  glm::vec3 point{0};
};

/// The read of texture `texture` at uv and the object-space point.
TextureRead texture_read(uint32_t texture, glm::vec2 uv, glm::vec3 point);

/// No read: read_texture_rgb gives 1.
TextureRead no_texture_read();

/// The value of read r, 1 for no read (a light without a texture; an empty
/// material slot, which apply_texture_values leaves alone).
glm::vec4 texture_read_value(const SceneBuffers& scene, const TextureRead& r);

/// The rgb of read r; 1 for no read or with textures off (--no-textures).
glm::vec3 read_texture_rgb(const SceneBuffers& scene, const TextureRead& r);

} // namespace vkray::cpu
