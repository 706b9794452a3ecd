// scene_textures.h — Scene::textures into the GPU's texture table and texels
// (shaders/shared/texture_layout.h), through TextureTable.
#pragma once

#include <cstddef>

#include "render/scene_buffers.h"
#include "scene/scene.h"

namespace vkray {

/// Fills out.textures and out.texels from scene.textures: entry i of
/// out.textures is Scene::textures[i] (the indices materials and the
/// background hold), image files decoded once however many textures name
/// them. Returns the number of image files decoded. Throws InputError naming
/// the file when an image cannot be read.
size_t compile_textures(const Scene& scene, SceneBuffers& out);

/// SceneGlobals.background_type of `background`: BACKGROUND_CONSTANT, _GRADIENT,
/// _SCREEN or _LATLONG.
uint32_t background_type(const Background& background);

/// SceneGlobals.background_texture: the image background's texture, TEXTURE_NONE for
/// other backgrounds and when textures are off.
uint32_t background_texture(const Background& background, bool textures);

} // namespace vkray
