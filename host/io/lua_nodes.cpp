// lua_nodes.cpp — see lua_nodes.h.
#include "io/lua_nodes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <unordered_set>
#include <utility>
#include <vector>

#include "core/error.h"

namespace vkray {

namespace {

class Flattener {
public:
  Flattener(const LuaNodes& graph, int32_t default_material, Scene& scene, std::size_t max_shapes)
      : graph_(graph), default_material_(default_material), scene_(scene),
        first_shape_(scene.shapes.size()), max_shapes_(max_shapes) {}

  /// Depth first with an explicit stack, not recursion: a chain of 100,000
  /// gr.nodes must not overflow the call stack. Each node reached by a path
  /// from the root counts; a DAG of transforms alone may have 2^60 paths.
  void visit(int32_t root, const glm::mat4& parent) {
    const std::size_t max_visits = 4 * max_shapes_;
    std::size_t visits = 0;
    std::vector<std::pair<int32_t, glm::mat4>> stack{{root, parent}};
    while (!stack.empty()) {
      const auto [index, above] = stack.back();
      stack.pop_back();
      if (++visits > max_visits)
        throw InputError("the node tree expands to more than " + std::to_string(max_visits) +
                         " nodes (each path from the root is one; share fewer subtrees)");
      const LuaNode& node = graph_.nodes[size_t(index)];
      const glm::mat4 world = above * node.matrix;
      add_geometry(node, world);
      const glm::mat4 below = world * node.joint;
      for (auto child = node.children.rbegin(); child != node.children.rend(); ++child)
        stack.emplace_back(*child, below); // popped in add_child order
    }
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
    if (scene_.shapes.size() - first_shape_ >= max_shapes_)
      throw InputError("the node tree expands to more than " + std::to_string(max_shapes_) +
                       " shapes (each path from the root is one instance)");
    scene_.shapes.push_back(shape);
  }

  const LuaNodes& graph_;
  int32_t default_material_;
  Scene& scene_;
  std::size_t first_shape_;
  std::size_t max_shapes_;
};

} // namespace

bool LuaNodes::reaches(int32_t from, int32_t to, uint64_t& visited) const {
  // depth-first with an explicit stack and a visited set: shared children
  // make the graph a DAG whose paths can be exponentially many. The set
  // holds the nodes visited only, so that a call costs what it walks (a
  // flag per node of the graph made a chain built top-down quadratic).
  std::unordered_set<int32_t> seen;
  std::vector<int32_t> stack{from};
  bool found = false;
  while (!stack.empty() && !found) {
    int32_t n = stack.back();
    stack.pop_back();
    found = n == to;
    if (found || !seen.insert(n).second) continue;
    for (int32_t child : nodes[size_t(n)].children) stack.push_back(child);
  }
  visited = seen.size();
  return found;
}

namespace {

/// The shapes and the node visits that flattening the DAG under `root`
/// makes, counted without making them: a post-order walk with an explicit
/// stack, each node's totals memoised (linear in nodes and edges), the sums
/// saturating at `cap`. A DAG that doubles at each of 40 levels is refused
/// here in microseconds rather than after allocating millions of shapes.
std::pair<uint64_t, uint64_t> expanded_size(const LuaNodes& graph, int32_t root, uint64_t cap) {
  const auto add = [cap](uint64_t a, uint64_t b) { return a > cap - std::min(b, cap) ? cap : a + b; };
  std::vector<std::pair<uint64_t, uint64_t>> total(graph.nodes.size());
  std::vector<char> state(graph.nodes.size(), 0); // 0 new, 1 open, 2 done
  std::vector<int32_t> stack{root};
  while (!stack.empty()) {
    const int32_t n = stack.back();
    const LuaNode& node = graph.nodes[size_t(n)];
    if (state[size_t(n)] == 0) {
      state[size_t(n)] = 1;
      for (int32_t child : node.children)
        if (state[size_t(child)] == 0) stack.push_back(child);
      continue;
    }
    stack.pop_back();
    if (state[size_t(n)] == 2) continue;
    state[size_t(n)] = 2;
    const bool transform = node.kind == LuaNodeKind::transform || node.kind == LuaNodeKind::joint;
    uint64_t shapes = transform ? 0 : node.kind == LuaNodeKind::mesh ? node.meshes.size() : 1;
    uint64_t visits = 1;
    for (int32_t child : node.children) {
      shapes = add(shapes, total[size_t(child)].first);
      visits = add(visits, total[size_t(child)].second);
    }
    total[size_t(n)] = {shapes, visits};
  }
  return total[size_t(root)];
}

} // namespace

void flatten_nodes(const LuaNodes& graph, int32_t root, int32_t default_material, Scene& scene,
                   std::size_t max_shapes) {
  const auto [shapes, visits] = expanded_size(graph, root, uint64_t(4) * max_shapes + 1);
  if (shapes > max_shapes)
    throw InputError("the node tree expands to more than " + std::to_string(max_shapes) +
                     " shapes (each path from the root is one instance)");
  if (visits > uint64_t(4) * max_shapes)
    throw InputError("the node tree expands to more than " + std::to_string(4 * max_shapes) +
                     " nodes (each path from the root is one; share fewer subtrees)");
  std::size_t before = scene.shapes.size();
  try {
    Flattener(graph, default_material, scene, max_shapes).visit(root, glm::mat4(1.0f));
  } catch (const InputError&) {
    scene.shapes.resize(before);
    throw;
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
