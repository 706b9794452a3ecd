// embree_raycast.cpp — see embree_raycast.h.
#include "embree_raycast.h"

#include <cstdio>
#include <cmath>
#include <limits>

#include <xmmintrin.h>

#include "bench_common.h"
#include "core/error.h"

namespace vkray::bench {

namespace {

/// Embree calls this from inside its C API, so it only reports; check()
/// then throws from our side of the call.
void on_error(void* /*user*/, RTCError code, const char* message) {
  std::fprintf(stderr, "vkray_bench: Embree error %d: %s\n", int(code), message ? message : "");
}

void check(RTCDevice device, const char* what) {
  RTCError code = rtcGetDeviceError(device);
  if (code != RTC_ERROR_NONE)
    throw RuntimeError(std::string("Embree: ") + what + " failed (error " +
                       std::to_string(int(code)) + ")");
}

} // namespace

std::string EmbreeTracer::version() {
  return std::to_string(RTC_VERSION_MAJOR) + "." + std::to_string(RTC_VERSION_MINOR) + "." +
         std::to_string(RTC_VERSION_PATCH);
}

EmbreeTracer::EmbreeTracer(const Scene& scene, uint32_t threads) {
  std::string config = "threads=" + std::to_string(threads);
  device_ = rtcNewDevice(config.c_str());
  if (!device_) throw RuntimeError("Embree: rtcNewDevice(\"" + config + "\") failed");
  rtcSetDeviceErrorFunction(device_, on_error, nullptr);
  scene_ = rtcNewScene(device_);
  rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_NONE);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);

  for (size_t s = 0; s < scene.shapes.size(); ++s) {
    const Shape& shape = scene.shapes[s];
    if (shape.type != ShapeType::mesh) continue;
    const Mesh& mesh = scene.meshes.at(size_t(shape.mesh));
    RTCGeometry geometry = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                3 * sizeof(float), mesh.positions.size()));
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
      glm::vec3 p(shape.transform * glm::vec4(mesh.positions[v], 1));
      vertices[3 * v] = p.x;
      vertices[3 * v + 1] = p.y;
      vertices[3 * v + 2] = p.z;
    }
    auto* indices = static_cast<uint32_t*>(
        rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                3 * sizeof(uint32_t), mesh.triangles.size()));
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      indices[3 * t] = mesh.triangles[t].x;
      indices[3 * t + 1] = mesh.triangles[t].y;
      indices[3 * t + 2] = mesh.triangles[t].z;
    }
    rtcSetGeometryBuildQuality(geometry, RTC_BUILD_QUALITY_MEDIUM);
    rtcCommitGeometry(geometry);
    rtcAttachGeometryByID(scene_, geometry, unsigned(s));
    rtcReleaseGeometry(geometry);
    triangles_ += mesh.triangles.size();
  }
  check(device_, "building the geometry");
  auto start = Clock::now();
  rtcCommitScene(scene_);
  build_ms_ = ms_since(start);
  check(device_, "rtcCommitScene");
}

EmbreeTracer::~EmbreeTracer() {
  if (scene_) rtcReleaseScene(scene_);
  if (device_) rtcReleaseDevice(device_);
}

std::vector<BenchResult> EmbreeTracer::trace(const std::vector<BenchRay>& rays, bool any_hit,
                                             uint32_t threads) const {
  std::vector<BenchResult> results(rays.size());
  parallel_chunks(threads, rays.size(), 256, [&](size_t begin, size_t end) {
    // Embree wants denormals flushed to zero (its API documentation); the
    // caller's mode is restored, as this may run on the calling thread
    const unsigned csr = _mm_getcsr();
    _mm_setcsr(csr | 0x8040); // FTZ | DAZ
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t i = begin; i < end; ++i) {
      const BenchRay& r = rays[i];
      RTCRayHit rh{};
      rh.ray.org_x = r.origin.x;
      rh.ray.org_y = r.origin.y;
      rh.ray.org_z = r.origin.z;
      rh.ray.dir_x = r.direction.x;
      rh.ray.dir_y = r.direction.y;
      rh.ray.dir_z = r.direction.z;
      rh.ray.tnear = r.t_min;
      rh.ray.tfar = r.t_max;
      rh.ray.mask = ~0u;
      BenchResult& out = results[i];
      out = BenchResult{0, 0, 0, 0};
      if (any_hit) {
        rtcOccluded1(scene_, &context, &rh.ray);
        if (rh.ray.tfar == -std::numeric_limits<float>::infinity()) out.hit = 1;
      } else {
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(scene_, &context, &rh);
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
          out = BenchResult{rh.ray.tfar, rh.hit.geomID, rh.hit.primID, 1};
      }
    }
    _mm_setcsr(csr);
  });
  return results;
}

} // namespace vkray::bench
