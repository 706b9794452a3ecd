// shape_bounds.cpp — see shape_bounds.h; each case follows the canonical form
// in shaders/shared/scene_layout.h.
#include "bvh/shape_bounds.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace vkray::bvh {

std::pair<glm::vec3, glm::vec3> shape_object_bounds(const ShapeData& shape) {
  const glm::vec4& p0 = shape.p0;
  switch (shape.type) {
  case SHAPE_SPHERE: {
    glm::vec3 centre(p0);
    return {centre - glm::vec3(p0.w), centre + glm::vec3(p0.w)};
  }
  case SHAPE_BOX: {
    glm::vec3 a(p0), b(shape.p1);
    return {glm::min(a, b), glm::max(a, b)};
  }
  case SHAPE_QUAD: {
    glm::vec3 corner(p0), edge_u(shape.p1), edge_v(shape.p2);
    glm::vec3 lo = corner, hi = corner;
    for (glm::vec3 q : {corner + edge_u, corner + edge_v, corner + edge_u + edge_v}) {
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
    return {lo, hi};
  }
  case SHAPE_DISK: {
    float r = p0.x;
    return {{-r, 0, -r}, {r, 0, r}};
  }
  case SHAPE_CYLINDER: {
    float r = p0.x;
    return {{-r, 0, -r}, {r, p0.y, r}};
  }
  case SHAPE_CONE: {
    float r = std::max(p0.x, p0.z);
    return {{-r, 0, -r}, {r, p0.y, r}};
  }
  case SHAPE_TORUS: {
    float outer = p0.x + p0.y;
    return {{-outer, -p0.y, -outer}, {outer, p0.y, outer}};
  }
  case SHAPE_PLANE:
    throw std::invalid_argument("shape_object_bounds: a plane is unbounded (it is kept out of the TLAS)");
  default:
    throw std::invalid_argument("shape_object_bounds: unknown shape type tag " +
                                std::to_string(shape.type));
  }
}

} // namespace vkray::bvh
