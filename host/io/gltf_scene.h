// gltf_scene.h — glTF 2.0 scenes (.gltf with external or embedded buffers,
// .glb) into vkray's scene model, through tinygltf. See docs/gltf.md.
//
// The scene `scene` names (else the first) is walked from its root nodes: each
// node's transform (matrix, or translation × rotation × scale) is composed
// with its parents' and every primitive of its mesh becomes a Shape of that
// world transform drawing the primitive's Mesh, which is stored once however
// many nodes draw it (gltf_meshes.h). Cameras and KHR_lights_punctual lights
// are placed by their nodes (gltf_lights.h), materials as gltf_materials.h
// says. glTF is right-handed with +Y up, in metres and radians, like vkray.
//
// Defaults: the path tracer at 16 spp. Scene::cameras lists the file's
// cameras by index (for --camera), and the first camera a node places is
// rendered; without one, a camera on the +Z side looking down -Z frames the
// scene's bounds (45° vertical field of view). Without lights the scene is
// lit by a sky: a gradient background from (0.8, 0.8, 0.8) below to
// (0.5, 0.7, 1) above. Each default, and what the importer does not render,
// is reported as a note.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace vkray {

/// A converted glTF file and the notes about it (without the file's name).
struct GltfImport {
  Scene scene;
  std::vector<std::string> notes;
};

/// Converts the glTF file at `path`, `name` being how messages spell it.
/// Throws InputError "NAME: PATH: problem" for bad input (gltf_model.h).
GltfImport import_gltf(const std::filesystem::path& path, const std::string& name);

/// import_gltf(path, path.string()), printing each note to stderr as
/// "vkray: note: FILE: note".
Scene load_gltf_scene(const std::filesystem::path& path);

} // namespace vkray
