// alpha_mask_test.cpp — alpha-masked triangles (glTF alphaMode MASK) on
// lavapipe and on the CPU reference, in both integrators, pixel by pixel.
//
// A quad of two triangles, x, y in [-1, 1] at z = 0, carries
// scenes/textures/lattice_alpha.png (64 x 64, nearest): bars 4 texels wide
// every 16 and a leaf of radius 5 in each cell have alpha 1, the gaps alpha
// 0. Each pixel's ray (its centre, no anti-aliasing) is intersected with the
// quad's plane here, in double precision, and the texel it lands in says what
// the pixel must show:
//  - camera rays: the quad's colour where alpha is 1, the wall's behind it
//    where alpha is 0 (Whitted: ambient colours; path tracer: emission at
//    max depth 1), exactly;
//  - shadow rays: the quad lies flat at y = 1 over a floor at y = 0 under a
//    light straight down; a floor point is lit (kd E, or rho/pi E) where
//    the texel above it is a hole and black where it is not.
// Pixels whose point falls within 1e-3 texel of a texel edge are left out
// (float rounding may put them either side). Blended coverage is stochastic:
// its pixels are mixes of whole samples, alpha of them on average. The factor alone (alpha 0.4
// without a texture) cuts the whole quad, as does the vertex colours' alpha;
// opaque ignores the texture; so does a render without textures. And next-event estimation finds no light
// in the holes of an emissive masked mesh.
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "gpu/render_util.h"
#include "cpu/camera.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

constexpr uint32_t size = 48;
constexpr int texels = 64;

/// The alpha of texel (i, j) of lattice_alpha.png, j = 0 the bottom row
/// (scripts/make_textures.py lattice_alpha, whose y = 0 is the top row).
bool lattice_solid(int i, int j) {
  int x = i % 16, y = (texels - 1 - j) % 16;
  if (x < 4 || y < 4) return true;
  double dx = x - 9.5, dy = y - 9.5;
  return dx * dx + dy * dy <= 25.0;
}

/// Whether uv lands in a solid texel; nullopt within 1e-3 texel of an edge
/// or outside [0, 1]^2.
std::optional<bool> solid_at(double u, double v) {
  double x = u * texels, y = v * texels;
  if (x < 0 || y < 0 || x >= texels || y >= texels) return std::nullopt;
  double fx = x - std::floor(x), fy = y - std::floor(y);
  if (fx < 1e-3 || fx > 1 - 1e-3 || fy < 1e-3 || fy > 1 - 1e-3) return std::nullopt;
  return lattice_solid(int(x), int(y));
}

/// What a surface of colour c shows in `integrator` with nothing lighting it:
/// its ambient colour (Whitted, ambient light 1) or its emission (path).
void set_unlit_colour(Material& m, Integrator integrator, glm::vec3 c) {
  (integrator == Integrator::path ? m.emission : m.ambient) = c;
}

Material lattice_material() {
  Material m;
  m.name = "lattice";
  m.diffuse = glm::vec3(0);
  m.ambient = glm::vec3(0);
  m.diffuse_texture = 0;
  m.alpha_mode = AlphaMode::mask;
  m.alpha_cutoff = 0.5f;
  return m;
}

