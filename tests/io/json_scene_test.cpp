// json_scene_test.cpp — the native JSON scene format v1: the shipped scenes
// load, every field's default, and every file in scenes/bad/ fails with the
// message it is meant to give.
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

// ---- Defaults --------------------------------------------------------------------

TEST(JsonSceneDefaults, MinimalScene) {
  Scene scene = parse_json_scene(scene_text(), "x.json");
  const Camera camera;
  const RenderSettings settings;
  expect_vec3(scene.camera.position, {0, 0, 0});
  expect_vec3(scene.camera.forward, {0, 0, -1});
  expect_vec3(scene.camera.up, {0, 1, 0});
  EXPECT_EQ(scene.camera.model, CameraModel::fov);
  EXPECT_FLOAT_EQ(scene.camera.fov_y_degrees, 45);
  EXPECT_EQ(scene.background.type, BackgroundType::constant);
  expect_vec3(scene.background.color, {0, 0, 0});
  expect_vec3(scene.ambient_light, {1, 1, 1});
  EXPECT_TRUE(scene.materials.empty());
  EXPECT_TRUE(scene.lights.empty());
  EXPECT_TRUE(scene.shapes.empty());
  EXPECT_TRUE(scene.meshes.empty());
  EXPECT_EQ(scene.settings.width, settings.width);
  EXPECT_EQ(scene.settings.height, settings.height);
  EXPECT_EQ(scene.settings.spp, settings.spp);
  EXPECT_EQ(scene.settings.max_depth, settings.max_depth);
  EXPECT_EQ(scene.settings.integrator, settings.integrator);
  EXPECT_EQ(scene.settings.seed, settings.seed);
  EXPECT_FLOAT_EQ(scene.settings.shadow_epsilon, settings.shadow_epsilon);
  EXPECT_FLOAT_EQ(scene.camera.focal_length_mm, camera.focal_length_mm);
}

TEST(JsonSceneDefaults, CameraDirectionIsNormalized) {
  Scene scene = parse_json_scene(
      scene_text("", R"({"position": [1, 2, 3], "direction": [0, 0, -4], "up": [0, 2, 0]})"),
      "x.json");
  expect_vec3(scene.camera.position, {1, 2, 3});
  expect_vec3(scene.camera.forward, {0, 0, -1});
  expect_vec3(scene.camera.up, {0, 1, 0});
}

TEST(JsonSceneDefaults, FocalLength) {
  Scene scene = parse_json_scene(
      scene_text("", R"({"position": [0, 0, 0], "look_at": [0, 0, -1], "focal_length_mm": 35})"),
      "x.json");
  EXPECT_EQ(scene.camera.model, CameraModel::focal_length);
  EXPECT_FLOAT_EQ(scene.camera.focal_length_mm, 35);
  EXPECT_FLOAT_EQ(scene.camera.sensor_width_mm, 36);
  EXPECT_EQ(scene.camera.sensor_fit, SensorFit::automatic);
  for (auto [name, fit] : {std::pair{"horizontal", SensorFit::horizontal},
                           std::pair{"vertical", SensorFit::vertical}}) {
    std::string camera = R"({"position": [0, 0, 0], "look_at": [0, 0, -1], "focal_length_mm": 35,)"
                         R"( "sensor_width_mm": 24, "sensor_fit": ")" +
                         std::string(name) + "\"}";
    Scene s = parse_json_scene(scene_text("", camera), "x.json");
    EXPECT_EQ(s.camera.sensor_fit, fit);
    EXPECT_FLOAT_EQ(s.camera.sensor_width_mm, 24);
  }
}

TEST(JsonSceneDefaults, ResolutionThenRenderOverrides) {
  std::string camera =
      R"({"position": [0, 0, 0], "look_at": [0, 0, -1], "resolution": [640, 480]})";
  Scene scene = parse_json_scene(scene_text("", camera), "x.json");
  EXPECT_EQ(scene.settings.width, 640u);
  EXPECT_EQ(scene.settings.height, 480u);
  scene = parse_json_scene(scene_text(R"(, "render": {"height": 100})", camera), "x.json");
  EXPECT_EQ(scene.settings.width, 640u);
  EXPECT_EQ(scene.settings.height, 100u);
}

