// mesh_file.cpp — OBJ and PLY files through assimp into Mesh and Material,
// and the cache of loaded files.
#include "io/mesh_file.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <set>
#include <system_error>
#include <string_view>
#include <unordered_map>
#include <utility>

#include <assimp/DefaultIOSystem.h>
#include <assimp/Importer.hpp>
#include <assimp/material.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/error.h"
#include "core/file.h"
#include "io/obj_check.h"
#include "io/ply_check.h"

namespace vkray {

namespace {

/// Polygons become triangles; nothing is generated, joined, scaled or flipped.
/// Read and checked first; triangulated after vkray's own check of the faces
/// (check_faces), because assimp 5.2.5 asserts (aborts) when it triangulates
/// a face of no vertices, which its ValidateDataStructure does not catch in
/// files whose loader leaves the primitive types unset (PLY; found by fuzzing).
constexpr unsigned import_flags = aiProcess_ValidateDataStructure;
constexpr unsigned triangulate_flags = aiProcess_Triangulate;

/// Throws when a face of some mesh of `scene` has no vertices.
void check_faces(const aiScene& scene, const std::string& filename) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m)
    for (unsigned f = 0; f < scene.mMeshes[m]->mNumFaces; ++f)
      if (scene.mMeshes[m]->mFaces[f].mNumIndices == 0)
        throw InputError(filename + ": face " + std::to_string(f) +
                         (scene.mNumMeshes > 1 ? " of mesh " + std::to_string(m) : "") +
                         " has no vertices");
}

/// Assimp's file access for an OBJ file: records the other files that the
/// reader opens (its MTL files) and fails to open, and opens only regular
/// files (a FIFO named as mtllib would block the reader forever).
class RecordingIOSystem final : public Assimp::DefaultIOSystem {
public:
  explicit RecordingIOSystem(std::string main_file) : main_file_(std::move(main_file)) {}
  /// assimp's own Exists() fopen()s the file, which blocks on a FIFO.
  bool Exists(const char* file) const override {
    std::error_code ec;
    return std::filesystem::exists(file, ec);
  }
  Assimp::IOStream* Open(const char* file, const char* mode = "rb") override {
    try {
      check_input_file(file, file);
    } catch (const InputError& e) {
      if (file != main_file_ && refused.empty()) refused = e.what();
      if (file != main_file_) failed.emplace_back(file);
      return nullptr;
    }
    Assimp::IOStream* stream = DefaultIOSystem::Open(file, mode);
    if (file != main_file_) (stream != nullptr ? opened : failed).emplace_back(file);
    return stream;
  }
  std::vector<std::string> opened, failed;
  std::string refused; ///< why the first file refused was, when it exists but is no regular file

private:
  std::string main_file_;
};

bool contains(std::string_view text, std::string_view part) {
  return text.find(part) != std::string_view::npos;
}

/// Assimp's reason for refusing a file, in our words where we know it.
std::string assimp_problem(std::string message) {
  if (contains(message, "out of range")) return "a face's vertex index is out of range";
  if (contains(message, "contains no faces") || contains(message, "mNumMeshes is 0") ||
      contains(message, "too small"))
    return "no triangles";
  if (contains(message, "No suitable reader")) return "not an OBJ file assimp can read";
  for (std::string_view prefix : {"OBJ: ", "PLY: ", "Validation failed: "})
    if (message.starts_with(prefix)) message.erase(0, prefix.size());
  while (!message.empty() &&
         (message.back() == '.' || std::isspace(static_cast<unsigned char>(message.back()))))
    message.pop_back();
  return "cannot read the file: " + message;
}

/// The names that `newmtl` lines define in the MTL files `files`, trimmed as assimp trims them.
std::set<std::string> defined_materials(const std::vector<std::string>& files) {
  std::set<std::string> names;
  constexpr std::string_view spaces = " \t\r\v\f";
  for (const std::string& file : files) {
    std::ifstream in(file, std::ios::binary);
    for (std::string line; std::getline(in, line);) {
      std::string_view text = line;
      text.remove_prefix(std::min(text.find_first_not_of(spaces), text.size()));
      if (!text.starts_with("newmtl") || text.size() < 7 || !contains(spaces, text.substr(6, 1)))
        continue;
      text.remove_prefix(6);
      text.remove_prefix(std::min(text.find_first_not_of(spaces), text.size()));
      text.remove_suffix(text.size() - std::min(text.find_last_not_of(spaces) + 1, text.size()));
      names.emplace(text);
    }
  }
  return names;
}