/// Two triangles over the square x, y in [-1, 1] at z = 0 (uv = (x + 1) / 2, (y + 1) / 2).
Mesh quad_mesh() {
  Mesh mesh;
  mesh.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
  mesh.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

Scene base_scene(Integrator integrator) {
  Scene s;
  s.settings.integrator = integrator;
  s.settings.width = s.settings.height = size;
  s.settings.spp = 1;
  s.settings.aa = AaMode::none;
  s.settings.max_depth = 1;
  s.ambient_light = glm::vec3(1);
  s.background.color = glm::vec3(0);
  Texture t;
  t.name = "lattice";
  t.file = VKRAY_SOURCE_DIR "/scenes/textures/lattice_alpha.png";
  t.filter = TextureFilter::nearest;
  s.textures = {t};
  s.meshes = {quad_mesh()};
  return s;
}

/// The quad facing a camera on +z, and a wall at z = -1 behind it.
Scene camera_scene(Integrator integrator) {
  Scene s = base_scene(integrator);
  s.camera.position = {0, 0, 3};
  s.camera.forward = {0, 0, -1};
  s.camera.fov_y_degrees = 40;
  Material lattice = lattice_material();
  set_unlit_colour(lattice, integrator, glm::vec3(0.5f));
  Material wall;
  wall.name = "wall";
  wall.diffuse = glm::vec3(0);
  wall.ambient = glm::vec3(0);
  set_unlit_colour(wall, integrator, glm::vec3(0, 0.25f, 0.75f));
  s.materials = {lattice, wall};
  Shape quad;
  quad.type = ShapeType::mesh;
  quad.mesh = 0;
  quad.material = 0;
  Shape back;
  back.type = ShapeType::quad;
  back.corner = {-5, -5, -1};
  back.edge_u = {10, 0, 0};
  back.edge_v = {0, 10, 0};
  back.material = 1;
  s.shapes = {quad, back};
  return s;
}

/// The quad lying at y = 1 (its uv over x, -z) above a floor at y = 0 under
/// a directional light straight down; the camera looks at the floor from
/// below the quad's level.
Scene shadow_scene(Integrator integrator) {
  Scene s = base_scene(integrator);
  s.settings.max_depth = 2; // the path tracer: the floor hit's next-event estimate
  s.ambient_light = glm::vec3(0);
  s.camera.position = {0, 0.6f, 2.2f};
  s.camera.forward = glm::normalize(glm::vec3(0, -0.6f, -2.2f));
  s.camera.fov_y_degrees = 40;
  Material floor;
  floor.name = "floor";
  floor.diffuse = glm::vec3(0.5f);
  floor.specular = glm::vec3(0);
  s.materials = {lattice_material(), floor};
  Shape quad;
  quad.type = ShapeType::mesh;
  quad.mesh = 0;
  quad.material = 0;
  // object (x, y, 0) -> world (x, 1, -y): uv (u, v) lies over x = 2u - 1, z = 1 - 2v
  quad.transform = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 1, 0, 0),
                             glm::vec4(0, 1, 0, 1));
  Shape ground;
  ground.type = ShapeType::quad;
  ground.corner = {-5, 0, -5};
  ground.edge_u = {0, 0, 10};
  ground.edge_v = {10, 0, 0};
  ground.material = 1;
  s.shapes = {quad, ground};
  Light sun;
  sun.type = LightType::directional;
  sun.direction = {0, -1, 0};
  sun.intensity = glm::vec3(2);
  s.lights = {sun};
  return s;
}

struct Render {
  Image image;
  CameraData camera;
};

Render render(const Scene& scene, const std::string& device, uint32_t spp = 1) {
  test::Rendered r = test::render_scene(scene, test::config_for(scene, scene.settings.integrator), device, spp);
  return {r.image(), r.camera};
}

/// Pixel (x, y)'s ray from the camera, in double precision.
glm::dvec3 pixel_direction(const CameraData& camera, uint32_t x, uint32_t y) {
  glm::vec2 film((float(x) + 0.5f) / float(size), (float(y) + 0.5f) / float(size));
  return glm::dvec3(cpu::camera_direction(camera, film));
}

/// Where pixel (x, y) of camera_scene's camera meets the plane z = 0.
glm::dvec2 camera_scene_point(const CameraData& camera, uint32_t x, uint32_t y) {
  glm::dvec3 d = pixel_direction(camera, x, y);
  glm::dvec3 p = glm::dvec3(0, 0, 3) + d * (-3.0 / d.z);
  return {p.x, p.y};
}

struct Case {
  std::string device;
  Integrator integrator;
};

class AlphaMask : public ::testing::TestWithParam<Case> {};

/// Counts pixels checked and pixels wrong, printing the first few wrong ones.
struct Tally {
  int checked = 0, wrong = 0;
  void check(uint32_t x, uint32_t y, glm::vec3 got, glm::vec3 want) {
    ++checked;
    if (glm::all(glm::lessThanEqual(glm::abs(got - want), glm::vec3(1e-5f)))) return;
    if (++wrong <= 5)
      ADD_FAILURE() << "pixel (" << x << ", " << y << "): got " << got.x << " " << got.y << " "
                    << got.z << ", want " << want.x << " " << want.y << " " << want.z;
  }
};

} // namespace

TEST_P(AlphaMask, CameraRaysSeeThroughHoles) {
  Scene scene = camera_scene(GetParam().integrator);
  Render r = render(scene, GetParam().device);
  const glm::vec3 quad(0.5f), wall(0, 0.25f, 0.75f);
  Tally tally;
  int holes = 0, solid = 0;
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      glm::dvec2 p = camera_scene_point(r.camera, x, y);
      std::optional<bool> inside = solid_at((p.x + 1) / 2, (p.y + 1) / 2);
      bool off_quad = std::abs(p.x) > 1.001 || std::abs(p.y) > 1.001;
      if (!inside && !off_quad) continue;
      bool is_solid = inside.value_or(false);
      (is_solid ? solid : holes) += 1;
      tally.check(x, y, glm::vec3(r.image.at(x, y)), is_solid ? quad : wall);
    }
  EXPECT_EQ(tally.wrong, 0) << "of " << tally.checked << " pixels";
  EXPECT_GT(holes, 300);
  EXPECT_GT(solid, 600);
}

