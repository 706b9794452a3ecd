// shader_object_ext.h — the declarations of VK_EXT_shader_object (Vulkan
// 1.3.246) that Debian 12's Vulkan headers (1.3.239) lack, as the Vulkan
// specification defines them; with newer headers, theirs are used.
//
// vkray uses the extension for one thing: a shader's binary
// (vkGetShaderBinaryDataEXT), kept in its kernel cache (gpu/kernel_cache.h)
// and handed back to vkCreateShadersEXT on the next run. On lavapipe that
// binary is the kernel's NIR after lowering, so a warm start skips
// spirv_to_nir and its optimisation loops.
#pragma once

#include <vulkan/vulkan.h>

#ifndef VK_EXT_shader_object
#define VK_EXT_shader_object 1
VK_DEFINE_NON_DISPATCHABLE_HANDLE(VkShaderEXT)
#define VK_EXT_SHADER_OBJECT_EXTENSION_NAME "VK_EXT_shader_object"

typedef enum VkShaderCodeTypeEXT {
  VK_SHADER_CODE_TYPE_BINARY_EXT = 0,
  VK_SHADER_CODE_TYPE_SPIRV_EXT = 1,
  VK_SHADER_CODE_TYPE_MAX_ENUM_EXT = 0x7FFFFFFF
} VkShaderCodeTypeEXT;
typedef VkFlags VkShaderCreateFlagsEXT;

// extension number 483: enum values 1000482000 + n
#define VKRAY_SHADER_OBJECT_ENUM(n) (1000482000 + (n))
static const VkStructureType VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_OBJECT_FEATURES_EXT =
    VkStructureType(VKRAY_SHADER_OBJECT_ENUM(0));
static const VkStructureType VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_SHADER_OBJECT_PROPERTIES_EXT =
    VkStructureType(VKRAY_SHADER_OBJECT_ENUM(1));
static const VkStructureType VK_STRUCTURE_TYPE_SHADER_CREATE_INFO_EXT =
    VkStructureType(VKRAY_SHADER_OBJECT_ENUM(2));
static const VkResult VK_ERROR_INCOMPATIBLE_SHADER_BINARY_EXT =
    VkResult(VKRAY_SHADER_OBJECT_ENUM(0));
#undef VKRAY_SHADER_OBJECT_ENUM

typedef struct VkPhysicalDeviceShaderObjectFeaturesEXT {
  VkStructureType sType;
  void* pNext;
  VkBool32 shaderObject;
} VkPhysicalDeviceShaderObjectFeaturesEXT;

typedef struct VkPhysicalDeviceShaderObjectPropertiesEXT {
  VkStructureType sType;
  void* pNext;
  uint8_t shaderBinaryUUID[VK_UUID_SIZE];
  uint32_t shaderBinaryVersion;
} VkPhysicalDeviceShaderObjectPropertiesEXT;

typedef struct VkShaderCreateInfoEXT {
  VkStructureType sType;
  const void* pNext;
  VkShaderCreateFlagsEXT flags;
  VkShaderStageFlagBits stage;
  VkShaderStageFlags nextStage;
  VkShaderCodeTypeEXT codeType;
  size_t codeSize;
  const void* pCode;
  const char* pName;
  uint32_t setLayoutCount;
  const VkDescriptorSetLayout* pSetLayouts;
  uint32_t pushConstantRangeCount;
  const VkPushConstantRange* pPushConstantRanges;
  const VkSpecializationInfo* pSpecializationInfo;
} VkShaderCreateInfoEXT;

typedef VkResult(VKAPI_PTR* PFN_vkCreateShadersEXT)(VkDevice device, uint32_t createInfoCount,
                                                    const VkShaderCreateInfoEXT* pCreateInfos,
                                                    const VkAllocationCallbacks* pAllocator,
                                                    VkShaderEXT* pShaders);
typedef void(VKAPI_PTR* PFN_vkDestroyShaderEXT)(VkDevice device, VkShaderEXT shader,
                                                const VkAllocationCallbacks* pAllocator);
typedef VkResult(VKAPI_PTR* PFN_vkGetShaderBinaryDataEXT)(VkDevice device, VkShaderEXT shader,
                                                          size_t* pDataSize, void* pData);
typedef void(VKAPI_PTR* PFN_vkCmdBindShadersEXT)(VkCommandBuffer commandBuffer,
                                                 uint32_t stageCount,
                                                 const VkShaderStageFlagBits* pStages,
                                                 const VkShaderEXT* pShaders);
#endif
