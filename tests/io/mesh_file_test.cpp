// mesh_file_test.cpp — OBJ (with MTL) and PLY (ascii, binary both byte
// orders) files through load_mesh_file(): exact positions, normals, uvs,
// vertex colours, triangles and materials; MeshCache; the course meshes in
// shared/scenes/external/cs488-meshes (read in place). The errors are in
// mesh_file_errors_test.cpp.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "external_scenes.h"
#include "io/mesh_file.h"
#include "io/mesh_test_dir.h"
#include "scene/scene.h"

namespace vkray {
namespace {

namespace fs = std::filesystem;

/// The triangle rotated so that its smallest index comes first (same winding).
glm::uvec3 rotated(glm::uvec3 t) {
  while (t.x > t.y || t.x > t.z)
    t = glm::uvec3(t.y, t.z, t.x);
  return t;
}

/// Expects the same triangles, in order, each up to rotation (assimp may rotate them).
void expect_triangles(const std::vector<glm::uvec3>& actual,
                      const std::vector<glm::uvec3>& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  for (std::size_t i = 0; i < actual.size(); ++i)
    EXPECT_EQ(rotated(actual[i]), rotated(expected[i])) << i;
}

// ---- OBJ ---------------------------------------------------------------------------

constexpr const char* two_groups_obj = R"(# a quad (red) and two triangles (blue)
mtllib two.mtl
v 0 0 0
v 1.5 0 0
v 1.5 2 0
v 0 2 0
v 0.25 0.5 -3
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
vn 0 1 0
usemtl red
f 1/1/1 2/2/1 3/3/1 4/4/1
usemtl blue
f 1/1/2 2/2/2 5/3/2
f 2/2/2 3/3/2 5/3/2
)";

constexpr const char* two_groups_mtl = R"(newmtl red
Ka 0.1 0.2 0.3
Kd 0.9 0.1 0.1
Ks 0.5 0.25 0.125
Ns 50
newmtl blue
Kd 0.1 0.1 0.9
Ns 0.25
newmtl unused
Kd 1 1 1
)";

TEST_F(MeshFileTest, ObjMaterialGroupsWithUvsAndNormals) {
  write("two.mtl", two_groups_mtl);
  const fs::path path = write("two.obj", two_groups_obj);
  const MeshFile file = load_mesh_file(path);

  ASSERT_EQ(file.materials.size(), 3u);
  EXPECT_EQ(file.materials[0].name, "red");
  EXPECT_EQ(file.materials[0].ambient, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(file.materials[0].diffuse, glm::vec3(0.9f, 0.1f, 0.1f));
  EXPECT_EQ(file.materials[0].specular, glm::vec3(0.5f, 0.25f, 0.125f));
  EXPECT_EQ(file.materials[0].shininess, 50.0f);
  EXPECT_EQ(file.materials[1].name, "blue");
  EXPECT_EQ(file.materials[1].diffuse, glm::vec3(0.1f, 0.1f, 0.9f));
  EXPECT_EQ(file.materials[1].specular, glm::vec3(0.0f));
  EXPECT_EQ(file.materials[1].shininess, 1.0f); // Ns 0.25 clamped
  EXPECT_EQ(file.materials[2].name, "unused");

  ASSERT_EQ(file.meshes.size(), 2u);
  ASSERT_EQ(file.mesh_material, (std::vector<int32_t>{0, 1}));

  const Mesh& red = file.meshes[0];
  EXPECT_EQ(red.name, path.string() + ":red");
  EXPECT_EQ(red.positions,
            (std::vector<glm::vec3>{{0, 0, 0}, {1.5f, 0, 0}, {1.5f, 2, 0}, {0, 2, 0}}));
  EXPECT_EQ(red.normals, std::vector<glm::vec3>(4, glm::vec3(0, 0, 1)));
  EXPECT_EQ(red.uvs, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  expect_triangles(red.triangles, {{0, 1, 2}, {0, 2, 3}}); // the quad, split

  const Mesh& blue = file.meshes[1];
  EXPECT_EQ(blue.name, path.string() + ":blue");
  // vertices shared only where position, normal and uv all agree
  EXPECT_EQ(blue.positions,
            (std::vector<glm::vec3>{{0, 0, 0}, {1.5f, 0, 0}, {0.25f, 0.5f, -3}, {1.5f, 2, 0}}));
  EXPECT_EQ(blue.normals, std::vector<glm::vec3>(4, glm::vec3(0, 1, 0)));
  EXPECT_EQ(blue.uvs, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {1, 1}, {1, 1}}));
  expect_triangles(blue.triangles, {{0, 1, 2}, {1, 3, 2}});
}