TEST(JsonSceneDefaults, RenderAovs) {
  Scene scene = parse_json_scene(scene_text(), "x.json");
  EXPECT_TRUE(scene.settings.aovs.empty()) << "no AOVs unless asked for";
  scene = parse_json_scene(scene_text(R"(, "render": {"aovs": ["depth", "albedo"]})"), "x.json");
  EXPECT_EQ(scene.settings.aovs, (std::vector<Aov>{Aov::depth, Aov::albedo})) << "in the order given";
  scene = parse_json_scene(scene_text(R"(, "render": {"aovs": []})"), "x.json");
  EXPECT_TRUE(scene.settings.aovs.empty());
}

TEST(JsonSceneDefaults, Render) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "render": {"width": 2.0, "height": 3, "spp": 16, "max_depth": 2,)"
                 R"( "integrator": "normals", "seed": 7, "shadow_epsilon": 0.01})"),
      "x.json");
  EXPECT_EQ(scene.settings.width, 2u) << "2.0 is an integer";
  EXPECT_EQ(scene.settings.height, 3u);
  EXPECT_EQ(scene.settings.spp, 16u);
  EXPECT_EQ(scene.settings.max_depth, 2u);
  EXPECT_EQ(scene.settings.integrator, Integrator::normals);
  EXPECT_EQ(scene.settings.seed, 7u);
  EXPECT_FLOAT_EQ(scene.settings.shadow_epsilon, 0.01f);
}

TEST(JsonSceneDefaults, ToneMap) {
  Scene scene = parse_json_scene(scene_text(""), "x.json");
  EXPECT_EQ(scene.settings.tone_map.op, ToneMapOperator::clamp);
  EXPECT_EQ(scene.settings.tone_map.encoding, DisplayEncoding::srgb);
  EXPECT_EQ(scene.settings.tone_map.exposure_stops, 0.0f);
  scene = parse_json_scene(
      scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "exposure": -1.5,)"
                 R"( "key": 0.36, "burn": 5, "gamma": 1.8}})"),
      "x.json");
  const ToneMapSettings& t = scene.settings.tone_map;
  EXPECT_EQ(t.op, ToneMapOperator::reinhard);
  EXPECT_FLOAT_EQ(t.exposure_stops, -1.5f);
  EXPECT_FLOAT_EQ(t.key, 0.36f);
  EXPECT_FLOAT_EQ(t.burn_percent, 5.0f);
  EXPECT_EQ(t.encoding, DisplayEncoding::gamma);
  EXPECT_FLOAT_EQ(t.gamma, 1.8f);
  scene = parse_json_scene(scene_text(R"(, "render": {"tonemap": {"operator": "aces"}})"), "x.json");
  EXPECT_EQ(scene.settings.tone_map.op, ToneMapOperator::aces);
  EXPECT_EQ(scene.settings.tone_map.encoding, DisplayEncoding::srgb) << "no gamma: sRGB";
  EXPECT_FLOAT_EQ(scene.settings.tone_map.key, 0.18f);
}

TEST(JsonSceneDefaults, Backgrounds) {
  Scene scene = parse_json_scene(scene_text(R"(, "background": [0.1, 0.2, 0.3])"), "x.json");
  EXPECT_EQ(scene.background.type, BackgroundType::constant);
  expect_vec3(scene.background.color, {0.1f, 0.2f, 0.3f});
  scene = parse_json_scene(
      scene_text(R"(, "background": {"type": "constant", "color": [1, 2, 3]})"), "x.json");
  expect_vec3(scene.background.color, {1, 2, 3});
  scene = parse_json_scene(
      scene_text(R"(, "background": {"type": "gradient", "top": [0, 0, 1], "bottom": [1, 1, 1]})"),
      "x.json");
  EXPECT_EQ(scene.background.type, BackgroundType::gradient);
  expect_vec3(scene.background.top, {0, 0, 1});
  expect_vec3(scene.background.bottom, {1, 1, 1});
}

