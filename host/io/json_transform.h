// json_transform.h — the "transform" of a shape or node in JSON scenes.
#pragma once

#include <glm/glm.hpp>

#include "io/json_reader.h"

namespace vkray {

/// Reads a list of operations, applied to the object in the order written:
///   [{"scale": 2}, {"rotate": {"axis": [0, 1, 0], "degrees": 30}}, {"translate": [1, 0, 0]}]
/// Operations: translate [x, y, z]; scale s or [x, y, z] (nonzero); rotate
/// {axis, degrees} (right-handed); quaternion [x, y, z, w]; matrix (four rows
/// of four numbers, an affine matrix acting on column vectors). Returns
/// object-to-world; fails when the result is singular.
glm::mat4 read_transform(const JsonReader& reader);

} // namespace vkray
