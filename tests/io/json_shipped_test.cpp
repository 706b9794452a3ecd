// json_shipped_test.cpp — the native JSON scene format v1 on the files that
// ship with vkray: every scene in scenes/ loads, two of them field by field,
// and the complete example of docs/scene-format.md.
#include "io/json_test_util.h"

#include <set>

namespace vkray {
namespace {

using namespace test_json;

// ---- Shipped scenes --------------------------------------------------------------

TEST(JsonSceneShipped, EverySceneLoads) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(source_dir / "scenes")) {
    if (entry.path().extension() != ".json" || entry.path().filename() == "schema.json") continue;
    SCOPED_TRACE(entry.path().string());
    EXPECT_NO_THROW(load_scene(entry.path()));
    ++count;
  }
  EXPECT_GE(count, 2);
}

TEST(JsonSceneShipped, Spheres) {
  Scene scene = load_json_scene(source_dir / "scenes/spheres.json");
  EXPECT_EQ(scene.settings.width, 320u);
  EXPECT_EQ(scene.settings.height, 240u);
  EXPECT_EQ(scene.settings.spp, 8u);
  EXPECT_EQ(scene.settings.integrator, Integrator::whitted);
  EXPECT_EQ(scene.camera.model, CameraModel::fov);
  EXPECT_FLOAT_EQ(scene.camera.fov_y_degrees, 40);
  EXPECT_NEAR(glm::length(scene.camera.forward), 1, 1e-6);
  EXPECT_EQ(scene.background.type, BackgroundType::gradient);
  expect_vec3(scene.background.top, {0.25f, 0.45f, 0.85f});
  ASSERT_EQ(scene.lights.size(), 2u);
  expect_vec3(scene.lights[0].intensity, {60, 58, 55});
  expect_vec3(scene.lights[0].attenuation, {0, 0, 1});

  // five named materials in file order, then the built-in default for the mesh
  ASSERT_EQ(scene.materials.size(), 6u);
  EXPECT_EQ(scene.materials[0].name, "ground");
  EXPECT_EQ(scene.materials[1].name, "red");
  EXPECT_FLOAT_EQ(scene.materials[1].shininess, 64);
  EXPECT_EQ(scene.materials[5].name, "default");

  ASSERT_EQ(scene.shapes.size(), 6u);
  std::set<ShapeType> types;
  for (const Shape& shape : scene.shapes)
    types.insert(shape.type);
  EXPECT_EQ(types.size(), 4u) << "every shape type appears";
  EXPECT_EQ(scene.shapes[0].type, ShapeType::quad);
  EXPECT_EQ(scene.shapes[1].type, ShapeType::sphere);
  EXPECT_EQ(scene.shapes[1].material, 1);
  EXPECT_FLOAT_EQ(scene.shapes[1].radius, 0.7f);
  const Shape& mesh_shape = scene.shapes[5];
  EXPECT_EQ(mesh_shape.type, ShapeType::mesh);
  EXPECT_EQ(mesh_shape.material, 5);
  ASSERT_EQ(mesh_shape.mesh, 0);
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].positions.size(), 5u);
  ASSERT_EQ(scene.meshes[0].triangles.size(), 6u);
  EXPECT_EQ(scene.meshes[0].triangles[0], glm::uvec3(0, 1, 4));
}

TEST(JsonSceneShipped, Shadows) {
  Scene scene = load_json_scene(source_dir / "scenes/shadows.json");
  EXPECT_EQ(scene.settings.width, 256u);
  EXPECT_EQ(scene.settings.height, 256u);
  EXPECT_EQ(scene.settings.spp, 4u);
  EXPECT_EQ(scene.camera.model, CameraModel::focal_length);
  EXPECT_FLOAT_EQ(scene.camera.focal_length_mm, 30);
  EXPECT_FLOAT_EQ(scene.camera.sensor_width_mm, 36);
  EXPECT_EQ(scene.camera.sensor_fit, SensorFit::automatic);
  expect_vec3(scene.camera.forward, glm::normalize(glm::vec3(0, -0.6f, -1)));
  EXPECT_EQ(scene.background.type, BackgroundType::constant);
  expect_vec3(scene.background.color, {0.08f, 0.08f, 0.1f});
  expect_vec3(scene.ambient_light, {0.2f, 0.2f, 0.2f});
  EXPECT_EQ(scene.lights.size(), 2u);
  EXPECT_EQ(scene.materials.size(), 3u) << "every shape names a material: no default added";
  EXPECT_EQ(scene.shapes.size(), 4u);
}

TEST(JsonSceneShipped, DocumentationExampleLoads) {
  std::ifstream in(source_dir / "docs/scene-format.md");
  ASSERT_TRUE(in) << "docs/scene-format.md is missing";
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::string heading = "## A complete example";
  std::size_t start = text.find("```json\n", text.find(heading));
  ASSERT_NE(text.find(heading), std::string::npos);
  ASSERT_NE(start, std::string::npos);
  start += 8;
  std::size_t end = text.find("```", start);
  ASSERT_NE(end, std::string::npos);
  Scene scene = parse_json_scene(text.substr(start, end - start), "docs/scene-format.md");
  EXPECT_EQ(scene.shapes.size(), 6u) << "4 top-level shapes and 2 in the node tree";
  EXPECT_EQ(scene.meshes.size(), 1u) << "the two pyramids share one mesh";
  EXPECT_EQ(scene.settings.width, 640u);
  EXPECT_EQ(scene.materials.back().name, "default");
}

} // namespace
} // namespace vkray
