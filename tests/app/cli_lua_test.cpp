// cli_lua_test.cpp — `vkray render SCRIPT.lua` as a user runs it, on the CPU
// reference (no Vulkan device needed): the output name gr.render gives, -o
// over it, a closed-form pixel value, the bounding-volume view, and exit
// status 2 with the script's line for bad scripts, writing nothing.
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "app/run_vkray.h"
#include "core/image_io.h"

namespace fs = std::filesystem;

namespace {

const std::string lua_dir = VKRAY_SOURCE_DIR "/tests/io/lua/";

using LuaRun = vkray::test::VkrayRun;

/// Runs `vkray render ARGS` in the folder `cwd`.
LuaRun run_vkray(const fs::path& cwd, const std::string& args) { return vkray::test::run_vkray("render " + args, cwd); }

class CliLua : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vkray-cli-lua-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// The files the run left in the folder.
  std::size_t files() const {
    return std::size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

} // namespace

TEST_F(CliLua, OutputNameComesFromGrRender) {
  LuaRun run = run_vkray(dir_, lua_dir + "analytic.lua --device cpu");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_TRUE(fs::exists(dir_ / "analytic.png")) << "gr.render's name, in the working directory";
  EXPECT_NE(run.err.find("wrote analytic.png"), std::string::npos) << run.err;
}

TEST_F(CliLua, AnalyticCentrePixel) {
  // -o wins over gr.render's name; EXR holds the linear radiance
  LuaRun run = run_vkray(dir_, lua_dir + "analytic.lua --device cpu -o sphere.exr");
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_FALSE(fs::exists(dir_ / "analytic.png"));
  vkray::Image image = vkray::read_image(dir_ / "sphere.exr");
  ASSERT_EQ(image.width, 5u);
  ASSERT_EQ(image.height, 5u);
  // ambient 0.1 x kd + (kd + ks) / (c0 + c1 d + c2 d^2): d = 4, n = l = v = h
  const float kd[] = {0.5f, 0.4f, 0.3f};
  const float falloff = 0.5f + 0.1f * 4 + 0.01f * 16;
  glm::vec4 centre = image.at(2, 2);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(centre[c], 0.1f * kd[c] + (kd[c] + 0.2f) / falloff, 1e-4f) << "channel " << c;
}

TEST_F(CliLua, MissesSeeTheGradient) {
  // nothing in the scene, the camera looking straight up: the gradient's top colour
  fs::path script = dir_ / "sky.lua";
  {
    FILE* f = std::fopen(script.c_str(), "w");
    std::fputs("gr.render(gr.node('empty'), 'sky.exr', 3, 3, {0, 0, 0}, {0, 1, 0}, {0, 0, -1}, 1,\n"
               "          {0, 0, 0}, {})\n",
               f);
    std::fclose(f);
  }
  LuaRun run = run_vkray(dir_, "sky.lua --device cpu");
  ASSERT_EQ(run.status, 0) << run.err;
  glm::vec4 centre = vkray::read_image(dir_ / "sky.exr").at(1, 1);
  EXPECT_NEAR(centre.x, 0.2f, 1e-4f);
  EXPECT_NEAR(centre.y, 0.35f, 1e-4f);
  EXPECT_NEAR(centre.z, 0.75f, 1e-4f);
}

TEST_F(CliLua, BoundingVolumeView) {
  // the icosahedron drawn as its bounding box covers more of the image
  fs::path script = dir_ / "ico.lua";
  {
    FILE* f = std::fopen(script.c_str(), "w");
    std::fprintf(f,
                 "m = gr.mesh('ico', '%s../../../scenes/meshes/icosahedron.obj')\n"
                 "m:set_material(gr.material({1, 1, 1}, {0, 0, 0}, 0))\n"
                 "gr.render(m, 'ico.exr', 32, 32, {0, 0, 4}, {0, 0, -1}, {0, 1, 0}, 40,\n"
                 "          {1, 1, 1}, {})\n",
                 lua_dir.c_str());
    std::fclose(f);
  }
  auto covered = [&](const std::string& integrator) {
    LuaRun run = run_vkray(dir_, "ico.lua --device cpu --integrator " + integrator);
    EXPECT_EQ(run.status, 0) << run.err;
    vkray::Image image = vkray::read_image(dir_ / "ico.exr");
    int n = 0;
    for (const glm::vec4& p : image.pixels) n += std::fabs(p.x - 1) < 1e-4f; // ambient 1 x kd 1
    return n;
  };
  int mesh = covered("whitted"), box = covered("bounds");
  EXPECT_GT(mesh, 100);
  EXPECT_GT(box, mesh + 50);
}

TEST_F(CliLua, BadScriptsExitTwoWithTheLine) {
  const std::string bad = lua_dir + "bad/";
  const std::pair<const char*, const char*> cases[] = {
      {"wrong_type.lua", ":3: gr.nh_sphere: argument 3 (radius): expected a number, got a string"},
      {"truncated.lua", ":4: unexpected symbol near <eof>"},
      {"runtime_error.lua", ":3: attempt to perform arithmetic on a nil value (global 'radius')"},
      {"missing_file.lua",
       ":4: gr.mesh: argument 2 (objfile): mesh file " VKRAY_SOURCE_DIR
       "/tests/io/lua/bad/no_such_mesh.obj does not exist"},
  };
  for (const auto& [file, message] : cases) {
    LuaRun run = run_vkray(dir_, bad + file + " --device cpu");
    EXPECT_EQ(run.status, 2) << file;
    EXPECT_EQ(run.err, "vkray: error: " + bad + file + message + "\n");
    EXPECT_EQ(files(), 0u) << file << ": nothing written";
  }
}

TEST_F(CliLua, ModuleErrorExitsTwoAtTheModulesLine) {
  // require_error.lua requires error_module.lua, which fails at its line 4
  const std::string bad = lua_dir + "bad/";
  LuaRun run = run_vkray(dir_, bad + "require_error.lua --device cpu");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err, "vkray: error: " + bad +
                         "error_module.lua:4: attempt to index a nil value (global 'undefined_table')\n");
  EXPECT_EQ(files(), 0u) << "nothing written";
}
