// json_shapes.h — the geometry of a JSON scene: "meshes", "shapes", "nodes".
#pragma once

#include <filesystem>

#include "io/json_reader.h"
#include "scene/scene.h"

namespace vkray {

/// Reads the document's named meshes, its shapes and its node trees into
/// `scene`, whose materials must already be read. Mesh files are found
/// relative to `base_dir` (the scene file's folder); each is loaded once.
/// Node trees are flattened: every shape gets its composed transform.
void read_geometry(const JsonReader& root, const std::filesystem::path& base_dir, Scene& scene);

} // namespace vkray
