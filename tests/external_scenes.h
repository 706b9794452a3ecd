// external_scenes.h — where the tests find the samples that the project did not
// make (the Khronos glTF samples, the CS488 meshes, the CENG795 course scenes):
// ../shared/scenes/external/ beside the source tree, read in place and never
// copied in, or the directory that $VKRAY_EXTERNAL_SCENES names. A clone with
// neither has none of them, and every test that reads one skips, printing the
// file that is absent (VKRAY_REQUIRE_EXTERNAL); none fails for its absence.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include <gtest/gtest.h>

#ifndef VKRAY_SOURCE_DIR
#error "VKRAY_SOURCE_DIR must name the source tree"
#endif

namespace vkray::test {

/// $VKRAY_EXTERNAL_SCENES when set and not empty, else ../shared/scenes/external
/// beside the source tree.
inline std::filesystem::path external_scenes_dir() {
  const char* env = std::getenv("VKRAY_EXTERNAL_SCENES");
  if (env && *env) return std::filesystem::path(env);
  return std::filesystem::path(VKRAY_SOURCE_DIR) / ".." / "shared" / "scenes" / "external";
}

/// A file or folder of the external samples, e.g. external_scene("gltf/Duck/glTF-Binary/Duck.glb").
inline std::filesystem::path external_scene(const std::string& relative) {
  return external_scenes_dir() / relative;
}

/// The shipped scenes (relative to the source tree) that read the external
/// samples in place, each with the file it reads, relative to the source tree:
/// a Lua script names its meshes by a path relative to itself, so
/// $VKRAY_EXTERNAL_SCENES cannot move them.
inline const std::map<std::string, std::string>& shipped_scenes_reading_external() {
  static const std::map<std::string, std::string> scenes = {
      {"scenes/lua/cows.lua", "../shared/scenes/external/cs488-meshes/cow.obj"}};
  return scenes;
}

/// The external file that the shipped scene `scene` (relative to the source
/// tree) reads, or "" when it reads none.
inline std::filesystem::path external_file_of_scene(const std::string& scene) {
  const auto& scenes = shipped_scenes_reading_external();
  auto it = scenes.find(scene);
  if (it == scenes.end()) return {};
  return std::filesystem::path(VKRAY_SOURCE_DIR) / it->second;
}

/// The line a skipped test prints for the absent `path`.
inline std::string external_absent_message(const std::filesystem::path& path) {
  return path.lexically_normal().string() +
         " is absent: this test reads the external samples (../shared/scenes/external/ beside the "
         "repository, or $VKRAY_EXTERNAL_SCENES)";
}

} // namespace vkray::test

/// Skips the test, printing which file is absent, when `file` does not exist.
#define VKRAY_REQUIRE_EXTERNAL(file)                                                               \
  if (const std::filesystem::path vkray_external_path_ = (file);                                   \
      !std::filesystem::exists(vkray_external_path_))                                              \
  GTEST_SKIP() << ::vkray::test::external_absent_message(vkray_external_path_)

/// Skips the test when the shipped scene `scene` (relative to the source tree)
/// reads an external file that is absent.
#define VKRAY_REQUIRE_SCENE_FILES(scene)                                                           \
  if (const std::filesystem::path vkray_external_path_ = ::vkray::test::external_file_of_scene(scene); \
      !vkray_external_path_.empty() && !std::filesystem::exists(vkray_external_path_))             \
  GTEST_SKIP() << ::vkray::test::external_absent_message(vkray_external_path_)
