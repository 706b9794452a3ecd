// hostile_fixture.h — a fresh folder per hostile test and the small scenes
// the cases are built from.
#pragma once

#include <string>

#include <gtest/gtest.h>

#include "hostile/hostile_run.h"

namespace vkray::hostile {

class Hostile : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir = fs::temp_directory_path() / ("vkray-hostile-" + std::to_string(::getpid())) /
          (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }

  /// Runs vkray ARGS in `dir` under `limits`.
  Outcome vkray(std::vector<std::string> args, const Limits& limits = {}) const {
    return run_vkray(args, dir, limits);
  }

  fs::path dir;
};

/// A valid JSON scene: one sphere under a gradient sky, 8 x 8 pixels;
/// `extra` goes inside the top-level object (`"textures": {...},` ...).
inline std::string small_json_scene(const std::string& extra = "",
                                    const std::string& shapes =
                                        R"({"type": "sphere", "center": [0, 0, 0], "radius": 1})") {
  return R"({"format": "vkray-scene", "version": 1,
  "camera": {"position": [0, 0, 5], "look_at": [0, 0, 0], "up": [0, 1, 0], "fov": 40},
  "background": {"type": "gradient", "top": [0.2, 0.4, 0.8], "bottom": [0.9, 0.9, 1.0]},
  "lights": [{"type": "point", "position": [4, 6, 4], "intensity": [60, 58, 55]}],
  )" + extra + R"(
  "shapes": [)" + shapes + R"(],
  "render": {"width": 8, "height": 8, "spp": 1}
})";
}

/// A CS488 script: `body` builds `root` (a gr.node), then gr.render names `output`.
inline std::string lua_scene(const std::string& body, const std::string& output = "out.png") {
  return body + "\ngr.render(root, '" + output +
         "', 8, 8, {0, 0, 5}, {0, 0, -1}, {0, 1, 0}, 40, {0.1, 0.1, 0.1}, "
         "{gr.light({0, 0, 5}, {1, 1, 1}, {1, 0, 0})})\n";
}

/// The arguments of a quick CPU render of `scene` to `output`.
inline std::vector<std::string> render_args(const std::string& scene, const std::string& output = "out.png") {
  return {"render", scene, "-o", output, "--device", "cpu", "--spp", "1"};
}

} // namespace vkray::hostile
