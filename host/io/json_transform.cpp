// json_transform.cpp — see json_transform.h.
#include "io/json_transform.h"

#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace vkray {

namespace {

glm::mat4 read_operation(const JsonReader& op) {
  op.expect_object();
  op.expect_keys({"translate", "scale", "rotate", "quaternion", "matrix"});
  if (op.json().size() != 1)
    op.fail("an operation has exactly one key: translate, scale, rotate, quaternion or matrix");
  if (auto t = op.optional("translate")) return glm::translate(glm::mat4(1), t->as_vec3());
  if (auto s = op.optional("scale")) {
    glm::vec3 factors = s->json().is_number() ? glm::vec3(s->as_float()) : s->as_vec3();
    for (int i = 0; i < 3; ++i)
      if (factors[i] == 0) s->fail("scale factors must be nonzero (the object would be flat)");
    return glm::scale(glm::mat4(1), factors);
  }
  if (auto r = op.optional("rotate")) {
    r->expect_object();
    r->expect_keys({"axis", "degrees"});
    JsonReader axis_reader = r->required("axis");
    glm::vec3 axis = axis_reader.as_vec3();
    if (!(glm::length(axis) > 0)) axis_reader.fail("must be nonzero");
    float degrees = r->required("degrees").as_float();
    return glm::rotate(glm::mat4(1), glm::radians(degrees), glm::normalize(axis));
  }
  if (auto q = op.optional("quaternion")) {
    q->expect_array_of(4, "numbers [x, y, z, w]");
    glm::quat quat(q->element(3).as_float(), q->element(0).as_float(), q->element(1).as_float(),
                   q->element(2).as_float());
    if (!(glm::length(quat) > 0)) q->fail("must be nonzero");
    return glm::mat4_cast(glm::normalize(quat));
  }
  JsonReader m = op.required("matrix");
  m.expect_array_of(4, "rows");
  glm::mat4 matrix(1);
  for (int r = 0; r < 4; ++r) {
    JsonReader row = m.element(r);
    row.expect_array_of(4, "numbers");
    for (int c = 0; c < 4; ++c) matrix[c][r] = row.element(c).as_float();
  }
  if (matrix[0][3] != 0 || matrix[1][3] != 0 || matrix[2][3] != 0 || matrix[3][3] != 1)
    m.element(3).fail("the last row of an affine matrix is [0, 0, 0, 1]");
  return matrix;
}

} // namespace

glm::mat4 read_transform(const JsonReader& reader) {
  reader.expect_array();
  glm::mat4 transform(1);
  for (std::size_t i = 0; i < reader.size(); ++i)
    transform = read_operation(reader.element(i)) * transform;
  // singular relative to its scale: the volume of the unit cube's image
  // against the product of its edge lengths
  float det = glm::determinant(glm::mat3(transform));
  float edges = glm::length(glm::vec3(transform[0])) * glm::length(glm::vec3(transform[1])) *
                glm::length(glm::vec3(transform[2]));
  if (!(std::abs(det) > 1e-6f * edges) || !std::isfinite(det))
    reader.fail("the transform is singular (determinant " + format_number(det) + ")");
  return transform;
}

} // namespace vkray
