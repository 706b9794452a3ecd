// gpu_renderer.cpp — see gpu_renderer.h.
#include "gpu/gpu_renderer.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "gpu/scene_types.h"
#include "gpu/shader_registry.h"

namespace vkray::gpu {

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

std::shared_ptr<Context> make_context(const ContextOptions& options) {
  return std::make_shared<Context>(options);
}

/// The kernel of an integrator and its specialization constants.
/// `node_texels`: the texel views cover the whole arrays (SPEC_NODE_TEXELS).
ComputePipelineDesc pipeline_desc(const SceneBuffers& scene, const RenderConfig& config,
                                  bool node_texels) {
  check_focus_resolved(scene);
  const KernelOptions options = kernel_options(config);
  const KernelSpec spec = kernel_spec(config.settings.integrator);
  const SceneTypes types = scene_types(scene);
  ComputePipelineDesc desc;
  desc.name = spec.kernel;
  desc.buffer_count = BINDING_COUNT;
  desc.texel_buffer_count = TEXEL_BINDING_COUNT;
  desc.push_constant_size = sizeof(PushConstants);
  desc.specialization = {{SPEC_SHADOWS, options.shadows ? 1u : 0u},
                         {SPEC_USE_BVH, options.use_bvh ? 1u : 0u},
                         {SPEC_STACK_SIZE, scene.stack_size},
                         {SPEC_MESH_BOUNDS, spec.mesh_bounds ? 1u : 0u},
                         {SPEC_DEBUG_MODE, spec.debug_mode},
                         {SPEC_MOTION, scene.motions.empty() ? 0u : 1u},
                         {SPEC_TEXTURES, config.settings.textures && !scene.textures.empty() ? 1u : 0u},
                         {SPEC_VERTEX_COLORS, scene.colors.empty() ? 0u : 1u},
                         {SPEC_NEE, options.nee ? 1u : 0u},
                         {SPEC_MIS, options.mis ? 1u : 0u},
                         {SPEC_RR, options.rr ? 1u : 0u},
                         {SPEC_AOVS, options.aovs ? 1u : 0u},
                         {SPEC_ALPHA_MASK, uses_alpha_mask(scene) ? 1u : 0u},
                         {SPEC_SINGLE_SIDED, uses_single_sided(scene) ? 1u : 0u},
                         {SPEC_SHAPE_TYPES, types.shapes},
                         {SPEC_BSDF_TYPES, types.bsdfs},
                         {SPEC_LIGHT_TYPES, types.lights},
                         {SPEC_EMITTER_TYPES, types.emitters},
                         {SPEC_MESHES, types.meshes ? 1u : 0u},
                         {SPEC_ENVIRONMENT, scene.globals.sample_environment != 0 ? 1u : 0u},
                         {SPEC_NODE_TEXELS, node_texels ? 1u : 0u},
                         {SPEC_LANE_COUNTERS, options.lane_counters ? 1u : 0u}};
  desc.spirv = shader_spirv(desc.name);
  if (desc.spirv.empty()) throw RuntimeError("no embedded SPIR-V for kernel '" + desc.name + "'");
  return desc;
}

/// One dispatch: a tile and a range of samples.
struct WorkItem {
  PushConstants push;
  uint32_t groups_x, groups_y;
};

} // namespace

GpuRenderer::GpuRenderer(const SceneBuffers& scene, const RenderConfig& config,
                         const ContextOptions& options)
    : GpuRenderer(scene, config, make_context(options)) {}

GpuRenderer::GpuRenderer(const SceneBuffers& scene, const RenderConfig& config,
                         std::shared_ptr<Context> context)
    : context_(std::move(context)), width_(scene.width()), height_(scene.height()),
      region_(render_region(config)),
      aovs_(kernel_options(config).aovs), scene_(*context_, scene, aovs_),
      pipeline_(*context_, pipeline_desc(scene, config, scene_.texel_views_whole())), timer_(*context_),
      film_(width_, height_, aovs_) {
  auto start = Clock::now();
  pipeline_.bind_buffers(scene_.bindings());
  pipeline_.bind_texel_buffers(scene_.texel_views());
  // lavapipe compiles the kernel with LLVM at its first dispatch: do that
  // now, with no samples, so that setup and render times say what they are
  context_->submit_and_wait([&](VkCommandBuffer cmd) {
    PushConstants push{uvec4(0, 0, 1, 1), uvec4(0, 0, 0, 0)};
    pipeline_.record_dispatch(cmd, push, 1, 1, 1);
  });
  stats_.setup_ms = pipeline_.creation_ms() + ms_since(start);
}

void GpuRenderer::render_samples(uint32_t count) {
  render_bands(count, std::span<const PixelRegion>(&region_, 1));
  finish_pass(count);
}

