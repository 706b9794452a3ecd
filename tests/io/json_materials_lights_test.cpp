// json_materials_lights_test.cpp — materials and lights of a JSON scene: the
// defaults of each field, spot and directional lights, and the built-in
// "default" material that shapes without one get.
#include "io/json_test_util.h"

#include <cmath>

namespace vkray {
namespace {

using namespace test_json;

// ---- Materials and lights ----------------------------------------------------------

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

} // namespace
} // namespace vkray
