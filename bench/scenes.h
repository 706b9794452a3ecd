// scenes.h — the benchmark scenes: two meshes read from the shared scene
// collection (the CS488 cow, the glTF Duck), a generated terrain of millions
// of triangles, and generated fields of spheres and boxes.
//
// Each mesh scene is one mesh placed once with the identity transform, so
// that its object space is world space and Embree can be given the very same
// triangles. The camera frames the mesh; one point light lights it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

#include "scene/scene.h"

namespace vkray::bench {

/// A scene to benchmark and where it came from.
struct BenchScene {
  std::string name;   ///< key in the JSON output
  std::string source; ///< the file it was read from, or how it was generated
  Scene scene;
};

/// The triangles of every mesh of the OBJ or PLY file at `path`
/// (io::load_mesh_file), merged into one mesh. Throws InputError.
Mesh load_mesh_merged(const std::filesystem::path& path);

/// The triangles of every mesh of the glTF (.gltf or .glb) file at `path`,
/// read with assimp with the node transforms baked in, merged into one mesh.
/// Throws InputError.
Mesh load_gltf_mesh(const std::filesystem::path& path);

/// A terrain: a height field of sums of sines over [-1, 1]^2 in xz, of
/// (n - 1)^2 * 2 triangles, with vertex normals.
Mesh generated_terrain(uint32_t n);

/// Where the camera and the light of a mesh scene are.
struct Framing {
  glm::vec3 view{0, 0, 1};  ///< from the mesh's centre towards the camera
  float distance = 1;       ///< camera distance, in bounding-sphere radii
  glm::vec3 light{1, 3, 1}; ///< light position from the centre, in bounding-sphere radii
};

/// `mesh` placed once, seen by a pinhole camera (40 degrees vertical field
/// of view) looking at the centre of its bounds as `framing` says, lit by one
/// point light, for an image of width x height pixels.
BenchScene mesh_scene(std::string name, std::string source, Mesh mesh, const Framing& framing,
                      uint32_t width, uint32_t height);

/// `count` spheres and boxes (alternately) at pseudo-random places in a
/// cube, with random Blinn–Phong materials, two point lights, for an image
/// of width x height pixels.
BenchScene shape_field(uint32_t count, uint32_t width, uint32_t height, uint32_t seed = 7);

} // namespace vkray::bench