TEST_P(AlphaMask, ShadowsHaveTheHoles) {
  Scene scene = shadow_scene(GetParam().integrator);
  Render r = render(scene, GetParam().device);
  const float lit = GetParam().integrator == Integrator::path ? float(0.5 / M_PI * 2) : 0.5f * 2;
  Tally tally;
  int shadowed = 0, sunny = 0;
  const glm::dvec3 eye(0, 0.6f, 2.2f);
  for (uint32_t y = 0; y < size; ++y)
    for (uint32_t x = 0; x < size; ++x) {
      glm::dvec3 d = pixel_direction(r.camera, x, y);
      if (d.y >= 0) continue;
      glm::dvec3 p = eye + d * (-eye.y / d.y); // on the floor y = 0
      if (std::abs(p.x) > 4.9 || std::abs(p.z) > 4.9) continue;
      std::optional<bool> above = solid_at((p.x + 1) / 2, (1 - p.z) / 2);
      bool off_quad = std::abs(p.x) > 1.001 || std::abs(p.z) > 1.001;
      if (!above && !off_quad) continue;
      bool in_shadow = above.value_or(false);
      (in_shadow ? shadowed : sunny) += 1;
      tally.check(x, y, glm::vec3(r.image.at(x, y)), glm::vec3(in_shadow ? 0.0f : lit));
    }
  EXPECT_EQ(tally.wrong, 0) << "of " << tally.checked << " pixels";
  EXPECT_GT(shadowed, 200);
  EXPECT_GT(sunny, 200);
}

TEST_P(AlphaMask, FactorOpaqueAndNoTextures) {
  const glm::vec3 quad(0.5f), wall(0, 0.25f, 0.75f);
  Scene masked = camera_scene(GetParam().integrator);
  // the first pixel from the middle row down whose ray lands in a hole of the lattice
  const CameraData camera = compile_scene(masked, masked.settings).globals.camera;
  uint32_t hx = size, hy = size / 2;
  for (; hy < size && hx == size; ++hy)
    for (uint32_t x = size / 2; x < size && hx == size; ++x) {
      glm::dvec2 p = camera_scene_point(camera, x, hy);
      if (solid_at((p.x + 1) / 2, (p.y + 1) / 2) == std::optional<bool>(false)) hx = x;
    }
  ASSERT_LT(hx, size) << "no hole below the middle row";
  --hy;
  auto centre = [&](const Scene& s) {
    return glm::vec3(render(s, GetParam().device).image.at(hx, hy));
  };
  EXPECT_EQ(centre(masked), wall);

  Scene opaque = masked;
  opaque.materials[0].alpha_mode = AlphaMode::opaque;
  EXPECT_EQ(centre(opaque), quad) << "opaque ignores alpha";

  Scene untextured = masked;
  untextured.settings.textures = false;
  EXPECT_EQ(centre(untextured), quad) << "without textures alpha is the factor, 1";
  untextured.materials[0].alpha = 0.4f;
  EXPECT_EQ(centre(untextured), wall) << "factor 0.4 < cutoff 0.5";
  untextured.materials[0].alpha_cutoff = 0.4f;
  EXPECT_EQ(centre(untextured), quad) << "alpha == cutoff is surface";

  // the vertex colours' alpha multiplies too (glTF's COLOR_0): 0.4 x 0.75 < 0.4
  untextured.meshes[0].colors.assign(4, glm::vec4(1, 1, 1, 0.75f));
  EXPECT_EQ(centre(untextured), wall) << "factor 0.4 x vertex alpha 0.75 < cutoff 0.4";
  untextured.meshes[0].colors.assign(4, glm::vec4(1, 1, 1, 1));
  EXPECT_EQ(centre(untextured), quad) << "vertex alpha 1";
}

