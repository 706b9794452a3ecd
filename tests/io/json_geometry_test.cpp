// json_geometry_test.cpp — the geometry of JSON scenes: transforms in the
// order written, node trees, named meshes drawn by many shapes, mesh files
// with their materials.
#include "io/json_test_util.h"

#include <set>

namespace vkray {
namespace {

using namespace test_json;

TEST(JsonSceneTransforms, ListComposesInTheWrittenOrder) {
  Scene scene = scene_with_shapes(
      R"([{"type": "sphere", "radius": 1, "transform": [{"scale": 2},)"
      R"( {"rotate": {"axis": [0, 3, 0], "degrees": 90}}, {"translate": [1, 0, 0]}]},)"
      R"( {"type": "sphere", "radius": 1, "transform": [{"translate": [1, 0, 0]},)"
      R"( {"rotate": {"axis": [0, 1, 0], "degrees": 90}}, {"scale": 2}]},)"
      R"( {"type": "sphere", "radius": 1, "transform": []}])");
  ASSERT_EQ(scene.shapes.size(), 3u);
  // scale: (2, 0, 0); a quarter turn about +y: (0, 0, -2); then translate
  expect_near3(to_world(scene.shapes[0], {1, 0, 0}), {1, 0, -2});
  // translate: (2, 0, 0); turn: (0, 0, -2); scale: (0, 0, -4)
  expect_near3(to_world(scene.shapes[1], {1, 0, 0}), {0, 0, -4});
  EXPECT_EQ(scene.shapes[2].transform, glm::mat4(1)) << "an empty list is the identity";
}

TEST(JsonSceneTransforms, EveryOperation) {
  Scene scene = scene_with_shapes(
      R"([{"type": "box", "min": [0, 0, 0], "max": [1, 1, 1],)"
      R"(  "transform": [{"matrix": [[1, 0, 0, 5], [0, 2, 0, 6], [0, 0, 3, 7], [0, 0, 0, 1]]}]},)"
      R"( {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1],)"
      R"(  "transform": [{"quaternion": [0, 0.7071067811865476, 0, 0.7071067811865476]}]},)"
      R"( {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1],)"
      R"(  "transform": [{"quaternion": [0, 2, 0, 2]}]},)"
      R"( {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1], "transform": [{"scale": [2, -3, 4]}]},)"
      R"( {"type": "box", "min": [0, 0, 0], "max": [1, 1, 1],)"
      R"(  "transform": [{"rotate": {"axis": [1, 0, 0], "degrees": 90}}]}])");
  ASSERT_EQ(scene.shapes.size(), 5u);
  // matrix rows as written: the translation is the last column
  expect_vec3(to_world(scene.shapes[0], {0, 0, 0}), {5, 6, 7});
  expect_vec3(to_world(scene.shapes[0], {1, 1, 1}), {6, 8, 10});
  // a quarter turn about +y, [x, y, z, w]; any length
  expect_near3(to_world(scene.shapes[1], {1, 0, 0}), {0, 0, -1});
  expect_near3(to_world(scene.shapes[2], {1, 0, 0}), {0, 0, -1});
  expect_vec3(to_world(scene.shapes[3], {1, 1, 1}), {2, -3, 4});
  // right-handed about +x: +y goes to +z
  expect_near3(to_world(scene.shapes[4], {0, 1, 0}), {0, 0, 1});
}

TEST(JsonSceneNodes, ComposeParentTimesChild) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1}],)"
                 R"( "nodes": [{"name": "parent", "transform": [{"translate": [10, 0, 0]}],)"
                 R"(   "shapes": [{"type": "box", "min": [0, 0, 0], "max": [1, 1, 1]}],)"
                 R"(   "children": [{"name": "child",)"
                 R"(     "transform": [{"rotate": {"axis": [0, 1, 0], "degrees": 90}}],)"
                 R"(     "shapes": [{"type": "torus", "major_radius": 1, "minor_radius": 0.5,)"
                 R"(                 "transform": [{"scale": 2}]}],)"
                 R"(     "children": [{"children": [{"shapes": [{"type": "disk", "radius": 1}]}]}]}]},)"
                 R"(  {"shapes": [{"type": "cylinder", "radius": 1, "height": 1}]}])"),
      "x.json");
  // top-level shapes first, then each tree depth-first, a node's shapes before its children's
  ASSERT_EQ(scene.shapes.size(), 5u);
  EXPECT_EQ(scene.shapes[0].type, ShapeType::sphere);
  EXPECT_EQ(scene.shapes[1].type, ShapeType::box);
  EXPECT_EQ(scene.shapes[2].type, ShapeType::torus);
  EXPECT_EQ(scene.shapes[3].type, ShapeType::disk);
  EXPECT_EQ(scene.shapes[4].type, ShapeType::cylinder);

  EXPECT_EQ(scene.shapes[0].transform, glm::mat4(1));
  expect_vec3(to_world(scene.shapes[1], {1, 0, 0}), {11, 0, 0});
  // the shape's own scale, then the child's turn, then the parent's translation
  expect_near3(to_world(scene.shapes[2], {1, 0, 0}), {10, 0, -2});
  // nodes without a transform pass their parent's on
  expect_near3(to_world(scene.shapes[3], {1, 0, 0}), {10, 0, -1});
  EXPECT_EQ(scene.shapes[4].transform, glm::mat4(1)) << "a second tree starts from the identity";
}

