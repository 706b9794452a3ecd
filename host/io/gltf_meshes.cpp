// gltf_meshes.cpp — see gltf_meshes.h. glTF 2.0 specification, section 3.7
// (geometry).
#include "io/gltf_meshes.h"

namespace vkray::gltf {

namespace {

/// The triangles of `mode` over the vertex list `indices` (section 3.7.2.1).
std::vector<glm::uvec3> triangles_of(int mode, const std::vector<uint32_t>& v) {
  std::vector<glm::uvec3> out;
  const size_t n = v.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    for (size_t i = 0; i + 2 < n; i += 3)
      out.emplace_back(v[i], v[i + 1], v[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    for (size_t i = 0; i + 2 < n; ++i) // every other triangle reversed, keeping the winding
      out.push_back(i % 2 == 0 ? glm::uvec3(v[i], v[i + 1], v[i + 2])
                               : glm::uvec3(v[i + 1], v[i], v[i + 2]));
  } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (size_t i = 1; i + 1 < n; ++i)
      out.emplace_back(v[i], v[i + 1], v[0]);
  }
  return out;
}

} // namespace

const std::vector<PrimitiveMesh>& MeshImporter::mesh(int index, const std::string& path) {
  check_index(file_, path, index, file_.model.meshes.size(), "mesh");
  if (auto it = meshes_.find(index); it != meshes_.end()) return it->second;
  std::vector<PrimitiveMesh> out;
  const tinygltf::Mesh& m = file_.model.meshes[size_t(index)];
  for (size_t p = 0; p < m.primitives.size(); ++p) {
    PrimitiveMesh converted = primitive(index, p);
    if (converted.mesh != invalid_id) out.push_back(converted);
  }
  return meshes_.emplace(index, std::move(out)).first->second;
}

PrimitiveMesh MeshImporter::primitive(int index, size_t p) {
  const tinygltf::Primitive& prim = file_.model.meshes[size_t(index)].primitives[p];
  const std::string path =
      "meshes[" + std::to_string(index) + "].primitives[" + std::to_string(p) + "]";
  const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
  if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN)
    file_.fail(path + ".mode", "unknown mode " + std::to_string(mode));
  if (mode < TINYGLTF_MODE_TRIANGLES) {
    notes_.push_back(path + " draws points or lines (mode " + std::to_string(mode) +
                     "), which vkray does not render");
    return {};
  }
  auto attribute = [&](const char* name) {
    auto it = prim.attributes.find(name);
    return it == prim.attributes.end() ? -1 : it->second;
  };
  const int position = attribute("POSITION");
  if (position < 0) file_.fail(path + ".attributes", "missing attribute POSITION");

  Mesh mesh;
  const tinygltf::Mesh& gm = file_.model.meshes[size_t(index)];
  // appended piece by piece: GCC 12's -Wrestrict misreads `"literal" + std::string&&`
  // after inlining (a false positive)
  mesh.name = gm.name;
  if (mesh.name.empty()) mesh.name.append("meshes[").append(std::to_string(index)).append("]");
  if (gm.primitives.size() > 1) mesh.name.append("/").append(std::to_string(p));
  for (const glm::vec4& v : read_floats(file_, position, 3, path + ".attributes.POSITION"))
    mesh.positions.emplace_back(v);
  const size_t vertices = mesh.positions.size();
  auto check_count = [&](size_t count, const char* name) {
    if (count != vertices)
      file_.fail(path + ".attributes." + name, std::to_string(count) + " elements for " +
                                                   std::to_string(vertices) + " positions");
  };
  if (int normal = attribute("NORMAL"); normal >= 0) {
    for (const glm::vec4& v : read_floats(file_, normal, 3, path + ".attributes.NORMAL"))
      mesh.normals.emplace_back(v);
    check_count(mesh.normals.size(), "NORMAL");
  }
  if (int uv = attribute("TEXCOORD_0"); uv >= 0) {
    for (const glm::vec4& v : read_floats(file_, uv, 2, path + ".attributes.TEXCOORD_0"))
      mesh.uvs.emplace_back(v.x, 1.0f - v.y);
    check_count(mesh.uvs.size(), "TEXCOORD_0");
  }
  if (int colour = attribute("COLOR_0"); colour >= 0) {
    // section 3.7.2.1: VEC3 or VEC4 of float, normalized unsigned byte or
    // normalized unsigned short; linear, interpolated across each triangle
    const std::string where = path + ".attributes.COLOR_0";
    check_index(file_, where, colour, file_.model.accessors.size(), "accessor");
    const tinygltf::Accessor& a = file_.model.accessors[size_t(colour)];
    const int type = a.componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_FLOAT && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT)
      file_.fail(where + " (accessor " + std::to_string(colour) + ")",
                 "expected float, unsigned byte or unsigned short components, got componentType " +
                     std::to_string(type));
    const int components = a.type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
    mesh.colors = read_floats(file_, colour, components, where);
    check_count(mesh.colors.size(), "COLOR_0");
    for (size_t i = 0; i < mesh.colors.size(); ++i)
      if (glm::any(glm::lessThan(mesh.colors[i], glm::vec4(0))))
        file_.fail(where + " (accessor " + std::to_string(colour) + ")",
                   "element " + std::to_string(i) + " has a negative component");
  }

  std::vector<uint32_t> indices;
  if (prim.indices >= 0) {
    indices = read_indices(file_, prim.indices, path + ".indices");
    for (size_t i = 0; i < indices.size(); ++i)
      if (indices[i] >= vertices)
        file_.fail(path + ".indices", "index " + std::to_string(indices[i]) + " (element " +
                                          std::to_string(i) + ") is out of range (" +
                                          std::to_string(vertices) + " vertices)");
  } else {
    for (uint32_t i = 0; i < vertices; ++i)
      indices.push_back(i);
  }
  mesh.triangles = triangles_of(mode, indices);
  if (mesh.triangles.empty()) {
    notes_.push_back(path + " holds no triangles");
    return {};
  }
  PrimitiveMesh out;
  // COLOR_0 is the mesh's (interpolated at each hit), not a factor of the material
  out.material = materials_.material(prim.material, glm::vec3(1), path);
  scene_.meshes.push_back(std::move(mesh));
  out.mesh = int32_t(scene_.meshes.size() - 1);
  return out;
}

} // namespace vkray::gltf