TEST_F(MeshFileTest, ObjWithoutNormalsOrMaterials) {
  const fs::path path = write("PENTA.OBJ", "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\n"
                                           "f 1 2 3 4 5\nf -5 -4 -1\nl 1 2\n");
  const MeshFile file = load_mesh_file(path);
  EXPECT_TRUE(file.materials.empty());
  ASSERT_EQ(file.meshes.size(), 1u);
  EXPECT_EQ(file.mesh_material, std::vector<int32_t>{invalid_id});
  const Mesh& mesh = file.meshes[0];
  EXPECT_EQ(mesh.name, path.string());
  EXPECT_EQ(mesh.positions,
            (std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}, {3, 1, 0}, {1, 2, 0}, {-1, 1, 0}}));
  EXPECT_TRUE(mesh.normals.empty()); // the renderer uses face normals
  EXPECT_TRUE(mesh.uvs.empty());
  ASSERT_EQ(mesh.triangles.size(),
            4u); // the pentagon as 3, the negative-index one; the line dropped
  for (const glm::uvec3& t : mesh.triangles) { // each keeps the winding: +z
    const glm::vec3 n = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                                   mesh.positions[t.z] - mesh.positions[t.x]);
    EXPECT_GT(n.z, 0);
  }
  EXPECT_EQ(rotated(mesh.triangles[3]), glm::uvec3(0, 1, 4));
}

TEST_F(MeshFileTest, ObjFacesWithoutNormalsGetFaceNormals) {
  const MeshFile file =
      load_mesh_file(write("mixed.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                        "vn 0.6 0 0.8\nf 1//1 2//1 3//1\nf 2 4 3\n"));
  ASSERT_EQ(file.meshes.size(), 1u);
  const Mesh& mesh = file.meshes[0];
  EXPECT_EQ(mesh.positions, (std::vector<glm::vec3>{
                                {0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}));
  EXPECT_EQ(
      mesh.normals,
      (std::vector<glm::vec3>{
          {0.6f, 0, 0.8f}, {0.6f, 0, 0.8f}, {0.6f, 0, 0.8f}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}}));
  expect_triangles(mesh.triangles, {{0, 1, 2}, {3, 4, 5}});
}

// ---- PLY ---------------------------------------------------------------------------

TEST_F(MeshFileTest, AsciiPlyQuadWithNormalsAndUvs) {
  const fs::path path = write("quad.ply", R"(ply
format ascii 1.0
comment a quad and a triangle
element vertex 5
property float x
property float y
property float z
property float nx
property float ny
property float nz
property float s
property float t
element face 2
property list uchar int vertex_indices
end_header
0 0 0 0 0 1 0 0
2 0 0 0 0 1 1 0
2 3 0 0 0 1 1 1
0 3 0 0 0 1 0 1
1 1 5 0 1 0 0.25 0.75
4 0 1 2 3
3 0 1 4
)");
  const MeshFile file = load_mesh_file(path);
  EXPECT_TRUE(file.materials.empty());
  ASSERT_EQ(file.meshes.size(), 1u);
  EXPECT_EQ(file.mesh_material, std::vector<int32_t>{invalid_id});
  const Mesh& mesh = file.meshes[0];
  EXPECT_EQ(mesh.name, path.string());
  EXPECT_EQ(mesh.positions,
            (std::vector<glm::vec3>{{0, 0, 0}, {2, 0, 0}, {2, 3, 0}, {0, 3, 0}, {1, 1, 5}}));
  EXPECT_EQ(mesh.normals,
            (std::vector<glm::vec3>{{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 1, 0}}));
  EXPECT_EQ(mesh.uvs, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.25f, 0.75f}}));
  expect_triangles(mesh.triangles, {{0, 1, 2}, {0, 2, 3}, {0, 1, 4}});
}

