// json_bad_scenes_test.cpp — every file in scenes/bad/ fails with the exact
// message it is meant to give (the table below), and scenes/bad/README.md
// lists every file.
#include "io/json_test_util.h"

#include <set>

namespace vkray {
namespace {

using namespace test_json;

// ---- scenes/bad/ -------------------------------------------------------------------

/// Each bad scene and the part of its message after "FILE" that names the
/// JSON path (or line:column) and the problem.
const std::map<std::string, std::string> bad_scenes = {
    {"attenuation-all-zero.json", ": lights[0].attenuation: must not be all zero"},
    {"directional-with-attenuation.json",
     ": lights[1].attenuation: unknown key (expected one of: type, direction, irradiance)"},
    {"spot-inner-above-outer.json",
     ": lights[0].inner_angle: must not be more than outer_angle (30 degrees), got 40"},
    {"spot-outer-angle-too-wide.json", ": lights[0].outer_angle: must be in (0, 90] degrees, got 120"},
    {"bad-format.json", R"(: format: expected "vkray-scene", got string "vkray")"},
    {"bad-version.json", ": version: unsupported version 2 (this vkray reads version 1)"},
    {"box-min-not-below-max.json",
     ": shapes[2].max: must exceed min on every axis (y: min 0, max 0)"},
    {"capped-not-boolean.json",
     R"(: shapes[1].capped: expected true or false, got string "false")"},
    {"cone-negative-top-radius.json", ": shapes[1].top_radius: must be >= 0, got -0.2"},
    {"cylinder-zero-height.json", ": shapes[1].height: must be > 0, got 0"},
    {"degenerate-quad.json", ": shapes[0].edge_v: must be nonzero and not parallel to edge_u"},
    {"disk-inner-radius-too-large.json",
     ": shapes[1].inner_radius: must be in [0, radius), got 0.6"},
    {"plane-zero-normal.json", ": shapes[1].normal: must be nonzero (the plane would face no way)"},
    {"plane-emissive.json",
     R"(: shapes[1].material: material "glow" has an emission, and a plane cannot emit (it is infinite: )"
     "it has no area to sample); use a quad or a disk"},
    {"duplicate-key.json", ": materials.red: duplicate key"},
    {"empty-mesh.json", ": shapes[2].indices: must contain at least one triangle"},
    {"fov-and-focal-length.json", ": camera: give either fov or focal_length_mm, not both"},
    {"fov-out-of-range.json", ": camera.fov: must be in (0, 180) degrees, got 180"},
    {"fractional-spp.json", ": render.spp: must be an integer, got 1.5"},
    {"orthographic-empty-window.json",
     ": camera.window: expected left != right and bottom != top, got [1.5, 1.5, -1, 1]"},
    {"look-at-and-direction.json", ": camera: give either look_at or direction, not both"},
    {"look-at-equals-position.json", ": camera.look_at: must differ from camera.position"},
    {"malformed-json.json", ":4:10: malformed JSON: syntax error while parsing object"},
    {"matrix-bad-last-row.json",
     ": shapes[1].transform[0].matrix[3]: the last row of an affine matrix is [0, 0, 0, 1]"},
    {"mesh-index-out-of-range.json",
     ": shapes[2].indices[1][2]: vertex index 3 out of range (the mesh has 3 vertices"},
    {"mesh-indices-wrong-length.json",
     ": shapes[2].indices[1]: expected an array of 3 vertex indices, got an array of 2 elements"},
    {"mesh-negative-index.json", ": shapes[2].indices[0][1]: must be >= 0, got -1"},
    {"mesh-colors-count.json", ": shapes[1].colors: must have one entry per vertex (3), got 2"},
    {"mesh-color-not-rgb.json",
     R"(: shapes[1].colors[2]: expected an array of 3 or 4 numbers [r, g, b] or [r, g, b, a], got string "blue")"},
    {"mesh-normals-count.json", ": shapes[1].normals: must have one entry per vertex (3), got 2"},
    {"mesh-smooth-normals-crease.json",
     ": shapes[1].smooth_normals.crease_angle: expected degrees from 0 to 180, got 200"},
    {"missing-format.json", ": format: missing required field"},
    {"missing-mesh-file.json", ": shapes[1].file: mesh file "},
    {"missing-required-field.json", ": camera.position: missing required field"},
    {"mistyped-field.json", R"(: shapes[1].radius: expected a number, got string "0.5")"},
    {"nan-string.json", R"(: camera.fov: expected a number, got string "NaN")"},
    {"negative-color.json", ": materials.red.diffuse[0]: must be >= 0, got -0.5"},
    {"negative-light-intensity.json", ": lights[0].intensity[1]: must be >= 0, got -5"},
    {"negative-radius.json", ": shapes[2].radius: must be > 0, got -1"},
    {"node-unknown-key.json",
     ": nodes[0].children[0].shape: unknown key (expected one of: name, transform, transform_end, "
     "keyframes, shapes, children)"},
    {"number-overflow.json", ":5:66: malformed JSON: number overflow parsing '1e999'"},
    {"rotate-zero-axis.json", ": shapes[1].transform[0].rotate.axis: must be nonzero"},
    {"singular-transform.json", ": shapes[1].transform: the transform is singular (determinant 0)"},
    {"torus-minor-not-below-major.json",
     ": shapes[1].minor_radius: must be less than major_radius (0.5)"},
    {"transform-operation-two-keys.json",
     ": shapes[1].transform[0]: an operation has exactly one key: translate, scale, rotate, quaternion or matrix"},
    {"transform-end-singular.json",
     ": shapes[1].transform_end: the transform is singular (determinant 0)"},
    {"unknown-integrator.json",
     R"(: render.integrator: unknown integrator "photon-mapping" (expected one of: whitted, path, normals, heatmap, bounds))"},
    {"unknown-key-nested.json",
     ": shapes[1].radiuss: unknown key (expected one of: type, material, transform, transform_end, "
     "velocity, keyframes, center, radius)"},
    {"unknown-key-top-level.json", ": lightz: unknown key (expected one of: $schema, format,"},
    {"unknown-material-key.json",
     ": materials.red.kd: unknown key (expected one of: type, ambient, diffuse, specular, shininess, "
     "reflectivity, transparency, ior, absorption, fresnel, eta, k, glossiness, roughness, "
     "diffuse_texture, specular_texture, emission_texture, normal_map, bump_map, bump_scale, "
     "emission, bsdf, metallic, sigma, alpha_mode, alpha, alpha_cutoff)"},
    {"unknown-material.json",
     R"(: shapes[1].material: unknown material "bleu" (defined: red, blue))"},
    {"unknown-named-mesh.json",
     R"(: shapes[1].mesh: unknown mesh "tri" (defined: triangle))"},
    {"unknown-shape-type.json",
     R"(: shapes[1].type: unknown value "teapot" (expected one of: sphere, box, quad, disk, cylinder, cone, torus, mesh, plane))"},
    {"unknown-transform-operation.json",
     ": shapes[1].transform[0].shear: unknown key (expected one of: translate, scale, rotate, quaternion, matrix)"},
    {"up-parallel-to-view.json",
     ": camera.up: the default [0, 1, 0] is parallel to the view direction"},
    {"velocity-wrong-length.json",
     ": shapes[1].velocity: expected an array of 3 numbers, got an array of 2 elements"},
    {"wrong-vector-length.json",
     ": camera.position: expected an array of 3 numbers, got an array of 2 elements"},
    {"zero-radius.json", ": shapes[1].radius: must be > 0, got 0"},
    {"zero-width.json", ": render.width: must be >= 1, got 0"},
    {"missing-texture-file.json",
     ": textures.wood.file: image file "},
    {"noise-zero-octaves.json",
     ": textures.clouds.octaves: must be >= 1, got 0"},
    {"texture-unknown-wrap.json",
     R"(: textures.wood.wrap: unknown value "tile" (expected one of: repeat, clamp, mirror))"},
    {"unknown-background-texture.json",
     R"(: background.texture: unknown texture "skye" (defined: sky))"},
    {"unknown-texture-type.json",
     R"(: textures.wood.type: unknown value "marble" (expected one of: image, checker, noise))"},
    {"unknown-texture.json",
     R"(: materials.red.diffuse_texture: unknown texture "wod" (defined: wood))"},
};

TEST(JsonSceneBad, EveryFileFailsWithItsMessage) {
  std::set<std::string> seen;
  for (const auto& entry : fs::directory_iterator(source_dir / "scenes/bad")) {
    if (entry.path().extension() != ".json") continue;
    std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    seen.insert(name);
    auto expected = bad_scenes.find(name);
    if (expected == bad_scenes.end()) {
      ADD_FAILURE() << "scenes/bad/" << name << " has no expected message in bad_scenes";
      continue;
    }
    try {
      load_scene(entry.path());
      ADD_FAILURE() << "loaded without error";
    } catch (const InputError& error) {
      std::string message = error.what();
      EXPECT_EQ(message.rfind(entry.path().string() + expected->second, 0), 0u)
          << "message:  " << message << "\nexpected: " << entry.path().string() << expected->second;
      EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    }
  }
  for (const auto& [name, message] : bad_scenes)
    EXPECT_TRUE(seen.count(name)) << "bad_scenes lists " << name << ", which scenes/bad/ lacks";
}

TEST(JsonSceneBad, MissingMeshFileIsLookedForBesideTheScene) {
  fs::path path = source_dir / "scenes/bad/missing-mesh-file.json";
  try {
    load_scene(path);
    FAIL() << "no error";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              path.string() + ": shapes[1].file: mesh file " +
                  (path.parent_path() / "no-such-mesh.obj").string() + " does not exist");
  }
}

TEST(JsonSceneBad, ReadmeListsEveryFile) {
  std::ifstream in(source_dir / "scenes/bad/README.md");
  ASSERT_TRUE(in) << "scenes/bad/README.md is missing";
  std::stringstream readme;
  readme << in.rdbuf();
  for (const auto& [name, message] : bad_scenes)
    EXPECT_NE(readme.str().find(name), std::string::npos) << "README.md does not list " << name;
}

} // namespace
} // namespace vkray
