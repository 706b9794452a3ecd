// load_scene.h — loads a scene file of any supported format.
#pragma once

#include <filesystem>

#include "scene/scene.h"

namespace vkray {

/// Loads the scene at `path`, choosing the importer by the file's extension
/// (case-insensitive): .json → load_json_scene(), .gltf and .glb →
/// load_gltf_scene(), .lua → load_lua_scene() (CS488 scripts), .xml →
/// load_xml_scene() (CENG795). Any other extension throws InputError
/// "FILE: unsupported scene format '.xyz' (supported: .json, .gltf, .glb, .lua (CS488), .xml (CENG795))".
Scene load_scene(const std::filesystem::path& path);

} // namespace vkray
