// lua_nodes.cpp — see lua_nodes.h.
#include "io/lua_nodes.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace vkray {

namespace {

class Flattener {
public:
  Flattener(const LuaNodes& graph, int32_t default_material, Scene& scene, std::size_t max_shapes)
      : graph_(graph), default_material_(default_material), scene_(scene),
        max_shapes_(scene.shapes.size() + max_shapes) {}

  void visit(int32_t index, const glm::mat4& parent) {
    const LuaNode& node = graph_.nodes[size_t(index)];
    glm::mat4 world = parent * node.matrix;
    add_geometry(node, world);
    glm::mat4 below = world * node.joint;
    for (int32_t child : node.children) visit(child, below);
  }

private:
  void add_geometry(const LuaNode& node, const glm::mat4& world) {
    Shape shape;
    shape.transform = world;
    shape.material = node.material != invalid_id ? node.material : default_material_;
    switch (node.kind) {
    case LuaNodeKind::transform:
    case LuaNodeKind::joint:
      return;
    case LuaNodeKind::sphere: // the unit sphere at the origin
      shape.type = ShapeType::sphere;
      shape.center = glm::vec3(0);
      shape.radius = 1;
      break;
    case LuaNodeKind::nh_sphere:
      shape.type = ShapeType::sphere;
      shape.center = node.center;
      shape.radius = node.size;
      break;
    case LuaNodeKind::cube: // the unit cube [0, 1]^3
      shape.type = ShapeType::box;
      shape.min = glm::vec3(0);
      shape.max = glm::vec3(1);
      break;
    case LuaNodeKind::nh_box:
      shape.type = ShapeType::box;
      shape.min = node.center;
      shape.max = node.center + glm::vec3(node.size);
      break;
    case LuaNodeKind::mesh:
      shape.type = ShapeType::mesh;
      for (int32_t mesh : node.meshes) {
        shape.mesh = mesh;
        push(shape);
      }
      return;
    }
    push(shape);
  }

  void push(const Shape& shape) {
    if (scene_.shapes.size() >= max_shapes_) throw InputError("too many shapes"); // reworded below
    scene_.shapes.push_back(shape);
  }

  const LuaNodes& graph_;
  int32_t default_material_;
  Scene& scene_;
  std::size_t max_shapes_;
};

} // namespace

bool LuaNodes::reaches(int32_t from, int32_t to) const {
  // depth-first with an explicit stack and a visited set: shared children
  // make the graph a DAG whose paths can be exponentially many
  std::vector<char> seen(nodes.size(), 0);
  std::vector<int32_t> stack{from};
  while (!stack.empty()) {
    int32_t n = stack.back();
    stack.pop_back();
    if (n == to) return true;
    if (seen[size_t(n)]) continue;
    seen[size_t(n)] = 1;
    for (int32_t child : nodes[size_t(n)].children) stack.push_back(child);
  }
  return false;
}

void flatten_nodes(const LuaNodes& graph, int32_t root, int32_t default_material, Scene& scene,
                   std::size_t max_shapes) {
  std::size_t before = scene.shapes.size();
  try {
    Flattener(graph, default_material, scene, max_shapes).visit(root, glm::mat4(1.0f));
  } catch (const InputError&) {
    scene.shapes.resize(before);
    throw InputError("the node tree expands to more than " + std::to_string(max_shapes) +
                     " shapes (each path from the root is one instance)");
  }
}

glm::mat4 axis_rotation(int axis, double degrees) {
  double radians = degrees * std::numbers::pi / 180.0;
  auto c = float(std::cos(radians)), s = float(std::sin(radians));
  // exact zeros and ones at multiples of 90 degrees
  if (std::fmod(degrees, 90.0) == 0) {
    c = std::round(c);
    s = std::round(s);
  }
  glm::mat4 m(1.0f);
  int i = (axis + 1) % 3, j = (axis + 2) % 3; // the plane rotated: y-z, z-x or x-y
  // column-major: m[column][row]; rotates i towards j
  m[i][i] = c;
  m[i][j] = s;
  m[j][i] = -s;
  m[j][j] = c;
  return m;
}

} // namespace vkray
