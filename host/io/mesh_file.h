// mesh_file.h — triangle meshes from OBJ (with MTL materials) and PLY files.
//
// Read through assimp (aiProcess_Triangulate | aiProcess_ValidateDataStructure;
// PLY files are first checked by check_ply(), io/ply_check.h). What a file
// holds comes out as in the file: positions, normals, uvs (channel 0, u and
// v, not flipped) and vertex colours (channel 0: PLY red, green, blue and
// alpha, integer types scaled to [0, 1] by their maximum, floats as they are,
// alpha 1 when absent; taken as linear) unscaled and unnormalised, polygons
// fanned into triangles with their winding kept, nothing generated. Vertices
// are shared only where position, normal, uv and colour are all bitwise equal.
//
// Conventions:
//  - a file without normals gives meshes with empty Mesh::normals (the
//    renderer uses face normals). Where some faces have normals and others do
//    not (OBJ `f 1//1 ...` and `f 1 ...`, or a zero normal), the corners
//    without one get their face's unit normal, so the mesh keeps normals;
//  - where some faces have uvs and others do not, the others get uv (0, 0),
//    and likewise colour (1, 1, 1, 1);
//  - one Mesh per material group: the OBJ faces that share a `usemtl`, from
//    every `o` and `g` group. A file with one group gives one Mesh named as
//    the caller spelled the path; with several, each is "FILE:MATERIAL" (or
//    "FILE:(none)" for the faces before any usemtl);
//  - points and lines (OBJ `p`, `l`, two-index faces) are dropped.
//
// Every error is InputError "FILE: problem" (FILE as the caller spelled it),
// "FILE:LINE: problem" where the line is known (PLY header and ascii data;
// assimp's OBJ reader gives no line numbers). A missing mtllib file and a
// usemtl naming no material of the mtllib files are errors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scene/scene.h"

namespace vkray {

/// What one mesh file holds: one Mesh per material group (OBJ `usemtl`), and the materials.
struct MeshFile {
  std::vector<Mesh> meshes;
  /// From the MTL files (OBJ), in the order assimp lists them, unused ones
  /// included; empty for PLY. Kd → diffuse, Ks → specular, Ka → ambient,
  /// Ns → shininess (at least 1); what a material leaves out is assimp's
  /// default (Kd 0.6, Ks and Ka 0, Ns 0 → 1). illum and maps are ignored.
  std::vector<Material> materials;
  /// Per mesh: index into `materials`, or invalid_id (no usemtl; PLY).
  std::vector<int32_t> mesh_material;
};

/// Loads the .obj or .ply (case-insensitive) file at `path`; throws
/// InputError "FILE: problem" for a missing, unreadable, truncated or
/// malformed file, an unknown extension, a file with no triangles, a face
/// index out of range, a non-finite value, a missing mtllib file or an
/// undefined usemtl material.
MeshFile load_mesh_file(const std::filesystem::path& path);

/// Caches by canonical path, so the same file loaded twice is one mesh set.
/// Not thread-safe; a load that throws caches nothing.
class MeshCache {
public:
  /// The file at `path`, loaded on first use (load_mesh_file()); the
  /// reference stays valid as long as the cache. Messages and mesh names
  /// spell the path as the first successful call did.
  const MeshFile& load(const std::filesystem::path& path);
  /// The number of distinct files loaded.
  std::size_t size() const { return files_.size(); }

private:
  std::map<std::filesystem::path, MeshFile> files_; ///< by canonical path
};

} // namespace vkray
