// context.cpp — instance (+ validation), device selection, device, queue, submit.
#include "gpu/context.h"

#include <algorithm>
#include <atomic>
#include <cstdio>

#include "core/error.h"
#include "gpu/vk_check.h"

namespace vkray::gpu {

// ---- Validation messages ---------------------------------------------------------

namespace {

constexpr const char* validation_layer = "VK_LAYER_KHRONOS_validation";

/// Messages of all Contexts, for total_validation_message_count().
std::atomic<uint32_t> process_message_count{0};

const char* severity_name(VkDebugUtilsMessageSeverityFlagBitsEXT severity) {
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) return "error";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) return "warning";
  if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT) return "info";
  return "verbose";
}

/// Prints each message to stderr and counts it in `*user`, a
/// std::atomic<uint32_t>. Any thread may call it.
VKAPI_ATTR VkBool32 VKAPI_CALL on_validation_message(
    VkDebugUtilsMessageSeverityFlagBitsEXT severity, VkDebugUtilsMessageTypeFlagsEXT /*types*/,
    const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* count = static_cast<std::atomic<uint32_t>*>(user);
  const uint32_t n = count->fetch_add(1) + 1;
  process_message_count.fetch_add(1);
  std::fprintf(stderr, "vkray: Vulkan validation %s #%u [%s]: %s\n", severity_name(severity), n,
               data->pMessageIdName != nullptr ? data->pMessageIdName : "", data->pMessage);
  std::fflush(stderr);
  return VK_FALSE; // never abort the call
}

std::vector<VkLayerProperties> instance_layers() {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, nullptr));
  std::vector<VkLayerProperties> layers(count);
  VK_CHECK(vkEnumerateInstanceLayerProperties(&count, layers.data()));
  layers.resize(count);
  return layers;
}

/// Instance extensions of the loader and drivers, or of one layer.
std::vector<VkExtensionProperties> instance_extensions(const char* layer) {
  uint32_t count = 0;
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, nullptr));
  std::vector<VkExtensionProperties> extensions(count);
  VK_CHECK(vkEnumerateInstanceExtensionProperties(layer, &count, extensions.data()));
  extensions.resize(count);
  return extensions;
}

bool contains_extension(const std::vector<VkExtensionProperties>& list, const char* name) {
  return std::any_of(list.begin(), list.end(), [&](const VkExtensionProperties& e) {
    return std::string_view(e.extensionName) == name;
  });
}

VkDebugUtilsMessengerCreateInfoEXT messenger_info(std::atomic<uint32_t>* message_count) {
  VkDebugUtilsMessengerCreateInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                         VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = &on_validation_message;
  info.pUserData = message_count;
  return info;
}

/// Creates an instance; given `message_count`, with validation and its callback
/// (also chained into VkInstanceCreateInfo, to cover vkCreate/DestroyInstance).
Handle<VkInstance> make_instance(std::atomic<uint32_t>* message_count,
                                 const std::vector<std::string>& extra_extensions = {}) {
  const std::vector<VkExtensionProperties> available = instance_extensions(nullptr);
  std::vector<const char*> extensions;
  for (const std::string& name : extra_extensions) {
    if (!contains_extension(available, name.c_str()))
      throw RuntimeError("the Vulkan instance extension " + name + " is not available");
    extensions.push_back(name.c_str());
  }
  std::vector<const char*> layers;
  VkInstanceCreateFlags flags = 0;

  // MoltenVK and other non-conformant drivers are listed only on request.
  if (contains_extension(available, VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME)) {
    extensions.push_back(VK_KHR_PORTABILITY_ENUMERATION_EXTENSION_NAME);
    flags |= VK_INSTANCE_CREATE_ENUMERATE_PORTABILITY_BIT_KHR;
  }

  VkDebugUtilsMessengerCreateInfoEXT messenger = messenger_info(message_count);
  const VkValidationFeatureEnableEXT enables[] = {
      VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  const void* next = nullptr;
  if (message_count != nullptr) {
    const std::vector<VkLayerProperties> installed = instance_layers();
    if (std::none_of(installed.begin(), installed.end(), [](const VkLayerProperties& l) {
          return std::string_view(l.layerName) == validation_layer;
        }))
      throw RuntimeError(
          std::string("validation was requested but the Vulkan layer ") + validation_layer +
          " is not installed: install vulkan-validationlayers (Debian/Ubuntu) or the Vulkan SDK");
    layers.push_back(validation_layer);
    const std::vector<VkExtensionProperties> layer_extensions =
        instance_extensions(validation_layer);
    if (!contains_extension(available, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) &&
        !contains_extension(layer_extensions, VK_EXT_DEBUG_UTILS_EXTENSION_NAME))
      throw RuntimeError("validation was requested but VK_EXT_debug_utils is not available");
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    next = &messenger;
    if (contains_extension(layer_extensions, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME)) {
      extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
      features.enabledValidationFeatureCount = static_cast<uint32_t>(std::size(enables));
      features.pEnabledValidationFeatures = enables;
      features.pNext = &messenger;
      next = &features;
    }
  }

  uint32_t loader_version = VK_API_VERSION_1_0;
  VK_CHECK(vkEnumerateInstanceVersion(&loader_version));
  if (loader_version < min_device_api_version)
    throw RuntimeError("the Vulkan loader supports only Vulkan " +
                       api_version_string(loader_version) + "; vkray needs " +
                       api_version_string(min_device_api_version) + " (update libvulkan1)");

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "vkray";
  app.pEngineName = "vkray";
  app.apiVersion = std::min<uint32_t>(loader_version, VK_API_VERSION_1_3);

  VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, next};
  info.flags = flags;
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkInstance instance = VK_NULL_HANDLE;
  VK_CHECK(vkCreateInstance(&info, nullptr, &instance));
  return Handle<VkInstance>(instance);
}

} // namespace