TEST(JsonSceneDefaults, MaterialAndLight) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "materials": {"m": {}}, "lights": [{"type": "point", "position": [1, 2, 3],)"
                 R"( "intensity": [4, 5, 6]}])"),
      "x.json");
  const Material defaults;
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].name, "m");
  expect_vec3(scene.materials[0].ambient, defaults.ambient);
  expect_vec3(scene.materials[0].diffuse, {0.8f, 0.8f, 0.8f});
  expect_vec3(scene.materials[0].specular, defaults.specular);
  EXPECT_FLOAT_EQ(scene.materials[0].shininess, 32);
  ASSERT_EQ(scene.lights.size(), 1u);
  expect_vec3(scene.lights[0].position, {1, 2, 3});
  expect_vec3(scene.lights[0].intensity, {4, 5, 6});
  expect_vec3(scene.lights[0].attenuation, {0, 0, 1});
}

TEST(JsonSceneLights, SpotAndDirectional) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "lights": [)"
                 R"({"type": "spot", "position": [0, 4, 0], "look_at": [0, 0, 0], "intensity": [8, 8, 8]},)"
                 R"({"type": "spot", "position": [1, 2, 3], "direction": [0, 0, -2], "intensity": [1, 2, 3],)"
                 R"( "inner_angle": 10, "outer_angle": 30, "falloff_exponent": 4, "attenuation": [1, 0, 0]},)"
                 R"({"type": "spot", "position": [0, 0, 0], "direction": [1, 0, 0], "intensity": [1, 1, 1],)"
                 R"( "outer_angle": 15},)"
                 R"({"type": "directional", "direction": [0, -3, 4], "irradiance": [2, 3, 4]}])"),
      "x.json");
  ASSERT_EQ(scene.lights.size(), 4u);
  const Light& a = scene.lights[0];
  EXPECT_EQ(a.type, LightType::spot);
  expect_vec3(a.position, {0, 4, 0});
  expect_vec3(a.direction, {0, -1, 0});
  expect_vec3(a.intensity, {8, 8, 8});
  expect_vec3(a.attenuation, {0, 0, 1});
  EXPECT_FLOAT_EQ(a.cos_inner, std::cos(glm::radians(22.5f))) << "default inner_angle 22.5";
  EXPECT_FLOAT_EQ(a.cos_outer, std::cos(glm::radians(45.0f))) << "default outer_angle 45";
  EXPECT_FLOAT_EQ(a.spot_exponent, 2) << "default: glTF's";
  const Light& b = scene.lights[1];
  expect_vec3(b.direction, {0, 0, -1});
  EXPECT_FLOAT_EQ(b.cos_inner, std::cos(glm::radians(10.0f)));
  EXPECT_FLOAT_EQ(b.cos_outer, std::cos(glm::radians(30.0f)));
  EXPECT_FLOAT_EQ(b.spot_exponent, 4);
  expect_vec3(b.attenuation, {1, 0, 0});
  EXPECT_FLOAT_EQ(scene.lights[2].cos_inner, std::cos(glm::radians(15.0f)))
      << "the default inner angle is clamped to a smaller outer one";
  const Light& d = scene.lights[3];
  EXPECT_EQ(d.type, LightType::directional);
  expect_vec3(d.direction, {0, -0.6f, 0.8f});
  expect_vec3(d.intensity, {2, 3, 4}); // the irradiance
}

TEST(JsonSceneDefaults, DefaultMaterialAddedOnceWhenUsed) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "materials": {"red": {"diffuse": [1, 0, 0]}}, "shapes": [)"
                 R"({"type": "sphere", "center": [0, 0, 0], "radius": 1},)"
                 R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "red"},)"
                 R"({"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "default"}])"),
      "x.json");
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.materials[1].name, "default");
  expect_vec3(scene.materials[1].diffuse, Material{}.diffuse);
  EXPECT_EQ(scene.shapes[0].material, 1);
  EXPECT_EQ(scene.shapes[1].material, 0);
  EXPECT_EQ(scene.shapes[2].material, 1);
}

TEST(JsonSceneDefaults, UserDefinedDefaultMaterialIsUsed) {
  Scene scene = parse_json_scene(
      scene_text(R"(, "materials": {"a": {}, "default": {"diffuse": [0, 1, 0]}}, "shapes": [)"
                 R"({"type": "box", "min": [0, 0, 0], "max": [1, 1, 1]}])"),
      "x.json");
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_EQ(scene.shapes[0].material, 1);
}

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

