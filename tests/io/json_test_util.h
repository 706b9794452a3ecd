// json_test_util.h — helpers shared by the JSON importer tests.
#pragma once

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <gtest/gtest.h>
#include "core/error.h"
#include "io/json_scene.h"
#include "io/load_scene.h"
#include "scene/scene.h"

#ifndef VKRAY_SOURCE_DIR
#error "VKRAY_SOURCE_DIR must name the source tree"
#endif

namespace vkray::test_json {

namespace fs = std::filesystem;

inline const std::filesystem::path source_dir = VKRAY_SOURCE_DIR;

/// A valid scene with `extra` spliced in after the camera (",\"key\": value ...").
inline std::string
scene_text(const std::string& extra = "",
           const std::string& camera = R"({"position": [0, 0, 0], "look_at": [0, 0, -1]})") {
  return R"({"format": "vkray-scene", "version": 1, "camera": )" + camera + extra + "}";
}

/// The message of the InputError that parsing `text` throws ("" if none).
inline std::string parse_error(const std::string& text) {
  try {
    parse_json_scene(text, "x.json");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

inline void expect_vec3(glm::vec3 actual, glm::vec3 expected) {
  EXPECT_FLOAT_EQ(actual.x, expected.x);
  EXPECT_FLOAT_EQ(actual.y, expected.y);
  EXPECT_FLOAT_EQ(actual.z, expected.z);
}

/// The same with an absolute tolerance, for results of rotations (cos 90° is not 0 in floats).
inline void expect_near3(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
  EXPECT_NEAR(actual.x, expected.x, tolerance);
  EXPECT_NEAR(actual.y, expected.y, tolerance);
  EXPECT_NEAR(actual.z, expected.z, tolerance);
}

/// Where `shape`'s transform takes the object-space point `p`.
inline glm::vec3 to_world(const Shape& shape, glm::vec3 p) {
  return glm::vec3(shape.transform * glm::vec4(p, 1));
}

/// The shapes of a scene made of `shapes` (a JSON array) and `extra` top-level members.
inline Scene scene_with_shapes(const std::string& shapes, const std::string& extra = "") {
  return parse_json_scene(scene_text(extra + R"(, "shapes": )" + shapes), "x.json");
}


} // namespace vkray::test_json
