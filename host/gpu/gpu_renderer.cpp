// gpu_renderer.cpp — see gpu_renderer.h.
#include "gpu/gpu_renderer.h"

#include <algorithm>
#include <chrono>

#include "core/error.h"
#include "gpu/scene_types.h"
#include "gpu/shader_registry.h"
#include "gpu/work_runs.h"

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

/// One dispatch: a range of a band's pixels and a range of samples, taken
/// by `groups` workgroups of persistent subgroups (lib/work_runs.glsl).
struct Dispatch {
  PushConstants push;
  uint32_t groups;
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
      pipeline_(*context_,
                pipeline_desc(scene, config, config.texel_buffers && scene_.texel_views_whole())),
      timer_(*context_),
      film_(width_, height_, aovs_) {
  auto start = Clock::now();
  pipeline_.bind_buffers(scene_.bindings());
  pipeline_.bind_texel_buffers(scene_.texel_views());
  // lavapipe compiles the kernel with LLVM at its first dispatch: do that
  // now, with no samples, so that setup and render times say what they are
  context_->submit_and_wait([&](VkCommandBuffer cmd) {
    PushConstants push{}; // no pixels
    push.region_width = 1;
    push.work_counter = COUNTER_WORK_FIRST;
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

  // dispatches: for each band, runs of as many samples as keep a dispatch
  // of the whole band within a submit's budget, or, where one sample of the
  // band is over it, the band in ranges of that many pixels
  std::vector<Dispatch> dispatches;
  uint64_t pixels = 0;
  for (const PixelRegion& band : bands) {
    const uint64_t band_pixels = uint64_t(band.width()) * band.height();
    if (band_pixels == 0) continue;
    pixels += band_pixels;
    const uint32_t run =
        uint32_t(std::clamp<uint64_t>(max_samples_per_submit / band_pixels, 1, count));
    const uint64_t range = std::min(band_pixels, max_samples_per_submit);
    for (uint32_t first = 0; first < count; first += run) {
      for (uint64_t begin = 0; begin < band_pixels; begin += range) {
        Dispatch d{};
        d.push.region_origin = uvec2(band.x0, band.y0);
        d.push.region_width = band.width();
        d.push.first_sample = next_sample_ + first;
        d.push.sample_count = std::min(run, count - first);
        d.push.pixel_begin = uint32_t(begin);
        d.push.pixel_count = uint32_t(std::min(range, band_pixels - begin));
        d.groups = work_run_groups(*context_, d.push.pixel_count, WORKGROUP_SIZE * WORKGROUP_SIZE);
        dispatches.push_back(d);
      }
    }
  }

  // submits, each tracing at most max_samples_per_submit samples in at most
  // COUNTER_WORK_SLOTS dispatches, whose run counters it zeroes first
  double kernel_ms = 0;
  bool timed = timer_.supported();
  for (size_t begin = 0; begin < dispatches.size();) {
    size_t end = begin;
    uint64_t samples = 0;
    while (end < dispatches.size() && end - begin < COUNTER_WORK_SLOTS) {
      const PushConstants& p = dispatches[end].push;
      uint64_t s = uint64_t(p.pixel_count) * p.sample_count;
      if (end > begin && samples + s > max_samples_per_submit) break;
      samples += s;
      ++end;
    }
    context_->submit_and_wait([&](VkCommandBuffer cmd) {
      record_zero_work_counters(cmd, scene_.counters(), uint32_t(end - begin));
      if (timed) timer_.begin(cmd);
      for (size_t i = begin; i < end; ++i) {
        // dispatches accumulate into the one film buffer: order them
        if (i > begin) compute_barrier(cmd);
        PushConstants push = dispatches[i].push;
        push.work_counter = COUNTER_WORK_FIRST + uint32_t(i - begin);
        pipeline_.record_dispatch(cmd, push, dispatches[i].groups, 1, 1);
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
