// main.cpp — vkray_bench: the benchmarks of vkray (not tests: they never
// fail on speed). Prints one JSON document on stdout; progress goes to stderr.
//
//   vkray_bench [--quick] [--json-out FILE] [--only PART...] [--shared-dir DIR]
//               [--threads N] [--shader-cache] [--mitsuba-python PY] [--no-mitsuba]
//
// Figures (bench/README.md says what each means):
//   ray_casting     per mesh scene (cow, Duck, a 2M-triangle terrain): BVH build
//                   and SAH cost; Mrays/s of primary, shadow and diffuse-bounce
//                   rays on lavapipe, the CPU reference and Embree, with ratios
//                   to Embree
//   brute_force_vs_bvh  Whitted renders of 10 and 1000 shapes, both back ends
//   blas_leaf_size  lavapipe primary rays with BLAS leaves of 2, 4 and 8
//   blas_build      the terrain's BLAS build against Embree's, round by round
//   cornell_box     the path-traced Cornell box, 256², 256 spp, on lavapipe and
//                   the CPU reference, beside Mitsuba 3 llvm_ad_rgb rendering
//                   mi.cornell_box() alike (bench/mitsuba_cornell.py)
//   terrain_path    the terrain path traced, 256x192, 64 spp, on lavapipe, the CPU
//                   reference and Mitsuba 3 from one PLY (bench/mitsuba_terrain.py)
//   first_sample    vkray render's time to its first sample, cold and warm Mesa
//                   shader cache (what `make render` waits for), and of a scene
//                   with an HDR environment map and textures
//   issue13_targets each figure of issue 13's table beside its target
//   denoise         Intel Open Image Denoise at 256², 512² and 1920x1080, with the
//                   albedo and normal (as render --denoise) and without
//   wide_bvh        the terrain (cow, duck) rays through BVH4 and compressed BVH8
//                   nodes collapsed from the binary BLAS, against the binary kernel
//                   and Embree in alternation (bench/wide_bench.h)
//   ray_query       (--only rayquery) the terrain and the triangulated Cornell box
//                   through VK_KHR_ray_query against the software BVH kernel
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench_common.h"
#include "build_bench.h"
#include "cornell_bench.h"
#include "first_sample_bench.h"
#include "targets.h"
#include "terrain_path_bench.h"
#include "denoise_bench.h"
#include "core/error.h"
#include "embree_raycast.h"
#include "gpu_raycast.h"
#include "lanes_bench.h"
#include "gpu/context.h"
#include "raycast_bench.h"
#include "render_bench.h"
#include "rq_bench.h"
#include "scenes.h"
#include "wide_bench.h"

using namespace vkray;
using namespace vkray::bench;
using json = nlohmann::ordered_json;

namespace {

/// The "model name" line of /proc/cpuinfo.
std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      size_t colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  }
  return "unknown";
}

std::string env_or(const char* name, const char* fallback) {
  const char* value = std::getenv(name);
  return value ? value : fallback;
}

std::string today() {
  std::time_t now = std::time(nullptr);
  char text[16];
  std::strftime(text, sizeof text, "%Y-%m-%d", std::gmtime(&now));
  return text;
}

/// The sizes of one run: a full run or a --quick smoke run.
struct Sizes {
  uint32_t mesh_width, mesh_height;     ///< primary ray grid of the mesh scenes
  uint32_t terrain_n;                   ///< terrain grid: (n - 1)^2 * 2 triangles
  uint32_t render_width, render_height; ///< brute force vs BVH renders
  uint32_t repetitions;
  uint32_t cornell_size, cornell_spp;   ///< the path-traced Cornell box
};

} // namespace