glm::vec3 material_color(const aiMaterial& material, const char* key, unsigned type, unsigned index,
                         glm::vec3 fallback, const std::string& context, const char* field) {
  aiColor3D color;
  if (material.Get(key, type, index, color) != AI_SUCCESS) return fallback;
  glm::vec3 value{color.r, color.g, color.b};
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(value[i]) || value[i] < 0)
      throw InputError(context + ": " + field + " must be finite and not negative");
  return value;
}

/// Converts the OBJ file's materials; `index` maps assimp's to ours (invalid_id: none).
std::vector<Material> convert_materials(const aiScene& scene, const RecordingIOSystem& io,
                                        const std::string& filename, std::vector<int32_t>& index) {
  if (!io.refused.empty() && io.refused.find("No such file") == std::string::npos)
    throw InputError(filename + ": material library (mtllib) " + io.refused);
  if (!io.failed.empty())
    throw InputError(filename + ": cannot open material library '" + io.failed.front() +
                     "' (mtllib)");
  const std::set<std::string> defined = defined_materials(io.opened);
  std::vector<Material> materials;
  index.assign(scene.mNumMaterials, invalid_id);
  for (unsigned i = 0; i < scene.mNumMaterials; ++i) {
    const aiMaterial& source = *scene.mMaterials[i];
    aiString name;
    source.Get(AI_MATKEY_NAME, name);
    Material material;
    material.name = name.C_Str();
    if (material.name == AI_DEFAULT_MATERIAL_NAME) continue; // faces before any usemtl
    if (!defined.contains(material.name))
      throw InputError(
          filename + ": usemtl '" + material.name + "' names no material of " +
          (io.opened.empty() ? std::string("any mtllib (the file has none)") : "its mtllib files"));
    const std::string context = filename + ": material '" + material.name + "'";
    material.diffuse =
        material_color(source, AI_MATKEY_COLOR_DIFFUSE, material.diffuse, context, "Kd");
    material.specular =
        material_color(source, AI_MATKEY_COLOR_SPECULAR, material.specular, context, "Ks");
    material.ambient =
        material_color(source, AI_MATKEY_COLOR_AMBIENT, material.ambient, context, "Ka");
    float shininess = 0;
    if (source.Get(AI_MATKEY_SHININESS, shininess) == AI_SUCCESS) {
      if (!std::isfinite(shininess)) throw InputError(context + ": Ns must be finite");
      material.shininess = std::max(shininess, 1.0f);
    }
    index[i] = static_cast<int32_t>(materials.size());
    materials.push_back(std::move(material));
  }
  return materials;
}

/// One aiMesh as placed by the node tree.
struct Part {
  const aiMesh* mesh;
  aiMatrix4x4 transform;
};

void collect_parts(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                   std::vector<Part>& parts) {
  const aiMatrix4x4 transform = parent * node.mTransformation;
  for (unsigned i = 0; i < node.mNumMeshes; ++i)
    parts.push_back({scene.mMeshes[node.mMeshes[i]], transform});
  for (unsigned i = 0; i < node.mNumChildren; ++i)
    collect_parts(scene, *node.mChildren[i], transform, parts);
}

/// A vertex's position, normal, uv and colour, bit for bit.
using VertexKey = std::array<uint32_t, 12>;
struct VertexKeyHash {
  std::size_t operator()(const VertexKey& key) const {
    uint64_t hash = 1469598103934665603ull;
    for (uint32_t word : key)
      hash = (hash ^ word) * 1099511628211ull;
    return static_cast<std::size_t>(hash);
  }
};

/// Builds one Mesh from the parts of one material group, sharing bitwise-equal vertices.
class MeshBuilder {
public:
  MeshBuilder(std::string name, const std::string& filename, bool normals, bool uvs, bool colors)
      : filename_(filename), normals_(normals), uvs_(uvs), colors_(colors) {
    mesh_.name = std::move(name);
  }

