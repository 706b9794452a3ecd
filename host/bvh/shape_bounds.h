// shape_bounds.h — tight object-space bounds of every analytic shape
// (SHAPE_* in shaders/shared/scene_layout.h), for the BVH builder: the box of
// the shape in its own object space, before an instance transform places it.
// C++ only (bounds are built on the host).
#pragma once

#include <utility>

#include <glm/glm.hpp>

#include "shared/scene_layout.h"

namespace vkray::bvh {

/// (min, max) of the shape in object space, tight: every face of the box
/// touches the surface. Flat shapes (quad, disk) give a box of zero thickness
/// along their normal. Throws std::invalid_argument on an unknown type tag
/// and on a plane (SHAPE_PLANE), which no box holds.
///   sphere    centre -+ radius
///   box       min, max (componentwise, whichever order they were given in)
///   quad      the box of its four corners
///   disk      (-R, 0, -R) to (R, 0, R)
///   cylinder  (-R, 0, -R) to (R, height, R)
///   cone      (-M, 0, -M) to (M, height, M), M the larger end radius
///   torus     (-(R + r), -r, -(R + r)) to (R + r, r, R + r)
std::pair<glm::vec3, glm::vec3> shape_object_bounds(const ShapeData& shape);

} // namespace vkray::bvh
