// json_writer_test.cpp — the JSON writer (io/json_writer.h): every scene of
// round_trip_scenes.txt read, written and read again gives the same Scene
// field by field and the same image on the CPU reference; and the parts:
// numbers, names, spot and directional lights, nothing half-written.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <gtest/gtest.h>

#include "core/error.h"
#include "cpu/autofocus.h"
#include "cpu/cpu_renderer.h"
#include "external_scenes.h"
#include "io/json_scene.h"
#include "io/json_writer.h"
#include "io/load_scene.h"
#include "io/mesh_file.h"
#include "io/scene_compare.h"
#include "render/scene_buffers.h"

namespace fs = std::filesystem;
using namespace vkray;

namespace {

/// The lines of round_trip_scenes.txt that name a scene.
std::vector<std::string> round_trip_scenes() {
  std::ifstream in(VKRAY_SOURCE_DIR "/tests/io/round_trip_scenes.txt");
  std::vector<std::string> scenes;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    line.erase(std::remove_if(line.begin(), line.end(), ::isspace), line.end());
    if (!line.empty()) scenes.push_back(line);
  }
  return scenes;
}

/// A fresh folder under the temporary directory, removed with the object.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / ("vkray-writer-" + std::to_string(::getpid()) + "-" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

/// The scene rendered at 24 x 24 pixels, at most 4 spp, on the CPU reference.
Film render_small(const Scene& scene) {
  RenderConfig config = scene_render_config(scene);
  RenderSettings& settings = config.settings;
  settings.width = settings.height = 24;
  settings.spp = std::min(settings.spp, 4u);
  SceneBuffers buffers = compile_scene(scene, config);
  if (cpu::needs_autofocus(buffers)) cpu::resolve_autofocus(buffers);
  cpu::CpuRenderer renderer(buffers, config, 2);
  renderer.render_samples(settings.spp);
  return renderer.film();
}

std::string file_name_of(const std::string& path) {
  std::string name = fs::path(path).stem().string();
  std::replace_if(name.begin(), name.end(), [](char c) { return !std::isalnum(c); }, '_');
  return name;
}

class RoundTrip : public ::testing::TestWithParam<std::string> {};

} // namespace

TEST(RoundTripList, NamesScenesThatExist) {
  const auto scenes = round_trip_scenes();
  EXPECT_GE(scenes.size(), 15u);
  for (const std::string& scene : scenes)
    EXPECT_TRUE(fs::is_regular_file(VKRAY_SOURCE_DIR "/" + scene)) << scene;
}

TEST_P(RoundTrip, SameSceneAndSameImage) {
  VKRAY_REQUIRE_SCENE_FILES(GetParam());
  const Scene original = load_scene(VKRAY_SOURCE_DIR "/" + GetParam());
  TempDir dir(file_name_of(GetParam()));
  const fs::path out = dir.path / "converted.json";
  JsonWriteResult result = write_json_scene(original, out);
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
  // a PLY file per mesh, but meshes with vertex colours go inline
  std::vector<fs::path> mesh_files;
  for (std::size_t i = 0; i < original.meshes.size(); ++i)
    if (original.meshes[i].colors.empty())
      mesh_files.push_back(dir.path / ("converted-mesh" + std::to_string(i) + ".ply"));
  ASSERT_EQ(result.files.size(), mesh_files.size() + 1);
  EXPECT_EQ(result.files.back(), out);
  for (std::size_t i = 0; i < mesh_files.size(); ++i) EXPECT_EQ(result.files[i], mesh_files[i]);

  const Scene converted = load_json_scene(out);
  test::SceneComparer comparer;
  comparer.compare(original, converted);
  for (std::size_t i = 0; i < std::min<std::size_t>(comparer.differences.size(), 20); ++i)
    ADD_FAILURE() << comparer.differences[i];

  // no temporaries left: the folder holds exactly the files written
  std::size_t entries = std::distance(fs::directory_iterator(dir.path), fs::directory_iterator());
  EXPECT_EQ(entries, result.files.size());

  const Film a = render_small(original), b = render_small(converted);
  ASSERT_EQ(a.sums.size(), b.sums.size());
  std::size_t different = 0;
  float largest = 0;
  for (std::size_t i = 0; i < a.sums.size(); ++i) {
    different += a.sums[i] != b.sums[i];
    for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(a.sums[i][c] - b.sums[i][c]));
  }
  EXPECT_EQ(different, 0u) << "pixels that differ, of " << a.sums.size() << "; largest difference " << largest;
}

