// gltf_cameras_test.cpp — glTF cameras on small models written by the tests:
// an orthographic camera's film (xmag and ymag as half-extents, times its
// node's scale) and frame, its errors, and `--camera` over cameras that no
// node places. The Khronos Cameras sample: gltf_scene_test.cpp.
#include <gtest/gtest.h>

#include "gltf_test_util.h"

namespace vkray {
namespace {

using namespace test_gltf;
void expect_near3(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

class GltfCameras : public GltfFileTest {
protected:
  /// The triangle with `cameras`, the first placed by a node under a parent
  /// turned 90° about +y (quaternion (0, sin 45°, 0, cos 45°)) and moved by
  /// (0, 2, 0), the node itself moved by (1, 0, 0) and scaled by (2, 3, 4).
  static json with_cameras(const json& cameras) {
    json m = triangle();
    m["cameras"] = cameras;
    m["scenes"][0]["nodes"] = {0, 1};
    m["nodes"].push_back(json::parse(R"({"translation": [0, 2, 0],
      "rotation": [0, 0.70710678, 0, 0.70710678], "children": [2]})"));
    m["nodes"].push_back(
        json::parse(R"({"translation": [1, 0, 0], "scale": [2, 3, 4], "camera": 0})"));
    return m;
  }
};

} // namespace

TEST_F(GltfCameras, OrthographicFilmIsScaledByItsNode) {
  json m = with_cameras(json::parse(R"([{"name": "top", "type": "orthographic",
    "orthographic": {"xmag": 1.5, "ymag": 0.5, "znear": 0.1, "zfar": 100}}])"));
  const GltfImport imported = import_gltf(write("ortho.gltf", m.dump()), "ortho.gltf");
  const Scene& s = imported.scene;
  ASSERT_EQ(s.cameras.size(), 1u);
  EXPECT_EQ(s.cameras[0].name, "top");
  EXPECT_TRUE(s.cameras[0].unusable.empty());
  // the default camera is the one placed; its film 2 xmag x 2 ymag times the scale (2, 3)
  EXPECT_EQ(s.camera.model, CameraModel::orthographic);
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(s.camera.window[i], (glm::vec4(-3, 3, -1.5f, 1.5f))[i], 1e-6f) << i;
  // the node's origin (1, 0, 0) turned to (0, 0, -1), plus (0, 2, 0); its -Z turned to -X
  expect_near3(s.camera.position, {0, 2, -1});
  expect_near3(s.camera.forward, {-1, 0, 0});
  expect_near3(s.camera.up, {0, 1, 0});
  EXPECT_FALSE(has_note(imported, "no camera"));
}

TEST_F(GltfCameras, OrthographicMagnificationMustBeNonzero) {
  EXPECT_EQ(error_of([](json& m) {
              m = with_cameras(json::parse(
                  R"([{"type": "orthographic", "orthographic": {"xmag": 0, "ymag": 1, "znear": 0, "zfar": 1}}])"));
            }),
            "bad.gltf: cameras[0].orthographic.xmag: must be nonzero, got 0.000000");
  EXPECT_EQ(error_of([](json& m) {
              m = with_cameras(json::parse(
                  R"([{"type": "orthographic", "orthographic": {"xmag": 1, "ymag": 0, "znear": 0, "zfar": 1}}])"));
            }),
            "bad.gltf: cameras[0].orthographic.ymag: must be nonzero, got 0.000000");
}

TEST_F(GltfCameras, NegativeMagnificationMirrors) {
  // glTF says xmag SHOULD NOT be negative; the projection matrix then mirrors x
  json m = with_cameras(json::parse(R"([{"type": "orthographic",
    "orthographic": {"xmag": -1, "ymag": 1, "znear": 0, "zfar": 10}}])"));
  const Scene s = import_gltf(write("mirror.gltf", m.dump()), "mirror.gltf").scene;
  EXPECT_EQ(s.camera.window.x, 2.0f);
  EXPECT_EQ(s.camera.window.y, -2.0f);
}

TEST_F(GltfCameras, ACameraNoNodePlacesIsListedButUnusable) {
  json m = with_cameras(json::parse(R"([
    {"type": "perspective", "perspective": {"yfov": 0.5, "znear": 0.1}},
    {"name": "spare", "type": "orthographic", "orthographic": {"xmag": 1, "ymag": 1, "znear": 0, "zfar": 1}}])"));
  Scene s = import_gltf(write("two.gltf", m.dump()), "two.gltf").scene;
  ASSERT_EQ(s.cameras.size(), 2u);
  EXPECT_EQ(s.cameras[1].unusable, "is placed by no node of the scene");
  try {
    select_camera(s, "spare");
    ADD_FAILURE() << "camera 1 has no place";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "--camera spare: camera 1 is placed by no node of the scene");
  }
  try {
    select_camera(s, "2");
    ADD_FAILURE() << "there is no camera 2";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "--camera 2: no camera has that index or name (cameras: 0, 1 'spare' (unusable))");
  }
  select_camera(s, "0");
  EXPECT_EQ(s.camera.model, CameraModel::fov);
}

} // namespace vkray
