// xml_scene_test.cpp — the CENG795 importer's mapping onto the scene model,
// on the two test files in tests/io/ceng795/ (the 2021 and the 2019 forms:
// every element the course scenes do not have), the warnings for what vkray
// cannot honour yet, and the asymmetric-frustum camera it needs.
#include <cmath>

#include <gtest/gtest.h>
#include <glm/gtc/matrix_transform.hpp>

#include "core/color.h"
#include "core/error.h"
#include "core/file.h"
#include "cpu/camera.h"
#include "io/load_scene.h"
#include "io/xml_scene.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

const std::string data_dir = VKRAY_SOURCE_DIR "/tests/io/ceng795/";

XmlSceneImport import(const std::string& name) {
  return parse_xml_scene(read_input_file(data_dir + name, name), name, data_dir);
}

void expect_vec3(glm::vec3 actual, glm::vec3 expected, float tolerance = 1e-5f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

glm::vec3 apply(const glm::mat4& m, glm::vec3 p) { return glm::vec3(m * glm::vec4(p, 1)); }

const Material& material_named(const Scene& s, const std::string& name) {
  for (const Material& m : s.materials)
    if (m.name == name) return m;
  throw std::runtime_error("no material " + name);
}

TEST(XmlScene2021, CameraToneMapAndRenderer) {
  Scene s = import("features-2021.xml").scene;
  EXPECT_EQ(s.settings.width, 320u);
  EXPECT_EQ(s.settings.height, 240u);
  EXPECT_EQ(s.settings.spp, 16u);
  EXPECT_EQ(s.settings.max_depth, 6u); // MaxRecursionDepth 4, path tracing with NEE: + 2
  EXPECT_FLOAT_EQ(s.settings.shadow_epsilon, 0.01f);
  EXPECT_EQ(s.camera.model, CameraModel::fov);
  EXPECT_FLOAT_EQ(s.camera.fov_y_degrees, 60);
  expect_vec3(s.camera.position, {0, 0, 10});
  expect_vec3(s.camera.forward, {0, 0, -1});
  EXPECT_FLOAT_EQ(s.camera.aperture_radius, 0.25f);
  EXPECT_FLOAT_EQ(s.camera.focus_distance.value(), 10);
  EXPECT_EQ(s.settings.tone_map.op, ToneMapOperator::reinhard);
  EXPECT_FLOAT_EQ(s.settings.tone_map.key, 0.18f);
  EXPECT_FLOAT_EQ(s.settings.tone_map.burn_percent, 1);
  EXPECT_EQ(s.settings.tone_map.encoding, DisplayEncoding::gamma);
  EXPECT_FLOAT_EQ(s.settings.tone_map.gamma, 2.2f);
  EXPECT_FLOAT_EQ(s.settings.tone_map.exposure_stops, 0);
  EXPECT_EQ(s.settings.integrator, Integrator::path);
  EXPECT_TRUE(s.settings.nee);
  EXPECT_TRUE(s.settings.mis);
  EXPECT_FALSE(s.settings.rr);
}

TEST(XmlScene2021, EveryLightType) {
  Scene s = import("features-2021.xml").scene;
  expect_vec3(s.ambient_light, {5, 5, 5});
  ASSERT_EQ(s.lights.size(), 4u);
  const Light& point = s.lights[0];
  EXPECT_EQ(point.type, LightType::point);
  expect_vec3(point.position, {1, 2, 3});
  expect_vec3(point.intensity, {100, 200, 300});
  expect_vec3(point.attenuation, {0, 0, 1});
  const Light& area = s.lights[1];
  EXPECT_EQ(area.type, LightType::quad);
  expect_vec3(area.position, {0, 5, 0});
  EXPECT_NEAR(glm::length(area.edge_u), 2, 1e-6);
  EXPECT_NEAR(glm::length(area.edge_v), 2, 1e-6);
  EXPECT_NEAR(glm::dot(area.edge_u, area.edge_v), 0, 1e-6);
  expect_vec3(glm::normalize(glm::cross(area.edge_u, area.edge_v)), {0, -1, 0});
  expect_vec3(area.intensity, {10, 10, 10});
  const Light& sun = s.lights[2];
  EXPECT_EQ(sun.type, LightType::directional);
  expect_vec3(sun.direction, {0, 0, -1});
  expect_vec3(sun.intensity, {1, 2, 3});
  const Light& spot = s.lights[3];
  EXPECT_EQ(spot.type, LightType::spot);
  expect_vec3(spot.position, {0, 4, 0});
  expect_vec3(spot.direction, {0, -1, 0});
  EXPECT_FLOAT_EQ(spot.cos_outer, std::cos(glm::radians(30.0f))); // half of CoverageAngle 60
  EXPECT_FLOAT_EQ(spot.cos_inner, std::cos(glm::radians(15.0f))); // half of FalloffAngle 30
  EXPECT_FLOAT_EQ(spot.spot_exponent, 4);
  // SphericalDirectionalLight: a lat-long background
  EXPECT_EQ(s.background.type, BackgroundType::image);
  EXPECT_EQ(s.background.mapping, BackgroundMapping::latlong);
  ASSERT_EQ(s.background.texture, 3);
  EXPECT_EQ(s.textures[3].file, data_dir + "tiny.ppm");
  EXPECT_FALSE(s.textures[3].srgb);
  expect_vec3(s.background.color, {1, 2, 3});
}

TEST(XmlScene2021, MaterialsAndBrdfs) {
  Scene s = import("features-2021.xml").scene;
  const Material& blinn = material_named(s, "1");
  EXPECT_EQ(blinn.type, MaterialType::phong);
  EXPECT_EQ(blinn.bsdf, PathBsdf::blinn_phong);
  EXPECT_FLOAT_EQ(blinn.shininess, 50);
  expect_vec3(blinn.ambient, {0.1f, 0.1f, 0.1f});
  expect_vec3(blinn.diffuse, {0.5f, 0.4f, 0.3f});
  expect_vec3(blinn.specular, {0.2f, 0.2f, 0.2f});
  const Material& mirror = material_named(s, "2");
  expect_vec3(mirror.reflectivity, {0.9f, 0.8f, 0.7f});
  EXPECT_FLOAT_EQ(mirror.roughness, 0.1f);
  EXPECT_NEAR(mirror.glossiness, 198, 1e-3); // 2 / r^2 - 2
  expect_vec3(mirror.diffuse, {0, 0, 0});
  const Material& glass = material_named(s, "3");
  EXPECT_EQ(glass.type, MaterialType::dielectric);
  EXPECT_FLOAT_EQ(glass.ior, 1.5f);
  expect_vec3(glass.absorption, {0.01f, 0.02f, 0.03f});
  const Material& metal = material_named(s, "4");
  EXPECT_EQ(metal.type, MaterialType::conductor);
  expect_vec3(metal.eta, glm::vec3(0.37f));
  expect_vec3(metal.k, glm::vec3(2.82f));
  const Material& phong = material_named(s, "5");
  EXPECT_EQ(phong.bsdf, PathBsdf::phong);
  EXPECT_FLOAT_EQ(phong.shininess, 30);
  expect_vec3(phong.diffuse, glm::vec3(srgb_decode(0.5f))); // degamma="true"
  const Material& ts = material_named(s, "6");
  EXPECT_EQ(ts.bsdf, PathBsdf::conductor);
  expect_vec3(ts.eta, glm::vec3(1.5f));
  EXPECT_NEAR(ts.roughness, std::sqrt(std::sqrt(2.0f / 100)), 1e-6);
}

TEST(XmlScene2021, ObjectsTransformsAndInstances) {
  Scene s = import("features-2021.xml").scene;
  // Meshes first, then the other objects in file order, then the instances
  ASSERT_EQ(s.shapes.size(), 8u);
  ASSERT_EQ(s.meshes.size(), 3u); // mesh 1, the PLY file (twice), the light mesh
  const Shape& mesh1 = s.shapes[0];
  EXPECT_EQ(mesh1.type, ShapeType::mesh);
  expect_vec3(apply(mesh1.transform, {1, 0, 0}), {1, 4, 3}); // "s1 r1 t1": T1·R1·S1
  expect_vec3(mesh1.velocity, {0, 1, 0});
  const Mesh& m = s.meshes[size_t(mesh1.mesh)];
  ASSERT_EQ(m.positions.size(), 4u);
  ASSERT_EQ(m.triangles.size(), 2u);
  ASSERT_EQ(m.normals.size(), 4u); // shadingMode="smooth": area-weighted vertex normals
  expect_vec3(m.normals[0], glm::normalize(glm::vec3(1, 0, 1)));
  expect_vec3(m.normals[1], {0, 0, 1});
  ASSERT_EQ(m.uvs.size(), 4u); // v flipped: the course's runs down the image
  EXPECT_EQ(m.uvs[0], glm::vec2(0, 1));
  EXPECT_EQ(m.uvs[3], glm::vec2(1, 0));
  const Material& textured = s.materials[size_t(mesh1.material)];
  EXPECT_EQ(textured.name, "1+1+2");
  EXPECT_EQ(textured.diffuse_texture, 0);
  EXPECT_EQ(textured.bump_texture, 1);
  EXPECT_FLOAT_EQ(textured.bump_scale, 0.5f);

  // one PLY file, two meshes: stored once
  EXPECT_EQ(s.shapes[1].mesh, s.shapes[2].mesh);
  EXPECT_NE(s.shapes[1].mesh, mesh1.mesh);
  EXPECT_EQ(s.meshes[size_t(s.shapes[1].mesh)].triangles.size(), 2u); // the quad, fanned
  EXPECT_EQ(s.materials[size_t(s.shapes[1].material)].name, "3");
  EXPECT_EQ(s.materials[size_t(s.shapes[2].material)].name, "4");

  const Shape& light_mesh = s.shapes[3];
  const Material& glow = s.materials[size_t(light_mesh.material)];
  expect_vec3(glow.emission, {7, 8, 9});
  expect_vec3(glow.diffuse, glm::vec3(srgb_decode(0.5f)));
  const Shape& light_sphere = s.shapes[4];
  EXPECT_EQ(light_sphere.type, ShapeType::sphere);
  expect_vec3(light_sphere.center, {1, 0, 0});
  EXPECT_FLOAT_EQ(light_sphere.radius, 0.5f);
  expect_vec3(s.materials[size_t(light_sphere.material)].emission, {1, 1, 1});
  const Shape& sphere = s.shapes[5];
  expect_vec3(sphere.center, {0, 0, 1});
  EXPECT_FLOAT_EQ(sphere.radius, 2);
  expect_vec3(apply(sphere.transform, {1, 1, 1}), {2, 2, 2});
  const Texture& checker = s.textures[size_t(s.materials[size_t(sphere.material)].diffuse_texture)];
  EXPECT_EQ(checker.type, TextureType::checker);
  EXPECT_FLOAT_EQ(checker.scale, 3);
  EXPECT_EQ(checker.space, TextureSpace::object);

  // MeshInstance 10: resetTransform, its own material; 11: on top of the base's transforms
  const Shape& reset = s.shapes[6];
  EXPECT_EQ(reset.mesh, mesh1.mesh);
  EXPECT_EQ(s.materials[size_t(reset.material)].name, "2");
  expect_vec3(apply(reset.transform, {1, 0, 0}), {2, 2, 3});
  expect_vec3(reset.velocity, {0, 0, 0});
  const Shape& on_top = s.shapes[7];
  EXPECT_EQ(on_top.mesh, mesh1.mesh);
  EXPECT_EQ(on_top.material, mesh1.material);
  expect_vec3(apply(on_top.transform, {1, 0, 0}), {6, 4, 3}); // C1 · T1·R1·S1
  expect_vec3(on_top.velocity, {0, 1, 0});

  const Texture& image = s.textures[0];
  EXPECT_EQ(image.type, TextureType::image);
  EXPECT_EQ(image.filter, TextureFilter::nearest);
  EXPECT_FALSE(image.srgb);
  const Texture& perlin = s.textures[1];
  EXPECT_EQ(perlin.type, TextureType::noise);
  EXPECT_EQ(perlin.noise, NoiseMode::vein);
  EXPECT_FLOAT_EQ(perlin.scale, 4);
}

TEST(XmlScene2021, WarnsOfWhatItCannotHonour) {
  std::vector<std::string> w = import("features-2021.xml").warnings;
  std::vector<std::string> expected = {
      "features-2021.xml:125: Scene/Textures/TextureMap[id=2]/NoiseConversion: approximated by "
      "vkray's marble veins (Perlin 1985), not the course's noise values",
      "features-2021.xml:59: Scene/BRDFs/OriginalBlinnPhong[id=1]: the path tracer uses the "
      "energy-normalized Blinn-Phong lobe",
      "features-2021.xml:62: Scene/BRDFs/ModifiedPhong[id=2]: rendered as the normalized modified "
      "Phong (path tracer) and the original Blinn-Phong (ray tracer)",
      "features-2021.xml:65: Scene/BRDFs/TorranceSparrow[id=3]: rendered as a GGX microfacet "
      "reflection of the same width (path tracer; kdfresnel ignored) and the original Blinn-Phong "
      "(ray tracer)",
  };
  EXPECT_EQ(w, expected);
}

TEST(XmlScene2019, CameraWindowIndicesGlassAndTextures) {
  XmlSceneImport result = import("features-2019.xml");
  const Scene& s = result.scene;
  EXPECT_EQ(s.camera.model, CameraModel::window);
  // NearPlane / NearDistance, mirrored for handedness="left"
  EXPECT_EQ(s.camera.window, glm::vec4(0.5f, -1.5f, -1, 1));
  EXPECT_EQ(s.settings.max_depth, 6u); // the default MaxRecursionDepth 5
  EXPECT_FLOAT_EQ(s.settings.shadow_epsilon, 1e-3f);
  // no <Tonemap>: 0-255 clamped, unencoded
  EXPECT_EQ(s.settings.tone_map.op, ToneMapOperator::clamp);
  EXPECT_FLOAT_EQ(std::exp2(s.settings.tone_map.exposure_stops), 1 / 255.0f);
  EXPECT_EQ(s.settings.tone_map.encoding, DisplayEncoding::gamma);
  EXPECT_FLOAT_EQ(s.settings.tone_map.gamma, 1);
  EXPECT_TRUE(s.settings.tone_map.truncate); // (unsigned char) value
  EXPECT_EQ(s.background.type, BackgroundType::image);
  EXPECT_EQ(s.background.mapping, BackgroundMapping::screen);
  EXPECT_EQ(s.background.texture, 2);

  // the 2019 glass: a Fresnel dielectric whose Transparency is what a unit
  // length transmits (absorption -ln 0.8)
  const Material& glass = material_named(s, "1");
  EXPECT_EQ(glass.type, MaterialType::dielectric);
  expect_vec3(glass.transparency, glm::vec3(0));
  expect_vec3(glass.absorption, glm::vec3(-std::log(0.8f)));
  EXPECT_FLOAT_EQ(glass.ior, 1.33f);
  EXPECT_TRUE(s.settings.shade_exits); // the course shades every hit
  EXPECT_FLOAT_EQ(glass.shininess, 1);
  ASSERT_EQ(s.shapes.size(), 2u);
  // the Mesh first; ZeroBasedIndexing, vertexOffset 1
  const Mesh& offset = s.meshes[size_t(s.shapes[0].mesh)];
  ASSERT_EQ(offset.positions.size(), 3u);
  expect_vec3(offset.positions[0], {0, 0, -5});
  expect_vec3(offset.positions[2], {0, 1, -5});
  const Mesh& triangle = s.meshes[size_t(s.shapes[1].mesh)];
  expect_vec3(triangle.positions[0], {9, 9, 9});
  const Material& textured = s.materials[size_t(s.shapes[1].material)];
  EXPECT_EQ(textured.diffuse_texture, 0);
  EXPECT_EQ(textured.bump_texture, 1);
  EXPECT_FLOAT_EQ(textured.bump_scale, 3);
  EXPECT_EQ(s.textures[0].wrap, TextureWrap::clamp);
  EXPECT_EQ(s.textures[0].filter, TextureFilter::bilinear);
  EXPECT_EQ(s.textures[1].type, TextureType::noise);
  EXPECT_FLOAT_EQ(s.textures[1].scale, 2);

  std::vector<std::string> expected = {
      "features-2019.xml:51: Scene/Textures/Texture[id=2]/Appearance: approximated by vkray's "
      "turbulence (Perlin 1985), not the course's noise values",
      "features-2019.xml:57: Scene/Objects/Triangle[id=1]/Textures: texture '1': blend_kd is not "
      "supported yet: the texture replaces kd",
  };
  EXPECT_EQ(result.warnings, expected);
}

TEST(XmlScene2019, AsymmetricLeftHandedWindowRays) {
  Scene s = import("features-2019.xml").scene;
  CameraData c = compile_camera(s.camera, s.settings.width, s.settings.height);
  auto ray = [&](float x, float y) { return cpu::camera_direction(c, {x, y}); };
  // left edge of the image at +0.5 along x (mirrored), right at -1.5; top at +1
  expect_vec3(ray(0, 0.5f), glm::normalize(glm::vec3(0.5f, 0, -1)));
  expect_vec3(ray(1, 0.5f), glm::normalize(glm::vec3(-1.5f, 0, -1)));
  expect_vec3(ray(0.5f, 0), glm::normalize(glm::vec3(-0.5f, 1, -1)));
  expect_vec3(ray(0.5f, 1), glm::normalize(glm::vec3(-0.5f, -1, -1)));
}

TEST(XmlScene, LoadSceneDispatchesXml) {
  Scene s = load_scene(data_dir + "features-2019.xml");
  EXPECT_EQ(s.shapes.size(), 2u);
}

} // namespace