TEST_F(MeshFileTest, BinaryPlyBothByteOrders) {
  for (bool big_endian : {false, true}) {
    SCOPED_TRACE(big_endian ? "big endian" : "little endian");
    const MeshFile file = load_mesh_file(write("bin.PLY", binary_ply(big_endian)));
    ASSERT_EQ(file.meshes.size(), 1u);
    const Mesh& mesh = file.meshes[0];
    EXPECT_EQ(mesh.positions, (std::vector<glm::vec3>{
                                  {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.1f, 0.2f, 0.3f}}));
    EXPECT_TRUE(mesh.normals.empty());
    EXPECT_EQ(mesh.uvs, (std::vector<glm::vec2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5f, 0.5f}}));
    expect_triangles(mesh.triangles, {{0, 1, 2}, {0, 2, 3}, {0, 1, 4}});
  }
}

TEST_F(MeshFileTest, PlyVariantsThatPassTheCheckLoad) {
  // what check_ply() lets through, assimp must read right: CRLF, comments,
  // other elements and types, '+' and exponents, odd spacing, trailing blank lines
  const MeshFile ascii = load_mesh_file(
      write("crlf.ply",
            "ply\r\nformat ascii 1.0\r\ncomment hi\r\nobj_info x\r\nelement vertex 3\r\n"
            "property double x\r\nproperty float32 y\r\nproperty float z\r\nproperty uint8 red\r\n"
            "element face 1\r\nproperty list uint8 uint32 vertex_index\r\nelement edge 1\r\n"
            "property int16 a\r\nend_header\r\n0 0 0 255\r\n+1 0 1e-3 0\r\n 0\t1 0 7 \r\n"
            "3 0 1 2\r\n-7\r\n\r\n \n"));
  ASSERT_EQ(ascii.meshes.size(), 1u);
  EXPECT_EQ(ascii.meshes[0].positions,
            (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0.001f}, {0, 1, 0}}));
  expect_triangles(ascii.meshes[0].triangles, {{0, 1, 2}});
  std::string binary =
      "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty float x\r\n"
      "property float y\r\nproperty float z\r\nelement face 1\r\n"
      "property list uchar int vertex_indices\r\nend_header\r\n";
  for (float value : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
    const uint32_t word = std::bit_cast<uint32_t>(value);
    for (int i = 0; i < 4; ++i)
      binary += static_cast<char>(word >> (8 * i));
  }
  binary += std::string("\3\0\0\0\0\1\0\0\0\2\0\0\0", 13);
  const MeshFile crlf_binary = load_mesh_file(write("crlf_binary.ply", binary));
  ASSERT_EQ(crlf_binary.meshes.size(), 1u);
  EXPECT_EQ(crlf_binary.meshes[0].positions,
            (std::vector<glm::vec3>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  expect_triangles(crlf_binary.meshes[0].triangles, {{0, 1, 2}});
}

TEST_F(MeshFileTest, PlyVertexColoursUcharAndFloat) {
  // uchar red, green, blue, alpha scaled by 1/255; a repeated position with
  // another colour stays a vertex of its own
  const MeshFile bytes = load_mesh_file(write("uchar.ply", R"(ply
format ascii 1.0
element vertex 4
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
property uchar alpha
element face 2
property list uchar int vertex_indices
end_header
0 0 0 255 0 0 255
1 0 0 0 255 0 128
0 1 0 0 0 255 0
0 0 0 51 102 204 255
3 0 1 2
3 3 2 1
)"));
  ASSERT_EQ(bytes.meshes.size(), 1u);
  const Mesh& mesh = bytes.meshes[0];
  ASSERT_EQ(mesh.positions.size(), 4u);
  EXPECT_EQ(mesh.colors, (std::vector<glm::vec4>{{1, 0, 0, 1},
                                                  {0, 1, 0, 128 / 255.0f},
                                                  {0, 0, 1, 0},
                                                  {51 / 255.0f, 102 / 255.0f, 204 / 255.0f, 1}}));
  // float red, green, blue as they are, no alpha: 1
  const MeshFile floats = load_mesh_file(write("float.ply", R"(ply
format ascii 1.0
element vertex 3
property float x
property float y
property float z
property float red
property float green
property float blue
element face 1
property list uchar int vertex_indices
end_header
0 0 0 0.25 0.5 2
1 0 0 0 0 0
0 1 0 1 1 1
3 0 1 2
)"));
  ASSERT_EQ(floats.meshes.size(), 1u);
  EXPECT_EQ(floats.meshes[0].colors,
            (std::vector<glm::vec4>{{0.25f, 0.5f, 2, 1}, {0, 0, 0, 1}, {1, 1, 1, 1}}));
  // no colour properties: no colours
  EXPECT_TRUE(load_mesh_file(write("bin.ply", binary_ply(false))).meshes[0].colors.empty());
}

// ---- MeshCache ---------------------------------------------------------------------------

TEST_F(MeshFileTest, CacheByCanonicalPath) {
  const fs::path a = write("a/x.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  write("b/x.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  MeshCache cache;
  EXPECT_THROW(cache.load(dir_ / "a/missing.obj"), InputError);
  EXPECT_EQ(cache.size(), 0u);
  const MeshFile& first = cache.load(a);
  const MeshFile& second = cache.load(dir_ / "a/../a/x.obj");
  EXPECT_EQ(&first, &second);
  EXPECT_EQ(second.meshes.at(0).name, a.string()); // as the first load spelled it
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_NE(&cache.load(dir_ / "b/x.obj"), &first);
  EXPECT_EQ(cache.size(), 2u);
}

// ---- The course meshes ----------------------------------------------------------------------

TEST(CourseMeshes, LoadWithTheirTriangleCounts) {
  const fs::path dir = test::external_scene("cs488-meshes");
  VKRAY_REQUIRE_EXTERNAL(dir);
  const std::vector<std::pair<std::string, std::size_t>> expected = {
      {"buckyball.obj", 116}, {"cow.obj", 5804},  {"cube.obj", 12},
      {"cylinder.obj", 36},   {"dodeca.obj", 36}, {"icosa.obj", 20},
      {"mickey.obj", 962},    {"plane.obj", 2},   {"smstdodeca.obj", 60}};
  for (const auto& [name, triangles] : expected) {
    SCOPED_TRACE(name);
    const MeshFile file = load_mesh_file(dir / name);
    ASSERT_EQ(file.meshes.size(), 1u);
    EXPECT_TRUE(file.materials.empty());
    const Mesh& mesh = file.meshes[0];
    EXPECT_EQ(mesh.triangles.size(), triangles);
    EXPECT_GE(mesh.positions.size(), 3u);
    EXPECT_LE(mesh.positions.size(), 3 * triangles);
    EXPECT_TRUE(mesh.normals.empty());
    for (const glm::uvec3& t : mesh.triangles)
      ASSERT_TRUE(t.x < mesh.positions.size() && t.y < mesh.positions.size() &&
                  t.z < mesh.positions.size());
  }
  EXPECT_EQ(load_mesh_file(dir / "cow.obj").meshes[0].positions.size(),
            2903u); // as many as the file's v lines
}

} // namespace
} // namespace vkray