TEST(JsonSceneDefaults, SchemaKeyIsAccepted) {
  EXPECT_EQ(parse_error(R"({"$schema": "schema.json", )" + scene_text().substr(1)), "");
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

// ---- Errors not covered by scenes/bad/ ----------------------------------------------

TEST(JsonSceneErrors, Inline) {
  const std::string camera_up =
      R"({"position": [0, 0, 0], "direction": [0, 1, 0], "up": [0, -3, 0]})";
  const std::map<std::string, std::string> cases = {
      {"[]", "x.json: (root): expected an object, got an empty array"},
      {"", "x.json:1:1: malformed JSON: "},
      {R"({"format": "vkray-scene", "version": 1})", "x.json: camera: missing required field"},
      {R"({"format": "vkray-scene", "version": "1"})",
       R"(x.json: version: expected an integer, got string "1")"},
      {scene_text("", R"({"position": [0, 0, 0]})"),
       "x.json: camera: missing look_at or direction"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 0]})"),
       "x.json: camera.direction: must be nonzero"},
      {scene_text("", camera_up), "x.json: camera.up: must not be parallel to the view direction"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "sensor_fit": "auto"})"),
       "x.json: camera.sensor_fit: only allowed together with focal_length_mm"},
      {scene_text(
           "",
           R"({"position": [0, 0, 0], "direction": [0, 0, 1], "focal_length_mm": 50, "sensor_fit": "fill"})"),
       R"(x.json: camera.sensor_fit: unknown value "fill" (expected one of: auto, horizontal, vertical))"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "resolution": [640]})"),
       "x.json: camera.resolution: expected an array of 2 integers (width, height), got an array "
       "of 1 element"},
      {scene_text(R"(, "background": "white")"),
       R"(x.json: background: expected an array of 3 numbers or an object, got string "white")"},
      {scene_text(R"(, "background": {"type": "gradient", "top": [1, 1, 1], "color": [0, 0, 0]})"),
       "x.json: background.color: unknown key (expected one of: type, top, bottom)"},
      {scene_text(R"(, "materials": {"a b": {"shininess": -1}})"),
       R"(x.json: materials["a b"].shininess: must be >= 0, got -1)"},
      {scene_text(R"(, "materials": [])"),
       "x.json: materials: expected an object, got an empty array"},
      {scene_text(R"(, "lights": [{"type": "laser"}])"),
       R"(x.json: lights[0].type: unknown value "laser" (expected one of: point, sphere, spot, directional, square, rectangle, disk))"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "intensity": [1, 1, 1]}])"),
       "x.json: lights[0]: missing look_at or direction (give exactly one)"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "look_at": [0, 1, 0], "intensity": [1, 1, 1]}])"),
       "x.json: lights[0].look_at: must differ from position"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "outer_angle": 0}])"),
       "x.json: lights[0].outer_angle: must be in (0, 90] degrees, got 0"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "inner_angle": -5}])"),
       "x.json: lights[0].inner_angle: must be in [0, 90] degrees, got -5"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "falloff_exponent": -1}])"),
       "x.json: lights[0].falloff_exponent: must be >= 0, got -1"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "radius": 1}])"),
       "x.json: lights[0].radius: unknown key (expected one of: type, position, direction, look_at, "
       "intensity, attenuation, inner_angle, outer_angle, falloff_exponent)"},
      {scene_text(R"(, "lights": [{"type": "directional", "direction": [0, 0, 0], "irradiance": [1, 1, 1]}])"),
       "x.json: lights[0].direction: must be a nonzero vector"},
      {scene_text(R"(, "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": [1, 1, 1]}])"),
       "x.json: lights[0].intensity: unknown key (expected one of: type, direction, irradiance)"},
      {scene_text(
           R"(, "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}])"),
       R"(x.json: shapes[0].material: unknown material "m" (no materials are defined))"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "center": [0, 0, 1e39], "radius": 1}])"),
       "x.json: shapes[0].center[2]: number too large for single precision, got 1e+39"},
      {scene_text(R"(, "shapes": [{"center": [0, 0, 0]}])"),
       "x.json: shapes[0].type: missing required field"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": -0.3}])"),
       "x.json: shapes[0].radius: must be > 0, got -0.3"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [], "indices": []}])"),
       "x.json: shapes[0].vertices: must contain at least one vertex"},
      {scene_text(R"(, "render": {"seed": 4294967296})"),
       "x.json: render.seed: must be <= 4294967295, got 4294967296"},
      {scene_text(R"(, "render": {"shadow_epsilon": -1})"),
       "x.json: render.shadow_epsilon: must be >= 0, got -1"},
      {scene_text(R"(, "render": {"max_depth": 0})"),
       "x.json: render.max_depth: must be >= 1, got 0"},
      {scene_text(R"(, "render": {"spp": true})"),
       "x.json: render.spp: expected an integer, got boolean true"},
      {scene_text(R"(, "render": {"aovs": ["albedo", "position"]})"),
       R"(x.json: render.aovs[1]: unknown value "position" (expected one of: albedo, normal, depth))"},
      {scene_text(R"(, "render": {"aovs": ["normal", "normal"]})"),
       R"(x.json: render.aovs[1]: "normal" is listed twice)"},
      {scene_text(R"(, "render": {"aovs": "albedo"})"),
       R"(x.json: render.aovs: expected an array, got string "albedo")"},
      {scene_text(R"(, "render": {"aov": ["albedo"]})"),
       "x.json: render.aov: unknown key (expected one of: width, height, spp, max_depth, integrator, "
       "seed, shadow_epsilon, aa, filter, filter_radius, gaussian_sigma, soft_shadows, glossy_samples, "
       "shutter, motion_blur, rr_depth, clamp, aovs, tonemap, nee, mis, rr)"},
      {scene_text(R"(, "render": {"tonemap": "reinhard"})"),
       R"(x.json: render.tonemap: expected an object, got string "reinhard")"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "filmic"}})"),
       R"(x.json: render.tonemap.operator: unknown value "filmic" (expected one of: clamp, reinhard, aces))"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "white": 2}})"),
       "x.json: render.tonemap.white: unknown key (expected one of: operator, exposure, key, burn, gamma)"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "key": 0}})"),
       "x.json: render.tonemap.key: must be > 0, got 0"},
      {scene_text(R"(, "render": {"nee": 0})"), "x.json: render.nee: expected true or false, got number 0"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "burn": 150}})"),
       "x.json: render.tonemap.burn: must be in [0, 100], got 150"},
      {scene_text(R"(, "render": {"tonemap": {"gamma": -2.2}})"),
       "x.json: render.tonemap.gamma: must be > 0, got -2.2"},
      {scene_text(R"(, "render": {"tonemap": {"exposure": "1"}})"),
       R"(x.json: render.tonemap.exposure: expected a number, got string "1")"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "aces", "key": 0.3}})"),
       R"(x.json: render.tonemap.key: applies to operator "reinhard" only, not "aces")"},
      {scene_text(R"(, "render": {"tonemap": {"burn": 10}})"),
       R"(x.json: render.tonemap.burn: applies to operator "reinhard" only, not "clamp")"},
      {scene_text(
           R"(, "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}, [1, {"a": 1, "a": 2}]])"),
       "x.json: shapes[1][1].a: duplicate key"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": [{"scale": [1, 0, 1]}]}])"),
       "x.json: shapes[0].transform[0].scale: scale factors must be nonzero"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": [{"quaternion": [0, 0, 0, 0]}]}])"),
       "x.json: shapes[0].transform[0].quaternion: must be nonzero"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": {"scale": 2}}])"),
       "x.json: shapes[0].transform: expected an array"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": [{"rotate": {"axis": [0, 1, 0]}}]}])"),
       "x.json: shapes[0].transform[0].rotate.degrees: missing required field"},
      {scene_text(R"(, "nodes": [{"transform": [{"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]}]}])"),
       "x.json: nodes[0].transform[0].matrix: expected an array of 4 rows, got an array of 3 elements"},
      {scene_text(R"(, "nodes": [{"name": 3}])"), "x.json: nodes[0].name: expected a string"},
      {scene_text(R"(, "nodes": {})"), "x.json: nodes: expected an array"},
      {scene_text(R"(, "meshes": {"m": {"file": "m.obj", "vertices": []}})"),
       "x.json: meshes.m.vertices: unknown key (expected one of: file)"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "mesh": "m", "vertices": []}])"),
       "x.json: shapes[0].vertices: unknown key (expected one of: type, material, transform, transform_end, velocity, mesh)"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "normals": [[0, 0, 0]]}])"),
       "x.json: shapes[0].normals[0]: a normal must be nonzero"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "uvs": [[0, 0, 0]]}])"),
       "x.json: shapes[0].uvs[0]: expected an array of 2 numbers [u, v], got an array of 3 elements"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": [[1, 0.5]]}])"),
       "x.json: shapes[0].colors[0]: expected an array of 3 or 4 numbers [r, g, b] or [r, g, b, a], got an array of 2 elements"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": [[1, -0.5, 0]]}])"),
       "x.json: shapes[0].colors[0][1]: must be >= 0, got -0.5"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": [[1, 1, 1, 2]]}])"),
       "x.json: shapes[0].colors[0][3]: alpha must be <= 1, got 2"},
      {scene_text(R"(, "meshes": {"m": {"vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": {}}})"),
       "x.json: meshes.m.colors: expected an array"},
      {scene_text(R"(, "shapes": [{"type": "cone", "radius": 1, "height": 1, "inner_radius": 0.5}])"),
       "x.json: shapes[0].inner_radius: unknown key (expected one of: type, material, transform, transform_end, velocity, radius, height, top_radius, capped)"},
      {"{\n  \"a\": [1,\n        2,,\n]}",
       "x.json:3:11: malformed JSON: syntax error while parsing value"},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    std::string message = parse_error(text);
    EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