TEST(JsonSceneMotion, VelocityAndTransformEnd) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "velocity": [1, 2, 3]},)"
                 R"( {"type": "sphere", "radius": 1, "transform": [{"translate": [1, 0, 0]}],)"
                 R"(  "transform_end": [{"scale": 2}, {"translate": [0, 1, 0]}]},)"
                 R"( {"type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]],)"
                 R"(  "indices": [[0, 1, 2]], "velocity": [0, 0, -1]}],)"
                 R"( "nodes": [{"transform": [{"translate": [10, 0, 0]}],)"
                 R"(   "transform_end": [{"translate": [20, 0, 0]}],)"
                 R"(   "shapes": [{"type": "box", "min": [0, 0, 0], "max": [1, 1, 1],)"
                 R"(               "transform": [{"translate": [0, 1, 0]}]}],)"
                 R"(   "children": [{"transform": [{"scale": 2}],)"
                 R"(     "shapes": [{"type": "disk", "radius": 1,)"
                 R"(                 "transform_end": [{"translate": [0, 0, 1]}]}]}]},)"
                 R"(  {"shapes": [{"type": "cylinder", "radius": 1, "height": 1}]}])"),
      "x.json");
  ASSERT_EQ(scene.shapes.size(), 6u);
  EXPECT_EQ(scene.shapes[0].velocity, glm::vec3(1, 2, 3));
  EXPECT_FALSE(scene.shapes[0].transform_end) << "a velocity alone keeps one transform";
  ASSERT_TRUE(scene.shapes[1].transform_end);
  expect_vec3(to_world(scene.shapes[1], {1, 0, 0}), {2, 0, 0});
  expect_vec3(glm::vec3(*scene.shapes[1].transform_end * glm::vec4(1, 0, 0, 1)), {2, 1, 0});
  EXPECT_EQ(scene.shapes[2].velocity, glm::vec3(0, 0, -1));
  // a node's transform_end composes like its transform; a shape without its
  // own transform_end uses its transform at both ends
  ASSERT_TRUE(scene.shapes[3].transform_end);
  expect_vec3(to_world(scene.shapes[3], {0, 0, 0}), {10, 1, 0});
  expect_vec3(glm::vec3(*scene.shapes[3].transform_end * glm::vec4(0, 0, 0, 1)), {20, 1, 0});
  // the disk: the child's scale at both ends, its own end translation, the parent's ends
  ASSERT_TRUE(scene.shapes[4].transform_end);
  expect_vec3(to_world(scene.shapes[4], {1, 0, 0}), {12, 0, 0});
  expect_vec3(glm::vec3(*scene.shapes[4].transform_end * glm::vec4(1, 0, 0, 1)), {22, 0, 2});
  EXPECT_FALSE(scene.shapes[5].transform_end) << "a second tree does not move";
  EXPECT_EQ(scene.shapes[5].velocity, glm::vec3(0));
}

TEST(JsonSceneMeshes, NamedMeshIsStoredOnceAndDrawnByEveryShape) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "materials": {"red": {}, "blue": {}},)"
                 R"( "meshes": {"tri": {"vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]]}},)"
                 R"( "shapes": [{"type": "mesh", "mesh": "tri", "material": "red"},)"
                 R"(   {"type": "mesh", "mesh": "tri", "material": "blue", "transform": [{"translate": [2, 0, 0]}]}],)"
                 R"( "nodes": [{"transform": [{"translate": [0, 3, 0]}],)"
                 R"(   "shapes": [{"type": "mesh", "mesh": "tri"}]}])"),
      "x.json");
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].name, "tri");
  EXPECT_EQ(scene.meshes[0].triangles.size(), 1u);
  ASSERT_EQ(scene.shapes.size(), 3u);
  for (const Shape& shape : scene.shapes) {
    EXPECT_EQ(shape.type, ShapeType::mesh);
    EXPECT_EQ(shape.mesh, 0);
  }
  EXPECT_EQ(scene.shapes[0].material, 0);
  EXPECT_EQ(scene.shapes[1].material, 1);
  EXPECT_EQ(scene.materials[size_t(scene.shapes[2].material)].name, "default");
  expect_vec3(to_world(scene.shapes[1], {0, 0, 0}), {2, 0, 0});
  expect_vec3(to_world(scene.shapes[2], {0, 0, 0}), {0, 3, 0});
}