/// Blended coverage (glTF BLEND), stochastic per ray: the quad of alpha 0.3
/// (no texture) keeps each sample with probability 0.3, so each pixel is
/// exactly k/64 quad + (1 - k/64) wall for its 64 samples, and over the
/// image k/64 averages 0.3; under the sun the floor below it is lit 0.7 of
/// the time.
TEST_P(AlphaMask, BlendCoversAlphaOnAverage) {
  const uint32_t spp = 64;
  auto blended = [](Scene s) {
    s.materials[0].alpha_mode = AlphaMode::blend;
    s.materials[0].diffuse_texture = invalid_id;
    s.materials[0].alpha = 0.3f;
    s.textures.clear();
    s.settings.spp = spp;
    return s;
  };
  auto render_spp = [&](const Scene& scene) { return render(scene, GetParam().device, spp); };
  {
    Render r = render_spp(blended(camera_scene(GetParam().integrator)));
    double kept = 0;
    int pixels = 0, inexact = 0;
    for (uint32_t y = 0; y < size; ++y)
      for (uint32_t x = 0; x < size; ++x) {
        glm::dvec2 p = camera_scene_point(r.camera, x, y);
        if (std::abs(p.x) > 0.999 || std::abs(p.y) > 0.999) continue;
        glm::vec4 c = r.image.at(x, y);
        double f = c.x / 0.5; // the quad's share: red is 0.5 on the quad, 0 on the wall
        inexact += std::abs(f * 64 - std::round(f * 64)) > 1e-3 ||
                   std::abs(c.z - (0.5 * f + 0.75 * (1 - f))) > 1e-5;
        kept += f;
        ++pixels;
      }
    ASSERT_GT(pixels, 1000);
    EXPECT_EQ(inexact, 0) << "pixels that are not k/64 quad + (1 - k/64) wall";
    EXPECT_NEAR(kept / pixels, 0.3, 0.01) << "mean coverage over " << pixels << " pixels";
  }
  {
    Render r = render_spp(blended(shadow_scene(GetParam().integrator)));
    const double lit = GetParam().integrator == Integrator::path ? 0.5 / M_PI * 2 : 0.5 * 2;
    const glm::dvec3 eye(0, 0.6f, 2.2f);
    double sum = 0;
    int pixels = 0;
    for (uint32_t y = 0; y < size; ++y)
      for (uint32_t x = 0; x < size; ++x) {
        glm::dvec3 d = pixel_direction(r.camera, x, y);
        if (d.y >= 0) continue;
        glm::dvec3 p = eye + d * (-eye.y / d.y);
        if (std::abs(p.x) > 0.999 || std::abs(p.z) > 0.999) continue;
        sum += r.image.at(x, y).x / lit;
        ++pixels;
      }
    ASSERT_GT(pixels, 300);
    EXPECT_NEAR(sum / pixels, 0.7, 0.015) << "the floor under the blend, lit fraction";
  }
}

/// The path tracer's next-event estimation samples an emissive masked
/// triangle's holes as emitting nothing: a floor under an emissive quad mesh
/// whose alpha (the factor 0.25) is below the cutoff receives no light at all,
/// with or without MIS; at alpha 1 it is lit.
TEST(AlphaMaskEmitter, HolesEmitNothing) {
  for (const char* device : {"cpu", "lavapipe"}) {
    for (bool mis : {true, false}) {
      Scene s = shadow_scene(Integrator::path);
      s.lights.clear();
      s.textures.clear();
      s.materials[0].diffuse_texture = invalid_id;
      s.materials[0].emission = glm::vec3(3);
      s.materials[0].alpha = 0.25f;
      // emission is one-sided: turn the quad's front (+z) down to the floor
      s.shapes[0].transform = glm::mat4(glm::vec4(1, 0, 0, 0), glm::vec4(0, 0, 1, 0),
                                        glm::vec4(0, -1, 0, 0), glm::vec4(0, 1, 0, 1));
      s.settings.width = s.settings.height = 8;
      s.settings.spp = 4;
      s.settings.aa = AaMode::jitter;
      s.settings.mis = mis;
      SceneBuffers b = compile_scene(s, s.settings);
      ASSERT_EQ(b.emitters.size(), 2u) << "the quad mesh's two triangles";
      RenderConfig config = test::config_for(s, Integrator::path);
      config.settings.mis = mis;
      for (float alpha : {0.25f, 1.0f}) {
        b.materials[0].alpha_factor = alpha;
        auto renderer = app::make_renderer(b, config, {device, true, false});
        renderer->render_samples(4);
        EXPECT_EQ(renderer->stats().validation_messages, 0u);
        Image image = renderer->film().resolve();
        double sum = 0;
        for (const glm::vec4& p : image.pixels) sum += double(p.x + p.y + p.z);
        if (alpha < 0.5f)
          EXPECT_EQ(sum, 0.0) << device << (mis ? " MIS" : " no MIS") << ": light from holes";
        else
          EXPECT_GT(sum / double(image.pixels.size()), 0.1) << device << ": the solid quad lights the floor";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Devices, AlphaMask,
                         ::testing::Values(Case{"cpu", Integrator::whitted},
                                           Case{"lavapipe", Integrator::whitted},
                                           Case{"cpu", Integrator::path},
                                           Case{"lavapipe", Integrator::path}),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return param_info.param.device + "_" +
                                  integrator_name(param_info.param.integrator);
                         });