TEST(JsonSceneErrors, MissingFile) {
  fs::path path = source_dir / "scenes/no-such-scene.json";
  try {
    load_json_scene(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(path.string() + ": cannot open file", 0), 0u)
        << error.what();
  }
}

TEST(JsonSceneErrors, LoadSceneDispatchesOnExtension) {
  try {
    load_scene("scene.xyz");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "scene.xyz: unsupported scene format '.xyz' (supported: .json, .gltf, .glb, .lua (CS488), .xml (CENG795))");
  }
  EXPECT_THROW(load_scene("scene"), InputError);

  fs::path path = fs::path(testing::TempDir()) / "vkray_json_scene_test_upper.JSON";
  {
    std::ofstream out(path);
    out << scene_text();
  }
  EXPECT_NO_THROW(load_scene(path)) << "the extension is case-insensitive";
  fs::remove(path);
}

// ---- scenes/bad/ -------------------------------------------------------------------

/// Each bad scene and the part of its message after "FILE" that names the
/// JSON path (or line:column) and the problem.
const std::map<std::string, std::string> bad_scenes = {
    {"attenuation-all-zero.json", ": lights[0].attenuation: must not be all zero"},
    {"directional-with-attenuation.json",
     ": lights[1].attenuation: unknown key (expected one of: type, direction, irradiance)"},
    {"spot-inner-above-outer.json",
     ": lights[0].inner_angle: must not be more than outer_angle (30 degrees), got 40"},
    {"spot-outer-angle-too-wide.json", ": lights[0].outer_angle: must be in (0, 90] degrees, got 120"},
    {"bad-format.json", R"(: format: expected "vkray-scene", got string "vkray")"},
    {"bad-version.json", ": version: unsupported version 2 (this vkray reads version 1)"},
    {"box-min-not-below-max.json",
     ": shapes[2].max: must exceed min on every axis (y: min 0, max 0)"},
    {"capped-not-boolean.json",
     R"(: shapes[1].capped: expected true or false, got string "false")"},
    {"cone-negative-top-radius.json", ": shapes[1].top_radius: must be >= 0, got -0.2"},
    {"cylinder-zero-height.json", ": shapes[1].height: must be > 0, got 0"},
    {"degenerate-quad.json", ": shapes[0].edge_v: must be nonzero and not parallel to edge_u"},
    {"disk-inner-radius-too-large.json",
     ": shapes[1].inner_radius: must be in [0, radius), got 0.6"},
    {"duplicate-key.json", ": materials.red: duplicate key"},
    {"empty-mesh.json", ": shapes[2].indices: must contain at least one triangle"},
    {"fov-and-focal-length.json", ": camera: give either fov or focal_length_mm, not both"},
    {"fov-out-of-range.json", ": camera.fov: must be in (0, 180) degrees, got 180"},
    {"fractional-spp.json", ": render.spp: must be an integer, got 1.5"},
    {"look-at-and-direction.json", ": camera: give either look_at or direction, not both"},
    {"look-at-equals-position.json", ": camera.look_at: must differ from camera.position"},
    {"malformed-json.json", ":4:10: malformed JSON: syntax error while parsing object"},
    {"matrix-bad-last-row.json",
     ": shapes[1].transform[0].matrix[3]: the last row of an affine matrix is [0, 0, 0, 1]"},
    {"mesh-index-out-of-range.json",
     ": shapes[2].indices[1][2]: vertex index 3 out of range (the mesh has 3 vertices"},
    {"mesh-indices-wrong-length.json",
     ": shapes[2].indices[1]: expected an array of 3 vertex indices, got an array of 2 elements"},
    {"mesh-negative-index.json", ": shapes[2].indices[0][1]: must be >= 0, got -1"},
    {"mesh-colors-count.json", ": shapes[1].colors: must have one entry per vertex (3), got 2"},
    {"mesh-color-not-rgb.json",
     R"(: shapes[1].colors[2]: expected an array of 3 or 4 numbers [r, g, b] or [r, g, b, a], got string "blue")"},
    {"mesh-normals-count.json", ": shapes[1].normals: must have one entry per vertex (3), got 2"},
    {"missing-format.json", ": format: missing required field"},
    {"missing-mesh-file.json", ": shapes[1].file: mesh file "},
    {"missing-required-field.json", ": camera.position: missing required field"},
    {"mistyped-field.json", R"(: shapes[1].radius: expected a number, got string "0.5")"},
    {"nan-string.json", R"(: camera.fov: expected a number, got string "NaN")"},
    {"negative-color.json", ": materials.red.diffuse[0]: must be >= 0, got -0.5"},
    {"negative-light-intensity.json", ": lights[0].intensity[1]: must be >= 0, got -5"},
    {"negative-radius.json", ": shapes[2].radius: must be > 0, got -1"},
    {"node-unknown-key.json",
     ": nodes[0].children[0].shape: unknown key (expected one of: name, transform, transform_end, "
     "shapes, children)"},
    {"number-overflow.json", ":5:66: malformed JSON: number overflow parsing '1e999'"},
    {"rotate-zero-axis.json", ": shapes[1].transform[0].rotate.axis: must be nonzero"},
    {"singular-transform.json", ": shapes[1].transform: the transform is singular (determinant 0)"},
    {"torus-minor-not-below-major.json",
     ": shapes[1].minor_radius: must be less than major_radius (0.5)"},
    {"transform-operation-two-keys.json",
     ": shapes[1].transform[0]: an operation has exactly one key: translate, scale, rotate, quaternion or matrix"},
    {"transform-end-singular.json",
     ": shapes[1].transform_end: the transform is singular (determinant 0)"},
    {"unknown-integrator.json",
     R"(: render.integrator: unknown integrator "photon-mapping" (expected one of: whitted, path, normals, heatmap, bounds))"},
    {"unknown-key-nested.json",
     ": shapes[1].radiuss: unknown key (expected one of: type, material, transform, transform_end, "
     "velocity, center, radius)"},
    {"unknown-key-top-level.json", ": lightz: unknown key (expected one of: $schema, format,"},
    {"unknown-material-key.json",
     ": materials.red.kd: unknown key (expected one of: type, ambient, diffuse, specular, shininess, "
     "reflectivity, transparency, ior, absorption, fresnel, eta, k, glossiness, roughness, "
     "diffuse_texture, specular_texture, emission_texture, normal_map, bump_map, bump_scale, "
     "emission, bsdf, metallic, sigma)"},
    {"unknown-material.json",
     R"(: shapes[1].material: unknown material "bleu" (defined: red, blue))"},
    {"unknown-named-mesh.json",
     R"(: shapes[1].mesh: unknown mesh "tri" (defined: triangle))"},
    {"unknown-shape-type.json",
     R"(: shapes[1].type: unknown value "teapot" (expected one of: sphere, box, quad, disk, cylinder, cone, torus, mesh))"},
    {"unknown-transform-operation.json",
     ": shapes[1].transform[0].shear: unknown key (expected one of: translate, scale, rotate, quaternion, matrix)"},
    {"up-parallel-to-view.json",
     ": camera.up: the default [0, 1, 0] is parallel to the view direction"},
    {"velocity-wrong-length.json",
     ": shapes[1].velocity: expected an array of 3 numbers, got an array of 2 elements"},
    {"wrong-vector-length.json",
     ": camera.position: expected an array of 3 numbers, got an array of 2 elements"},
    {"zero-radius.json", ": shapes[1].radius: must be > 0, got 0"},
    {"zero-width.json", ": render.width: must be >= 1, got 0"},
    {"missing-texture-file.json",
     ": textures.wood.file: image file "},
    {"noise-zero-octaves.json",
     ": textures.clouds.octaves: must be >= 1, got 0"},
    {"texture-unknown-wrap.json",
     R"(: textures.wood.wrap: unknown value "tile" (expected one of: repeat, clamp, mirror))"},
    {"unknown-background-texture.json",
     R"(: background.texture: unknown texture "skye" (defined: sky))"},
    {"unknown-texture-type.json",
     R"(: textures.wood.type: unknown value "marble" (expected one of: image, checker, noise))"},
    {"unknown-texture.json",
     R"(: materials.red.diffuse_texture: unknown texture "wod" (defined: wood))"},
};