TEST(JsonSceneMeshes, InlineNormalsAreNormalizedAndUvsRead) {
  const std::string mesh = R"("vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]],)"
                           R"( "normals": [[0, 0, 2], [3, 0, 4], [0, 0.5, 0]],)"
                           R"( "uvs": [[0, 0], [1, 0.25], [-0.5, 2]])";
  Scene scene = scene_with_shapes(R"([{"type": "mesh", )" + mesh + "}]",
                                  R"(, "meshes": {"named": {)" + mesh + "}}");
  ASSERT_EQ(scene.meshes.size(), 2u) << "the named mesh (unused) and the shape's";
  for (const Mesh& m : scene.meshes) {
    SCOPED_TRACE(m.name);
    ASSERT_EQ(m.normals.size(), 3u);
    expect_vec3(m.normals[0], {0, 0, 1});
    expect_vec3(m.normals[1], {0.6f, 0, 0.8f});
    expect_vec3(m.normals[2], {0, 1, 0});
    ASSERT_EQ(m.uvs.size(), 3u);
    EXPECT_EQ(m.uvs[0], glm::vec2(0, 0));
    EXPECT_EQ(m.uvs[1], glm::vec2(1, 0.25f));
    EXPECT_EQ(m.uvs[2], glm::vec2(-0.5f, 2));
  }
  EXPECT_EQ(scene.meshes[0].name, "named");
  EXPECT_EQ(scene.shapes[0].mesh, 1);

  scene = scene_with_shapes(
      R"([{"type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]]}])");
  EXPECT_TRUE(scene.meshes[0].normals.empty());
  EXPECT_TRUE(scene.meshes[0].uvs.empty());
}

/// A fresh directory for scene and mesh files, removed afterwards.
class JsonSceneMeshFiles : public testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::path(testing::TempDir()) /
           ("vkray_json_scene_test_" +
            std::string(testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "models");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }
  fs::path dir_;
};

TEST_F(JsonSceneMeshFiles, MaterialsAndSharing) {
  write("models/two.mtl", "newmtl red\nKd 1 0 0\nnewmtl green\nKd 0 1 0\n");
  write("models/two.obj", "mtllib two.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                          "usemtl red\nf 1 2 3\nusemtl green\nf 2 4 3\n");
  fs::path path = write(
      "scene.json",
      scene_text(R"(, "materials": {"green": {"diffuse": [0, 0, 1]}, "mine": {}},)"
                 R"( "meshes": {"two": {"file": "models/two.obj"}},)"
                 R"( "shapes": [{"type": "mesh", "file": "models/two.obj"},)"
                 R"(   {"type": "mesh", "mesh": "two", "material": "mine",)"
                 R"(    "transform": [{"translate": [0, 2, 0]}]}])"));
  Scene scene = load_json_scene(path);
  ASSERT_EQ(scene.meshes.size(), 2u) << "one mesh per usemtl group, the file loaded once";
  ASSERT_EQ(scene.shapes.size(), 4u) << "each shape draws both groups";
  auto material = [&](std::size_t shape) {
    return scene.materials[size_t(scene.shapes[shape].material)];
  };
  // without a "material": each group's MTL material, named FILE:NAME so that
  // it never takes the place of a scene material of the same name
  EXPECT_EQ(material(0).name, "two.obj:red");
  expect_vec3(material(0).diffuse, {1, 0, 0});
  EXPECT_EQ(material(1).name, "two.obj:green");
  expect_vec3(material(1).diffuse, {0, 1, 0});
  // with one: every group
  EXPECT_EQ(material(2).name, "mine");
  EXPECT_EQ(material(3).name, "mine");
  std::set<int32_t> meshes;
  for (const Shape& shape : scene.shapes)
    meshes.insert(shape.mesh);
  EXPECT_EQ(meshes, (std::set<int32_t>{0, 1}));
  expect_vec3(to_world(scene.shapes[3], {0, 0, 0}), {0, 2, 0});
}

TEST_F(JsonSceneMeshFiles, MissingFileNamesThePathBesideTheScene) {
  fs::path path = write("scene.json",
                        scene_text(R"(, "shapes": [{"type": "mesh", "file": "models/none.obj"}])"));
  try {
    load_json_scene(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": shapes[0].file: mesh file " + (dir_ / "models/none.obj").string() +
                  " does not exist");
  }
}

} // namespace
} // namespace vkray