  void add(const Part& part) {
    const aiMesh& source = *part.mesh;
    const std::size_t n = source.mNumVertices;
    const bool identity = part.transform.IsIdentity();
    const aiMatrix3x3 normal_matrix = aiMatrix3x3(part.transform).Inverse().Transpose();
    std::vector<glm::vec3> positions(n), normals(n, glm::vec3(0));
    std::vector<glm::vec2> uvs(n, glm::vec2(0));
    std::vector<glm::vec4> colors(n, glm::vec4(1)); // a part without colours is white
    for (std::size_t v = 0; v < n; ++v) {
      aiVector3D p = identity ? source.mVertices[v] : part.transform * source.mVertices[v];
      positions[v] = check_finite(glm::vec3(p.x, p.y, p.z), "position");
      if (source.HasNormals()) {
        aiVector3D q = identity ? source.mNormals[v] : normal_matrix * source.mNormals[v];
        if (!identity && q.SquareLength() > 0) q.Normalize();
        normals[v] = check_finite(glm::vec3(q.x, q.y, q.z), "normal");
      }
      if (source.HasTextureCoords(0)) {
        const aiVector3D& t = source.mTextureCoords[0][v];
        uvs[v] = check_finite(glm::vec2(t.x, t.y), "uv");
      }
      if (source.HasVertexColors(0)) {
        // PLY red, green, blue, alpha: integers scaled to [0, 1] by assimp, floats as they are
        const aiColor4D& c = source.mColors[0][v];
        colors[v] = check_finite(glm::vec4(c.r, c.g, c.b, c.a), "colour");
        if (glm::any(glm::lessThan(colors[v], glm::vec4(0))))
          throw InputError(filename_ + ": a vertex has a negative colour component");
      }
    }
    // Keep the file's vertex order where nothing needs splitting; corners
    // without a normal get their face's normal (a vertex of their own).
    auto needs_face_normal = [&](unsigned v) { return normals_ && normals[v] == glm::vec3(0); };
    std::vector<char> used(n, 0);
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue; // points and lines
      for (unsigned k = 0; k < 3; ++k) {
        if (face.mIndices[k] >= n)
          throw InputError(filename_ + ": a face's vertex index is out of range");
        used[face.mIndices[k]] = 1;
      }
    }
    std::vector<uint32_t> remap(n, 0);
    for (unsigned v = 0; v < n; ++v)
      if (used[v] && !needs_face_normal(v))
        remap[v] = intern(positions[v], normals[v], uvs[v], colors[v]);
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;
      const unsigned* i = face.mIndices;
      glm::vec3 face_normal =
          glm::cross(positions[i[1]] - positions[i[0]], positions[i[2]] - positions[i[0]]);
      if (glm::length(face_normal) > 0)
        face_normal = glm::normalize(face_normal) + glm::vec3(0.0f); // no -0
      glm::uvec3 triangle;
      for (int k = 0; k < 3; ++k)
        triangle[k] =
            needs_face_normal(i[k]) ? intern(positions[i[k]], face_normal, uvs[i[k]], colors[i[k]])
                                    : remap[i[k]];
      mesh_.triangles.push_back(triangle);
    }
  }

  Mesh take() { return std::move(mesh_); }

private:
  template <typename Vec> Vec check_finite(Vec value, const char* what) const {
    for (int i = 0; i < Vec::length(); ++i)
      if (!std::isfinite(value[i]))
        throw InputError(filename_ + ": a vertex has a non-finite " + what + " (nan or inf)");
    return value;
  }

  uint32_t intern(glm::vec3 position, glm::vec3 normal, glm::vec2 uv, glm::vec4 color) {
    const VertexKey key = {std::bit_cast<uint32_t>(position.x), std::bit_cast<uint32_t>(position.y),
                           std::bit_cast<uint32_t>(position.z), std::bit_cast<uint32_t>(normal.x),
                           std::bit_cast<uint32_t>(normal.y),   std::bit_cast<uint32_t>(normal.z),
                           std::bit_cast<uint32_t>(uv.x),       std::bit_cast<uint32_t>(uv.y),
                           std::bit_cast<uint32_t>(color.x),    std::bit_cast<uint32_t>(color.y),
                           std::bit_cast<uint32_t>(color.z),    std::bit_cast<uint32_t>(color.w)};
    auto [it, inserted] = ids_.try_emplace(key, static_cast<uint32_t>(mesh_.positions.size()));
    if (inserted) {
      mesh_.positions.push_back(position);
      if (normals_) mesh_.normals.push_back(normal);
      if (uvs_) mesh_.uvs.push_back(uv);
      if (colors_) mesh_.colors.push_back(color);
    }
    return it->second;
  }

  const std::string& filename_;
  bool normals_, uvs_, colors_;
  Mesh mesh_;
  std::unordered_map<VertexKey, uint32_t, VertexKeyHash> ids_;
};