// ---- Construction ---------------------------------------------------------------

Context::Context(const ContextOptions& options) : force_staging_(options.force_staging) {
  create_instance(options);
  choose_device(options);
  create_device(options.device_extensions, options.ray_query);
}

Context::~Context() = default; // Handles free in reverse order of declaration

std::vector<DeviceReport> Context::list_devices() {
  const Handle<VkInstance> instance = make_instance(nullptr);
  return select_device(instance.get(), "auto").reports;
}

void Context::create_instance(const ContextOptions& options) {
  validating_ = options.validate;
  instance_ = make_instance(validating_ ? &message_count_ : nullptr, options.instance_extensions);
  if (!validating_) return;

  const VkDebugUtilsMessengerCreateInfoEXT info = messenger_info(&message_count_);
  const auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
      vkGetInstanceProcAddr(instance_.get(), "vkCreateDebugUtilsMessengerEXT"));
  set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(instance_.get(), "vkSetDebugUtilsObjectNameEXT"));
  if (create == nullptr)
    throw RuntimeError(
        "vkCreateDebugUtilsMessengerEXT is missing although VK_EXT_debug_utils is on");
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VK_CHECK(create(instance_.get(), &info, nullptr, &messenger));
  messenger_ = Handle<VkDebugUtilsMessengerEXT>(instance_.get(), messenger);
}

void Context::choose_device(const ContextOptions& options) {
  DeviceSelection selection = select_device(instance_.get(), options.device);
  reports_ = selection.reports;
  if (options.verbose)
    for (const DeviceReport& report : reports_)
      std::fprintf(stderr, "vkray: Vulkan device [%u] %s: %s\n", report.index,
                   report.describe().c_str(), report.reason.c_str());
  if (!selection.chosen) throw RuntimeError(no_device_message(selection, options.device));

  physical_device_ = selection.devices[*selection.chosen];
  queue_family_ = reports_[*selection.chosen].queue_family;
  vkGetPhysicalDeviceProperties(physical_device_, &properties_);
  vkGetPhysicalDeviceMemoryProperties(physical_device_, &memory_properties_);

  VkPhysicalDeviceSubgroupProperties subgroup{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SUBGROUP_PROPERTIES};
  VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                          &subgroup};
  vkGetPhysicalDeviceProperties2(physical_device_, &properties2);
  subgroup_size_ = subgroup.subgroupSize;

  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical_device_, &family_count, families.data());
  timestamp_valid_bits_ = families[queue_family_].timestampValidBits;
}

