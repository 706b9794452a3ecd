// gltf_alpha_test.cpp — glTF alphaMode (section 3.9.4): MASK becomes an
// alpha-masked material (cutoff, the base colour factor's alpha, the base
// colour texture whose alpha channel is read straight), BLEND a blended one
// (stochastic coverage), anything else is an error naming its JSON path. The JSON
// format's alpha keys read the same fields.
#include <gtest/gtest.h>

#include "core/textures.h"

#include "gltf_test_util.h"
#include "json_test_util.h"
#include "render/scene_buffers.h"

namespace vkray {
namespace {

using namespace test_gltf;

const fs::path alpha_scene = fs::path(VKRAY_SOURCE_DIR) / "scenes/gltf/alpha_mask.gltf";

const Material& material_named(const Scene& scene, const std::string& name) {
  for (const Material& m : scene.materials)
    if (m.name == name) return m;
  ADD_FAILURE() << "no material " << name;
  return scene.materials.at(0);
}

TEST(GltfAlpha, MaskBecomesAnAlphaMaskedMaterial) {
  GltfImport import = import_gltf(alpha_scene, "alpha_mask.gltf");
  const Material& lattice = material_named(import.scene, "lattice");
  EXPECT_EQ(lattice.alpha_mode, AlphaMode::mask);
  EXPECT_EQ(lattice.alpha_cutoff, 0.5f);
  EXPECT_EQ(lattice.alpha, 1.0f);
  ASSERT_NE(lattice.diffuse_texture, invalid_id);
  EXPECT_EQ(material_named(import.scene, "wall").alpha_mode, AlphaMode::opaque);
  EXPECT_FALSE(has_note(import, "alphaMode"));

  // on the GPU side: the cutoff in alpha.x (0 for opaque), the factor in alpha.y
  SceneBuffers b = compile_scene(import.scene, import.scene.settings);
  EXPECT_TRUE(uses_alpha_mask(b));
  int masked = 0;
  for (const MaterialData& m : b.materials) {
    masked += m.alpha_cutoff > 0;
    EXPECT_TRUE(m.alpha_cutoff == 0.0f || m.alpha_cutoff == 0.5f);
  }
  EXPECT_EQ(masked, 1);
  // the texture keeps its alpha: the gaps of lattice_alpha.png are 0, the bars 1
  int zero = 0, one = 0, texels = 0;
  for (const TextureData& t : b.textures)
    for (uint32_t i = 0; i < t.width * t.height; ++i, ++texels) {
      const float a = cpu::load_texel(b.texels, t, i).w;
      zero += a == 0.0f;
      one += a == 1.0f;
    }
  EXPECT_EQ(zero + one, texels);
  EXPECT_GT(zero, 500);
  EXPECT_GT(one, 2000);
}

TEST(GltfAlpha, OpaqueScenesCompileTheTestOut) {
  VKRAY_REQUIRE_GLTF_SAMPLES();
  GltfImport box = import_gltf(sample("Box", "glTF", "Box.gltf"), "Box.gltf");
  EXPECT_FALSE(uses_alpha_mask(compile_scene(box.scene, box.scene.settings)));
}

using GltfAlphaErrors = GltfFileTest;

TEST_F(GltfAlphaErrors, FactorCutoffBlendAndUnknownModes) {
  auto import_with = [&](const char* material) {
    json model = triangle();
    model["materials"] = json::array({json::parse(material)});
    model["meshes"][0]["primitives"][0]["material"] = 0;
    return import_gltf(write("alpha.gltf", model.dump(2)), "alpha.gltf");
  };
  GltfImport mask = import_with(
      R"({"alphaMode": "MASK", "alphaCutoff": 0.25, "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.2]}})");
  EXPECT_EQ(mask.scene.materials.at(0).alpha_mode, AlphaMode::mask);
  EXPECT_EQ(mask.scene.materials.at(0).alpha_cutoff, 0.25f);
  EXPECT_EQ(mask.scene.materials.at(0).alpha, 0.2f);

  GltfImport blend = import_with(R"({"alphaMode": "BLEND", "pbrMetallicRoughness": {"baseColorFactor": [1, 1, 1, 0.4]}})");
  EXPECT_EQ(blend.scene.materials.at(0).alpha_mode, AlphaMode::blend);
  EXPECT_EQ(blend.scene.materials.at(0).alpha, 0.4f);
  EXPECT_FALSE(has_note(blend, "alphaMode"));
  EXPECT_EQ(compile_scene(blend.scene, blend.scene.settings).materials.at(0).alpha_cutoff, ALPHA_BLEND);

  EXPECT_EQ(error_of([](json& m) {
              m["materials"] = json::parse(R"([{"alphaMode": "CUTOUT"}])");
              m["meshes"][0]["primitives"][0]["material"] = 0;
            }),
            "bad.gltf: materials[0].alphaMode: is 'CUTOUT'; expected OPAQUE, MASK or BLEND");
  EXPECT_EQ(error_of([](json& m) {
              m["materials"] = json::parse(R"([{"alphaMode": "MASK", "alphaCutoff": -1}])");
              m["meshes"][0]["primitives"][0]["material"] = 0;
            }),
            "bad.gltf: materials[0].alphaCutoff: must be a number >= 0");
}

TEST(JsonAlpha, KeysAndErrors) {
  using test_json::parse_error;
  using test_json::scene_text;
  Scene scene = parse_json_scene(
      scene_text(R"(, "materials": {"m": {"alpha_mode": "mask", "alpha": 0.75, "alpha_cutoff": 0.3},
                                    "plain": {}})"),
      "x.json");
  ASSERT_EQ(scene.materials.size(), 2u);
  for (const Material& m : scene.materials) {
    if (m.name == "m") {
      EXPECT_EQ(m.alpha_mode, AlphaMode::mask);
      EXPECT_EQ(m.alpha, 0.75f);
      EXPECT_EQ(m.alpha_cutoff, 0.3f);
    } else {
      EXPECT_EQ(m.alpha_mode, AlphaMode::opaque);
      EXPECT_EQ(m.alpha, 1.0f);
      EXPECT_EQ(m.alpha_cutoff, 0.5f);
    }
  }
  EXPECT_EQ(parse_json_scene(scene_text(R"(, "materials": {"m": {"alpha_mode": "blend"}})"), "x.json")
                .materials.at(0)
                .alpha_mode,
            AlphaMode::blend);
  EXPECT_EQ(parse_error(scene_text(R"(, "materials": {"m": {"alpha_mode": "cutout"}})")),
            R"(x.json: materials.m.alpha_mode: unknown value "cutout" (expected one of: opaque, mask, blend))");
  EXPECT_EQ(parse_error(scene_text(R"(, "materials": {"m": {"alpha_cutoff": 1.5}})")),
            "x.json: materials.m.alpha_cutoff: must be in [0, 1], got 1.5");
  EXPECT_EQ(parse_error(scene_text(R"(, "materials": {"m": {"alpha": "half"}})")),
            R"(x.json: materials.m.alpha: expected a number, got string "half")");
}

} // namespace
} // namespace vkray
