// motion.h — C++ twin of shaders/lib/motion.glsl: a moving instance's
// transform at a ray's time, from its MotionData (scene_layout.h):
// translation lerped, rotation slerped (Shoemake 1985), stretch lerped, as
// the 3x4 rows that InstanceData stores. Same names and order of operations
// as the GLSL; tests/gpu/motion_test.cpp compares the two.
// It lives in core/ rather than cpu/ because the host build (render/'s
// compile_scene and environment tables) needs it as well as the CPU
// reference, and imports run only downward (scripts/check_includes.py);
// it keeps the cpu:: namespace of the twins.
#pragma once

#include <glm/glm.hpp>

#include "shared/scene_layout.h"

namespace vkray::cpu {

/// Above this cosine between the two quaternions slerp falls back to the
/// normalised lerp.
inline constexpr float motion_nlerp_cos = 0.9995f;

/// Spherical linear interpolation of unit quaternions (x, y, z, w)
/// (Shoemake, "Animating Rotation with Quaternion Curves", SIGGRAPH 1985;
/// pbrt-v3's Slerp): q0 turned towards q1 by t of the angle between them,
/// 2 fast_atan(|q1 - q0| / |q1 + q0|) (host/core/fast_math.h).
glm::vec4 motion_slerp(glm::vec4 q0, glm::vec4 q1, float t);
/// The rotation matrix of unit quaternion q = (x, y, z, w).
glm::mat3 motion_rotation_matrix(glm::vec4 q);
/// The stretch S lerped to t.
glm::mat3 motion_stretch(const MotionData& m, float t);
/// The inverse of a 3x3 matrix by its cofactors.
glm::mat3 motion_inverse(const glm::mat3& a);
/// 3x4 rows of linear part `a` and translation `t`.
void motion_store_rows(const glm::mat3& a, glm::vec3 t, vec4& r0, vec4& r1, vec4& r2);
/// Object to world at `time` (clamped to [0, 1]): M = T R S.
void motion_object_to_world(const MotionData& m, float time, vec4& r0, vec4& r1, vec4& r2);
/// World to object at `time` (clamped to [0, 1]): S^-1 R^T (p - T).
void motion_world_to_object(const MotionData& m, float time, vec4& r0, vec4& r1, vec4& r2);

} // namespace vkray::cpu