TEST(JsonSceneBad, EveryFileFailsWithItsMessage) {
  std::set<std::string> seen;
  for (const auto& entry : fs::directory_iterator(source_dir / "scenes/bad")) {
    if (entry.path().extension() != ".json") continue;
    std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    seen.insert(name);
    auto expected = bad_scenes.find(name);
    if (expected == bad_scenes.end()) {
      ADD_FAILURE() << "scenes/bad/" << name << " has no expected message in bad_scenes";
      continue;
    }
    try {
      load_scene(entry.path());
      ADD_FAILURE() << "loaded without error";
    } catch (const InputError& error) {
      std::string message = error.what();
      EXPECT_EQ(message.rfind(entry.path().string() + expected->second, 0), 0u)
          << "message:  " << message << "\nexpected: " << entry.path().string() << expected->second;
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    }
  }
  for (const auto& [name, message] : bad_scenes)
    EXPECT_TRUE(seen.count(name)) << "bad_scenes lists " << name << ", which scenes/bad/ lacks";
}

TEST(JsonSceneBad, MissingMeshFileIsLookedForBesideTheScene) {
  fs::path path = source_dir / "scenes/bad/missing-mesh-file.json";
  try {
    load_scene(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": shapes[1].file: mesh file " +
                  (path.parent_path() / "no-such-mesh.obj").string() + " does not exist");
  }
}

