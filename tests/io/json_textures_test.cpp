// json_textures_test.cpp — the "textures" object of a JSON scene, the
// material keys that name textures, image backgrounds, the linear default of
// normal and bump maps, and the errors that name the JSON path.
#include "io/json_test_util.h"

#include "io/json_textures.h"

namespace vkray {
namespace {

using namespace test_json;

/// Parses `extra` spliced into a minimal scene that sits in scenes/ (so that
/// "textures/tiles.png" names a shipped image).
Scene parse_in_scenes(const std::string& extra) {
  return parse_json_scene(scene_text(extra), (source_dir / "scenes" / "x.json").string());
}

std::string error_in_scenes(const std::string& extra) {
  try {
    parse_in_scenes(extra);
  } catch (const InputError& error) {
    std::string message = error.what();
    std::string prefix = (source_dir / "scenes" / "x.json").string();
    return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
  }
  return "";
}

const std::string every_kind = R"(,
  "textures": {
    "tiles": {"type": "image", "file": "textures/tiles.png", "wrap": "mirror", "filter": "nearest"},
    "raw": {"type": "image", "file": "textures/tiles.png", "srgb": false},
    "check": {"type": "checker", "scale": 4, "color_a": [1, 0, 0], "color_b": [0, 0, 1], "space": "object"},
    "cloud": {"type": "noise", "mode": "vein", "scale": 2, "octaves": 3, "vein_strength": 5}
  })";

TEST(JsonTextures, EveryKindAndItsDefaults) {
  Scene scene = parse_in_scenes(every_kind);
  ASSERT_EQ(scene.textures.size(), 4u);
  const Texture& tiles = scene.textures[0];
  EXPECT_EQ(tiles.name, "tiles");
  EXPECT_EQ(tiles.type, TextureType::image);
  EXPECT_EQ(fs::path(tiles.file), source_dir / "scenes" / "textures/tiles.png");
  EXPECT_EQ(tiles.wrap, TextureWrap::mirror);
  EXPECT_EQ(tiles.filter, TextureFilter::nearest);
  EXPECT_TRUE(tiles.srgb);
  EXPECT_FALSE(scene.textures[1].srgb);
  EXPECT_EQ(scene.textures[1].wrap, TextureWrap::repeat);
  EXPECT_EQ(scene.textures[1].filter, TextureFilter::bilinear);
  const Texture& check = scene.textures[2];
  EXPECT_EQ(check.type, TextureType::checker);
  EXPECT_FLOAT_EQ(check.scale, 4);
  expect_vec3(check.color_a, {1, 0, 0});
  expect_vec3(check.color_b, {0, 0, 1});
  EXPECT_EQ(check.space, TextureSpace::object);
  const Texture& cloud = scene.textures[3];
  EXPECT_EQ(cloud.type, TextureType::noise);
  EXPECT_EQ(cloud.noise, NoiseMode::vein);
  EXPECT_FLOAT_EQ(cloud.scale, 2);
  EXPECT_EQ(cloud.octaves, 3u);
  EXPECT_FLOAT_EQ(cloud.vein_strength, 5);
  EXPECT_EQ(cloud.space, TextureSpace::object) << "noise defaults to object space";
  expect_vec3(cloud.color_a, {0, 0, 0});
  expect_vec3(cloud.color_b, {1, 1, 1});

  Scene defaults = parse_in_scenes(R"(, "textures": {"c": {"type": "checker"}, "n": {"type": "noise"}})");
  EXPECT_EQ(defaults.textures[0].space, TextureSpace::uv) << "checkers default to uv";
  EXPECT_FLOAT_EQ(defaults.textures[0].scale, 1);
  expect_vec3(defaults.textures[0].color_a, {1, 1, 1});
  expect_vec3(defaults.textures[0].color_b, {0, 0, 0});
  EXPECT_EQ(defaults.textures[1].noise, NoiseMode::perlin);
  EXPECT_EQ(defaults.textures[1].octaves, 7u);
}

TEST(JsonTextures, MaterialSlotsAndBackground) {
  Scene scene = parse_in_scenes(every_kind + R"(,
  "background": {"type": "image", "texture": "tiles", "mapping": "latlong", "color": [0.1, 0.2, 0.3]},
  "materials": {
    "plain": {"diffuse": [0.5, 0.5, 0.5]},
    "all": {"diffuse_texture": "check", "specular_texture": "tiles", "emission_texture": "cloud",
            "normal_map": "raw", "bump_map": "check", "bump_scale": -0.25},
    "glow": {"emission": [2, 3, 4]}
  })");
  ASSERT_EQ(scene.materials.size(), 3u);
  const Material& plain = scene.materials[0];
  EXPECT_EQ(plain.diffuse_texture, invalid_id);
  EXPECT_EQ(plain.normal_texture, invalid_id);
  EXPECT_EQ(plain.bump_texture, invalid_id);
  expect_vec3(plain.emission, {0, 0, 0});
  const Material& all = scene.materials[1];
  EXPECT_EQ(all.diffuse_texture, 2);
  EXPECT_EQ(all.specular_texture, 0);
  EXPECT_EQ(all.emission_texture, 3);
  EXPECT_EQ(all.normal_texture, 1);
  EXPECT_EQ(all.bump_texture, 2);
  EXPECT_FLOAT_EQ(all.bump_scale, -0.25f);
  expect_vec3(all.emission, {1, 1, 1}); // an emission texture alone emits its own colour
  expect_vec3(scene.materials[2].emission, {2, 3, 4});
  EXPECT_EQ(scene.background.type, BackgroundType::image);
  EXPECT_EQ(scene.background.texture, 0);
  EXPECT_EQ(scene.background.mapping, BackgroundMapping::latlong);
  expect_vec3(scene.background.color, {0.1f, 0.2f, 0.3f});
  Scene screen = parse_in_scenes(every_kind + R"(, "background": {"type": "image", "texture": "check"})");
  EXPECT_EQ(screen.background.mapping, BackgroundMapping::screen);
}

TEST(JsonTextures, NormalAndBumpMapsDefaultToLinear) {
  Scene scene = parse_in_scenes(R"(,
  "textures": {
    "normals": {"type": "image", "file": "textures/dimples_normal.png"},
    "both": {"type": "image", "file": "textures/bricks_height.png"},
    "forced": {"type": "image", "file": "textures/tiles.png", "srgb": true}
  },
  "materials": {
    "a": {"normal_map": "normals", "diffuse_texture": "both"},
    "b": {"bump_map": "both", "normal_map": "forced"}
  })");
  ASSERT_EQ(scene.textures.size(), 4u) << "a linear copy of the texture used both ways";
  EXPECT_FALSE(scene.textures[0].srgb) << "used only as a normal map";
  EXPECT_TRUE(scene.textures[1].srgb) << "still sRGB for its colour slot";
  EXPECT_TRUE(scene.textures[2].srgb) << "srgb given in the file wins";
  EXPECT_EQ(scene.textures[3].name, "both (linear)");
  EXPECT_FALSE(scene.textures[3].srgb);
  EXPECT_EQ(scene.textures[3].file, scene.textures[1].file);
  EXPECT_EQ(scene.materials[0].diffuse_texture, 1);
  EXPECT_EQ(scene.materials[0].normal_texture, 0);
  EXPECT_EQ(scene.materials[1].bump_texture, 3);
  EXPECT_EQ(scene.materials[1].normal_texture, 2);
}

TEST(JsonTextures, ErrorsNameTheJsonPath) {
  EXPECT_EQ(error_in_scenes(every_kind + R"(, "materials": {"m": {"normal_map": "tile"}})"),
            R"(: materials.m.normal_map: unknown texture "tile" (defined: tiles, raw, check, cloud))");
  EXPECT_EQ(error_in_scenes(R"(, "materials": {"m": {"bump_map": "x"}})"),
            R"(: materials.m.bump_map: unknown texture "x" (no textures are defined))");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"c": {"type": "checker", "scale": 0}})"),
            ": textures.c.scale: must be > 0, got 0");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"n": {"type": "noise", "mode": "worley"}})"),
            R"(: textures.n.mode: unknown value "worley" (expected one of: perlin, turbulence, vein))");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"n": {"type": "noise", "octaves": 17}})"),
            ": textures.n.octaves: must be <= 16, got 17");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"i": {"type": "image", "file": "textures/tiles.png", "srgb": 1}})"),
            ": textures.i.srgb: expected true or false, got number 1");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"i": {"type": "image"}})"),
            ": textures.i.file: missing required field");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"c": {"type": "checker", "file": "a.png"}})"),
            ": textures.c.file: unknown key (expected one of: type, scale, color_a, color_b, space)");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"c": {"type": "checker"}}, "background": {"type": "image", "texture": "c", "mapping": "cube"})"),
            R"(: background.mapping: unknown value "cube" (expected one of: screen, latlong))");
  EXPECT_EQ(error_in_scenes(R"(, "textures": {"c": {"type": "checker"}}, "materials": {"m": {"bump_scale": "big"}})"),
            R"(: materials.m.bump_scale: expected a number, got string "big")");
}

} // namespace
} // namespace vkray
