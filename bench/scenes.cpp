// scenes.cpp — see scenes.h.
#include "scenes.h"

#include <cmath>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/error.h"
#include "cpu/rng.h"
#include "io/mesh_file.h"

namespace vkray::bench {

namespace {

/// Appends `part`'s triangles (and its normals where both have them) to `into`.
void append_mesh(Mesh& into, const Mesh& part) {
  bool normals = (into.positions.empty() || !into.normals.empty()) && !part.normals.empty();
  if (!normals) into.normals.clear();
  auto base = uint32_t(into.positions.size());
  into.positions.insert(into.positions.end(), part.positions.begin(), part.positions.end());
  if (normals) into.normals.insert(into.normals.end(), part.normals.begin(), part.normals.end());
  for (glm::uvec3 t : part.triangles) into.triangles.push_back(t + base);
}

} // namespace

Mesh load_mesh_merged(const std::filesystem::path& path) {
  MeshFile file = load_mesh_file(path);
  Mesh mesh;
  mesh.name = path.string();
  for (const Mesh& part : file.meshes) append_mesh(mesh, part);
  return mesh;
}

Mesh load_gltf_mesh(const std::filesystem::path& path) {
  Assimp::Importer importer;
  const aiScene* ai = importer.ReadFile(
      path.string(), aiProcess_Triangulate | aiProcess_PreTransformVertices |
                         aiProcess_JoinIdenticalVertices | aiProcess_ValidateDataStructure);
  if (!ai) throw InputError(path.string() + ": " + importer.GetErrorString());
  Mesh mesh;
  mesh.name = path.string();
  for (unsigned m = 0; m < ai->mNumMeshes; ++m) {
    const aiMesh* a = ai->mMeshes[m];
    Mesh part;
    for (unsigned v = 0; v < a->mNumVertices; ++v) {
      part.positions.emplace_back(a->mVertices[v].x, a->mVertices[v].y, a->mVertices[v].z);
      if (a->HasNormals())
        part.normals.emplace_back(a->mNormals[v].x, a->mNormals[v].y, a->mNormals[v].z);
    }
    for (unsigned f = 0; f < a->mNumFaces; ++f) {
      const aiFace& face = a->mFaces[f];
      if (face.mNumIndices == 3)
        part.triangles.emplace_back(face.mIndices[0], face.mIndices[1], face.mIndices[2]);
    }
    append_mesh(mesh, part);
  }
  if (mesh.triangles.empty()) throw InputError(path.string() + ": no triangles");
  return mesh;
}

Mesh generated_terrain(uint32_t n) {
  Mesh mesh;
  mesh.name = "terrain " + std::to_string(n) + "x" + std::to_string(n);
  // h(x, z) = sum of three sine products; its gradient gives the normals
  struct Wave {
    float a, kx, kz;
  };
  const Wave waves[] = {{0.12f, 3.1f, 2.3f}, {0.05f, 9.7f, 7.9f}, {0.015f, 31.0f, 27.0f}};
  mesh.positions.reserve(size_t(n) * n);
  mesh.normals.reserve(size_t(n) * n);
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      float x = -1 + 2.0f * float(i) / float(n - 1), z = -1 + 2.0f * float(j) / float(n - 1);
      float h = 0, dx = 0, dz = 0;
      for (const Wave& w : waves) {
        h += w.a * std::sin(w.kx * x) * std::cos(w.kz * z);
        dx += w.a * w.kx * std::cos(w.kx * x) * std::cos(w.kz * z);
        dz -= w.a * w.kz * std::sin(w.kx * x) * std::sin(w.kz * z);
      }
      mesh.positions.emplace_back(x, h, z);
      mesh.normals.push_back(glm::normalize(glm::vec3(-dx, 1, -dz)));
    }
  }
  mesh.triangles.reserve(size_t(n - 1) * (n - 1) * 2);
  for (uint32_t j = 0; j + 1 < n; ++j) {
    for (uint32_t i = 0; i + 1 < n; ++i) {
      uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      mesh.triangles.emplace_back(a, c, b);
      mesh.triangles.emplace_back(b, c, d);
    }
  }
  return mesh;
}

BenchScene mesh_scene(std::string name, std::string source, Mesh mesh, const Framing& framing,
                      uint32_t width, uint32_t height) {
  glm::vec3 lo(INFINITY), hi(-INFINITY);
  for (glm::vec3 p : mesh.positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  glm::vec3 centre = 0.5f * (lo + hi);
  float radius = 0.5f * glm::length(hi - lo);

  BenchScene out{std::move(name), std::move(source), {}};
  Scene& s = out.scene;
  s.camera.fov_y_degrees = 40;
  glm::vec3 v = glm::normalize(framing.view);
  s.camera.position = centre + framing.distance * radius * v;
  s.camera.forward = -v;
  s.camera.up = {0, 1, 0};
  s.background.color = {0.2f, 0.3f, 0.5f};
  Material m;
  m.diffuse = {0.7f, 0.6f, 0.5f};
  s.materials = {m};
  glm::vec3 light = centre + radius * framing.light;
  float light_distance = glm::length(light - centre);
  s.lights = {{.position = light, .intensity = glm::vec3(light_distance * light_distance)}};
  s.meshes = {std::move(mesh)};
  Shape shape;
  shape.type = ShapeType::mesh;
  shape.mesh = 0;
  shape.material = 0;
  s.shapes = {shape};
  s.settings.width = width;
  s.settings.height = height;
  s.settings.spp = 1;
  return out;
}

BenchScene shape_field(uint32_t count, uint32_t width, uint32_t height, uint32_t seed) {
  BenchScene out{std::to_string(count) + "_shapes",
                 "generated: " + std::to_string(count) + " spheres and boxes", {}};
  Scene& s = out.scene;
  // shapes of radius ~ r in a cube of edge 2, r shrinking as the count grows
  // so that the field keeps about the same fill
  float r = 0.5f / std::cbrt(float(count));
  auto random = [&](uint32_t i, uint32_t d) { return cpu::rng(i, 0, d, seed); };
  for (uint32_t i = 0; i < count; ++i) {
    glm::vec3 c(2 * random(i, 0) - 1, 2 * random(i, 1) - 1, 2 * random(i, 2) - 1);
    float size = r * (0.6f + 0.8f * random(i, 3));
    Material m;
    m.diffuse = {random(i, 4), random(i, 5), random(i, 6)};
    m.specular = glm::vec3(0.3f);
    m.shininess = 30;
    m.ambient = 0.1f * m.diffuse;
    s.materials.push_back(m);
    Shape shape;
    shape.material = int32_t(i);
    if (i % 2 == 0) {
      shape.type = ShapeType::sphere;
      shape.center = c;
      shape.radius = size;
    } else {
      shape.type = ShapeType::box;
      shape.min = c - glm::vec3(size);
      shape.max = c + glm::vec3(size);
    }
    s.shapes.push_back(shape);
  }
  s.camera.position = {0, 0.6f, 4.2f};
  s.camera.forward = glm::normalize(-s.camera.position);
  s.camera.fov_y_degrees = 40;
  s.ambient_light = glm::vec3(0.2f);
  s.background.color = {0.1f, 0.1f, 0.15f};
  s.lights = {{.position = {3, 4, 3}, .intensity = glm::vec3(20)}, {.position = {-3, 2, 4}, .intensity = glm::vec3(10)}};
  s.settings.width = width;
  s.settings.height = height;
  s.settings.spp = 1;
  return out;
}

} // namespace vkray::bench
