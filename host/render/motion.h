// motion.h — moving shapes on the host: an affine transform decomposed into
// translation, rotation and stretch (M = T R S), a shape's two keyframes as
// the MotionData the kernels interpolate (shaders/lib/motion.glsl), and the
// world bounds an object box sweeps over a time interval (for the TLAS).
#pragma once

#include <optional>

#include <glm/glm.hpp>

#include "bvh/bounds.h"
#include "scene/scene.h"
#include "shared/scene_layout.h"

namespace vkray {

/// An affine transform as M = T R S.
struct DecomposedTransform {
  glm::vec3 translation{0};
  glm::vec4 rotation{0, 0, 0, 1}; ///< unit quaternion (x, y, z, w)
  glm::mat3 stretch{1};           ///< symmetric
};

/// Polar decomposition of M's linear part (Shoemake and Duff, "Matrix
/// Animation and Polar Decomposition", Graphics Interface 1992; pbrt-v3's
/// AnimatedTransform::Decompose): iterates M_{i+1} = (M_i + M_i^-T) / 2 to
/// the rotation R, then S = R^T M. A mirroring M (det < 0) gives R = -Q and
/// S = -Q^T M, so that R is still a rotation. Computed in double.
DecomposedTransform decompose_transform(const glm::mat4& m);

/// The composed transform T R S as a matrix.
glm::mat4 compose_transform(const DecomposedTransform& d);

/// The motion from object-to-world `start` (time 0) to `end` (time 1); the
/// end quaternion is negated if need be so that the rotation takes the
/// shorter arc.
MotionData make_motion(const glm::mat4& start, const glm::mat4& end);

/// A shape's motion, or nothing when it stands still: from `transform` to
/// `transform_end` (or `transform` itself when unset), moved on by
/// `velocity` (end = translate(velocity) * end).
std::optional<MotionData> shape_motion(const Shape& shape);

/// The world bounds of object box `object` over times [t0, t1] (clamped to
/// [0, 1]): the transform sampled at `steps` intervals, each sample's eight
/// corners, padded for what the rotation's arc, the stretch and the
/// translation may add between samples.
bvh::Bounds3 motion_bounds(const MotionData& motion, const bvh::Bounds3& object, float t0,
                           float t1, int steps = 64);

} // namespace vkray
