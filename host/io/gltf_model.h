// gltf_model.h — a glTF 2.0 file read through tinygltf, and typed reads of its
// accessors, for the glTF importer (gltf_scene.h).
//
// Every error is InputError "FILE: PATH: problem", FILE as the caller spelled
// it and PATH the element in the glTF JSON ("meshes[0].primitives[1].indices"),
// or "FILE: problem" with tinygltf's words for a file it cannot parse.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

// tinygltf is compiled into vkray (host/io/gltf_tinygltf.cpp) rather than
// linked from Debian's libtinygltf.so, whose TinyGLTF class does not match
// the header it ships (its loads corrupt the heap). Images are never decoded
// by tinygltf: OpenImageIO decodes them (render/texture_table.h).
#define TINYGLTF_NO_STB_IMAGE
#define TINYGLTF_NO_STB_IMAGE_WRITE
#define TINYGLTF_NO_EXTERNAL_IMAGE
#include <tiny_gltf.h>

namespace vkray::gltf {

/// A loaded glTF model and where it came from.
struct GltfFile {
  tinygltf::Model model;
  std::string name;               ///< the file as the caller spelled it, for messages
  std::filesystem::path base_dir; ///< where relative URIs resolve
  /// Throws InputError "NAME: PATH: problem".
  [[noreturn]] void fail(const std::string& path, const std::string& problem) const;
};

/// The extensions the importer reads; a file requiring any other is refused.
inline const char* const supported_extensions[] = {"KHR_lights_punctual",
                                                   "KHR_materials_emissive_strength"};

/// Reads the .gltf (JSON, buffers in files or data URIs) or .glb (binary)
/// file at `path`, by its extension. Images are not decoded here: an image
/// with a URI keeps it (Image::uri), an embedded one (data URI, buffer view)
/// keeps its encoded bytes in Image::image with as_is set. Throws InputError
/// for a missing, truncated or malformed file, a missing buffer file, a
/// required extension vkray does not read, and tinygltf's other refusals.
GltfFile read_gltf_file(const std::filesystem::path& path, const std::string& name);

/// Checks that `index` is a valid index of a list of `size` elements
/// `list` ("accessors"); else fails at `path` with
/// "LIST INDEX is out of range (the file has SIZE)".
void check_index(const GltfFile& file, const std::string& path, int index, size_t size,
                 const std::string& list);

/// Accessor `index` as `components`-wide floats (1 to 4; SCALAR, VEC2, VEC3,
/// VEC4): float components as they are, normalized integer ones divided by
/// their maximum (glTF 2.0 section 3.11). Fails at `path` for an accessor of
/// another type, out of range, reaching past its buffer view or buffer, or
/// sparse.
std::vector<glm::vec4> read_floats(const GltfFile& file, int index, int components,
                                   const std::string& path);

/// Accessor `index` as vertex indices (SCALAR unsigned byte, short or int).
std::vector<uint32_t> read_indices(const GltfFile& file, int index, const std::string& path);

} // namespace vkray::gltf