INSTANTIATE_TEST_SUITE_P(Scenes, RoundTrip, ::testing::ValuesIn(round_trip_scenes()),
                         [](const auto& param_info) { return file_name_of(param_info.param); });

// ---- The parts ------------------------------------------------------------------

namespace {

Scene one_sphere() {
  Scene scene;
  Material m;
  m.name = "red";
  scene.materials.push_back(m);
  Shape s;
  s.material = 0;
  scene.shapes.push_back(s);
  return scene;
}

Json to_json(const Scene& scene, std::vector<std::string>& warnings) {
  JsonFileNames files;
  for (std::size_t i = 0; i < scene.meshes.size(); ++i) files.mesh_files.push_back("m.ply");
  files.texture_files.resize(scene.textures.size());
  return scene_to_json(scene, files, warnings);
}

} // namespace

TEST(JsonWriter, FloatsReadBackBitForBit) {
  Scene scene = one_sphere();
  // the shortest decimal of each, and values where it would round twice
  const float values[] = {0.1f, 1.0f / 3.0f, 3.4028235e38f, 1.17549435e-38f, 1.4e-45f,
                          16777217.0f, -0.0f, 7.038531e-26f, 0.3f};
  for (float v : values) {
    scene.shapes[0].center = glm::vec3(v, -v, v * 0.5f);
    std::vector<std::string> warnings;
    const std::string text = to_json(scene, warnings).dump();
    const Scene back = parse_json_scene(text, "t.json");
    EXPECT_EQ(back.shapes[0].center, scene.shapes[0].center) << v;
  }
  std::vector<std::string> warnings;
  EXPECT_NE(to_json(one_sphere(), warnings).dump().find("\"radius\":1.0"), std::string::npos);
}

TEST(JsonWriter, NonFiniteNumbersAreInputErrors) {
  Scene scene = one_sphere();
  scene.shapes[0].radius = std::numeric_limits<float>::infinity();
  std::vector<std::string> warnings;
  try {
    to_json(scene, warnings);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "cannot write the number inf (JSON has no NaN or infinity)");
  }
}

TEST(JsonWriter, UniqueNames) {
  EXPECT_EQ(unique_names({"a", "", "a", "material 1", "a (2)", ""}, "material"),
            (std::vector<std::string>{"a", "material 1 (2)", "a (3)", "material 1", "a (2)",
                                      "material 5"}));
  Scene scene = one_sphere();
  scene.materials.push_back(scene.materials[0]); // "red" twice
  scene.shapes[0].material = 1;
  std::vector<std::string> warnings;
  const Json j = to_json(scene, warnings);
  EXPECT_TRUE(j["materials"].contains("red (2)"));
  EXPECT_EQ(j["shapes"][0]["material"], "red (2)");
}

TEST(JsonWriter, SpotAndDirectionalLights) {
  Scene scene = one_sphere();
  Light spot;
  spot.type = LightType::spot;
  spot.position = {1, 2, 3};
  spot.direction = {0, -1, 0};
  spot.cos_inner = 0.5f; // 60 degrees
  spot.cos_outer = 0.0f; // 90 degrees
  spot.spot_exponent = 4;
  Light sun;
  sun.type = LightType::directional;
  sun.direction = {0, 0, -1};
  sun.intensity = {2, 2, 2};
  scene.lights = {spot, sun};
  std::vector<std::string> warnings;
  const Json j = to_json(scene, warnings);
  const Json expected_spot = Json::parse(R"({"type": "spot", "position": [1.0, 2.0, 3.0],
    "direction": [0.0, -1.0, 0.0], "intensity": [1.0, 1.0, 1.0], "inner_angle": 60.0,
    "outer_angle": 90.0, "falloff_exponent": 4.0, "attenuation": [0.0, 0.0, 1.0]})");
  EXPECT_EQ(j["lights"][0], expected_spot);
  EXPECT_EQ(j["lights"][1], Json::parse(R"({"type": "directional", "direction": [0.0, 0.0, -1.0],
    "irradiance": [2.0, 2.0, 2.0]})"));
}

TEST(JsonWriter, WarnsWhatTheFormatCannotSay) {
  Scene scene = one_sphere();
  scene.materials[0].roughness = 0.5f;
  scene.materials[0].glossiness = 100; // not 2 / r^2 - 2 = 6
  scene.settings.textures = false;
  scene.shapes.push_back(Shape{}); // no material
  std::vector<std::string> warnings;
  const Json j = to_json(scene, warnings);
  EXPECT_EQ(j["materials"]["red"]["roughness"], 0.5);
  EXPECT_EQ(j["materials"]["red"]["glossiness"], 100) << "not 2 / r^2 - 2 = 6: written after the roughness";
  EXPECT_FALSE(j["shapes"][1].contains("material"));
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "shapes without a material are written without one: they read back "
                         "with the material \"default\"");
  EXPECT_EQ(warnings[1], "render: textures off is not written (use --no-textures)");
}

