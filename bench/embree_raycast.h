// embree_raycast.h — the baseline: Intel Embree 3 (Wald et al., "Embree: A
// Kernel Framework for Efficient CPU Ray Tracing", ACM TOG 33(4), 2014)
// tracing the same triangles and rays, one rtcIntersect1 / rtcOccluded1 call
// per ray, on as many host threads as the other back ends use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <embree3/rtcore.h>

#include "scene/scene.h"
#include "shaders/raycast_layout.h"

namespace vkray::bench {

/// An Embree device and scene holding every mesh instance of a Scene as one
/// triangle geometry in world space (analytic shapes are left out).
/// RTC_SCENE_FLAG_NONE, RTC_BUILD_QUALITY_MEDIUM (Embree's default: a binned
/// SAH build without spatial splits, as vkray's own builder).
class EmbreeTracer {
public:
  /// Builds the scene with `threads` builder threads (the device's
  /// "threads=" setting). Throws RuntimeError when Embree fails.
  EmbreeTracer(const Scene& scene, uint32_t threads);
  ~EmbreeTracer();
  EmbreeTracer(const EmbreeTracer&) = delete;
  EmbreeTracer& operator=(const EmbreeTracer&) = delete;

  /// Milliseconds rtcCommitScene took (the BVH build).
  double build_ms() const { return build_ms_; }
  /// Triangles in the scene.
  size_t triangles() const { return triangles_; }
  /// Traces every ray on `threads` threads; results as the raycast kernel's,
  /// with y = geomID (the shape index) and z = primID (input triangle order).
  std::vector<BenchResult> trace(const std::vector<BenchRay>& rays, bool any_hit,
                                 uint32_t threads) const;

  /// The build quality used, for the report.
  static constexpr const char* build_quality = "RTC_BUILD_QUALITY_MEDIUM";
  /// The scene flags used, for the report.
  static constexpr const char* scene_flags = "RTC_SCENE_FLAG_NONE";
  /// Embree's version string ("3.13.5").
  static std::string version();

private:
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
  double build_ms_ = 0;
  size_t triangles_ = 0;
};

} // namespace vkray::bench
