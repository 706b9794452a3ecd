// glsl_cpp.h — lets one header be read as GLSL and as C++.
//
// Headers in shaders/shared/ are included by the GLSL kernels and by the C++
// host. Under C++ the GLSL vector types map to GLM, and every declaration
// lands in namespace vkray; under GLSL these macros vanish.
#ifndef VKRAY_SHARED_GLSL_CPP_H
#define VKRAY_SHARED_GLSL_CPP_H

#ifdef __cplusplus
#include <cstddef> // offsetof in the layout static_asserts
#include <cstdint>
#include <glm/glm.hpp>
#define VKRAY_BEGIN_NAMESPACE namespace vkray {
#define VKRAY_END_NAMESPACE }
#define VKRAY_CONST inline constexpr
VKRAY_BEGIN_NAMESPACE
using uint = std::uint32_t;
using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using uvec2 = glm::uvec2;
using uvec3 = glm::uvec3;
using uvec4 = glm::uvec4;
using ivec4 = glm::ivec4;
VKRAY_END_NAMESPACE
#else
#define VKRAY_BEGIN_NAMESPACE
#define VKRAY_END_NAMESPACE
#define VKRAY_CONST const
#endif

#endif