void Context::create_device(const std::vector<std::string>& extra_extensions, bool ray_query) {
  // Optional features: query what the device has, enable the ones vkray may use.
  uint32_t extension_count = 0;
  VK_CHECK(
      vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &extension_count, nullptr));
  std::vector<VkExtensionProperties> available(extension_count);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical_device_, nullptr, &extension_count,
                                                available.data()));
  available.resize(extension_count);
  const bool has_clock = contains_extension(available, VK_KHR_SHADER_CLOCK_EXTENSION_NAME);
  const bool has_shader_object =
      !validating_ && contains_extension(available, VK_EXT_SHADER_OBJECT_EXTENSION_NAME);

  VkPhysicalDeviceShaderObjectFeaturesEXT shader_object{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_OBJECT_FEATURES_EXT};
  VkPhysicalDeviceShaderClockFeaturesKHR clock{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_CLOCK_FEATURES_KHR,
      has_shader_object ? &shader_object : nullptr};
  void* query_chain = has_clock ? static_cast<void*>(&clock)
                                : (has_shader_object ? &shader_object : nullptr);
  // ray queries only on request (ContextOptions::ray_query)
  const bool has_ray_query =
      ray_query && contains_extension(available, VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME) &&
      contains_extension(available, VK_KHR_RAY_QUERY_EXTENSION_NAME) &&
      contains_extension(available, VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME);
  VkPhysicalDeviceRayQueryFeaturesKHR ray_query_features{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR, query_chain};
  VkPhysicalDeviceAccelerationStructureFeaturesKHR accel_features{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR, &ray_query_features};
  if (has_ray_query) query_chain = &accel_features;
  VkPhysicalDeviceVulkan12Features vk12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                        query_chain};
  VkPhysicalDeviceFeatures2 supported{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &vk12};
  vkGetPhysicalDeviceFeatures2(physical_device_, &supported);

  features_.shader_int64 = supported.features.shaderInt64 == VK_TRUE;
  features_.shader_float64 = supported.features.shaderFloat64 == VK_TRUE;
  features_.shader_int16 = supported.features.shaderInt16 == VK_TRUE;
  features_.scalar_block_layout = vk12.scalarBlockLayout == VK_TRUE;
  features_.buffer_device_address = vk12.bufferDeviceAddress == VK_TRUE;
  features_.shader_clock =
      has_clock && clock.shaderSubgroupClock == VK_TRUE && clock.shaderDeviceClock == VK_TRUE;
  features_.shader_object = has_shader_object && shader_object.shaderObject == VK_TRUE;
  features_.ray_query = has_ray_query && accel_features.accelerationStructure == VK_TRUE &&
                        ray_query_features.rayQuery == VK_TRUE &&
                        features_.buffer_device_address;

  VkPhysicalDeviceShaderObjectFeaturesEXT enable_shader_object{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_OBJECT_FEATURES_EXT};
  enable_shader_object.shaderObject = VK_TRUE;
  VkPhysicalDeviceShaderClockFeaturesKHR enable_clock{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_CLOCK_FEATURES_KHR};
  enable_clock.shaderSubgroupClock = VK_TRUE;
  enable_clock.shaderDeviceClock = VK_TRUE;
  void* enable_chain = features_.shader_object ? &enable_shader_object : nullptr;
  if (features_.shader_clock) {
    enable_clock.pNext = enable_chain;
    enable_chain = &enable_clock;
  }
  VkPhysicalDeviceRayQueryFeaturesKHR enable_ray_query{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_RAY_QUERY_FEATURES_KHR, enable_chain};
  enable_ray_query.rayQuery = VK_TRUE;
  VkPhysicalDeviceAccelerationStructureFeaturesKHR enable_accel{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_ACCELERATION_STRUCTURE_FEATURES_KHR, &enable_ray_query};
  enable_accel.accelerationStructure = VK_TRUE;
  if (features_.ray_query) enable_chain = &enable_accel;
  VkPhysicalDeviceVulkan12Features enable12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                            enable_chain};
  enable12.scalarBlockLayout = features_.scalar_block_layout ? VK_TRUE : VK_FALSE;
  enable12.bufferDeviceAddress = features_.buffer_device_address ? VK_TRUE : VK_FALSE;
  VkPhysicalDeviceFeatures2 enable{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &enable12};
  enable.features.shaderInt64 = supported.features.shaderInt64;
  enable.features.shaderFloat64 = supported.features.shaderFloat64;
  enable.features.shaderInt16 = supported.features.shaderInt16;

  std::vector<const char*> extensions;
  if (features_.shader_clock) extensions.push_back(VK_KHR_SHADER_CLOCK_EXTENSION_NAME);
  if (features_.shader_object) extensions.push_back(VK_EXT_SHADER_OBJECT_EXTENSION_NAME);
  if (features_.ray_query)
    for (const char* name : {VK_KHR_ACCELERATION_STRUCTURE_EXTENSION_NAME,
                             VK_KHR_RAY_QUERY_EXTENSION_NAME,
                             VK_KHR_DEFERRED_HOST_OPERATIONS_EXTENSION_NAME})
      extensions.push_back(name);
  // The spec requires enabling VK_KHR_portability_subset wherever it is offered.
  if (contains_extension(available, "VK_KHR_portability_subset"))
    extensions.push_back("VK_KHR_portability_subset");
  for (const std::string& name : extra_extensions) {
    if (!contains_extension(available, name.c_str()))
      throw RuntimeError("the Vulkan device " + device_name() + " lacks the extension " + name);
    extensions.push_back(name.c_str());
  }

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = queue_family_;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, &enable};
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue_info;
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();
  VkDevice device = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDevice(physical_device_, &info, nullptr, &device));
  device_ = Handle<VkDevice>(device);
  vkGetDeviceQueue(device, queue_family_, 0, &queue_);
  if (features_.shader_object) load_shader_object_api();

  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pool_info.queueFamilyIndex = queue_family_;
  VkCommandPool pool = VK_NULL_HANDLE;
  VK_CHECK(vkCreateCommandPool(device, &pool_info, nullptr, &pool));
  command_pool_ = Handle<VkCommandPool>(device, pool);

  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFence(device, &fence_info, nullptr, &fence));
  fence_ = Handle<VkFence>(device, fence);
}

