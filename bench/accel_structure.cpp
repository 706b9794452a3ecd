// accel_structure.cpp — see accel_structure.h.
#include "accel_structure.h"

#include <algorithm>
#include <cstring>
#include <limits>
#include <utility>

#include <sys/resource.h>

#include "bench_common.h"
#include "core/error.h"
#include "gpu/vk_check.h"

namespace vkray::bench {

namespace {

/// The process's CPU time so far (user + system, every thread), in ms.
double process_cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  auto ms = [](const timeval& t) { return double(t.tv_sec) * 1e3 + double(t.tv_usec) / 1e3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

template <typename F> F device_function(VkDevice device, const char* name) {
  auto fn = reinterpret_cast<F>(vkGetDeviceProcAddr(device, name));
  if (fn == nullptr)
    throw RuntimeError(std::string("the Vulkan device has no ") + name +
                       " (create the context with ContextOptions::ray_query)");
  return fn;
}

VkDeviceSize align_up(VkDeviceSize value, VkDeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

/// minAccelerationStructureScratchOffsetAlignment of the context's device.
VkDeviceSize scratch_alignment(const gpu::Context& context) {
  VkPhysicalDeviceAccelerationStructurePropertiesKHR accel{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_PROPERTIES_KHR};
  VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &accel};
  vkGetPhysicalDeviceProperties2(context.physical_device(), &properties);
  return std::max<VkDeviceSize>(accel.minAccelerationStructureScratchOffsetAlignment, 1);
}

/// A barrier from acceleration-structure builds to `stage` reading what they wrote.
void after_builds(VkCommandBuffer cmd, VkPipelineStageFlags stage, VkAccessFlags access) {
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_ACCELERATION_STRUCTURE_WRITE_BIT_KHR;
  barrier.dstAccessMask = access;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR, stage, 0, 1,
                       &barrier, 0, nullptr, 0, nullptr);
}

/// The context's device, which must have ray queries on.
VkDevice ray_query_device(const gpu::Context& context) {
  if (!context.features().ray_query)
    throw RuntimeError(context.device_name() +
                       " offers no VK_KHR_acceleration_structure and VK_KHR_ray_query, or the "
                       "context did not ask for them (ContextOptions::ray_query)");
  return context.device();
}

constexpr VkBufferUsageFlags build_input_usage =
    VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_BUILD_INPUT_READ_ONLY_BIT_KHR;

} // namespace

// ---- AccelApi ------------------------------------------------------------------

AccelApi::AccelApi(VkDevice device)
    : create(device_function<PFN_vkCreateAccelerationStructureKHR>(
          device, "vkCreateAccelerationStructureKHR")),
      destroy(device_function<PFN_vkDestroyAccelerationStructureKHR>(
          device, "vkDestroyAccelerationStructureKHR")),
      build_sizes(device_function<PFN_vkGetAccelerationStructureBuildSizesKHR>(
          device, "vkGetAccelerationStructureBuildSizesKHR")),
      cmd_build(device_function<PFN_vkCmdBuildAccelerationStructuresKHR>(
          device, "vkCmdBuildAccelerationStructuresKHR")),
      device_address(device_function<PFN_vkGetAccelerationStructureDeviceAddressKHR>(
          device, "vkGetAccelerationStructureDeviceAddressKHR")),
      cmd_write_properties(device_function<PFN_vkCmdWriteAccelerationStructuresPropertiesKHR>(
          device, "vkCmdWriteAccelerationStructuresPropertiesKHR")) {}

// ---- AsBuffer ------------------------------------------------------------------

AsBuffer::AsBuffer(gpu::Context& context, const std::string& name, VkDeviceSize bytes,
                   VkBufferUsageFlags usage, bool host_visible)
    : name_(name), size_(bytes) {
  const VkDevice device = context.device();
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = std::max<VkDeviceSize>(align_up(bytes, 16), 16);
  info.usage = usage | VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
  buffer_ = gpu::Handle<VkBuffer>(device, buffer);

  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  const uint32_t type =
      host_visible
          ? context.choose_memory_type(requirements.memoryTypeBits,
                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT |
                                           VK_MEMORY_PROPERTY_HOST_COHERENT_BIT)
          : context.choose_memory_type(requirements.memoryTypeBits, 0,
                                       VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
  flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
  VkMemoryAllocateInfo allocate{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO, &flags};
  allocate.allocationSize = requirements.size;
  allocate.memoryTypeIndex = type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  if (VkResult result = vkAllocateMemory(device, &allocate, nullptr, &memory); result != VK_SUCCESS)
    throw RuntimeError("cannot allocate " + std::to_string(requirements.size) +
                       " bytes for buffer '" + name + "': " + gpu::vk_result_name(result));
  memory_ = gpu::Handle<VkDeviceMemory>(device, memory);
  VK_CHECK(vkBindBufferMemory(device, buffer, memory, 0));
  if (host_visible) VK_CHECK(vkMapMemory(device, memory, 0, VK_WHOLE_SIZE, 0, &mapped_));

  VkBufferDeviceAddressInfo address{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
  address.buffer = buffer;
  address_ = vkGetBufferDeviceAddress(device, &address);
}

void AsBuffer::upload(const void* data, size_t bytes) {
  if (mapped_ == nullptr) throw RuntimeError("buffer '" + name_ + "' is not host-visible");
  if (bytes > size_)
    throw RuntimeError("upload of " + std::to_string(bytes) + " bytes passes the end of buffer '" +
                       name_ + "' (" + std::to_string(size_) + " bytes)");
  std::memcpy(mapped_, data, bytes); // coherent memory: visible to the next submit
}

// ---- AccelerationStructure -----------------------------------------------------

AccelerationStructure::AccelerationStructure(gpu::Context& context, const AccelApi& api,
                                             const std::string& name,
                                             VkAccelerationStructureTypeKHR type,
                                             VkDeviceSize bytes)
    : device_(context.device()), destroy_(api.destroy),
      storage_(context, name, bytes, VK_BUFFER_USAGE_ACCELERATION_STRUCTURE_STORAGE_BIT_KHR,
               false) {
  VkAccelerationStructureCreateInfoKHR info{
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_CREATE_INFO_KHR};
  info.buffer = storage_.handle();
  info.size = bytes;
  info.type = type;
  VK_CHECK(api.create(device_, &info, nullptr, &handle_));
  VkAccelerationStructureDeviceAddressInfoKHR address{
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_DEVICE_ADDRESS_INFO_KHR};
  address.accelerationStructure = handle_;
  address_ = api.device_address(device_, &address);
}

AccelerationStructure::AccelerationStructure(AccelerationStructure&& other) noexcept
    : device_(other.device_), destroy_(other.destroy_), storage_(std::move(other.storage_)),
      handle_(std::exchange(other.handle_, VK_NULL_HANDLE)),
      address_(std::exchange(other.address_, 0)) {}

AccelerationStructure& AccelerationStructure::operator=(AccelerationStructure&& other) noexcept {
  if (this != &other) {
    reset();
    device_ = other.device_;
    destroy_ = other.destroy_;
    storage_ = std::move(other.storage_);
    handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    address_ = std::exchange(other.address_, 0);
  }
  return *this;
}

AccelerationStructure::~AccelerationStructure() { reset(); }

void AccelerationStructure::reset() {
  if (handle_ != VK_NULL_HANDLE) destroy_(device_, std::exchange(handle_, VK_NULL_HANDLE), nullptr);
}

// ---- HwAccel -------------------------------------------------------------------

HwAccel::HwAccel(gpu::Context& context, const SceneBuffers& scene,
                 std::span<const TriangleData> triangles)
    : api_(ray_query_device(context)) {
  if (triangles.empty()) triangles = scene.triangles;
  if (triangles.size() != scene.triangles.size())
    throw RuntimeError("HwAccel: " + std::to_string(triangles.size()) + " triangles given for a " +
                       "scene of " + std::to_string(scene.triangles.size()));
  const VkDevice device = context.device();
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const InstanceData& instance = scene.instances[i];
    if (instance.type != INSTANCE_MESH)
      throw InputError("instance " + std::to_string(i) +
                       " is an analytic shape: the ray-query benchmark takes triangle meshes only");
    if (instance.motion != MOTION_NONE)
      throw InputError("instance " + std::to_string(i) +
                       " moves: the ray-query benchmark takes static instances only");
  }

  // the inputs: every mesh's triangles (TriangleData: three vec4 corners, so
  // a vertex stride of 16 bytes and no index buffer) and the instances
  auto input_start = Clock::now();
  AsBuffer vertices(context, "rq vertices", triangles.size() * sizeof(TriangleData),
                    build_input_usage, true);
  vertices.upload(triangles.data(), triangles.size() * sizeof(TriangleData));
  stats_.input_ms = ms_since(input_start);

  // the BLASes: sizes first, then one scratch buffer with a slice for each
  const VkDeviceSize alignment = scratch_alignment(context);
  std::vector<VkAccelerationStructureGeometryKHR> geometries(scene.meshes.size());
  std::vector<VkAccelerationStructureBuildGeometryInfoKHR> builds(scene.meshes.size());
  std::vector<VkAccelerationStructureBuildRangeInfoKHR> ranges(scene.meshes.size());
  std::vector<VkDeviceSize> scratch_offsets(scene.meshes.size());
  VkDeviceSize scratch_bytes = 0;
  blas_.reserve(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    const MeshData& mesh = scene.meshes[m];
    VkAccelerationStructureGeometryKHR& geometry = geometries[m];
    geometry = {VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR};
    geometry.geometryType = VK_GEOMETRY_TYPE_TRIANGLES_KHR;
    geometry.flags = VK_GEOMETRY_OPAQUE_BIT_KHR;
    VkAccelerationStructureGeometryTrianglesDataKHR& data = geometry.geometry.triangles;
    data = {VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_TRIANGLES_DATA_KHR};
    data.vertexFormat = VK_FORMAT_R32G32B32_SFLOAT;
    data.vertexData.deviceAddress =
        vertices.address() + VkDeviceAddress(mesh.first_triangle) * sizeof(TriangleData);
    data.vertexStride = sizeof(vec4);
    data.maxVertex = std::max(1u, 3 * mesh.triangle_count) - 1;
    data.indexType = VK_INDEX_TYPE_NONE_KHR;

    VkAccelerationStructureBuildGeometryInfoKHR& build = builds[m];
    build = {VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
    build.type = VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR;
    build.flags = VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR |
                  VK_BUILD_ACCELERATION_STRUCTURE_ALLOW_COMPACTION_BIT_KHR;
    build.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
    build.geometryCount = 1;
    build.pGeometries = &geometry;
    VkAccelerationStructureBuildSizesInfoKHR sizes{
        VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR};
    api_.build_sizes(device, VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR, &build,
                     &mesh.triangle_count, &sizes);
    blas_.emplace_back(context, api_, "rq BLAS " + std::to_string(m),
                       VK_ACCELERATION_STRUCTURE_TYPE_BOTTOM_LEVEL_KHR,
                       sizes.accelerationStructureSize);
    build.dstAccelerationStructure = blas_.back().handle();
    scratch_offsets[m] = scratch_bytes;
    scratch_bytes += align_up(sizes.buildScratchSize, alignment);
    ranges[m] = {mesh.triangle_count, 0, 0, 0};
    stats_.blas_bytes += sizes.accelerationStructureSize;
    stats_.triangles += mesh.triangle_count;
  }
  stats_.blas_count = uint32_t(blas_.size());
  stats_.blas_scratch_bytes = scratch_bytes;
  AsBuffer scratch(context, "rq BLAS scratch", scratch_bytes + alignment,
                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  for (size_t m = 0; m < builds.size(); ++m)
    builds[m].scratchData.deviceAddress = align_up(scratch.address(), alignment) +
                                          scratch_offsets[m];

  // build them all in one call, one submit (lavapipe builds at execution)
  std::vector<const VkAccelerationStructureBuildRangeInfoKHR*> range_pointers;
  for (const VkAccelerationStructureBuildRangeInfoKHR& range : ranges)
    range_pointers.push_back(&range);
  double cpu_before = process_cpu_ms();
  auto blas_start = Clock::now();
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    if (!builds.empty())
      api_.cmd_build(cmd, uint32_t(builds.size()), builds.data(), range_pointers.data());
  });
  stats_.blas_ms = ms_since(blas_start);
  stats_.blas_cpu_ms = process_cpu_ms() - cpu_before;

  // their compacted sizes (the figure a renderer would keep after compaction)
  if (!blas_.empty()) {
    VkQueryPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    pool_info.queryType = VK_QUERY_TYPE_ACCELERATION_STRUCTURE_COMPACTED_SIZE_KHR;
    pool_info.queryCount = uint32_t(blas_.size());
    VkQueryPool raw_pool = VK_NULL_HANDLE;
    VK_CHECK(vkCreateQueryPool(device, &pool_info, nullptr, &raw_pool));
    gpu::Handle<VkQueryPool> pool(device, raw_pool);
    std::vector<VkAccelerationStructureKHR> handles;
    for (const AccelerationStructure& blas : blas_) handles.push_back(blas.handle());
    context.submit_and_wait([&](VkCommandBuffer cmd) {
      vkCmdResetQueryPool(cmd, raw_pool, 0, pool_info.queryCount);
      after_builds(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                   VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR);
      api_.cmd_write_properties(cmd, uint32_t(handles.size()), handles.data(),
                                pool_info.queryType, raw_pool, 0);
    });
    std::vector<uint64_t> compacted(blas_.size());
    VK_CHECK(vkGetQueryPoolResults(device, raw_pool, 0, pool_info.queryCount,
                                   compacted.size() * sizeof(uint64_t), compacted.data(),
                                   sizeof(uint64_t),
                                   VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (uint64_t bytes : compacted) stats_.blas_compacted_bytes += bytes;
  }

  // the TLAS: one instance per vkray instance, its custom index the vkray index
  std::vector<VkAccelerationStructureInstanceKHR> instances;
  first_triangles_.resize(scene.instances.size());
  for (size_t i = 0; i < scene.instances.size(); ++i) {
    const InstanceData& instance = scene.instances[i];
    first_triangles_[i] = scene.meshes[instance.index].first_triangle;
    VkAccelerationStructureInstanceKHR out{};
    for (int row = 0; row < 3; ++row)
      for (int column = 0; column < 4; ++column)
        out.transform.matrix[row][column] = instance.object_to_world[row][column];
    out.instanceCustomIndex = uint32_t(i) & 0xFFFFFFu;
    out.mask = 0xFF;
    out.instanceShaderBindingTableRecordOffset = 0;
    out.flags = VK_GEOMETRY_INSTANCE_TRIANGLE_FACING_CULL_DISABLE_BIT_KHR;
    out.accelerationStructureReference = blas_[instance.index].address();
    instances.push_back(out);
  }
  if (instances.size() > 0xFFFFFFu)
    throw InputError("the scene has " + std::to_string(instances.size()) +
                     " instances; a TLAS custom index holds 24 bits");
  stats_.instances = uint32_t(instances.size());
  input_start = Clock::now();
  AsBuffer instance_buffer(context, "rq instances",
                           instances.size() * sizeof(VkAccelerationStructureInstanceKHR),
                           build_input_usage, true);
  instance_buffer.upload(instances.data(),
                         instances.size() * sizeof(VkAccelerationStructureInstanceKHR));
  stats_.input_ms += ms_since(input_start);

  VkAccelerationStructureGeometryKHR geometry{
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_KHR};
  geometry.geometryType = VK_GEOMETRY_TYPE_INSTANCES_KHR;
  geometry.geometry.instances = {
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_GEOMETRY_INSTANCES_DATA_KHR};
  geometry.geometry.instances.arrayOfPointers = VK_FALSE;
  geometry.geometry.instances.data.deviceAddress = instance_buffer.address();
  VkAccelerationStructureBuildGeometryInfoKHR build{
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_GEOMETRY_INFO_KHR};
  build.type = VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR;
  build.flags = VK_BUILD_ACCELERATION_STRUCTURE_PREFER_FAST_TRACE_BIT_KHR;
  build.mode = VK_BUILD_ACCELERATION_STRUCTURE_MODE_BUILD_KHR;
  build.geometryCount = 1;
  build.pGeometries = &geometry;
  const uint32_t instance_count = stats_.instances;
  VkAccelerationStructureBuildSizesInfoKHR sizes{
      VK_STRUCTURE_TYPE_ACCELERATION_STRUCTURE_BUILD_SIZES_INFO_KHR};
  api_.build_sizes(device, VK_ACCELERATION_STRUCTURE_BUILD_TYPE_DEVICE_KHR, &build,
                   &instance_count, &sizes);
  tlas_ = AccelerationStructure(context, api_, "rq TLAS",
                                VK_ACCELERATION_STRUCTURE_TYPE_TOP_LEVEL_KHR,
                                sizes.accelerationStructureSize);
  stats_.tlas_bytes = sizes.accelerationStructureSize;
  AsBuffer tlas_scratch(context, "rq TLAS scratch", sizes.buildScratchSize + alignment,
                        VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
  build.dstAccelerationStructure = tlas_.handle();
  build.scratchData.deviceAddress = align_up(tlas_scratch.address(), alignment);
  const VkAccelerationStructureBuildRangeInfoKHR range{instance_count, 0, 0, 0};
  const VkAccelerationStructureBuildRangeInfoKHR* range_pointer = &range;
  auto tlas_start = Clock::now();
  context.submit_and_wait([&](VkCommandBuffer cmd) {
    after_builds(cmd, VK_PIPELINE_STAGE_ACCELERATION_STRUCTURE_BUILD_BIT_KHR,
                 VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR);
    api_.cmd_build(cmd, 1, &build, &range_pointer);
    after_builds(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT,
                 VK_ACCESS_ACCELERATION_STRUCTURE_READ_BIT_KHR);
  });
  stats_.tlas_ms = ms_since(tlas_start);
}


// ---- The model of lavapipe's builder -------------------------------------------

namespace {

struct Box {
  glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
  void grow(const Box& b) { lo = glm::min(lo, b.lo), hi = glm::max(hi, b.hi); }
  double area() const {
    glm::dvec3 d = glm::max(glm::dvec3(hi - lo), glm::dvec3(0));
    return 2 * (d.x * d.y + d.y * d.z + d.z * d.x);
  }
};

Box triangle_box(const TriangleData& t) {
  Box b;
  for (const vec4& v : {t.v0, t.v1, t.v2}) b.grow({glm::vec3(v), glm::vec3(v)});
  return b;
}

/// lvp_build_internal_node's recursion over leaves first..last: the node's
/// box; adds the areas of its inner nodes to `inner` and of its leaves to `leaves`.
Box median_split(std::span<const TriangleData> triangles, uint32_t first, uint32_t last,
                 double& inner, double& leaves) {
  const uint32_t split = (first + last) / 2;
  Box node;
  auto leaf = [&](uint32_t i) {
    Box b = triangle_box(triangles[i]);
    leaves += b.area();
    return b;
  };
  node.grow(first < split ? median_split(triangles, first, split, inner, leaves) : leaf(first));
  if (first < last)
    node.grow(split + 1 < last ? median_split(triangles, split + 1, last, inner, leaves)
                               : leaf(last));
  inner += node.area();
  return node;
}

/// Orders order[first..last] as lavapipe's recursion will split it.
void median_order(std::span<const glm::vec3> centroids, std::vector<uint32_t>& order,
                  uint32_t first, uint32_t last) {
  if (first >= last) return;
  Box bounds;
  for (uint32_t i = first; i <= last; ++i) bounds.grow({centroids[order[i]], centroids[order[i]]});
  const glm::vec3 extent = bounds.hi - bounds.lo;
  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : (extent.y >= extent.z ? 1 : 2);
  const uint32_t split = (first + last) / 2; // lvp_build_internal_node: [first, split], [split + 1, last]
  std::nth_element(order.begin() + first, order.begin() + split, order.begin() + last + 1,
                   [&](uint32_t a, uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
  median_order(centroids, order, first, split);
  median_order(centroids, order, split + 1, last);
}

} // namespace

std::vector<uint32_t> lavapipe_median_order(std::span<const TriangleData> triangles) {
  std::vector<glm::vec3> centroids(triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i)
    centroids[i] = (glm::vec3(triangles[i].v0) + glm::vec3(triangles[i].v1) +
                    glm::vec3(triangles[i].v2)) / 3.0f;
  std::vector<uint32_t> order(triangles.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = uint32_t(i);
  if (!order.empty()) median_order(centroids, order, 0, uint32_t(order.size() - 1));
  return order;
}

double lavapipe_median_split_sah_cost(std::span<const TriangleData> triangles) {
  if (triangles.empty()) return 0;
  double inner = 0, leaves = 0;
  Box root = median_split(triangles, 0, uint32_t(triangles.size() - 1), inner, leaves);
  double root_area = root.area();
  return root_area > 0 ? (inner + leaves) / root_area : double(triangles.size());
}

} // namespace vkray::bench