TEST(JsonWriter, AMeshUsedTwiceIsWrittenOnce) {
  TempDir dir("twice");
  Scene scene = one_sphere();
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.uvs = {{0, 0}, {1, 0}, {0, 1}};
  mesh.triangles = {{0, 1, 2}};
  scene.meshes.push_back(mesh);
  for (float x : {0.0f, 2.0f}) {
    Shape s;
    s.type = ShapeType::mesh;
    s.mesh = 0;
    s.material = 0;
    s.transform[3] = glm::vec4(x, 0, 0, 1);
    scene.shapes.push_back(s);
  }
  JsonWriteResult result = write_json_scene(scene, dir.path / "two.json");
  ASSERT_EQ(result.files.size(), 2u);
  EXPECT_EQ(result.files[0], dir.path / "two-mesh0.ply");
  const MeshFile back = load_mesh_file(result.files[0]);
  ASSERT_EQ(back.meshes.size(), 1u);
  EXPECT_EQ(back.meshes[0].positions, mesh.positions);
  EXPECT_TRUE(back.meshes[0].normals.empty());
  EXPECT_EQ(back.meshes[0].uvs, mesh.uvs);
  EXPECT_EQ(back.meshes[0].triangles, mesh.triangles);
  const Scene converted = load_json_scene(dir.path / "two.json");
  ASSERT_EQ(converted.shapes.size(), 3u);
  EXPECT_EQ(converted.shapes[1].mesh, 0);
  EXPECT_EQ(converted.shapes[2].mesh, 0);
  EXPECT_EQ(converted.shapes[2].transform[3], glm::vec4(2, 0, 0, 1));
}

TEST(JsonWriter, AFailedWriteLeavesNothing) {
  TempDir dir("failed");
  Scene scene = one_sphere();
  scene.shapes[0].radius = std::nanf(""); // the JSON cannot hold it
  Mesh mesh;
  mesh.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  mesh.triangles = {{0, 1, 2}};
  scene.meshes.push_back(mesh);
  EXPECT_THROW(write_json_scene(scene, dir.path / "bad.json"), InputError);
  EXPECT_TRUE(fs::is_empty(dir.path));
  // a folder where the JSON should go: the rename fails after the PLY is written
  scene.shapes[0].radius = 1;
  fs::create_directories(dir.path / "taken.json" / "x");
  EXPECT_THROW(write_json_scene(scene, dir.path / "taken.json"), RuntimeError);
  EXPECT_FALSE(fs::exists(dir.path / "taken-mesh0.ply"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST(JsonWriter, OrthographicCameraRoundTrips) {
  Scene scene = one_sphere();
  scene.camera.model = CameraModel::orthographic;
  scene.camera.position = {0.1f, 2, 7};
  scene.camera.forward = glm::normalize(glm::vec3(0.1f, -0.3f, -1));
  scene.camera.window = {1.3f, -0.7f, -0.4f, 1.1f}; // off-centre and mirrored
  scene.camera.aperture_radius = 0.05f;
  scene.camera.focus_distance = 6.5f;
  std::vector<std::string> warnings;
  const Json j = to_json(scene, warnings);
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_EQ(j["camera"]["projection"], "orthographic");
  EXPECT_FALSE(j["camera"].contains("fov"));
  const Scene back = parse_json_scene(j.dump(), "t.json");
  test::SceneComparer comparer;
  comparer.compare(scene, back);
  for (const std::string& d : comparer.differences) ADD_FAILURE() << d;
}

TEST(JsonWriter, TheGltfOrthographicCameraRoundTrips) {
  const fs::path gltf = test::external_scene("gltf/Cameras/glTF/Cameras.gltf");
  VKRAY_REQUIRE_EXTERNAL(gltf);
  Scene original = load_scene(gltf);
  select_camera(original, "1");
  TempDir dir("gltf-ortho");
  JsonWriteResult result = write_json_scene(original, dir.path / "cameras.json");
  EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
  Scene converted = load_json_scene(dir.path / "cameras.json");
  EXPECT_EQ(converted.camera.model, CameraModel::orthographic);
  test::SceneComparer comparer;
  comparer.compare(original, converted);
  for (const std::string& d : comparer.differences) ADD_FAILURE() << d;
  const Film a = render_small(original), b = render_small(converted);
  EXPECT_EQ(a.sums, b.sums);
}
