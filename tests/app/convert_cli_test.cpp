// convert_cli_test.cpp — `vkray convert` as a user runs it: the files it
// writes, that the converted scene renders the same image, and exit status 2
// with nothing written for bad input. Renders use --device cpu.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "app/run_vkray.h"
#include "external_scenes.h"

namespace fs = std::filesystem;

namespace {

using vkray::test::VkrayRun;

/// Runs vkray with `args` (shell words).
VkrayRun run_vkray_in(const std::string& args, const fs::path&) { return vkray::test::run_vkray(args); }

std::string bytes_of(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

class Convert : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("vkray-convert-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::size_t entries() const {
    return std::size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  fs::path dir_;
};

const std::string scenes = VKRAY_SOURCE_DIR "/scenes/";

} // namespace

TEST_F(Convert, WritesJsonAndPlyThatRenderTheSameImage) {
  const fs::path out = dir_ / "sub" / "meshes.json"; // the folder is created
  VkrayRun run = run_vkray_in("convert " + scenes + "meshes.json -o " + out.string(), dir_);
  ASSERT_EQ(run.status, 0) << run.err;
  for (const char* name : {"meshes-mesh0.ply", "meshes-mesh1.ply", "meshes-mesh2.ply", "meshes.json"}) {
    EXPECT_TRUE(fs::is_regular_file(dir_ / "sub" / name)) << name;
    EXPECT_NE(run.err.find("wrote " + (dir_ / "sub" / name).string()), std::string::npos) << run.err;
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "sub"), fs::directory_iterator()), 4);
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;
  const std::string render = " --device cpu --width 48 --height 36 --spp 2 -o ";
  ASSERT_EQ(run_vkray_in("render " + scenes + "meshes.json" + render + (dir_ / "a.ppm").string(), dir_).status, 0);
  ASSERT_EQ(run_vkray_in("render " + out.string() + render + (dir_ / "b.ppm").string(), dir_).status, 0);
  EXPECT_EQ(bytes_of(dir_ / "a.ppm"), bytes_of(dir_ / "b.ppm"));
  // and converting the converted scene gives the same JSON (but for the file names)
  ASSERT_EQ(run_vkray_in("convert " + out.string() + " -o " + (dir_ / "sub" / "again.json").string(), dir_).status, 0);
  std::string first = bytes_of(out), second = bytes_of(dir_ / "sub" / "again.json");
  for (std::string* text : {&first, &second})
    for (std::size_t at; (at = text->find("again-mesh")) != std::string::npos;) text->replace(at, 10, "meshes-mesh");
  EXPECT_EQ(first, second);
}

TEST_F(Convert, BadInputExitsTwoAndWritesNothing) {
  const fs::path out = dir_ / "out.json";
  VkrayRun bad = run_vkray_in("convert " + scenes + "bad/negative-radius.json -o " + out.string(), dir_);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("vkray: error: " + scenes + "bad/negative-radius.json: shapes[2].radius: must be > 0, got -1"),
            std::string::npos)
      << bad.err;
  VkrayRun missing = run_vkray_in("convert " + (dir_ / "nothing.json").string() + " -o " + out.string(), dir_);
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("nothing.json: cannot open file"), std::string::npos) << missing.err;
  VkrayRun not_json = run_vkray_in("convert " + scenes + "spheres.json -o " + (dir_ / "out.obj").string(), dir_);
  EXPECT_EQ(not_json.status, 2);
  EXPECT_NE(not_json.err.find("out.obj: the output of convert is a .json scene (got '.obj')"),
            std::string::npos)
      << not_json.err;
  EXPECT_EQ(run_vkray_in("convert " + scenes + "spheres.json", dir_).status, 2); // -o is required
  EXPECT_EQ(entries(), 0u) << "nothing is written for bad input";
}

TEST_F(Convert, PlaneRoundTripsAndItsErrorsExitTwo) {
  // the infinite plane is written back as a plane (point, normal) and renders the same image
  const fs::path out = dir_ / "plane.json";
  ASSERT_EQ(run_vkray_in("convert " + scenes + "features/plane.json -o " + out.string(), dir_).status, 0);
  const std::string text = bytes_of(out);
  EXPECT_NE(text.find(R"("type": "plane")"), std::string::npos) << text;
  EXPECT_NE(text.find(R"("normal": [)"), std::string::npos) << text;
  const std::string render = " --device cpu --width 48 --height 36 --spp 2 -o ";
  ASSERT_EQ(run_vkray_in("render " + scenes + "features/plane.json" + render + (dir_ / "a.ppm").string(), dir_).status, 0);
  ASSERT_EQ(run_vkray_in("render " + out.string() + render + (dir_ / "b.ppm").string(), dir_).status, 0);
  EXPECT_EQ(bytes_of(dir_ / "a.ppm"), bytes_of(dir_ / "b.ppm"));
  for (const char* bad : {"plane-zero-normal.json", "plane-emissive.json"}) {
    VkrayRun run = run_vkray_in("render " + scenes + "bad/" + bad + render + (dir_ / "c.ppm").string(), dir_);
    EXPECT_EQ(run.status, 2) << bad;
    EXPECT_NE(run.err.find(std::string("bad/") + bad + ": shapes[1]."), std::string::npos) << run.err;
  }
  EXPECT_FALSE(fs::exists(dir_ / "c.ppm"));
}

TEST_F(Convert, OrthographicGltfCameraRendersTheSameImage) {
  const std::string gltf = vkray::test::external_scene("gltf/Cameras/glTF/Cameras.gltf").string();
  VKRAY_REQUIRE_EXTERNAL(gltf);
  const fs::path out = dir_ / "cameras.json";
  VkrayRun run = run_vkray_in("convert " + gltf + " --camera 1 -o " + out.string(), dir_);
  ASSERT_EQ(run.status, 0) << run.err;
  EXPECT_EQ(run.err.find("warning"), std::string::npos) << run.err;
  const std::string json = bytes_of(out);
  EXPECT_NE(json.find(R"("projection": "orthographic")"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("window": [)"), std::string::npos) << json;
  const std::string render = " --device cpu --width 24 --height 24 --spp 2 -o ";
  VkrayRun a = run_vkray_in("render " + gltf + " --camera 1" + render + (dir_ / "a.ppm").string(), dir_);
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(run_vkray_in("render " + out.string() + render + (dir_ / "b.ppm").string(), dir_).status, 0);
  EXPECT_EQ(bytes_of(dir_ / "a.ppm"), bytes_of(dir_ / "b.ppm"));
  // a camera that is not there: exit 2, nothing written
  const fs::path none = dir_ / "none.json";
  VkrayRun bad = run_vkray_in("convert " + gltf + " --camera 5 -o " + none.string(), dir_);
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("vkray: error: --camera 5: no camera has that index or name (cameras: 0, 1)"),
            std::string::npos)
      << bad.err;
  EXPECT_FALSE(fs::exists(none));
}
