// accel_structure.h — a scene's meshes as the device's own acceleration
// structures (VK_KHR_acceleration_structure), for the ray-query benchmark
// (bench/rq_raycast.h): one bottom-level structure (BLAS) per mesh, of its
// triangles in SceneBuffers::triangles order (opaque, PREFER_FAST_TRACE), and
// one top-level structure (TLAS) of the scene's mesh instances, built by
// vkCmdBuildAccelerationStructuresKHR on the device (lavapipe builds them on
// its CPU threads), the builds timed.
//
//   gpu::Context context({.device = "lavapipe", .ray_query = true});
//   HwAccel accel(context, buffers);           // throws RuntimeError
//   accel.tlas(); accel.stats().blas_ms;
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"
#include "render/scene_buffers.h"

namespace vkray::bench {

/// The VK_KHR_acceleration_structure entry points, from vkGetDeviceProcAddr
/// (the loader does not export them).
struct AccelApi {
  /// Looks them up; throws RuntimeError when the device lacks one
  /// (DeviceFeatures::ray_query off).
  explicit AccelApi(VkDevice device);
  PFN_vkCreateAccelerationStructureKHR create = nullptr;
  PFN_vkDestroyAccelerationStructureKHR destroy = nullptr;
  PFN_vkGetAccelerationStructureBuildSizesKHR build_sizes = nullptr;
  PFN_vkCmdBuildAccelerationStructuresKHR cmd_build = nullptr;
  PFN_vkGetAccelerationStructureDeviceAddressKHR device_address = nullptr;
  PFN_vkCmdWriteAccelerationStructuresPropertiesKHR cmd_write_properties = nullptr;
};

/// A buffer with the usage flags acceleration structures need (which
/// gpu::Buffer does not give), always with a device address. Move-only.
class AsBuffer {
public:
  AsBuffer() = default;
  /// `bytes` bytes with `usage` | SHADER_DEVICE_ADDRESS; host-visible and
  /// mapped when `host_visible` (build inputs: throws RuntimeError where the
  /// device has no such memory), else device-local where it can be.
  AsBuffer(gpu::Context& context, const std::string& name, VkDeviceSize bytes,
           VkBufferUsageFlags usage, bool host_visible);
  /// Copies `bytes` bytes from `data` to the start (host-visible buffers only).
  void upload(const void* data, size_t bytes);
  VkBuffer handle() const { return buffer_.get(); }   ///< the VkBuffer
  VkDeviceAddress address() const { return address_; } ///< its device address
  VkDeviceSize size() const { return size_; }         ///< bytes asked for

private:
  std::string name_;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  VkDeviceAddress address_ = 0;
  gpu::Handle<VkDeviceMemory> memory_; // declared before buffer_: freed after it
  gpu::Handle<VkBuffer> buffer_;
};

/// One acceleration structure and the buffer that holds it. Move-only.
class AccelerationStructure {
public:
  AccelerationStructure() = default;
  /// A structure of `type` and `bytes` bytes (vkGetAccelerationStructureBuildSizesKHR).
  AccelerationStructure(gpu::Context& context, const AccelApi& api, const std::string& name,
                        VkAccelerationStructureTypeKHR type, VkDeviceSize bytes);
  AccelerationStructure(AccelerationStructure&& other) noexcept;
  AccelerationStructure& operator=(AccelerationStructure&& other) noexcept;
  AccelerationStructure(const AccelerationStructure&) = delete;
  AccelerationStructure& operator=(const AccelerationStructure&) = delete;
  /// Destroys the structure, then its buffer.
  ~AccelerationStructure();