int main(int argc, char** argv) {
  CLI::App app{"vkray_bench: ray-casting and rendering benchmarks of vkray on lavapipe, the "
               "CPU reference and Embree. Prints one JSON document on stdout.",
               "vkray_bench"};
  bool quick = false, shader_cache = false, no_mitsuba = false;
  std::string mitsuba_python = "/usr/bin/python3";
  std::string json_out;
  std::vector<std::string> only;
  std::filesystem::path shared_dir = VKRAY_SHARED_DIR;
  uint32_t threads = std::max(1u, std::thread::hardware_concurrency());
  app.add_flag("--quick", quick, "Small ray counts and images (a smoke run for CI)");
  app.add_option("--json-out", json_out, "Also write the JSON document to this file");
  app.add_option("--only", only,
                 "Run only these parts: cow, duck, terrain (ray casting and leaf sizes), "
                 "renders (brute force vs BVH), build (the terrain's BLAS build against Embree's), "
                 "cornell (the path-traced Cornell box and Mitsuba 3), terrain-path (the terrain path "
                 "traced by vkray and Mitsuba 3 from one PLY), first-sample (vkray render's time to "
                 "its first sample, cold and warm shader cache), denoise (Open Image Denoise), lanes (the "
                 "active SIMD lanes, nodes and triangles per ray of the terrain's rays and the Cornell "
                 "box's path tracer, from kernels built with lane counters), wide (wide BVH nodes "
                 "against the binary traversal), rayquery (VK_KHR_ray_query against the software BVH; "
                 "not in a full run)");
  app.add_option("--shared-dir", shared_dir, "Where scenes/external/ is (the shared folder)")
      ->capture_default_str();
  app.add_option("--threads", threads,
                 "Threads of the CPU reference and Embree, and of lavapipe unless "
                 "LP_NUM_THREADS is set")
      ->capture_default_str();
  app.add_flag("--shader-cache", shader_cache,
               "Keep Mesa's on-disk shader cache (default: disabled, so that the first "
               "dispatch times a cold JIT compile)");
  app.add_option("--mitsuba-python", mitsuba_python,
                 "Interpreter of bench/mitsuba_cornell.py (it finds the Mitsuba environment "
                 "of scripts/install-deps.sh --test by itself)")
      ->capture_default_str();
  app.add_flag("--no-mitsuba", no_mitsuba, "Leave Mitsuba 3 out of the Cornell box figures");
  CLI11_PARSE(app, argc, argv);

  // before the first Vulkan call: Mesa reads these when the device is created.
  // lavapipe gets as many threads as the host back ends unless told otherwise.
  if (!shader_cache) setenv("MESA_SHADER_CACHE_DISABLE", "true", 1);
  const bool lp_threads_given = std::getenv("LP_NUM_THREADS") != nullptr;
  if (!lp_threads_given) setenv("LP_NUM_THREADS", std::to_string(threads).c_str(), 1);
  // full: 0.79 M primary rays per scene (three dispatches of at most 2^18
  // rays); the terrain has two million triangles
  const Sizes sizes = quick ? Sizes{96, 72, 301, 48, 36, 1, 64, 16}
                            : Sizes{1024, 768, 1001, 128, 96, 5, 256, 256};
  auto start = Clock::now();

  try {
    json doc;
    doc["benchmark"] = "vkray_bench";
    doc["vkray_version"] = VKRAY_VERSION;
    doc["date"] = today();
    doc["quick"] = quick;
    gpu::Context context({.device = "lavapipe"});
    std::string driver_info;
    for (const gpu::DeviceReport& r : context.device_reports())
      if (r.chosen) driver_info = r.driver_info;
    doc["machine"] = {{"nproc", std::thread::hardware_concurrency()},
                      {"cpu_model", cpu_model()},
                      {"host_threads", threads},
                      {"vulkan_device", context.device_name()},
                      {"driver_info", driver_info},
                      {"LP_NUM_THREADS", env_or("LP_NUM_THREADS", "")},
                      {"LP_NUM_THREADS_from", lp_threads_given ? "environment" : "--threads"},
                      {"mesa_shader_cache",
                       shader_cache ? env_or("MESA_SHADER_CACHE_DIR", "default") : "disabled"}};
    doc["embree"] = {{"version", EmbreeTracer::version()},
                     {"build_quality", EmbreeTracer::build_quality},
                     {"scene_flags", EmbreeTracer::scene_flags},
                     {"queries", "rtcIntersect1 / rtcOccluded1, one ray per call"}};
    doc["repetitions"] = sizes.repetitions;
    doc["statistic"] = "fastest of the timed passes (median beside it), the back ends timed "
                       "in turn within each round, after one untimed warm-up pass "
                       "(lavapipe, Embree)";

    // ---- the mesh scenes ----
    auto wanted = [&](const std::string& part) {
      return only.empty() || std::find(only.begin(), only.end(), part) != only.end();
    };
    std::vector<BenchScene> scenes;
    json skipped = json::array();
    const std::filesystem::path external = shared_dir / "scenes" / "external";
    auto add_file_scene = [&](const std::string& name, const std::filesystem::path& path,
                              bool gltf, const Framing& framing) {
      if (!wanted(name)) return;
      if (!std::filesystem::exists(path)) {
        skipped.push_back({{"scene", name}, {"reason", path.string() + " does not exist"}});
        return;
      }
      Mesh mesh = gltf ? load_gltf_mesh(path) : load_mesh_merged(path);
      scenes.push_back(mesh_scene(name, path.string(), std::move(mesh), framing, sizes.mesh_width,
                                  sizes.mesh_height));
    };
    // three-quarter views of the objects, the light above and to the front;
    // the terrain seen from above one edge, lit low so that its hills cast shadows
    const Framing cow_view{{0.8f, 0.35f, 1}, 1.9f, {1.2f, 3, 1.6f}};
    const Framing duck_view{{0.7f, 0.4f, 1}, 1.9f, {1.2f, 3, 1.6f}};
    const Framing terrain_view{{0, 0.9f, 1.1f}, 1.5f, {2, 1, 0.5f}};
    add_file_scene("cow", external / "cs488-meshes" / "cow.obj", false, cow_view);
    add_file_scene("duck", external / "gltf" / "Duck" / "glTF-Binary" / "Duck.glb", true,
                   duck_view);
    auto terrain_scene = [&] {
      Mesh terrain = generated_terrain(sizes.terrain_n);
      std::string source = "generated: " + terrain.name + " height field";
      return mesh_scene("terrain", source, std::move(terrain), terrain_view, sizes.mesh_width,
                        sizes.mesh_height);
    };
    if (wanted("build"))
      doc["blas_build"] =
          bench_build(terrain_scene(), {.threads = threads, .repetitions = sizes.repetitions});
    if (wanted("terrain")) scenes.push_back(terrain_scene());

    const RaycastOptions raycast{.threads = threads, .repetitions = sizes.repetitions};
    json ray_casting = json::array();
    for (const BenchScene& s : scenes) ray_casting.push_back(bench_raycast(context, s, raycast));
    doc["ray_casting"] = ray_casting;
    if (!skipped.empty()) doc["skipped"] = skipped;

    // ---- wide BVH nodes against the binary traversal ----
    if (wanted("wide")) {
      json wide = json::array();
      wide.push_back(bench_wide(context, terrain_scene(), raycast));
      const std::filesystem::path cow = external / "cs488-meshes" / "cow.obj";
      const std::filesystem::path duck = external / "gltf" / "Duck" / "glTF-Binary" / "Duck.glb";
      if (std::filesystem::exists(cow))
        wide.push_back(bench_wide(context, mesh_scene("cow", cow.string(), load_mesh_merged(cow),
                                                      cow_view, sizes.mesh_width,
                                                      sizes.mesh_height), raycast));
      if (std::filesystem::exists(duck))
        wide.push_back(bench_wide(context, mesh_scene("duck", duck.string(), load_gltf_mesh(duck),
                                                      duck_view, sizes.mesh_width,
                                                      sizes.mesh_height), raycast));
      doc["wide_bvh"] = wide;
    }

    // ---- brute force vs BVH ----
    json renders = json::array();
    for (uint32_t count : {10u, 1000u}) {
      if (!wanted("renders")) break;
      std::fprintf(stderr, "vkray_bench: brute force vs BVH, %u shapes\n", count);
      renders.push_back(bench_render(shape_field(count, sizes.render_width, sizes.render_height),
                                     {.repetitions = sizes.repetitions, .threads = threads}));
    }
    doc["brute_force_vs_bvh"] = renders;

    // ---- BLAS leaf sizes ----
    json leaves = json::array();
    RaycastKernels kernels(context);
    for (const BenchScene& s : scenes)
      if (s.name == "cow" || s.name == "terrain")
        leaves.push_back(bench_leaf_sizes(context, kernels, s, {2, 4, 8}, 4, raycast));
    doc["blas_leaf_size"] = leaves;

    // ---- what the SIMD lanes get: the kernels built with lane counters ----
    if (wanted("lanes")) {
      json lanes;
      lanes["terrain_rays"] = bench_lanes_raycast(context, terrain_scene(), threads);
      lanes["cornell_path"] = bench_lanes_path(
          std::filesystem::path(VKRAY_SOURCE_DIR) / "scenes" / "cornell-box.json",
          sizes.cornell_size, quick ? 1u : 4u);
      doc["lanes"] = lanes;
    }

    // ---- the path-traced Cornell box against Mitsuba 3 ----
    if (wanted("cornell")) {
      CornellBenchOptions cornell{
          .scene = std::filesystem::path(VKRAY_SOURCE_DIR) / "scenes" / "cornell-box.json",
          .size = sizes.cornell_size,
          .spp = sizes.cornell_spp,
          .repetitions = quick ? 1u : 2u,
          .threads = threads,
          .python = no_mitsuba ? "" : mitsuba_python,
          .mitsuba_script = std::filesystem::path(VKRAY_SOURCE_DIR) / "bench" / "mitsuba_cornell.py"};
      doc["cornell_box"] = bench_cornell(cornell);
    }

    // ---- the terrain path traced, in vkray and in Mitsuba 3 from one PLY ----
    if (wanted("terrain-path")) {
      TerrainPathOptions terrain_path{
          .terrain_n = sizes.terrain_n,
          .framing = terrain_view,
          .width = quick ? 64u : 256u,
          .height = quick ? 48u : 192u,
          .spp = quick ? 4u : 64u,
          .threads = threads,
          .python = no_mitsuba ? "" : mitsuba_python,
          .mitsuba_script = std::filesystem::path(VKRAY_SOURCE_DIR) / "bench" / "mitsuba_terrain.py",
          .work_dir = std::filesystem::temp_directory_path() /
                      ("vkray-bench-" + std::to_string(getpid()))};
      doc["terrain_path"] = bench_terrain_path(terrain_path);
    }

    // ---- what `make render` waits for ----
    if (wanted("first-sample")) {
      FirstSampleOptions first{
          .vkray = VKRAY_EXECUTABLE,
          .scene = std::filesystem::path(VKRAY_SOURCE_DIR) / "scenes" / "cornell-box.json",
          .environment_scene =
              std::filesystem::path(VKRAY_SOURCE_DIR) / "scenes" / "parity" / "path-env-latlong.json",
          .work_dir = std::filesystem::temp_directory_path() /
                      ("vkray-bench-" + std::to_string(getpid()))};
      std::filesystem::create_directories(first.work_dir);
      doc["first_sample"] = bench_first_sample(first);
      std::error_code ignored;
      std::filesystem::remove_all(first.work_dir, ignored);
    }

    // ---- Open Image Denoise ----
    if (wanted("denoise")) {
      DenoiseBenchOptions denoise;
      if (quick) denoise.sizes = {{256, 256}}, denoise.repetitions = 1;
      doc["denoise"] = bench_denoise(denoise);
    }

    // ---- issue 13's ray-query lever: only when asked for by name ----
    if (std::find(only.begin(), only.end(), "rayquery") != only.end()) {
      gpu::Context rq_context({.device = "lavapipe", .ray_query = true});
      if (!rq_context.features().ray_query) {
        skipped.push_back({{"part", "rayquery"},
                           {"reason", rq_context.device_name() +
                                          " offers no VK_KHR_acceleration_structure and "
                                          "VK_KHR_ray_query"}});
        doc["skipped"] = skipped;
      } else {
        const RayQueryOptions rq{.threads = threads,
                                 .repetitions = sizes.repetitions,
                                 .build_rounds = quick ? 1u : 3u};
        json ray_query = json::array();
        ray_query.push_back(bench_ray_query(rq_context, terrain_scene(), rq));
        // the Cornell box's quads as triangles, a point light under the ceiling's emitter
        const uint32_t cornell_size = quick ? 64u : 768u;
        ray_query.push_back(bench_ray_query(
            rq_context,
            triangulated_scene("cornell_box",
                               std::filesystem::path(VKRAY_SOURCE_DIR) / "scenes" /
                                   "cornell-box.json",
                               cornell_size, {0.0f, 0.9f, 0.0f}),
            rq));
        doc["ray_query"] = ray_query;
      }
    }

    doc["issue13_targets"] = issue13_targets(doc);
    doc["peak_rss_mib"] = peak_rss_mib();
    doc["total_s"] = ms_since(start) / 1000;

    std::string text = doc.dump(2);
    std::printf("%s\n", text.c_str());
    if (!json_out.empty()) {
      std::ofstream file(json_out);
      file << text << "\n";
      if (!file) throw RuntimeError("cannot write " + json_out);
    }
    return 0;
  } catch (const InputError& e) {
    std::fprintf(stderr, "vkray_bench: %s\n", e.what());
    return exit_bad_input;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vkray_bench: %s\n", e.what());
    return exit_runtime_failure;
  }
}
