// json_errors_test.cpp — bad JSON scenes written inline: each gives its exact
// one-line message naming the file and the JSON path (or line:column); a
// missing file and an unknown extension. The files of scenes/bad/ are checked
// in json_bad_scenes_test.cpp.
#include "io/json_test_util.h"

namespace vkray {
namespace {

using namespace test_json;

// ---- Errors not covered by scenes/bad/ ----------------------------------------------

TEST(JsonSceneErrors, Inline) {
  const std::string camera_up =
      R"({"position": [0, 0, 0], "direction": [0, 1, 0], "up": [0, -3, 0]})";
  const std::map<std::string, std::string> cases = {
      {"[]", "x.json: (root): expected an object, got an empty array"},
      {"", "x.json:1:1: malformed JSON: "},
      {R"({"format": "vkray-scene", "version": 1})", "x.json: camera: missing required field"},
      {R"({"format": "vkray-scene", "version": "1"})",
       R"(x.json: version: expected an integer, got string "1")"},
      {scene_text("", R"({"position": [0, 0, 0]})"),
       "x.json: camera: missing look_at or direction"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 0]})"),
       "x.json: camera.direction: must be nonzero"},
      {scene_text("", camera_up), "x.json: camera.up: must not be parallel to the view direction"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "sensor_fit": "auto"})"),
       "x.json: camera.sensor_fit: only allowed together with focal_length_mm"},
      {scene_text(
           "",
           R"({"position": [0, 0, 0], "direction": [0, 0, 1], "focal_length_mm": 50, "sensor_fit": "fill"})"),
       R"(x.json: camera.sensor_fit: unknown value "fill" (expected one of: auto, horizontal, vertical))"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "parallel"})"),
       R"(x.json: camera.projection: unknown value "parallel" (expected one of: perspective, orthographic))"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "orthographic"})"),
       "x.json: camera.window: missing required field (an orthographic camera's film, [left, right, "
       "bottom, top] in world units)"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "orthographic", )"
                      R"("window": [-1, 1, -1, 1], "fov": 30})"),
       "x.json: camera.fov: not allowed with an orthographic projection (its film is the window)"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "orthographic", )"
                      R"("window": [-1, 1, -1, 1], "focal_length_mm": 50})"),
       "x.json: camera.focal_length_mm: not allowed with an orthographic projection (its film is the "
       "window)"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "window": [-1, 1, -1, 1]})"),
       R"(x.json: camera.window: only allowed together with "projection": "orthographic")"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "orthographic", )"
                      R"("window": [-1, 1, 2]})"),
       "x.json: camera.window: expected an array of 4 numbers (left, right, bottom, top), got an "
       "array of 3 elements"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "orthographic", )"
                      R"("window": [-1, 1, 2, 2]})"),
       "x.json: camera.window: expected left != right and bottom != top, got [-1, 1, 2, 2]"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "orthographic", )"
                      R"("window": [-3e38, 3e38, -1, 1]})"),
       "x.json: camera.window: is too large to represent in single precision, got [-3e+38, 3e+38, -1, "
       "1]"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "projection": "orthographic", )"
                      R"("window": [-1, "1", -1, 1]})"),
       R"(x.json: camera.window[1]: expected a number, got string "1")"},
      {scene_text("", R"({"position": [0, 0, 0], "direction": [0, 0, 1], "resolution": [640]})"),
       "x.json: camera.resolution: expected an array of 2 integers (width, height), got an array "
       "of 1 element"},
      {scene_text(R"(, "background": "white")"),
       R"(x.json: background: expected an array of 3 numbers or an object, got string "white")"},
      {scene_text(R"(, "background": {"type": "gradient", "top": [1, 1, 1], "color": [0, 0, 0]})"),
       "x.json: background.color: unknown key (expected one of: type, top, bottom)"},
      {scene_text(R"(, "materials": {"a b": {"shininess": -1}})"),
       R"(x.json: materials["a b"].shininess: must be >= 0, got -1)"},
      {scene_text(R"(, "materials": [])"),
       "x.json: materials: expected an object, got an empty array"},
      {scene_text(R"(, "lights": [{"type": "laser"}])"),
       R"(x.json: lights[0].type: unknown value "laser" (expected one of: point, sphere, spot, directional, square, rectangle, disk))"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "intensity": [1, 1, 1]}])"),
       "x.json: lights[0]: missing look_at or direction (give exactly one)"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "look_at": [0, 1, 0], "intensity": [1, 1, 1]}])"),
       "x.json: lights[0].look_at: must differ from position"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "outer_angle": 0}])"),
       "x.json: lights[0].outer_angle: must be in (0, 90] degrees, got 0"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "inner_angle": -5}])"),
       "x.json: lights[0].inner_angle: must be in [0, 90] degrees, got -5"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "falloff_exponent": -1}])"),
       "x.json: lights[0].falloff_exponent: must be >= 0, got -1"},
      {scene_text(R"(, "lights": [{"type": "spot", "position": [0, 1, 0], "direction": [0, -1, 0],)"
                  R"( "intensity": [1, 1, 1], "radius": 1}])"),
       "x.json: lights[0].radius: unknown key (expected one of: type, position, direction, look_at, "
       "intensity, attenuation, inner_angle, outer_angle, falloff_exponent)"},
      {scene_text(R"(, "lights": [{"type": "directional", "direction": [0, 0, 0], "irradiance": [1, 1, 1]}])"),
       "x.json: lights[0].direction: must be a nonzero vector"},
      {scene_text(R"(, "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": [1, 1, 1]}])"),
       "x.json: lights[0].intensity: unknown key (expected one of: type, direction, irradiance)"},
      {scene_text(
           R"(, "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}])"),
       R"(x.json: shapes[0].material: unknown material "m" (no materials are defined))"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "center": [0, 0, 1e39], "radius": 1}])"),
       "x.json: shapes[0].center[2]: number too large for single precision, got 1e+39"},
      {scene_text(R"(, "shapes": [{"center": [0, 0, 0]}])"),
       "x.json: shapes[0].type: missing required field"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": -0.3}])"),
       "x.json: shapes[0].radius: must be > 0, got -0.3"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [], "indices": []}])"),
       "x.json: shapes[0].vertices: must contain at least one vertex"},
      {scene_text(R"(, "render": {"seed": 4294967296})"),
       "x.json: render.seed: must be <= 4294967295, got 4294967296"},
      {scene_text(R"(, "render": {"shadow_epsilon": -1})"),
       "x.json: render.shadow_epsilon: must be >= 0, got -1"},
      {scene_text(R"(, "render": {"max_depth": 0})"),
       "x.json: render.max_depth: must be >= 1, got 0"},
      {scene_text(R"(, "render": {"spp": true})"),
       "x.json: render.spp: expected an integer, got boolean true"},
      {scene_text(R"(, "render": {"aovs": ["albedo", "position"]})"),
       R"(x.json: render.aovs[1]: unknown value "position" (expected one of: albedo, normal, depth))"},
      {scene_text(R"(, "render": {"aovs": ["normal", "normal"]})"),
       R"(x.json: render.aovs[1]: "normal" is listed twice)"},
      {scene_text(R"(, "render": {"aovs": "albedo"})"),
       R"(x.json: render.aovs: expected an array, got string "albedo")"},
      {scene_text(R"(, "render": {"aov": ["albedo"]})"),
       "x.json: render.aov: unknown key (expected one of: width, height, spp, max_depth, integrator, "
       "seed, shadow_epsilon, aa, filter, filter_radius, gaussian_sigma, soft_shadows, glossy_samples, "
       "shutter, motion_blur, rr_depth, clamp, aovs, tonemap, nee, mis, rr, fps, shade_exits)"},
      {scene_text(R"(, "render": {"tonemap": "reinhard"})"),
       R"(x.json: render.tonemap: expected an object, got string "reinhard")"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "filmic"}})"),
       R"(x.json: render.tonemap.operator: unknown value "filmic" (expected one of: clamp, reinhard, aces))"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "white": 2}})"),
       "x.json: render.tonemap.white: unknown key (expected one of: operator, exposure, key, burn, delta, gamma)"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "key": 0}})"),
       "x.json: render.tonemap.key: must be > 0, got 0"},
      {scene_text(R"(, "render": {"nee": 0})"), "x.json: render.nee: expected true or false, got number 0"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "burn": 150}})"),
       "x.json: render.tonemap.burn: must be in [0, 100], got 150"},
      {scene_text(R"(, "render": {"tonemap": {"gamma": -2.2}})"),
       "x.json: render.tonemap.gamma: must be > 0, got -2.2"},
      {scene_text(R"(, "render": {"tonemap": {"exposure": "1"}})"),
       R"(x.json: render.tonemap.exposure: expected a number, got string "1")"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "aces", "key": 0.3}})"),
       R"(x.json: render.tonemap.key: applies to operator "reinhard" only, not "aces")"},
      {scene_text(R"(, "render": {"tonemap": {"burn": 10}})"),
       R"(x.json: render.tonemap.burn: applies to operator "reinhard" only, not "clamp")"},
      {scene_text(R"(, "render": {"tonemap": {"delta": 1e-6}})"),
       R"(x.json: render.tonemap.delta: applies to operator "reinhard" only, not "clamp")"},
      {scene_text(R"(, "render": {"tonemap": {"operator": "reinhard", "delta": 0}})"),
       "x.json: render.tonemap.delta: must be > 0, got 0"},
      {scene_text(
           R"(, "shapes": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}, [1, {"a": 1, "a": 2}]])"),
       "x.json: shapes[1][1].a: duplicate key"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": [{"scale": [1, 0, 1]}]}])"),
       "x.json: shapes[0].transform[0].scale: scale factors must be nonzero"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": [{"quaternion": [0, 0, 0, 0]}]}])"),
       "x.json: shapes[0].transform[0].quaternion: must be nonzero"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": {"scale": 2}}])"),
       "x.json: shapes[0].transform: expected an array"},
      {scene_text(R"(, "shapes": [{"type": "sphere", "radius": 1, "transform": [{"rotate": {"axis": [0, 1, 0]}}]}])"),
       "x.json: shapes[0].transform[0].rotate.degrees: missing required field"},
      {scene_text(R"(, "nodes": [{"transform": [{"matrix": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0]]}]}])"),
       "x.json: nodes[0].transform[0].matrix: expected an array of 4 rows, got an array of 3 elements"},
      {scene_text(R"(, "nodes": [{"name": 3}])"), "x.json: nodes[0].name: expected a string"},
      {scene_text(R"(, "nodes": {})"), "x.json: nodes: expected an array"},
      {scene_text(R"(, "meshes": {"m": {"file": "m.obj", "vertices": []}})"),
       "x.json: meshes.m.vertices: unknown key (expected one of: file, smooth_normals)"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "mesh": "m", "vertices": []}])"),
       "x.json: shapes[0].vertices: unknown key (expected one of: type, material, transform, transform_end, velocity, keyframes, mesh)"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "normals": [[0, 0, 0]]}])"),
       "x.json: shapes[0].normals[0]: a normal must be nonzero"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "uvs": [[0, 0, 0]]}])"),
       "x.json: shapes[0].uvs[0]: expected an array of 2 numbers [u, v], got an array of 3 elements"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": [[1, 0.5]]}])"),
       "x.json: shapes[0].colors[0]: expected an array of 3 or 4 numbers [r, g, b] or [r, g, b, a], got an array of 2 elements"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": [[1, -0.5, 0]]}])"),
       "x.json: shapes[0].colors[0][1]: must be >= 0, got -0.5"},
      {scene_text(R"(, "shapes": [{"type": "mesh", "vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": [[1, 1, 1, 2]]}])"),
       "x.json: shapes[0].colors[0][3]: alpha must be <= 1, got 2"},
      {scene_text(R"(, "meshes": {"m": {"vertices": [[0, 0, 0]], "indices": [[0, 0, 0]], "colors": {}}})"),
       "x.json: meshes.m.colors: expected an array"},
      {scene_text(R"(, "shapes": [{"type": "cone", "radius": 1, "height": 1, "inner_radius": 0.5}])"),
       "x.json: shapes[0].inner_radius: unknown key (expected one of: type, material, transform, transform_end, velocity, keyframes, radius, height, top_radius, capped)"},
      {"{\n  \"a\": [1,\n        2,,\n]}",
       "x.json:3:11: malformed JSON: syntax error while parsing value"},
  };
  for (const auto& [text, expected] : cases) {
    SCOPED_TRACE(text);
    std::string message = parse_error(text);
    EXPECT_NE(message.find(expected), std::string::npos) << "message: " << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
  }
}

TEST(JsonSceneErrors, MissingFile) {
  fs::path path = source_dir / "scenes/no-such-scene.json";
  try {
    load_json_scene(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()).rfind(path.string() + ": cannot open file", 0), 0u)
        << error.what();
  }
}

TEST(JsonSceneErrors, LoadSceneDispatchesOnExtension) {
  try {
    load_scene("scene.xyz");
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "scene.xyz: unsupported scene format '.xyz' (supported: .json, .gltf, .glb, .lua (CS488), .xml (CENG795))");
  }
  EXPECT_THROW(load_scene("scene"), InputError);

  fs::path path = fs::path(testing::TempDir()) / "vkray_json_scene_test_upper.JSON";
  {
    std::ofstream out(path);
    out << scene_text();
  }
  EXPECT_NO_THROW(load_scene(path)) << "the extension is case-insensitive";
  fs::remove(path);
}

} // namespace
} // namespace vkray
