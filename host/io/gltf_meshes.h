// gltf_meshes.h — glTF 2.0 mesh primitives as vkray meshes.
//
// Each primitive becomes one Mesh (in its object space: the node's) with its
// material: POSITION, NORMAL (as stored; none: face normals), TEXCOORD_0 with
// v flipped (glTF's uv origin is the image's top-left corner, vkray's the
// bottom-left: uv = (u, 1 - v)) and the indices (none: 0, 1, 2 ...).
// Triangles, strips and fans are read (section 3.7.2.1); points and lines are
// dropped with a note. COLOR_0 (vertex colours: VEC3 or VEC4, float or
// normalized unsigned byte or short, alpha 1 for VEC3) becomes Mesh::colors,
// interpolated at each hit to multiply the base colour. Morph targets and
// skins are not read. A mesh drawn by several nodes is converted once.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "io/gltf_materials.h"
#include "io/gltf_model.h"
#include "scene/scene.h"

namespace vkray::gltf {

/// A converted primitive: the scene mesh and the material it is drawn with.
struct PrimitiveMesh {
  int32_t mesh = invalid_id;
  int32_t material = invalid_id;
};

/// Adds the glTF meshes a scene draws to a Scene, once each.
class MeshImporter {
public:
  MeshImporter(const GltfFile& file, Scene& scene, MaterialImporter& materials,
               std::vector<std::string>& notes)
      : file_(file), scene_(scene), materials_(materials), notes_(notes) {}

  /// The primitives of glTF mesh `index` (`path`: the node naming it) that
  /// hold triangles, converted on first use.
  const std::vector<PrimitiveMesh>& mesh(int index, const std::string& path);

private:
  /// Converts primitive `p` of mesh `index`; a mesh of nothing when it draws no triangles.
  PrimitiveMesh primitive(int index, size_t p);

  const GltfFile& file_;
  Scene& scene_;
  MaterialImporter& materials_;
  std::vector<std::string>& notes_;
  std::map<int, std::vector<PrimitiveMesh>> meshes_;
};

} // namespace vkray::gltf
