// mesh_file_errors_test.cpp — what load_mesh_file() says about missing,
// unsupported, garbage, truncated and inconsistent files, files without
// triangles and broken material libraries.
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/mesh_file.h"
#include "io/mesh_test_dir.h"

namespace vkray {
namespace {

namespace fs = std::filesystem;

TEST_F(MeshFileTest, MissingAndUnsupportedFiles) {
  const fs::path missing = dir_ / "none.obj";
  EXPECT_EQ(load_error(missing),
            missing.string() + ": cannot open file: No such file or directory");
  const fs::path stl = write("x.stl", "solid x\n");
  EXPECT_EQ(load_error(stl),
            stl.string() + ": unsupported mesh format '.stl' (supported: .obj, .ply)");
  EXPECT_EQ(load_error(dir_),
            dir_.string() + ": unsupported mesh format (no extension) (supported: .obj, .ply)");
}

TEST_F(MeshFileTest, GarbageFiles) {
  std::string garbage;
  uint32_t state = 12345;
  for (int i = 0; i < 3000; ++i)
    garbage += static_cast<char>((state = state * 1664525u + 1013904223u) >> 24);
  for (const char* name : {"garbage.obj", "garbage.ply", "empty.obj", "empty.ply"}) {
    const fs::path path = write(name, std::string(name).starts_with("empty") ? "" : garbage);
    const std::string error = load_error(path);
    EXPECT_TRUE(error.starts_with(path.string() + ": ")) << error;
  }
  EXPECT_EQ(load_error(dir_ / "garbage.ply"),
            (dir_ / "garbage.ply").string() + ": not a PLY file (the first line is not \"ply\")");
  EXPECT_EQ(load_error(dir_ / "empty.obj"), (dir_ / "empty.obj").string() + ": no triangles");
}

TEST_F(MeshFileTest, TruncatedPly) {
  const std::string whole = binary_ply(false);
  const fs::path body = write("body.ply", whole.substr(0, whole.size() - 5));
  EXPECT_EQ(load_error(body),
            body.string() + ": the data ends after 1 of the 2 'face' elements (truncated?)");
  const fs::path header = write("header.ply", whole.substr(0, 60));
  EXPECT_EQ(load_error(header),
            header.string() + ": the header has no end_header line (truncated?)");
  const fs::path ascii =
      write("ascii.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nend_header\n0 0 0\n1 0\n");
  EXPECT_EQ(load_error(ascii),
            ascii.string() + ":9: too few values for element 'vertex' (property 'z' is missing)");
}

TEST_F(MeshFileTest, NoTriangles) {
  for (const auto& [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"},
           {"lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"},
           {"words.obj", "hello\nworld\n"},
           {"points.ply",
            "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
            "property float z\nend_header\n0 0 0\n"}}) {
    const fs::path path = write(name, text);
    EXPECT_EQ(load_error(path), path.string() + ": no triangles");
  }
}

TEST_F(MeshFileTest, FaceWithoutVertices) {
  // assimp 5.2.5 aborts triangulating a face of no vertices: vkray checks
  // first; ASCII faces in ply_check, binary ones (the file the PLY fuzzer
  // found in CI) after assimp has read them
  const fs::path ascii = write("empty-face.ply",
                               "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nelement face 2\n"
                               "property list uchar int vertex_indices\nend_header\n"
                               "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n");
  EXPECT_EQ(load_error(ascii), ascii.string() + ":14: a face with 0 vertices (fewer than 3)");
  const fs::path fuzzed = fs::path(VKRAY_SOURCE_DIR) / "tests/fuzz/corpus/ply/empty-face.ply";
  EXPECT_EQ(load_error(fuzzed), fuzzed.string() + ": face 0 has no vertices") << "an error, not an abort";
}

TEST_F(MeshFileTest, IndexOutOfRangeAndNonFinite) {
  const fs::path obj = write("range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n");
  EXPECT_EQ(load_error(obj), obj.string() + ": a face's vertex index is out of range");
  const fs::path ply =
      write("range.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                         "property float y\nproperty float z\nelement face 1\n"
                         "property list uchar int vertex_indices\nend_header\n"
                         "0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  EXPECT_EQ(load_error(ply),
            ply.string() + ":13: vertex index 3 is out of range (the file has 3 vertices)");
  const fs::path nan = write("nan.obj", "v 0 nan 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(load_error(nan), nan.string() + ": a vertex has a non-finite position (nan or inf)");
}

TEST_F(MeshFileTest, MaterialLibraryProblems) {
  const fs::path gone = write("gone.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(load_error(gone), gone.string() + ": cannot open material library '" +
                                  (dir_ / "gone.mtl").string() + "' (mtllib)");
  write("lib.mtl", "newmtl red\nKd 1 0 0\n");
  const fs::path typo =
      write("typo.obj", "mtllib lib.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl rde\nf 1 2 3\n");
  EXPECT_EQ(load_error(typo),
            typo.string() + ": usemtl 'rde' names no material of its mtllib files");
  const fs::path none = write("none.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
  EXPECT_EQ(load_error(none),
            none.string() + ": usemtl 'red' names no material of any mtllib (the file has none)");
  write("negative.mtl", "newmtl red\nKd 1 -1 0\n");
  const fs::path negative = write(
      "negative.obj", "mtllib negative.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n");
  EXPECT_EQ(load_error(negative),
            negative.string() + ": material 'red': Kd must be finite and not negative");
}

} // namespace
} // namespace vkray
