// gltf_textures_test.cpp — glTF textures as the renderer reads them: texel
// values through the meshes' uvs (v flipped), the sampler's wrap and filter,
// embedded images (.glb, data URIs) decoded like the external file.
#include <cmath>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "core/color.h"
#include "core/textures.h"
#include "gltf_test_util.h"
#include "render/scene_buffers.h"
#include "render/scene_textures.h"

namespace vkray {
namespace {

using namespace test_gltf;

/// The 8-bit RGBA texels of a PNG, top row first.
std::vector<unsigned char> png_texels(const fs::path& file, int& width, int& height) {
  auto in = OIIO::ImageInput::open(file.string());
  EXPECT_TRUE(in) << file;
  width = in->spec().width;
  height = in->spec().height;
  std::vector<unsigned char> texels(size_t(width * height * 4));
  in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, texels.data());
  return texels;
}

TEST(GltfTextures, BoxTexturedTexelsThroughTheUvs) {
  VKRAY_REQUIRE_GLTF_SAMPLES();
  int width = 0, height = 0;
  const std::vector<unsigned char> png =
      png_texels(sample("BoxTextured", "glTF", "CesiumLogoFlat.png"), width, height);
  ASSERT_EQ(width, 256);
  for (const char* variant :
       {"glTF/BoxTextured.gltf", "glTF-Binary/BoxTextured.glb", "glTF-Embedded/BoxTextured.gltf"}) {
    SCOPED_TRACE(variant);
    const GltfImport box = import_gltf(samples / "BoxTextured" / variant, variant);
    const Scene& scene = box.scene;
    ASSERT_EQ(scene.textures.size(), 1u);
    const Texture& t = scene.textures[0];
    EXPECT_TRUE(t.srgb);
    EXPECT_EQ(t.wrap, TextureWrap::repeat);       // sampler 0: wrapS 10497
    EXPECT_EQ(t.filter, TextureFilter::bilinear); // magFilter 9729 (LINEAR)
    const Material& m = scene.materials[size_t(scene.shapes[0].material)];
    EXPECT_EQ(m.diffuse_texture, 0);
    EXPECT_EQ(m.metallic, 0.0f);

    SceneBuffers buffers;
    compile_textures(scene, buffers);
    ASSERT_EQ(buffers.textures.size(), 1u);
    // glTF's TEXCOORD_0 of each vertex, (u, 1 - v) in the mesh: at the
    // texel the glTF uv names (its top-left origin), the image's sRGB colour
    const Mesh& mesh = scene.meshes[0];
    ASSERT_EQ(mesh.uvs.size(), 24u);
    int checked = 0;
    for (glm::vec2 uv : mesh.uvs) {
      // move from the corner to the centre of the texel inside the image
      const float gu = uv.x - std::floor(uv.x), gv = 1 - uv.y;
      const int col = std::clamp(int(gu * float(width)), 0, width - 1);
      const int row = std::clamp(int(gv * float(height)), 0, height - 1);
      const glm::vec2 centre((float(col) + 0.5f) / float(width),
                             1 - (float(row) + 0.5f) / float(height));
      const glm::vec2 at = centre + glm::vec2(std::floor(uv.x), 0);
      const glm::vec4 got =
          cpu::evaluate_texture(buffers.textures, buffers.texels, 0, at, glm::vec3(0));
      const unsigned char* p = &png[size_t((row * width + col) * 4)];
      EXPECT_FLOAT_EQ(got.x, srgb_decode(float(p[0]) / 255.0f));
      EXPECT_FLOAT_EQ(got.y, srgb_decode(float(p[1]) / 255.0f));
      EXPECT_FLOAT_EQ(got.z, srgb_decode(float(p[2]) / 255.0f));
      ++checked;
    }
    EXPECT_EQ(checked, 24);
    // u reaches 6 on the box: the repeat wrap reads u = 5.5 as u = 0.5
    const glm::vec2 a(0.5f, 0.5f), b(5.5f, 0.5f);
    EXPECT_EQ(cpu::evaluate_texture(buffers.textures, buffers.texels, 0, a, {}),
              cpu::evaluate_texture(buffers.textures, buffers.texels, 0, b, {}));
  }
}

TEST(GltfTextures, DuckEmbeddedImageDecodesLikeItsFile) {
  VKRAY_REQUIRE_GLTF_SAMPLES();
  SceneBuffers file, glb;
  compile_textures(import_gltf(sample("Duck", "glTF", "Duck.gltf"), "Duck.gltf").scene, file);
  compile_textures(import_gltf(sample("Duck", "glTF-Binary", "Duck.glb"), "Duck.glb").scene, glb);
  ASSERT_FALSE(file.texels.empty());
  EXPECT_EQ(file.texels, glb.texels);
  EXPECT_EQ(file.textures[0].first_word, glb.textures[0].first_word);
  EXPECT_EQ(file.textures[0].width, glb.textures[0].width);
  EXPECT_EQ(file.textures[0].height, glb.textures[0].height);
  EXPECT_EQ(file.textures[0].flags, glb.textures[0].flags);
}

} // namespace
} // namespace vkray

namespace vkray {
namespace {

// Khronos samples whose textures passed the 128 MiB of one storage buffer
// binding at 16 bytes a texel (issue 17): they load, at one word a texel.
using namespace test_gltf;

TEST(GltfTextures, LargeTextureSetsLoadAtOneWordATexel) {
  std::string absent;
  for (const auto& [model, file] : {std::pair<std::string, std::string>{"DamagedHelmet", "DamagedHelmet.glb"},
                                    {"Avocado", "Avocado.glb"}}) {
    const fs::path path = sample(model, "glTF-Binary", file);
    if (!fs::exists(path)) {
      absent += test::external_absent_message(path) + "\n";
      continue;
    }
    SceneBuffers b;
    compile_textures(import_gltf(path, file).scene, b);
    uint64_t texels = 0;
    for (const TextureData& t : b.textures) texels += uint64_t(t.width) * t.height;
    EXPECT_GT(texels, 0u) << model;
    EXPECT_LE(b.texels.size(), SRGB_DECODE_TABLE_SIZE + texels) << model << ": one word a texel";
  }
  if (!absent.empty()) GTEST_SKIP() << absent;
}

} // namespace
} // namespace vkray