TEST(JsonSceneBad, ReadmeListsEveryFile) {
  std::ifstream in(source_dir / "scenes/bad/README.md");
  ASSERT_TRUE(in) << "scenes/bad/README.md is missing";
  std::stringstream readme;
  readme << in.rdbuf();
  for (const auto& [name, message] : bad_scenes)
    EXPECT_NE(readme.str().find(name), std::string::npos) << "README.md does not list " << name;
}

// ---- Integrator names ---------------------------------------------------------------

TEST(SceneNames, IntegratorRoundTrip) {
  for (Integrator integrator :
       {Integrator::whitted, Integrator::path, Integrator::normals, Integrator::heatmap,
        Integrator::bounds})
    EXPECT_EQ(integrator_from_name(integrator_name(integrator)), integrator);
  EXPECT_STREQ(integrator_name(Integrator::whitted), "whitted");
  EXPECT_STREQ(integrator_name(Integrator::normals), "normals");
  EXPECT_STREQ(integrator_name(Integrator::heatmap), "heatmap");
  EXPECT_STREQ(integrator_name(Integrator::bounds), "bounds");
  EXPECT_STREQ(integrator_name(Integrator::path), "path");
  EXPECT_EQ(integrator_from_name("photon-mapping"), std::nullopt);
  EXPECT_EQ(integrator_from_name("Whitted"), std::nullopt);
}

} // namespace
} // namespace vkray
