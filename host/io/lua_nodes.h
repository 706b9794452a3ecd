// lua_nodes.h — the node graph a CS488 Lua script builds (docs/cs488-lua.md),
// and its flattening into Scene shapes.
//
// The graph is plain data: nodes in a vector, children by index, so that the
// Lua userdata handles only hold an index. A child may hang under several
// parents (instancing): every path from the root becomes one set of shapes
// with the matrices along it composed. Cycles are refused when they are made
// (add_child), so flattening always ends.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/scene.h"

namespace vkray {

/// What a node draws: nothing (gr.node, gr.joint) or one primitive.
enum class LuaNodeKind { transform, joint, sphere, cube, nh_sphere, nh_box, mesh };

/// One node of the script's tree, in the script's model coordinates.
struct LuaNode {
  std::string name;
  LuaNodeKind kind = LuaNodeKind::transform;
  int line = 0;                 ///< the script line that made it, for messages
  glm::mat4 matrix{1.0f};       ///< built by translate/scale/rotate, each M <- T * M
  /// gr.joint: Rx(x_init) * Ry(y_init), between the node's matrix and its
  /// children (a joint draws nothing itself); identity otherwise.
  glm::mat4 joint{1.0f};
  glm::vec3 center{0, 0, 0};    ///< nh_sphere: centre; nh_box: minimum corner
  float size = 1;               ///< nh_sphere: radius; nh_box: edge length
  std::vector<int32_t> meshes;  ///< mesh: indices into Scene::meshes (one per OBJ group)
  int32_t material = invalid_id; ///< index into Scene::materials; invalid_id: the default
  std::vector<int32_t> children; ///< indices into LuaNodes::nodes, in add_child order
  bool has_parent = false;       ///< added under a node: only then can it close a cycle
};

struct LuaNodes {
  std::vector<LuaNode> nodes;

  /// Whether `to` is `from` or is reached from `from` through children;
  /// `visited` is set to the number of nodes the walk visited, its cost.
  bool reaches(int32_t from, int32_t to, uint64_t& visited) const;
};

/// Appends the shapes of the tree under `root` to scene.shapes, depth first
/// in add_child order: a primitive's object-to-world matrix is the product
/// of the matrices from the root down to its node (P * M). Geometry without
/// a material gets `default_material`. Throws InputError (message without a
/// file name) when the tree expands to more than `max_shapes` shapes or
/// 4 `max_shapes` node visits. Iterative: any depth.
void flatten_nodes(const LuaNodes& graph, int32_t root, int32_t default_material, Scene& scene,
                   std::size_t max_shapes = std::size_t(1) << 24);

/// The matrix of rotating `degrees` about the x, y or z axis (axis 0, 1, 2).
glm::mat4 axis_rotation(int axis, double degrees);

} // namespace vkray
