// motion.cpp — see motion.h; follows shaders/lib/motion.glsl step by step.
#include "core/motion.h"

#include <algorithm>
#include <cmath>

#include "core/fast_math.h"

namespace vkray::cpu {

glm::vec4 motion_slerp(glm::vec4 q0, glm::vec4 q1, float t) {
  float cos_theta = glm::dot(q0, q1);
  if (cos_theta > motion_nlerp_cos) return glm::normalize((1.0f - t) * q0 + t * q1);
  float theta = 2.0f * fast_atan(glm::length(q1 - q0) / glm::length(q1 + q0));
  float theta_t = theta * t;
  glm::vec4 q_perp = glm::normalize(q1 - q0 * cos_theta);
  return q0 * std::cos(theta_t) + q_perp * std::sin(theta_t);
}

glm::mat3 motion_rotation_matrix(glm::vec4 q) {
  float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return glm::mat3(glm::vec3(1.0f - 2.0f * (yy + zz), 2.0f * (xy + wz), 2.0f * (xz - wy)),
                   glm::vec3(2.0f * (xy - wz), 1.0f - 2.0f * (xx + zz), 2.0f * (yz + wx)),
                   glm::vec3(2.0f * (xz + wy), 2.0f * (yz - wx), 1.0f - 2.0f * (xx + yy)));
}

glm::mat3 motion_stretch(const MotionData& m, float t) {
  return glm::mat3(glm::vec3((1.0f - t) * m.stretch0[0] + t * m.stretch1[0]),
                   glm::vec3((1.0f - t) * m.stretch0[1] + t * m.stretch1[1]),
                   glm::vec3((1.0f - t) * m.stretch0[2] + t * m.stretch1[2]));
}

glm::mat3 motion_inverse(const glm::mat3& a) {
  glm::vec3 c0 = glm::cross(a[1], a[2]), c1 = glm::cross(a[2], a[0]), c2 = glm::cross(a[0], a[1]);
  float inv_det = 1.0f / glm::dot(a[0], c0);
  // the cross products are the inverse's rows; mat3() takes columns, hence the transpose
  return glm::transpose(glm::mat3(c0 * inv_det, c1 * inv_det, c2 * inv_det));
}

void motion_store_rows(const glm::mat3& a, glm::vec3 t, vec4& r0, vec4& r1, vec4& r2) {
  r0 = vec4(a[0].x, a[1].x, a[2].x, t.x);
  r1 = vec4(a[0].y, a[1].y, a[2].y, t.y);
  r2 = vec4(a[0].z, a[1].z, a[2].z, t.z);
}

void motion_object_to_world(const MotionData& m, float time, vec4& r0, vec4& r1, vec4& r2) {
  float t = std::clamp(time, 0.0f, 1.0f);
  glm::vec3 translation = glm::vec3((1.0f - t) * m.translation[0] + t * m.translation[1]);
  glm::mat3 r = motion_rotation_matrix(motion_slerp(m.rotation[0], m.rotation[1], t));
  motion_store_rows(r * motion_stretch(m, t), translation, r0, r1, r2);
}

void motion_world_to_object(const MotionData& m, float time, vec4& r0, vec4& r1, vec4& r2) {
  float t = std::clamp(time, 0.0f, 1.0f);
  glm::vec3 translation = glm::vec3((1.0f - t) * m.translation[0] + t * m.translation[1]);
  glm::mat3 r = motion_rotation_matrix(motion_slerp(m.rotation[0], m.rotation[1], t));
  glm::mat3 a = motion_inverse(motion_stretch(m, t)) * glm::transpose(r);
  motion_store_rows(a, -(a * translation), r0, r1, r2);
}

} // namespace vkray::cpu