bool has_triangles(const aiMesh& mesh) {
  for (unsigned f = 0; f < mesh.mNumFaces; ++f)
    if (mesh.mFaces[f].mNumIndices == 3) return true;
  return false;
}

} // namespace

MeshFile load_mesh_file(const std::filesystem::path& path) {
  const std::string filename = path.string();
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension != ".obj" && extension != ".ply")
    throw InputError(
        filename + ": unsupported mesh format " +
        (extension.empty() ? "(no extension)" : "'" + path.extension().string() + "'") +
        " (supported: .obj, .ply)");
  const bool is_obj = extension == ".obj";

  Assimp::Importer importer;
  const aiScene* scene = nullptr;
  RecordingIOSystem* io = nullptr; // owned by `importer`
  if (is_obj) {
    // a clear message for a missing file; indices assimp would take out of range
    check_obj_indices(read_input_file(path, filename), filename);
    io = new RecordingIOSystem(filename);
    importer.SetIOHandler(io);
    scene = importer.ReadFile(filename, import_flags);
  } else {
    const std::string data = read_input_file(path, filename);
    check_ply(data, filename);
    scene = importer.ReadFileFromMemory(data.data(), data.size(), import_flags, "ply");
  }
  if (scene == nullptr)
    throw InputError(filename + ": " + assimp_problem(importer.GetErrorString()));
  check_faces(*scene, filename);
  scene = importer.ApplyPostProcessing(triangulate_flags);
  if (scene == nullptr)
    throw InputError(filename + ": " + assimp_problem(importer.GetErrorString()));

  MeshFile file;
  std::vector<int32_t> material_index(scene->mNumMaterials, invalid_id);
  if (is_obj) file.materials = convert_materials(*scene, *io, filename, material_index);

  // Group the triangle-holding parts by material, in the order they come.
  std::vector<Part> parts;
  collect_parts(*scene, *scene->mRootNode, aiMatrix4x4(), parts);
  std::vector<std::pair<unsigned, std::vector<Part>>> groups;
  for (const Part& part : parts) {
    if (!has_triangles(*part.mesh)) continue;
    const unsigned material = is_obj ? part.mesh->mMaterialIndex : 0;
    auto group = std::find_if(groups.begin(), groups.end(),
                              [&](const auto& g) { return g.first == material; });
    if (group == groups.end()) {
      groups.emplace_back(material, std::vector<Part>{});
      group = std::prev(groups.end());
    }
    group->second.push_back(part);
  }
  if (groups.empty()) throw InputError(filename + ": no triangles");

  for (const auto& [material, group_parts] : groups) {
    const int32_t index = material < material_index.size() ? material_index[material] : invalid_id;
    std::string name = filename;
    if (groups.size() >
        1) { // "FILE:MATERIAL" (appended piecewise: GCC 12 -Wrestrict misfires on "x" + string&&)
      name += ':';
      name += index == invalid_id ? std::string("(none)") : file.materials[index].name;
    }
    const bool normals = std::any_of(group_parts.begin(), group_parts.end(),
                                     [](const Part& p) { return p.mesh->HasNormals(); });
    const bool uvs = std::any_of(group_parts.begin(), group_parts.end(),
                                 [](const Part& p) { return p.mesh->HasTextureCoords(0); });
    const bool colors = std::any_of(group_parts.begin(), group_parts.end(),
                                    [](const Part& p) { return p.mesh->HasVertexColors(0); });
    MeshBuilder builder(std::move(name), filename, normals, uvs, colors);
    for (const Part& part : group_parts)
      builder.add(part);
    file.meshes.push_back(builder.take());
    file.mesh_material.push_back(index);
  }
  return file;
}

const MeshFile& MeshCache::load(const std::filesystem::path& path) {
  std::error_code error;
  std::filesystem::path key = std::filesystem::canonical(path, error);
  if (error) key = path.lexically_normal(); // load_mesh_file() says what is wrong
  if (auto it = files_.find(key); it != files_.end()) return it->second;
  MeshFile file = load_mesh_file(path);
  return files_.emplace(std::move(key), std::move(file)).first->second;
}

} // namespace vkray
