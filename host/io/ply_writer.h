// ply_writer.h — a Mesh as a binary little-endian PLY file, through assimp's
// PLY exporter ("plyb").
//
// The file holds the mesh's positions, its normals and uvs when it has them
// (properties nx ny nz, s t) and its triangles (vertex_indices), in the
// mesh's order, so that load_mesh_file() (io/mesh_file.h) reads the same
// Mesh back, bit for bit, where every vertex is used by a triangle and no two
// vertices are bitwise equal (what load_mesh_file() itself produces).
// Vertex colours are not written: assimp's exporter keeps 8 bits of them, and
// assimp 5.2 writes them as floats under a uchar header, a file no reader
// takes; io/json_writer.h writes a mesh with colours inline instead.
#pragma once

#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace vkray {

/// The bytes of `mesh` as a PLY file, exported to memory (assimp's
/// ExportToBlob) so that the caller checks every write of the file
/// (core/staged_files.h StagedFiles::write). Throws RuntimeError with
/// assimp's reason, naming `path`, the file the bytes are meant for.
std::string ply_mesh_bytes(const Mesh& mesh, const std::filesystem::path& path);

} // namespace vkray
