// json_shapes_test.cpp — the shapes of a JSON scene (host/io/json_shapes.cpp):
// inline meshes, each analytic shape's parameters and their defaults.
// Transforms, node trees and mesh files are in json_geometry_test.cpp.
#include "io/json_test_util.h"

namespace vkray {
namespace {

using namespace test_json;

// ---- Shapes ------------------------------------------------------------------------

TEST(JsonSceneDefaults, ShapesAndMeshes) {
  Scene scene = parse_json_scene(
      scene_text(
          R"(, "shapes": [)"
          R"({"type": "quad", "corner": [0, 0, 0], "edge_u": [2, 0, 0], "edge_v": [0, 3, 0]},)"
          R"({"type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]], "indices": [[0, 1, 2]]},)"
          R"({"type": "box", "min": [-1, -2, -3], "max": [1, 2, 3]},)"
          R"({"type": "mesh", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]],)"
          R"( "indices": [[0, 1, 2], [2, 1, 3]]}])"),
      "x.json");
  ASSERT_EQ(scene.shapes.size(), 4u);
  EXPECT_EQ(scene.shapes[0].type, ShapeType::quad);
  expect_vec3(scene.shapes[0].edge_v, {0, 3, 0});
  EXPECT_EQ(scene.shapes[0].mesh, invalid_id);
  EXPECT_EQ(scene.shapes[1].mesh, 0);
  expect_vec3(scene.shapes[2].min, {-1, -2, -3});
  expect_vec3(scene.shapes[2].max, {1, 2, 3});
  EXPECT_EQ(scene.shapes[3].mesh, 1);
  ASSERT_EQ(scene.meshes.size(), 2u);
  EXPECT_EQ(scene.meshes[1].triangles[1], glm::uvec3(2, 1, 3));
  EXPECT_EQ(scene.materials.size(), 1u);
}

TEST(JsonSceneDefaults, SphereWithoutCenterIsAtTheOrigin) {
  Scene scene = scene_with_shapes(R"([{"type": "sphere", "radius": 2}])");
  ASSERT_EQ(scene.shapes.size(), 1u);
  EXPECT_EQ(scene.shapes[0].type, ShapeType::sphere);
  expect_vec3(scene.shapes[0].center, {0, 0, 0});
  EXPECT_FLOAT_EQ(scene.shapes[0].radius, 2);
  EXPECT_EQ(scene.shapes[0].transform, glm::mat4(1)) << "no transform: the identity";
}

TEST(JsonSceneDefaults, NewShapeTypesParameters) {
  Scene scene = scene_with_shapes(
      R"([{"type": "disk", "radius": 2},)"
      R"( {"type": "disk", "radius": 2, "inner_radius": 0.5},)"
      R"( {"type": "cylinder", "radius": 0.5, "height": 3},)"
      R"( {"type": "cylinder", "radius": 0.5, "height": 3, "capped": false},)"
      R"( {"type": "cone", "radius": 1.5, "height": 2},)"
      R"( {"type": "cone", "radius": 1.5, "height": 2, "top_radius": 0.75, "capped": false},)"
      R"( {"type": "torus", "major_radius": 3, "minor_radius": 0.5}])");
  ASSERT_EQ(scene.shapes.size(), 7u);
  const std::vector<Shape>& s = scene.shapes;
  EXPECT_EQ(s[0].type, ShapeType::disk);
  EXPECT_FLOAT_EQ(s[0].radius, 2);
  EXPECT_FLOAT_EQ(s[0].inner_radius, 0) << "default: a full disk";
  EXPECT_FLOAT_EQ(s[1].inner_radius, 0.5f);

  EXPECT_EQ(s[2].type, ShapeType::cylinder);
  EXPECT_FLOAT_EQ(s[2].radius, 0.5f);
  EXPECT_FLOAT_EQ(s[2].height, 3);
  EXPECT_TRUE(s[2].capped) << "default: capped";
  EXPECT_FALSE(s[3].capped);

  EXPECT_EQ(s[4].type, ShapeType::cone);
  EXPECT_FLOAT_EQ(s[4].radius, 1.5f);
  EXPECT_FLOAT_EQ(s[4].height, 2);
  EXPECT_FLOAT_EQ(s[4].top_radius, 0) << "default: a pointed cone";
  EXPECT_TRUE(s[4].capped);
  EXPECT_FLOAT_EQ(s[5].top_radius, 0.75f);
  EXPECT_FALSE(s[5].capped);

  EXPECT_EQ(s[6].type, ShapeType::torus);
  EXPECT_FLOAT_EQ(s[6].major_radius, 3);
  EXPECT_FLOAT_EQ(s[6].minor_radius, 0.5f);
  for (const Shape& shape : s) {
    EXPECT_EQ(shape.mesh, invalid_id);
    EXPECT_EQ(shape.material, 0) << "the built-in default";
  }
  EXPECT_EQ(scene.materials.size(), 1u);
}

TEST(JsonSceneDefaults, PlanePointAndNormal) {
  Scene scene = scene_with_shapes(
      R"([{"type": "plane", "point": [1, 2, 3], "normal": [0, 0, -2]},)"
      R"( {"type": "plane", "normal": [0, 1, 0], "transform": [{"translate": [0, -1, 0]}]}])");
  ASSERT_EQ(scene.shapes.size(), 2u);
  const std::vector<Shape>& s = scene.shapes;
  EXPECT_EQ(s[0].type, ShapeType::plane);
  expect_vec3(s[0].point, {1, 2, 3});
  expect_vec3(s[0].normal, {0, 0, -2}); // kept as written; compile_scene normalizes it
  expect_vec3(s[1].point, {0, 0, 0});   // default: through the origin
  EXPECT_EQ(s[1].transform[3], glm::vec4(0, -1, 0, 1));
  EXPECT_EQ(s[1].material, 0) << "the built-in default";
}

TEST(JsonSceneErrors, PlaneNormalAndEmission) {
  auto shapes = [](const std::string& list, const std::string& materials = "") {
    return parse_error(scene_text(materials + R"(, "shapes": )" + list));
  };
  EXPECT_EQ(shapes(R"([{"type": "sphere", "radius": 1}, {"type": "plane", "normal": [0, 0, 0]}])"),
            "x.json: shapes[1].normal: must be nonzero (the plane would face no way)");
  EXPECT_EQ(shapes(R"([{"type": "plane", "point": [0, 0, 0]}])"), "x.json: shapes[0].normal: missing required field");
  EXPECT_EQ(shapes(R"([{"type": "plane", "normal": [0, 1, 0], "radius": 1}])"),
            "x.json: shapes[0].radius: unknown key (expected one of: type, material, transform, transform_end, "
            "velocity, keyframes, point, normal)");
  const std::string lamp = R"(, "materials": {"lamp": {"emission": [1, 0, 0]}, "grey": {"diffuse": [0.5, 0.5, 0.5]}})";
  EXPECT_EQ(shapes(R"([{"type": "plane", "normal": [0, 1, 0], "material": "lamp"}])", lamp),
            R"(x.json: shapes[0].material: material "lamp" has an emission, and a plane cannot emit (it is )"
            "infinite: it has no area to sample); use a quad or a disk");
  EXPECT_EQ(shapes(R"([{"type": "plane", "normal": [0, 1, 0], "material": "grey"},)"
                   R"( {"type": "quad", "corner": [0, 0, 0], "edge_u": [1, 0, 0], "edge_v": [0, 0, 1], "material": "lamp"}])",
                   lamp),
            "")
      << "a quad may emit";
}

} // namespace
} // namespace vkray
