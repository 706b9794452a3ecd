// gltf_test_util.h — for the glTF importer tests: where the Khronos samples
// are, and the import of one with its notes.
#pragma once

#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "core/error.h"
#include "external_scenes.h"
#include "io/gltf_scene.h"

namespace vkray::test_gltf {

namespace fs = std::filesystem;

/// The Khronos glTF sample models (external_scenes.h: ../shared/scenes/external/gltf).
inline const fs::path samples = test::external_scene("gltf");

/// SAMPLES/MODEL/VARIANT/FILE, e.g. sample("Box", "glTF", "Box.gltf").
inline fs::path sample(const std::string& model, const std::string& variant,
                       const std::string& file) {
  return samples / model / variant / file;
}

/// Skips the test, saying why, when the samples are not there.
#define VKRAY_REQUIRE_GLTF_SAMPLES() VKRAY_REQUIRE_EXTERNAL(::vkray::test_gltf::samples)

/// True when some note contains `part`.
inline bool has_note(const GltfImport& import, const std::string& part) {
  for (const std::string& note : import.notes)
    if (note.find(part) != std::string::npos) return true;
  return false;
}

/// The message of the InputError that importing `path` throws ("" if none).
inline std::string import_error(const fs::path& path, const std::string& name) {
  try {
    import_gltf(path, name);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

using nlohmann::json;

/// A fresh directory per test holding tri.bin: three float3 positions, then
/// three uint16 indices (bytes 36 to 41), two bytes of padding and three
/// float4 vertex colours (bytes 44 to 91).
class GltfFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("vkray_gltf_test_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const uint16_t indices[4] = {0, 1, 2, 0};
    const float colours[12] = {1, 0.5f, 0, 1, 1, 0.5f, 0, 1, 0.4f, 0.5f, 0, 1};
    std::string bytes(92, '\0');
    std::memcpy(bytes.data(), positions, 36);
    std::memcpy(bytes.data() + 36, indices, 8);
    std::memcpy(bytes.data() + 44, colours, 48);
    write("tri.bin", bytes);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The valid model.
  static json triangle() {
    return json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "buffers": [{"uri": "tri.bin", "byteLength": 92}],
      "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                      {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
         "min": [0, 0, 0], "max": [1, 1, 0]},
        {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}]
    })");
  }

  fs::path write(const std::string& name, const std::string& bytes) {
    const fs::path path = dir_ / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  /// The message of importing the triangle changed by `change`, as "bad.gltf".
  std::string error_of(const std::function<void(json&)>& change) {
    json model = triangle();
    change(model);
    return import_error(write("bad.gltf", model.dump(2)), "bad.gltf");
  }

  fs::path dir_;
};

} // namespace vkray::test_gltf
