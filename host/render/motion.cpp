// motion.cpp — see motion.h.
#include "render/motion.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/motion.h"
#include "core/transform.h"

namespace vkray {

namespace {

double max_abs_difference(const glm::dmat3& a, const glm::dmat3& b) {
  double d = 0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  return d;
}

/// The angle of the rotation taking unit quaternion a to b, from the chord
/// and the sum (better conditioned than acos of the dot product near 0).
double rotation_angle(glm::vec4 a, glm::vec4 b) {
  glm::dvec4 da(a), db(b);
  if (glm::dot(da, db) < 0) db = -db;
  return 4 * std::atan2(glm::length(da - db), glm::length(da + db));
}

glm::vec3 corner(const bvh::Bounds3& b, int i) {
  return {(i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z};
}

} // namespace

DecomposedTransform decompose_transform(const glm::mat4& m) {
  glm::dmat3 a(m);
  // polar decomposition: the Newton iteration converges quadratically to
  // the orthogonal factor Q of a = Q P (Higham 1986)
  glm::dmat3 q = a;
  for (int i = 0; i < 100; ++i) {
    glm::dmat3 next = 0.5 * (q + glm::inverse(glm::transpose(q)));
    double change = max_abs_difference(next, q);
    q = next;
    if (change < 1e-15) break;
  }
  if (glm::determinant(q) < 0) q = -q; // a mirror: R = -Q, S = -Q^T a
  glm::dmat3 s = glm::transpose(q) * a;
  s = 0.5 * (s + glm::transpose(s));
  glm::dquat rotation = glm::normalize(glm::quat_cast(q));
  DecomposedTransform d;
  d.translation = glm::vec3(m[3]);
  d.rotation = glm::vec4(float(rotation.x), float(rotation.y), float(rotation.z), float(rotation.w));
  d.stretch = glm::mat3(s);
  return d;
}

glm::mat4 compose_transform(const DecomposedTransform& d) {
  glm::quat q(d.rotation.w, d.rotation.x, d.rotation.y, d.rotation.z);
  glm::mat4 m(glm::mat3_cast(q) * d.stretch);
  m[3] = glm::vec4(d.translation, 1);
  return m;
}

MotionData make_motion(const glm::mat4& start, const glm::mat4& end) {
  DecomposedTransform d[2] = {decompose_transform(start), decompose_transform(end)};
  // q and -q are the same rotation: take the one on the shorter arc
  if (glm::dot(d[0].rotation, d[1].rotation) < 0) d[1].rotation = -d[1].rotation;
  MotionData m{};
  for (int k = 0; k < 2; ++k) {
    m.translation[k] = vec4(d[k].translation, 0);
    m.rotation[k] = d[k].rotation;
  }
  // S is symmetric: its columns are its rows
  for (int r = 0; r < 3; ++r) {
    m.stretch0[r] = vec4(d[0].stretch[r], 0);
    m.stretch1[r] = vec4(d[1].stretch[r], 0);
  }
  return m;
}

std::optional<MotionData> shape_motion(const Shape& shape) {
  if (!shape.transform_end && shape.velocity == glm::vec3(0)) return std::nullopt;
  glm::mat4 end = shape.transform_end.value_or(shape.transform);
  end = glm::translate(glm::mat4(1), shape.velocity) * end;
  return make_motion(shape.transform, end);
}

bvh::Bounds3 motion_bounds(const MotionData& motion, const bvh::Bounds3& object, float t0,
                           float t1, int steps) {
  t0 = std::clamp(t0, 0.0f, 1.0f);
  t1 = std::clamp(t1, 0.0f, 1.0f);
  if (t1 < t0) std::swap(t0, t1);
  if (t1 == t0) steps = 0;
  bvh::Bounds3 out;
  double pad = 0, radius = 0, reach = 0;
  glm::vec4 previous_rotation(0);
  glm::vec3 previous_translation(0), previous_stretched[8];
  for (int k = 0; k <= steps; ++k) {
    float t = steps == 0 ? t0 : t0 + (t1 - t0) * float(k) / float(steps);
    if (k == steps) t = t1;
    vec4 rows[3];
    cpu::motion_object_to_world(motion, t, rows[0], rows[1], rows[2]);
    glm::mat3 stretch = cpu::motion_stretch(motion, t);
    glm::vec4 rotation = cpu::motion_slerp(motion.rotation[0], motion.rotation[1], t);
    glm::vec3 translation(rows[0].w, rows[1].w, rows[2].w);
    double stretch_change = 0;
    for (int i = 0; i < 8; ++i) {
      glm::vec3 c = corner(object, i);
      out.grow(cpu::transform_point(rows[0], rows[1], rows[2], c));
      glm::vec3 stretched = stretch * c;
      radius = std::max(radius, double(glm::length(stretched)));
      if (k > 0)
        stretch_change = std::max(stretch_change,
                                  double(glm::length(stretched - previous_stretched[i])));
      previous_stretched[i] = stretched;
    }
    reach = std::max(reach, double(glm::length(translation)));
    if (k > 0) {
      // between two samples a point turns about one axis (slerp is a
      // geodesic) by the step's angle: it leaves the chord by at most
      // r (1 - cos(angle / 2)); a changing stretch moves it off the chord by
      // at most its own change; the translation's weight differs from the
      // rotation's by less than the same 1 - cos factor
      double half = 0.5 * rotation_angle(previous_rotation, rotation);
      double bulge = 1 - std::cos(half);
      double moved = glm::length(translation - previous_translation);
      pad = std::max(pad, (radius + moved) * bulge + stretch_change);
    }
    previous_rotation = rotation;
    previous_translation = translation;
  }
  // and the rounding of the transforms, here and in the kernels
  pad += 1e-5 * (radius + reach);
  out.min -= glm::vec3(float(pad));
  out.max += glm::vec3(float(pad));
  return out;
}

} // namespace vkray
