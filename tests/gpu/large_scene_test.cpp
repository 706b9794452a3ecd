// large_scene_test.cpp — a generated mesh of 2.4 million triangles, whose
// triangle attributes alone pass the 128 MiB one storage buffer binding holds
// on lavapipe, renders on lavapipe (the arrays go by buffer device address)
// and matches the CPU reference.
#include <cmath>

#include <gtest/gtest.h>

#include "app/make_renderer.h"
#include "gpu/context.h"
#include "parity/image_compare.h"
#include "render/scene_buffers.h"

using namespace vkray;

namespace {

/// A wavy height field of (n - 1)^2 * 2 triangles over [-1, 1]^2 in xz, with
/// vertex normals.
Mesh height_field(uint32_t n) {
  Mesh mesh;
  mesh.name = "height field";
  auto height = [](float x, float z) { return 0.08f * std::sin(9 * x) * std::cos(7 * z); };
  for (uint32_t j = 0; j < n; ++j) {
    for (uint32_t i = 0; i < n; ++i) {
      float x = -1 + 2.0f * i / (n - 1), z = -1 + 2.0f * j / (n - 1);
      mesh.positions.emplace_back(x, height(x, z), z);
      // the normal of y = h(x, z): (-dh/dx, 1, -dh/dz)
      float dx = 0.08f * 9 * std::cos(9 * x) * std::cos(7 * z);
      float dz = -0.08f * 7 * std::sin(9 * x) * std::sin(7 * z);
      mesh.normals.push_back(glm::normalize(glm::vec3(-dx, 1, -dz)));
    }
  }
  for (uint32_t j = 0; j + 1 < n; ++j) {
    for (uint32_t i = 0; i + 1 < n; ++i) {
      uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      mesh.triangles.emplace_back(a, c, b);
      mesh.triangles.emplace_back(b, c, d);
    }
  }
  return mesh;
}

} // namespace

TEST(GpuLargeScene, TwoMillionTrianglesPastOneBindingRender) {
  Scene scene;
  scene.camera.position = {0, 2.2f, 1.6f};
  scene.camera.forward = glm::normalize(glm::vec3(0, -2.2f, -1.6f));
  scene.camera.fov_y_degrees = 40;
  scene.background.color = {0.2f, 0.3f, 0.5f};
  Material m;
  m.diffuse = {0.7f, 0.6f, 0.5f};
  m.specular = glm::vec3(0.3f);
  m.shininess = 40;
  scene.materials = {m};
  scene.lights = {{.position = {1.5f, 2, 1}, .intensity = {6, 6, 6}}};
  scene.meshes = {height_field(1100)};
  Shape shape;
  shape.type = ShapeType::mesh;
  shape.mesh = 0;
  shape.material = 0;
  scene.shapes = {shape};
  scene.settings.width = scene.settings.height = 96;
  scene.settings.spp = 1;

  SceneBuffers buffers = compile_scene(scene, scene.settings);
  ASSERT_GE(buffers.triangles.size(), 2'000'000u);
  {
    gpu::Context probe({.device = "lavapipe"});
    uint64_t limit = probe.properties().limits.maxStorageBufferRange;
    ASSERT_GT(buffers.attributes.size() * sizeof(TriangleAttributes), limit)
        << "the test must need more than one binding holds";
  }

  const RenderConfig config = scene_render_config(scene);
  auto gpu = app::make_renderer(buffers, config, {"lavapipe", true, false});
  auto cpu = app::make_renderer(buffers, config, {"cpu", false, false});
  gpu->render_samples(1);
  cpu->render_samples(1);
  Image gi = gpu->film().resolve(), ci = cpu->film().resolve();
  test::SameSamplesResult result = test::compare_same_samples(gi, ci);
  test::write_parity_artifacts("large-scene", gi, ci); // for a person to look at
  EXPECT_TRUE(result.passes()) << result.summary();
  // the field is lit and covers the middle of the image
  EXPECT_GT(gi.at(48, 48).x, 0.05f);
  EXPECT_NE(gi.at(48, 48), glm::vec4(0.2f, 0.3f, 0.5f, 1));
  EXPECT_EQ(gpu->stats().validation_messages, 0u);
}