void GpuRenderer::render_bands(uint32_t count, std::span<const PixelRegion> bands) {
  auto start = Clock::now();

  // dispatches: for each run of samples, every tile of every band; a run is
  // as many samples as keep one tile's dispatch within a submit's budget.
  // A tile is TILE_SIZE² pixels, as wide as that allows in a band fewer
  // rows high (the one-row pieces of a pass: a dispatch per row, not per 64
  // pixels of it)
  const uint32_t tile_pixels = TILE_SIZE * TILE_SIZE;
  const uint32_t run = uint32_t(std::clamp<uint64_t>(max_samples_per_submit / tile_pixels, 1, count));
  std::vector<WorkItem> items;
  uint64_t pixels = 0;
  for (const PixelRegion& band : bands) {
    pixels += uint64_t(band.width()) * band.height();
    const uint32_t tile_h = std::min(TILE_SIZE, band.height());
    const uint32_t tile_w =
        std::max(TILE_SIZE, tile_pixels / std::max(tile_h, 1u) / WORKGROUP_SIZE * WORKGROUP_SIZE);
    for (uint32_t first = 0; first < count; first += run) {
      uint32_t n = std::min(run, count - first);
      for (uint32_t y = band.y0; y < band.y1; y += tile_h) {
        for (uint32_t x = band.x0; x < band.x1; x += tile_w) {
          uint32_t w = std::min(tile_w, band.x1 - x), h = std::min(tile_h, band.y1 - y);
          WorkItem item{};
          item.push.tile_origin = uvec2(x, y);
          item.push.tile_size = uvec2(w, h);
          item.push.first_sample = next_sample_ + first;
          item.push.sample_count = n;
          item.groups_x = (w + WORKGROUP_SIZE - 1) / WORKGROUP_SIZE;
          item.groups_y = (h + WORKGROUP_SIZE - 1) / WORKGROUP_SIZE;
          items.push_back(item);
        }
      }
    }
  }

  // submits, each tracing at most max_samples_per_submit samples
  double kernel_ms = 0;
  bool timed = timer_.supported();
  for (size_t begin = 0; begin < items.size();) {
    size_t end = begin;
    uint64_t samples = 0;
    while (end < items.size()) {
      const PushConstants& p = items[end].push;
      uint64_t s = uint64_t(p.tile_size.x) * p.tile_size.y * p.sample_count;
      if (end > begin && samples + s > max_samples_per_submit) break;
      samples += s;
      ++end;
    }
    context_->submit_and_wait([&](VkCommandBuffer cmd) {
      if (timed) timer_.begin(cmd);
      for (size_t i = begin; i < end; ++i) {
        // dispatches accumulate into the one film buffer: order them
        if (i > begin) compute_barrier(cmd);
        pipeline_.record_dispatch(cmd, items[i].push, items[i].groups_x, items[i].groups_y, 1);
      }
      if (timed) timer_.end(cmd);
    });
    if (auto ms = timer_.elapsed_ms()) kernel_ms += *ms;
    else timed = false;
    begin = end;
  }

  film_stale_ = true;
  uint32_t nonfinite = 0;
  scene_.counters().download(&nonfinite, sizeof(nonfinite), COUNTER_NONFINITE * sizeof(uint32_t));
  stats_.nonfinite_samples = nonfinite;
  stats_.samples += uint64_t(count) * pixels;
  stats_.wall_ms += ms_since(start);
  if (timed) stats_.kernel_ms = stats_.kernel_ms.value_or(0) + kernel_ms;
}

const Film& GpuRenderer::film() {
  if (film_stale_) {
    scene_.film().download(film_.sums.data(), film_.sums.size() * sizeof(glm::vec4));
    if (aovs_)
      scene_.aov_film().download(film_.aov_sums.data(), film_.aov_sums.size() * sizeof(glm::vec4));
    film_stale_ = false;
  }
  return film_;
}

void GpuRenderer::reset() {
  scene_.film().fill_zero();
  scene_.counters().fill_zero();
  scene_.aov_film().fill_zero();
  film_ = Film(width_, height_, aovs_);
  film_stale_ = false;
  next_sample_ = 0;
  stats_ = RenderStats{.setup_ms = stats_.setup_ms};
}

void GpuRenderer::restore(const Film& film, uint32_t next_sample) {
  if (film.width != width_ || film.height != height_ || film.has_aovs() != aovs_)
    throw RuntimeError("restore: the film is not of this render's size or AOVs");
  scene_.film().upload(film.sums);
  if (aovs_) scene_.aov_film().upload(film.aov_sums);
  film_ = film;
  film_stale_ = false;
  next_sample_ = next_sample;
}

std::vector<uint32_t> GpuRenderer::counters() {
  std::vector<uint32_t> words(COUNTER_COUNT);
  scene_.counters().download(words.data(), words.size() * sizeof(uint32_t), 0);
  return words;
}

RenderStats GpuRenderer::stats() const {
  RenderStats s = stats_;
  s.validation_messages = context_->validation_message_count();
  return s;
}

} // namespace vkray::gpu
