// motion.glsl — a moving instance's transform at a ray's time: translation
// lerped, rotation slerped, stretch lerped (MotionData, scene_layout.h),
// rebuilt as the 3x4 rows that InstanceData stores. The host decomposes the
// two keyframes (host/render/motion.cpp). C++ twin: host/core/motion.cpp.
#ifndef VKRAY_LIB_MOTION_GLSL
#define VKRAY_LIB_MOTION_GLSL

#include "lib/fast_math.glsl"
#include "shared/scene_layout.h"

/// Above this cosine between the two quaternions slerp divides by almost
/// zero; the normalised lerp is as exact there.
const float MOTION_NLERP_COS = 0.9995;

/// Spherical linear interpolation of unit quaternions (Shoemake, "Animating
/// Rotation with Quaternion Curves", SIGGRAPH 1985; in the form of pbrt-v3's
/// Slerp): q0 turned towards q1 by t of the angle between them. The host
/// makes dot(q0, q1) >= 0, so this is the shorter arc. The angle is
/// 2 atan(|q1 - q0| / |q1 + q0|), exact where acos(dot) loses digits, by the
/// polynomial fast_atan (lavapipe's atan is good to only about 1e-4).
vec4 motion_slerp(vec4 q0, vec4 q1, float t) {
  float cos_theta = dot(q0, q1);
  if (cos_theta > MOTION_NLERP_COS) return normalize((1.0 - t) * q0 + t * q1);
  float theta = 2.0 * fast_atan(length(q1 - q0) / length(q1 + q0));
  float theta_t = theta * t;
  vec4 q_perp = normalize(q1 - q0 * cos_theta);
  return q0 * cos(theta_t) + q_perp * sin(theta_t);
}

/// The rotation matrix of unit quaternion q = (x, y, z, w), by columns.
mat3 motion_rotation_matrix(vec4 q) {
  float xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  float xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  float wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  return mat3(vec3(1.0 - 2.0 * (yy + zz), 2.0 * (xy + wz), 2.0 * (xz - wy)),
              vec3(2.0 * (xy - wz), 1.0 - 2.0 * (xx + zz), 2.0 * (yz + wx)),
              vec3(2.0 * (xz + wy), 2.0 * (yz - wx), 1.0 - 2.0 * (xx + yy)));
}

/// The stretch S lerped to t, by columns (S is symmetric: rows = columns).
mat3 motion_stretch(MotionData m, float t) {
  return mat3((1.0 - t) * m.stretch0[0].xyz + t * m.stretch1[0].xyz,
              (1.0 - t) * m.stretch0[1].xyz + t * m.stretch1[1].xyz,
              (1.0 - t) * m.stretch0[2].xyz + t * m.stretch1[2].xyz);
}

/// The inverse of a 3x3 matrix by its cofactors, written out so that the
/// C++ twin rounds the same way.
mat3 motion_inverse(mat3 a) {
  vec3 c0 = cross(a[1], a[2]), c1 = cross(a[2], a[0]), c2 = cross(a[0], a[1]);
  float inv_det = 1.0 / dot(a[0], c0);
  // the cross products are the inverse's rows; mat3() takes columns, hence the transpose
  return transpose(mat3(c0 * inv_det, c1 * inv_det, c2 * inv_det));
}

/// 3x4 rows of linear part `a` (by columns) and translation `t`.
void motion_store_rows(mat3 a, vec3 t, out vec4 r0, out vec4 r1, out vec4 r2) {
  r0 = vec4(a[0].x, a[1].x, a[2].x, t.x);
  r1 = vec4(a[0].y, a[1].y, a[2].y, t.y);
  r2 = vec4(a[0].z, a[1].z, a[2].z, t.z);
}

/// Object to world at `time` (clamped to [0, 1]): M = T R S.
void motion_object_to_world(MotionData m, float time, out vec4 r0, out vec4 r1, out vec4 r2) {
  float t = clamp(time, 0.0, 1.0);
  vec3 translation = (1.0 - t) * m.translation[0].xyz + t * m.translation[1].xyz;
  mat3 r = motion_rotation_matrix(motion_slerp(m.rotation[0], m.rotation[1], t));
  motion_store_rows(r * motion_stretch(m, t), translation, r0, r1, r2);
}

/// World to object at `time` (clamped to [0, 1]): M^-1 p = S^-1 R^T (p - T).
void motion_world_to_object(MotionData m, float time, out vec4 r0, out vec4 r1, out vec4 r2) {
  float t = clamp(time, 0.0, 1.0);
  vec3 translation = (1.0 - t) * m.translation[0].xyz + t * m.translation[1].xyz;
  mat3 r = motion_rotation_matrix(motion_slerp(m.rotation[0], m.rotation[1], t));
  mat3 a = motion_inverse(motion_stretch(m, t)) * transpose(r);
  motion_store_rows(a, -(a * translation), r0, r1, r2);
}

#endif
