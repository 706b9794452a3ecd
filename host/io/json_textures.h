// json_textures.h — the textures of a JSON scene: the top-level "textures"
// object of named textures, the material keys that name them, and image
// backgrounds (docs/scene-format.md, "Textures").
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/json_reader.h"
#include "scene/scene.h"

namespace vkray {

/// What read_textures learnt beyond Scene::textures.
struct JsonTextures {
  std::vector<bool> srgb_given; ///< per texture: did the file say "srgb"?
};

/// Reads the document's "textures" object into scene.textures, in file
/// order. Image files are found relative to `base_dir` (the scene file's
/// folder) and must exist.
JsonTextures read_textures(const JsonReader& root, const std::filesystem::path& base_dir,
                           Scene& scene);

/// The index in `textures` of the texture that the string at `reference`
/// names; fails "unknown texture" naming the JSON path and the defined names.
int32_t read_texture_reference(const JsonReader& reference, const std::vector<Texture>& textures);

/// A material's texture keys: "diffuse_texture", "specular_texture",
/// "emission_texture", "normal_map", "bump_map" (texture names),
/// "bump_scale" and "emission" (default black, or white when an emission
/// texture is given, which multiplies it).
void read_material_textures(const JsonReader& reader, const std::vector<Texture>& textures,
                            Material& material);

/// The keys read_material_textures reads.
inline constexpr std::string_view material_texture_keys[] = {
    "diffuse_texture", "specular_texture", "emission_texture", "normal_map",
    "bump_map",        "bump_scale",       "emission"};

/// An image background {"type": "image", "texture", "mapping", "color"}.
Background read_image_background(const JsonReader& reader, const std::vector<Texture>& textures);

/// Image textures without an explicit "srgb" default to sRGB, except where
/// they serve only as normal or bump maps, which read linear; a texture used
/// both ways gets a linear copy (appended to scene.textures) for its maps.
void default_linear_maps(const JsonTextures& read, Scene& scene);

} // namespace vkray