void Context::load_shader_object_api() {
  VkPhysicalDeviceShaderObjectPropertiesEXT properties{
      VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_OBJECT_PROPERTIES_EXT};
  VkPhysicalDeviceProperties2 properties2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2,
                                          &properties};
  vkGetPhysicalDeviceProperties2(physical_device_, &properties2);
  ShaderObjectApi& api = shader_object_api_;
  std::copy(std::begin(properties.shaderBinaryUUID), std::end(properties.shaderBinaryUUID),
            api.binary_uuid);
  api.binary_version = properties.shaderBinaryVersion;
  const VkDevice device = device_.get();
  api.create_shaders =
      reinterpret_cast<PFN_vkCreateShadersEXT>(vkGetDeviceProcAddr(device, "vkCreateShadersEXT"));
  api.get_binary = reinterpret_cast<PFN_vkGetShaderBinaryDataEXT>(
      vkGetDeviceProcAddr(device, "vkGetShaderBinaryDataEXT"));
  api.bind_shaders =
      reinterpret_cast<PFN_vkCmdBindShadersEXT>(vkGetDeviceProcAddr(device, "vkCmdBindShadersEXT"));
  if (!api.create_shaders || !api.get_binary || !api.bind_shaders) {
    features_.shader_object = false; // a loader or layer that hides them: use pipelines
    api = {};
  }
}

// ---- Queries ------------------------------------------------------------------------

std::string Context::device_name() const { return properties_.deviceName; }

std::string Context::describe() const {
  for (const DeviceReport& report : reports_)
    if (report.chosen) return report.describe();
  return device_name();
}

uint32_t Context::validation_message_count() const { return message_count_.load(); }

uint32_t Context::total_validation_message_count() { return process_message_count.load(); }

void Context::set_debug_name(VkObjectType type, uint64_t handle, const std::string& name) const {
  if (set_object_name_ == nullptr || handle == 0) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  VK_CHECK(set_object_name_(device_.get(), &info));
}

uint32_t Context::choose_memory_type(uint32_t type_bits, VkMemoryPropertyFlags required,
                                     VkMemoryPropertyFlags preferred) const {
  // The spec orders types so that the first match has the fewest extra flags.
  for (const VkMemoryPropertyFlags flags : {required | preferred, required})
    for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i)
      if ((type_bits & (1u << i)) != 0 &&
          (memory_properties_.memoryTypes[i].propertyFlags & flags) == flags)
        return i;
  char text[96];
  std::snprintf(text, sizeof text,
                "no Vulkan memory type with property flags 0x%x among memoryTypeBits 0x%x on ",
                required, type_bits);
  throw RuntimeError(text + device_name());
}

// ---- Work -----------------------------------------------------------------------------

void Context::submit_and_wait(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = command_pool_.get();
  allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer raw = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateCommandBuffers(device_.get(), &allocate, &raw));
  const Handle<VkCommandBuffer> cmd({device_.get(), command_pool_.get()}, raw);

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(raw, &begin));
  record(raw);
  // A fence wait alone does not make device writes visible to the host.
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_MEMORY_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(raw, VK_PIPELINE_STAGE_ALL_COMMANDS_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1,
                       &to_host, 0, nullptr, 0, nullptr);
  VK_CHECK(vkEndCommandBuffer(raw));

  const VkFence fence = fence_.get();
  VK_CHECK(vkResetFences(device_.get(), 1, &fence));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &raw;
  VK_CHECK(vkQueueSubmit(queue_, 1, &submit, fence));
  VK_CHECK(vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX));
}

} // namespace vkray::gpu
