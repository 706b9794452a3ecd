// scene_texels_test.cpp — the kernels read the scene's arrays through texel
// buffers (lib/scene_texels.glsl) or, where an array outgrows
// maxTexelBufferElements, by device address (SPEC_NODE_TEXELS 0): both
// rebuild the same structs, so the two render the same pixels, bit for bit,
// on scenes that read every array (instances, shapes, meshes, materials,
// lights, emitters and the instances' emitters; the BVH's nodes and triangles).
#include <string>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "io/load_scene.h"
#include "render/scene_buffers.h"

namespace vkray {
namespace {

struct TexelCase {
  std::string scene;
  Integrator integrator;
};

/// The film of `c` at 4 spp, 48 x 36, with the arrays read as `texel_buffers` says.
Image render(const TexelCase& c, bool texel_buffers) {
  Scene scene = load_scene(std::string(VKRAY_SOURCE_DIR "/scenes/") + c.scene);
  RenderConfig config = scene_render_config(scene);
  config.settings.integrator = c.integrator;
  config.settings.width = 48;
  config.settings.height = 36;
  config.texel_buffers = texel_buffers;
  SceneBuffers buffers = compile_scene(scene, config);
  auto gpu = app::make_renderer(buffers, config, {"lavapipe", true, false});
  gpu->render_samples(4);
  EXPECT_EQ(gpu->stats().validation_messages, 0u);
  return gpu->film().resolve();
}

class SceneTexels : public ::testing::TestWithParam<TexelCase> {};

TEST_P(SceneTexels, TexelBuffersAndDeviceAddressesRenderTheSamePixels) {
  const Image texels = render(GetParam(), true);
  const Image addresses = render(GetParam(), false);
  ASSERT_EQ(texels.width, addresses.width);
  ASSERT_EQ(texels.pixels.size(), addresses.pixels.size());
  size_t differing = 0, lit = 0;
  for (size_t i = 0; i < texels.pixels.size(); ++i) {
    differing += texels.pixels[i] != addresses.pixels[i];
    lit += texels.pixels[i].x + texels.pixels[i].y + texels.pixels[i].z > 0.01f;
  }
  EXPECT_EQ(differing, 0u);
  EXPECT_GT(lit, texels.pixels.size() / 4) << "a dark image would prove nothing";
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, SceneTexels,
    ::testing::Values(TexelCase{"cornell-box.json", Integrator::path},          // quads, meshes, an area emitter
                      TexelCase{"features/path-materials.json", Integrator::path}, // every BSDF, sphere emitters
                      TexelCase{"features/spot-directional.json", Integrator::whitted}, // lights of each kind
                      TexelCase{"instances.json", Integrator::whitted}),           // instanced meshes
    [](const ::testing::TestParamInfo<TexelCase>& param_info) {
      const TexelCase& c = param_info.param;
      std::string name = c.scene.substr(c.scene.rfind('/') + 1);
      name = name.substr(0, name.find('.'));
      for (char& ch : name)
        if (ch == '-') ch = '_';
      return name + (c.integrator == Integrator::path ? "_path" : "_whitted");
    });

} // namespace
} // namespace vkray
