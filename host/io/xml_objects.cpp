// xml_objects.cpp — CENG795 <Transformations> and <Objects>: meshes (inline
// faces or PLY files), triangles, spheres, mesh instances, light meshes and
// light spheres, with their transforms and motion blur. Instances are
// flattened to shapes with composed transforms; a mesh used twice (by an
// instance, or one PLY file named twice) is stored once.
#include <cmath>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "io/xml_internal.h"

namespace vkray::xml {

namespace {

/// Area-weighted vertex normals, for shadingMode="smooth".
void smooth_normals(Mesh& mesh) {
  mesh.normals.assign(mesh.positions.size(), glm::vec3(0));
  for (const glm::uvec3& t : mesh.triangles) {
    glm::vec3 a = mesh.positions[t.x], b = mesh.positions[t.y], c = mesh.positions[t.z];
    glm::vec3 n = glm::cross(b - a, c - a); // length: twice the area
    for (int i = 0; i < 3; ++i) mesh.normals[t[i]] += n;
  }
  for (glm::vec3& n : mesh.normals) {
    float length = glm::length(n);
    n = length > 0 ? n / length : glm::vec3(0, 0, 1);
  }
}

bool smooth_shading(const XmlFile& f, pugi::xml_node node) {
  std::string mode = node.attribute("shadingMode").value();
  if (mode.empty() || mode == "flat") return false;
  if (mode == "smooth") return true;
  f.fail(node, "attribute shadingMode: expected smooth or flat, got '" + mode + "'");
}

int32_t material_of(Builder& b, pugi::xml_node node, bool required) {
  pugi::xml_node m = node.child("Material");
  if (!m) {
    if (required) b.file.fail(node, "missing <Material>");
    return invalid_id;
  }
  std::string id = b.file.text(m);
  auto it = b.materials.find(id);
  if (it == b.materials.end()) b.file.fail(m, "unknown material '" + id + "'");
  return it->second;
}

/// A copy of `material` (or of a black one) emitting <Radiance>.
int32_t emissive_material(Builder& b, pugi::xml_node node, int32_t material) {
  Material m;
  if (material != invalid_id) {
    m = b.scene.materials[size_t(material)];
  } else {
    m.ambient = m.diffuse = m.specular = glm::vec3(0);
  }
  m.name += "+Radiance";
  m.emission = b.file.vec3(b.file.required(node, "Radiance"));
  b.scene.materials.push_back(m);
  return int32_t(b.scene.materials.size() - 1);
}

/// Inline <Faces>: index triples into VertexData, compacted into one Mesh.
Mesh inline_mesh(Builder& b, pugi::xml_node faces, const std::string& name) {
  XmlFile& f = b.file;
  std::vector<int64_t> indices = f.integers(faces);
  if (indices.empty()) f.fail(faces, "no faces");
  if (indices.size() % 3) f.fail(faces, "expected index triples, got " + std::to_string(indices.size()) + " indices");
  int64_t offset = f.integer_attribute(faces, "vertexOffset", 0);
  int64_t uv_offset = f.integer_attribute(faces, "textureOffset", 0);
  Mesh mesh;
  mesh.name = name;
  std::map<uint32_t, uint32_t> local;
  bool with_uvs = !b.uvs.empty();
  glm::uvec3 triangle;
  for (size_t i = 0; i < indices.size(); ++i) {
    uint32_t v = b.vertex_index(faces, indices[i], offset);
    auto [it, added] = local.emplace(v, uint32_t(mesh.positions.size()));
    if (added) {
      mesh.positions.push_back(b.vertices[v]);
      int64_t uv = int64_t(v) - offset + uv_offset;
      if (uv < 0 || uv >= int64_t(b.uvs.size())) with_uvs = false;
      else mesh.uvs.push_back(b.uvs[size_t(uv)]);
    }
    triangle[int(i % 3)] = it->second;
    if (i % 3 == 2) mesh.triangles.push_back(triangle);
  }
  if (!with_uvs) mesh.uvs.clear();
  return mesh;
}

/// A Mesh element's geometry: the scene mesh index (PLY files shared).
int32_t mesh_geometry(Builder& b, pugi::xml_node node, pugi::xml_node faces, bool smooth) {
  XmlFile& f = b.file;
  if (pugi::xml_attribute ply = faces.attribute("plyFile")) {
    std::string path = b.resolve_file(faces, ply.value());
    const MeshFile* file = nullptr;
    try {
      file = &b.ply_cache.load(path);
    } catch (const std::exception& error) {
      f.fail(faces, std::string("plyFile: ") + error.what());
    }
    if (file->meshes.size() != 1) f.fail(faces, "plyFile: expected one mesh in the file");
    const Mesh* key = &file->meshes[0];
    auto it = b.ply_meshes.find(key);
    if (it != b.ply_meshes.end() && (smooth == false || !b.scene.meshes[size_t(it->second)].normals.empty()))
      return it->second;
    Mesh mesh = *key;
    if (smooth && mesh.normals.empty()) smooth_normals(mesh);
    b.scene.meshes.push_back(std::move(mesh));
    int32_t index = int32_t(b.scene.meshes.size() - 1);
    if (it == b.ply_meshes.end()) b.ply_meshes.emplace(key, index);
    return index;
  }
  Mesh mesh = inline_mesh(b, faces, f.filename() + ": " + XmlFile::element_path(node));
  if (smooth) smooth_normals(mesh);
  b.scene.meshes.push_back(std::move(mesh));
  return int32_t(b.scene.meshes.size() - 1);
}

/// The parts every object shares: transform, motion blur, textures.
Shape placed(Builder& b, pugi::xml_node node, ShapeType type, int32_t material) {
  Shape s;
  s.type = type;
  s.transform = compose_transformations(b, node);
  if (auto m = node.child("MotionBlur")) s.velocity = b.file.vec3(m);
  for (const char* name : {"Textures", "Texture"})
    if (auto t = node.child(name)) material = textured_material(b, t, material);
  s.material = material;
  return s;
}

void read_mesh(Builder& b, pugi::xml_node node, bool light) {
  XmlFile& f = b.file;
  if (light)
    f.expect_children(node, {"Material", "Radiance", "Texture", "Textures", "Transformations", "MotionBlur", "Faces"});
  else
    f.expect_children(node, {"Material", "Texture", "Textures", "Transformations", "MotionBlur", "Faces"});
  int32_t material = material_of(b, node, !light);
  if (light) material = emissive_material(b, node, material);
  int32_t mesh = mesh_geometry(b, node, f.required(node, "Faces"), smooth_shading(f, node));
  Shape s = placed(b, node, ShapeType::mesh, material);
  s.mesh = mesh;
  std::string id = node.attribute("id").value();
  MeshRecord record{mesh, s.material, s.transform, s.velocity}; // textures included
  if (!light && !id.empty() && !b.meshes.emplace(id, record).second) // MeshInstance's bases
    f.fail(node, "mesh id '" + id + "' is defined twice");
  b.scene.shapes.push_back(s);
}

void read_triangle(Builder& b, pugi::xml_node node) {
  XmlFile& f = b.file;
  f.expect_children(node, {"Material", "Texture", "Textures", "Transformations", "MotionBlur", "Indices"});
  int32_t material = material_of(b, node, true);
  pugi::xml_node indices = f.required(node, "Indices");
  if (f.integers(indices).size() != 3) f.fail(indices, "expected 3 vertex indices");
  Mesh mesh = inline_mesh(b, indices, f.filename() + ": " + XmlFile::element_path(node));
  b.scene.meshes.push_back(std::move(mesh));
  Shape s = placed(b, node, ShapeType::mesh, material);
  s.mesh = int32_t(b.scene.meshes.size() - 1);
  b.scene.shapes.push_back(s);
}

void read_sphere(Builder& b, pugi::xml_node node, bool light) {
  XmlFile& f = b.file;
  if (light)
    f.expect_children(node, {"Material", "Radiance", "Texture", "Textures", "Transformations", "MotionBlur", "Center", "Radius"});
  else
    f.expect_children(node, {"Material", "Texture", "Textures", "Transformations", "MotionBlur", "Center", "Radius"});
  int32_t material = material_of(b, node, !light);
  if (light) material = emissive_material(b, node, material);
  Shape s = placed(b, node, ShapeType::sphere, material);
  pugi::xml_node center = f.required(node, "Center");
  s.center = b.vertices[b.vertex_index(center, f.integer(center), 0)];
  pugi::xml_node radius = f.required(node, "Radius");
  s.radius = f.number(radius);
  if (!(s.radius > 0)) f.fail(radius, "must be > 0, got " + f.text(radius));
  b.scene.shapes.push_back(s);
}

void read_mesh_instance(Builder& b, pugi::xml_node node) {
  XmlFile& f = b.file;
  f.expect_children(node, {"Material", "Texture", "Textures", "Transformations", "MotionBlur"});
  pugi::xml_attribute base_id = node.attribute("baseMeshId");
  if (!base_id) f.fail(node, "missing attribute baseMeshId");
  auto it = b.meshes.find(base_id.value());
  if (it == b.meshes.end())
    f.fail(node, "attribute baseMeshId: unknown mesh '" + std::string(base_id.value()) + "'");
  const MeshRecord base = it->second;
  int32_t material = node.child("Material") ? material_of(b, node, true) : base.material;
  Shape s = placed(b, node, ShapeType::mesh, material);
  s.mesh = base.mesh;
  // resetTransform drops the base mesh's own transforms (and motion); else they apply first
  bool reset = f.boolean_attribute(node, "resetTransform", false);
  if (!reset) s.transform = s.transform * base.transform;
  if (!reset && !node.child("MotionBlur")) s.velocity = base.velocity;
  std::string id = node.attribute("id").value();
  if (!id.empty()) b.meshes.emplace(id, MeshRecord{s.mesh, s.material, s.transform, s.velocity});
  b.scene.shapes.push_back(s);
}

} // namespace

void read_transformations(Builder& b, pugi::xml_node node) {
  XmlFile& f = b.file;
  f.expect_children(node, {"Translation", "Scaling", "Rotation", "Composite"});
  for (pugi::xml_node t : node.children()) {
    if (t.type() != pugi::node_element) continue;
    std::string kind = t.name(), id = t.attribute("id").value();
    if (id.empty()) f.fail(t, "missing attribute id");
    glm::mat4 m(1.0f);
    char prefix = 't';
    if (kind == "Translation") {
      m = glm::translate(m, f.vec3(t));
    } else if (kind == "Scaling") {
      prefix = 's';
      m = glm::scale(m, f.vec3(t));
    } else if (kind == "Rotation") {
      prefix = 'r';
      glm::vec4 r = f.vec4(t); // angle in degrees, axis
      glm::vec3 axis(r.y, r.z, r.w);
      if (!(glm::length(axis) > 0)) f.fail(t, "the rotation axis must be nonzero");
      m = glm::rotate(m, glm::radians(r.x), glm::normalize(axis));
    } else { // Composite: 16 numbers, row-major
      prefix = 'c';
      std::vector<float> v = f.floats(t, 16);
      m = glm::transpose(glm::make_mat4(v.data()));
    }
    if (!b.transforms.emplace(prefix + id, m).second)
      f.fail(t, kind + " id '" + id + "' is defined twice");
  }
}

glm::mat4 compose_transformations(const Builder& b, pugi::xml_node node) {
  glm::mat4 m(1.0f);
  pugi::xml_node t = node.child("Transformations");
  if (!t) return m;
  std::istringstream words(b.file.text(t));
  for (std::string word; words >> word;) {
    auto it = b.transforms.find(word);
    if (it == b.transforms.end()) {
      if (word.size() < 2 || std::string("tsrc").find(word[0]) == std::string::npos)
        b.file.fail(t, "'" + word + "' is not a transformation reference (t, s, r or c and an id, as in t1)");
      b.file.fail(t, "unknown transformation '" + word + "'");
    }
    m = it->second * m; // left to right: "s2 r1 t1" is T1·R1·S2
  }
  return m;
}

void read_objects(Builder& b, pugi::xml_node objects) {
  XmlFile& f = b.file;
  f.expect_children(objects, {"Mesh", "Triangle", "Sphere", "MeshInstance", "LightMesh", "LightSphere"});
  // Mesh elements first: a MeshInstance may come before its base mesh
  for (pugi::xml_node n : objects.children("Mesh")) read_mesh(b, n, false);
  for (pugi::xml_node n : objects.children()) {
    std::string kind = n.name();
    if (kind == "Triangle") read_triangle(b, n);
    else if (kind == "Sphere") read_sphere(b, n, false);
    else if (kind == "LightMesh") read_mesh(b, n, true);
    else if (kind == "LightSphere") read_sphere(b, n, true);
  }
  for (pugi::xml_node n : objects.children("MeshInstance")) read_mesh_instance(b, n);
}

} // namespace vkray::xml
