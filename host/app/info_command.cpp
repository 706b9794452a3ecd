// info_command.cpp — `vkray info SCENE`: counts, BVH shape and memory.
#include <chrono>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/render_command.h"
#include "io/load_scene.h"
#include "render/scene_buffers.h"

namespace vkray::app {

namespace {

template <typename T> double megabytes(const std::vector<T>& v) {
  return double(v.size() * sizeof(T)) / (1024.0 * 1024.0);
}

nlohmann::json accel_json(const AccelStats& s) {
  return {{"nodes", s.nodes},         {"depth", s.depth},         {"node_depth", s.node_depth},
          {"sah_cost", s.sah_cost},   {"leaf_size_histogram", s.leaf_sizes},
          {"build_ms", s.build_ms}};
}

} // namespace

int run_info(const std::string& scene_path, uint32_t leaf_size, bool json) {
  auto start = std::chrono::steady_clock::now();
  Scene scene = load_scene(scene_path);
  double load_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  SceneBuffers b = compile_scene(scene, scene.settings, {.blas_leaf_size = leaf_size});

  uint64_t mesh_triangles = 0;
  for (const Mesh& m : scene.meshes) mesh_triangles += m.triangles.size();
  uint64_t instanced_triangles = 0;
  for (const Shape& s : scene.shapes)
    if (s.type == ShapeType::mesh) instanced_triangles += scene.meshes[size_t(s.mesh)].triangles.size();

  nlohmann::json memory = {
      {"materials", megabytes(b.materials)}, {"lights", megabytes(b.lights)},
      {"instances", megabytes(b.instances)}, {"shapes", megabytes(b.shapes)},
      {"meshes", megabytes(b.meshes)},       {"tlas", megabytes(b.tlas)},
      {"blas", megabytes(b.blas)},           {"triangles", megabytes(b.triangles)},
      {"triangle_attributes", megabytes(b.attributes)}, {"vertex_colors", megabytes(b.colors)}};
  double total_mb = 0;
  for (const auto& [name, mb] : memory.items()) total_mb += mb.get<double>();

  nlohmann::json info = {
      {"scene", scene_path},
      {"shapes", scene.shapes.size()},
      {"instances", b.instances.size()},
      {"analytic_shapes", b.shapes.size()},
      {"meshes", scene.meshes.size()},
      {"triangles", mesh_triangles},
      {"instanced_triangles", instanced_triangles},
      {"lights", scene.lights.size()},
      {"materials", scene.materials.size()},
      {"tlas", accel_json(b.tlas_stats)},
      {"blas", accel_json(b.blas_stats)},
      {"blas_leaf_size", leaf_size},
      {"traversal_stack", b.stack_size},
      {"memory_mb", memory},
      {"memory_total_mb", total_mb},
      {"load_ms", load_ms},
  };
  if (json) {
    std::printf("%s\n", info.dump().c_str());
    return 0;
  }
  std::printf("%s\n", scene_path.c_str());
  std::printf("  shapes %zu (%zu analytic, %zu mesh instances), %zu meshes, %llu triangles "
              "(%llu instanced)\n",
              scene.shapes.size(), b.shapes.size(), b.instances.size() - b.shapes.size(),
              scene.meshes.size(), (unsigned long long)mesh_triangles,
              (unsigned long long)instanced_triangles);
  std::printf("  lights %zu, materials %zu; loaded in %.1f ms\n", scene.lights.size(),
              scene.materials.size(), load_ms);
  for (auto [name, s] : {std::pair{"TLAS", &b.tlas_stats}, std::pair{"BLAS", &b.blas_stats}}) {
    std::printf("  %s: %u nodes, depth %u (%u node levels), SAH cost %.2f, built in %.1f ms; leaf sizes:",
                name, s->nodes, s->depth, s->node_depth, s->sah_cost, s->build_ms);
    for (size_t i = 1; i < s->leaf_sizes.size(); ++i)
      if (s->leaf_sizes[i]) std::printf(" %zu:%u", i, s->leaf_sizes[i]);
    std::printf("\n");
  }
  std::printf("  traversal stack %u entries\n", b.stack_size);
  std::printf("  memory %.3f MB:", total_mb);
  for (const auto& [name, mb] : memory.items()) std::printf(" %s %.3f", name.c_str(), mb.get<double>());
  std::printf("\n");
  return 0;
}

} // namespace vkray::app
