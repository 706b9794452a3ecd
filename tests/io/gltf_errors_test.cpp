// gltf_errors_test.cpp — bad glTF input: each file has one problem and gets
// one exact message naming the file and the JSON path (exit status 2 in the
// CLI, tests/app/gltf_cli_test.cpp). The files are written by the tests from
// a valid one-triangle model (positions and indices in tri.bin).
#include <gtest/gtest.h>

#include "gltf_test_util.h"

namespace vkray {
namespace {

using namespace test_gltf;

using GltfErrors = GltfFileTest;

TEST_F(GltfErrors, TheValidTriangleLoads) {
  const GltfImport tri = import_gltf(write("tri.gltf", triangle().dump()), "tri.gltf");
  ASSERT_EQ(tri.scene.meshes.size(), 1u);
  EXPECT_EQ(tri.scene.meshes[0].triangles[0], glm::uvec3(0, 1, 2));
  EXPECT_EQ(tri.scene.meshes[0].positions[1], glm::vec3(1, 0, 0));
}

TEST_F(GltfErrors, MissingFile) {
  EXPECT_EQ(import_error(dir_ / "none.gltf", "none.gltf"),
            "none.gltf: cannot open file: No such file or directory");
}

TEST_F(GltfErrors, TruncatedFiles) {
  const std::string text = triangle().dump(2);
  EXPECT_EQ(import_error(write("cut.gltf", text.substr(0, text.size() / 2)), "cut.gltf"),
            "cut.gltf: cannot read the glTF file: [json.exception.parse_error.101] parse error "
            "at line 33, column 17: syntax error while parsing object key - invalid string: "
            "missing closing quote; last read: '\"byteOffse'; expected string literal");
  EXPECT_EQ(import_error(write("cut.glb", "glTF\x02\0\0\0"), "cut.glb"),
            "cut.glb: cannot read the glTF file: Too short data size for glTF Binary.");
}

TEST_F(GltfErrors, WrongAccessorType) {
  EXPECT_EQ(error_of([](json& m) { m["accessors"][0]["type"] = "VEC2"; }),
            "bad.gltf: meshes[0].primitives[0].attributes.POSITION (accessor 0): expected type "
            "VEC3, got VEC2");
}

TEST_F(GltfErrors, VertexColours) {
  // tri.bin holds three float4 colours at byte 44
  auto with_colours = [](json& m) {
    m["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 48}});
    m["accessors"].push_back(
        {{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC4"}});
    m["meshes"][0]["primitives"][0]["attributes"]["COLOR_0"] = 2;
  };
  EXPECT_EQ(error_of([&](json& m) {
              with_colours(m);
              m["accessors"][2]["count"] = 2;
            }),
            "bad.gltf: meshes[0].primitives[0].attributes.COLOR_0: 2 elements for 3 positions");
  EXPECT_EQ(error_of([&](json& m) {
              with_colours(m);
              m["accessors"][2]["type"] = "SCALAR";
            }),
            "bad.gltf: meshes[0].primitives[0].attributes.COLOR_0 (accessor 2): expected type "
            "VEC3, got SCALAR");
  EXPECT_EQ(error_of([&](json& m) {
              with_colours(m);
              m["accessors"][2]["componentType"] = 5120; // signed bytes
              m["accessors"][2]["normalized"] = true;
            }),
            "bad.gltf: meshes[0].primitives[0].attributes.COLOR_0 (accessor 2): expected float, "
            "unsigned byte or unsigned short components, got componentType 5120");
  EXPECT_EQ(error_of([&](json& m) {
              with_colours(m);
              m["accessors"][2]["componentType"] = 5121; // unsigned bytes, not normalized
              m["accessors"][2]["count"] = 3;
            }),
            "bad.gltf: meshes[0].primitives[0].attributes.COLOR_0 (accessor 2): expected float "
            "or normalized integer components, got componentType 5121");
}

TEST_F(GltfErrors, VertexIndexOutOfRange) {
  EXPECT_EQ(error_of([](json& m) {
              m["bufferViews"][1]["byteOffset"] = 38; // indices 1, 2, 0 over two positions
              m["accessors"][1]["count"] = 3;
              m["accessors"][0]["count"] = 2;
              m["bufferViews"][0]["byteLength"] = 24;
            }),
            "bad.gltf: meshes[0].primitives[0].indices: index 2 (element 1) is out of range (2 "
            "vertices)");
}

TEST_F(GltfErrors, AccessorIndexOutOfRange) {
  // tinygltf checks the indices and attributes of primitives itself, in its own words
  EXPECT_EQ(error_of([](json& m) { m["meshes"][0]["primitives"][0]["indices"] = 7; }),
            "bad.gltf: cannot read the glTF file: primitive indices accessor out of bounds");
  // the importer checks the references tinygltf leaves alone
  EXPECT_EQ(error_of([](json& m) { m["nodes"][0]["mesh"] = 2; }),
            "bad.gltf: nodes[0].mesh: mesh 2 is out of range (the file has 1)");
}

TEST_F(GltfErrors, AccessorPastItsBufferView) {
  EXPECT_EQ(error_of([](json& m) { m["accessors"][0]["count"] = 4; }),
            "bad.gltf: meshes[0].primitives[0].attributes.POSITION (accessor 0): reaches past "
            "its bufferView (48 bytes of 36)");
}

TEST_F(GltfErrors, MissingBufferFile) {
  EXPECT_EQ(error_of([](json& m) { m["buffers"][0]["uri"] = "none.bin"; }),
            "bad.gltf: cannot read the glTF file: File not found : none.bin");
}

TEST_F(GltfErrors, MissingImageFile) {
  EXPECT_EQ(error_of([](json& m) {
              m["images"] = json::parse(R"([{"uri": "none.png"}])");
              m["textures"] = json::parse(R"([{"source": 0}])");
              m["materials"] =
                  json::parse(R"([{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}])");
              m["meshes"][0]["primitives"][0]["material"] = 0;
            }),
            "bad.gltf: images[0].uri: missing image file '" + (dir_ / "none.png").string() + "'");
}

TEST_F(GltfErrors, UnknownRequiredExtension) {
  EXPECT_EQ(error_of([](json& m) {
              m["extensionsUsed"] = {"KHR_draco_mesh_compression"};
              m["extensionsRequired"] = {"KHR_draco_mesh_compression"};
            }),
            "bad.gltf: extensionsRequired[0]: unsupported extension 'KHR_draco_mesh_compression' "
            "(vkray reads KHR_lights_punctual, KHR_materials_emissive_strength)");
}

TEST_F(GltfErrors, NodeCycle) {
  EXPECT_EQ(error_of([](json& m) { m["nodes"][0]["children"] = {0}; }),
            "bad.gltf: nodes[0]: the node is its own ancestor (a cycle)");
}

TEST_F(GltfErrors, MissingPosition) {
  EXPECT_EQ(error_of([](json& m) {
              m["meshes"][0]["primitives"][0]["attributes"] = json::parse(R"({"NORMAL": 0})");
            }),
            "bad.gltf: meshes[0].primitives[0].attributes: missing attribute POSITION");
}

TEST_F(GltfErrors, MaterialOutOfRange) {
  EXPECT_EQ(error_of([](json& m) { m["meshes"][0]["primitives"][0]["material"] = 3; }),
            "bad.gltf: meshes[0].primitives[0].material: material 3 is out of range (the file "
            "has 0)");
}

TEST_F(GltfErrors, UnknownLightType) {
  EXPECT_EQ(error_of([](json& m) {
              m["extensionsUsed"] = {"KHR_lights_punctual"};
              m["extensions"] =
                  json::parse(R"({"KHR_lights_punctual": {"lights": [{"type": "area"}]}})");
              m["nodes"][0]["extensions"] = json::parse(R"({"KHR_lights_punctual": {"light": 0}})");
            }),
            "bad.gltf: extensions.KHR_lights_punctual.lights[0].type: unknown light type 'area' "
            "(expected point, spot or directional), placed by nodes[0]");
}

} // namespace
} // namespace vkray

namespace vkray {
namespace {

using GltfJsonTypes = test_gltf::GltfFileTest;

TEST_F(GltfJsonTypes, WrongTypesThatTinygltfWouldIgnore) {
  EXPECT_EQ(error_of([](test_gltf::json& m) { m["nodes"][0]["translation"] = "abc"; }),
            "bad.gltf: nodes[0].translation: expected an array of numbers, got string \"abc\"");
  EXPECT_EQ(error_of([](test_gltf::json& m) { m["nodes"][0]["mesh"] = "zero"; }),
            "bad.gltf: nodes[0].mesh: expected an integer, got string \"zero\"");
  EXPECT_EQ(error_of([](test_gltf::json& m) {
              m["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 1.5;
            }),
            "bad.gltf: meshes[0].primitives[0].attributes.NORMAL: expected an integer, got "
            "number 1.5");
  EXPECT_EQ(error_of([](test_gltf::json& m) {
              m["materials"] =
                  test_gltf::json::parse(R"([{"pbrMetallicRoughness": {"metallicFactor": "1"}}])");
            }),
            "bad.gltf: materials[0].pbrMetallicRoughness.metallicFactor: expected a number, got "
            "string \"1\"");
}

} // namespace
} // namespace vkray