  VkAccelerationStructureKHR handle() const { return handle_; } ///< the structure
  VkDeviceAddress address() const { return address_; }          ///< for TLAS instances
  VkDeviceSize size() const { return storage_.size(); }         ///< bytes of its buffer

private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  PFN_vkDestroyAccelerationStructureKHR destroy_ = nullptr;
  AsBuffer storage_ = {};
  VkAccelerationStructureKHR handle_ = VK_NULL_HANDLE;
  VkDeviceAddress address_ = 0;
};

/// What building a scene's structures cost.
struct HwAccelStats {
  uint32_t blas_count = 0;          ///< one per mesh
  uint64_t triangles = 0;           ///< over every BLAS
  uint32_t instances = 0;           ///< in the TLAS
  double blas_ms = 0;               ///< host wall time of the BLAS builds' submit
  double blas_cpu_ms = 0;           ///< the process's CPU time (every thread) during it
  double tlas_ms = 0;               ///< host wall time of the TLAS build's submit
  double input_ms = 0;              ///< writing the vertices and instances to their buffers
  uint64_t blas_bytes = 0;          ///< accelerationStructureSize, summed over the BLASes
  uint64_t blas_compacted_bytes = 0; ///< their compacted sizes (queried, not compacted)
  uint64_t blas_scratch_bytes = 0;  ///< buildScratchSize, summed
  uint64_t tlas_bytes = 0;          ///< accelerationStructureSize of the TLAS
};

/// The BLASes of every mesh of `scene` and the TLAS of its instances, on the
/// device. Needs DeviceFeatures::ray_query. Each BLAS holds its mesh's
/// triangles in SceneBuffers::triangles order, so that a hit's primitive
/// index plus first_triangle(instance) is the software BVH's primitive; each
/// TLAS instance has the vkray instance's index as its custom index.
class HwAccel {
public:
  /// Builds them. Throws RuntimeError where the device lacks ray queries, and
  /// InputError for a scene the structures cannot hold as built here: an
  /// analytic-shape instance or a moving one (the renderer would need AABB
  /// geometry with vkray's intersection routines, and motion, for those).
  /// `triangles`, when given, replaces scene.triangles as the build input
  /// (the same count per mesh, in another order: primitive indices then
  /// follow that order, not the software BVH's).
  HwAccel(gpu::Context& context, const SceneBuffers& scene,
          std::span<const TriangleData> triangles = {});

  /// The top-level structure, for the kernel's descriptor.
  VkAccelerationStructureKHR tlas() const { return tlas_.handle(); }
  /// Per vkray instance: the first triangle of its mesh in SceneBuffers::triangles.
  const std::vector<uint32_t>& first_triangles() const { return first_triangles_; }
  /// The build's figures.
  const HwAccelStats& stats() const { return stats_; }

private:
  AccelApi api_;
  std::vector<AccelerationStructure> blas_;
  AccelerationStructure tlas_;
  std::vector<uint32_t> first_triangles_;
  HwAccelStats stats_;
};

/// The SAH cost (as bvh::sah_cost: 1 per inner node, 1 per triangle, each
/// weighted by its box's area over the root's) of the BLAS that lavapipe's
/// builder of Mesa 25.0 makes over `triangles`: no sorting, a binary tree
/// split at the middle index of the triangles in the order given, one
/// triangle a leaf (lvp_build_internal_node in Mesa's
/// lvp_acceleration_structure.c; later Mesa releases use the common
/// Morton-code builder instead). Modelled on the host, so that it does not
/// depend on the driver's private node layout.
double lavapipe_median_split_sah_cost(std::span<const TriangleData> triangles);

/// An order of `triangles` for lavapipe's builder (see above): a
/// permutation p such that, given triangles[p[0]], triangles[p[1]], ..., its
/// split at the middle index of each range is an object-median split along
/// the longest axis of the range's centroids (the median-cut hierarchy of Kay
/// and Kajiya, "Ray Tracing Complex Scenes", SIGGRAPH 1986), built by
/// recursive std::nth_element on the host with the builder's own index
/// arithmetic. The hit primitive i of a structure built so is p[i].
std::vector<uint32_t> lavapipe_median_order(std::span<const TriangleData> triangles);

} // namespace vkray::bench
