// lua_api.cpp — see lua_api.h. The CS488 A4 interface (University of
// Waterloo, CS488/688 "scene_lua.cpp"): gr.* constructors returning node,
// material and light userdata, node methods through the node metatable.
#include "io/lua_api.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>

#include "core/error.h"
#include "core/limits.h"
#include "io/lua_args.h"
#include "io/lua_budget.h"
#include "io/lua_modules.h"
#include "io/mesh_file.h"

namespace vkray {

namespace {

// ---- Entry wrapper ------------------------------------------------------------

using Impl = int (*)(LuaSceneBuilder&, lua_State*);

LuaSceneBuilder& builder_of(lua_State* L) {
  return *static_cast<LuaSceneBuilder*>(lua_touserdata(L, lua_upvalueindex(1)));
}

/// Runs `impl`, turning a C++ exception into a Lua error at the calling
/// script line. The C++ objects of the try block are gone before lua_error
/// longjmps.
template <Impl impl> int entry(lua_State* L) {
  try {
    return impl(builder_of(L), L);
  } catch (const std::exception& e) {
    lua_pushstring(L, e.what());
  } catch (...) {
    lua_pushstring(L, "internal error");
  }
  luaL_where(L, 1); // "chunk:LINE: " of the script line that made the call
  lua_insert(L, -2);
  lua_concat(L, 2);
  return lua_error(L);
}

int push_handle(lua_State* L, int32_t index, const char* type) {
  auto* h = static_cast<LuaHandle*>(lua_newuserdatauv(L, sizeof(LuaHandle), 0));
  h->index = index;
  luaL_setmetatable(L, type);
  return 1;
}

std::string in_quotes(const std::string& name) { return "'" + name + "'"; }

// ---- gr: materials, lights, nodes -----------------------------------------------

int gr_material(LuaSceneBuilder& b, lua_State* L) {
  LuaArgs args(L, "gr.material");
  Material m;
  m.diffuse = args.color(1, "kd");
  m.ambient = m.diffuse; // CS488: the ambient term is ambient x kd
  m.specular = args.color(2, "ks");
  double shininess = args.number(3, "shininess");
  if (shininess < 0) args.fail(3, "shininess", "must be >= 0, got " + format_lua_number(shininess));
  m.shininess = float(shininess);
  LuaLocation at = lua_location(L, b);
  m.name = at.file + ":" + std::to_string(at.line) + " gr.material";
  b.scene.materials.push_back(m);
  return push_handle(L, int32_t(b.scene.materials.size() - 1), lua_material_type);
}

int gr_light(LuaSceneBuilder& b, lua_State* L) {
  LuaArgs args(L, "gr.light");
  Light light;
  light.type = LightType::point;
  light.position = glm::vec3(args.vec3(1, "position"));
  light.intensity = args.color(2, "colour");
  light.attenuation = glm::vec3(args.vec3(3, "falloff", "{c0, c1, c2}"));
  for (int k = 0; k < 3; ++k)
    if (light.attenuation[k] < 0)
      args.fail(3, "falloff", "element " + std::to_string(k + 1) + " must not be negative, got " +
                                  format_lua_number(light.attenuation[k]));
  if (light.attenuation == glm::vec3(0))
    args.fail(3, "falloff", "must not be all zero (the light would be infinitely bright)");
  b.lights.push_back(light);
  return push_handle(L, int32_t(b.lights.size() - 1), lua_light_type);
}

/// Appends a node named by argument 1 and pushes its handle.
LuaNode& add_node(LuaSceneBuilder& b, const LuaArgs& args, LuaNodeKind kind) {
  LuaNode node;
  node.name = args.string(1, "name");
  node.kind = kind;
  node.line = lua_current_line(args.state());
  b.graph.nodes.push_back(std::move(node));
  push_handle(args.state(), int32_t(b.graph.nodes.size() - 1), lua_node_type);
  return b.graph.nodes.back();
}

int gr_node(LuaSceneBuilder& b, lua_State* L) {
  add_node(b, LuaArgs(L, "gr.node"), LuaNodeKind::transform);
  return 1;
}

int gr_sphere(LuaSceneBuilder& b, lua_State* L) {
  add_node(b, LuaArgs(L, "gr.sphere"), LuaNodeKind::sphere);
  return 1;
}

int gr_cube(LuaSceneBuilder& b, lua_State* L) {
  add_node(b, LuaArgs(L, "gr.cube"), LuaNodeKind::cube);
  return 1;
}

int gr_nh_sphere(LuaSceneBuilder& b, lua_State* L) {
  LuaArgs args(L, "gr.nh_sphere");
  glm::dvec3 center = args.vec3(2, "centre");
  double radius = args.positive(3, "radius");
  LuaNode& node = add_node(b, args, LuaNodeKind::nh_sphere);
  node.center = glm::vec3(center);
  node.size = float(radius);
  return 1;
}

int gr_nh_box(LuaSceneBuilder& b, lua_State* L) {
  LuaArgs args(L, "gr.nh_box");
  glm::dvec3 corner = args.vec3(2, "corner");
  double size = args.positive(3, "size");
  LuaNode& node = add_node(b, args, LuaNodeKind::nh_box);
  node.center = glm::vec3(corner);
  node.size = float(size);
  return 1;
}

/// The scene meshes of an OBJ file, loaded once per canonical path, with
/// their normals dropped: CS488 meshes are shaded with face normals.
std::vector<int32_t> load_mesh(LuaSceneBuilder& b, const LuaArgs& args, const std::string& file) {
  std::filesystem::path path = b.base_dir / file;
  std::error_code error;
  std::filesystem::path key = std::filesystem::weakly_canonical(path, error);
  if (error) key = path;
  if (auto it = b.mesh_files.find(key.string()); it != b.mesh_files.end()) return it->second;
  if (!std::filesystem::exists(path))
    args.fail(2, "objfile", "mesh file " + path.string() + " does not exist");
  MeshFile loaded;
  try {
    loaded = load_mesh_file(path);
  } catch (const InputError& e) {
    args.fail(2, "objfile", e.what()); // the mesh file's own message
  }
  std::vector<int32_t> meshes;
  for (Mesh& mesh : loaded.meshes) {
    mesh.normals.clear();
    meshes.push_back(int32_t(b.scene.meshes.size()));
    b.scene.meshes.push_back(std::move(mesh));
  }
  return b.mesh_files[key.string()] = meshes;
}

/// The older course form gr.mesh(name, {{x, y, z}, ...}, {{i, j, k, ...}, ...}):
/// vertices and polygons of 0-based vertex indices, fanned into triangles.
Mesh read_inline_mesh(const LuaArgs& args, const std::string& name) {
  lua_State* L = args.state();
  Mesh mesh;
  mesh.name = name;
  int vertices = args.stack_index(2), faces = args.stack_index(3);
  for (lua_Integer k = 1; k <= lua_Integer(lua_rawlen(L, vertices)); ++k) {
    lua_rawgeti(L, vertices, k);
    mesh.positions.push_back(glm::vec3(
        args.vec3_at(lua_gettop(L), "argument 2 (vertices): vertex " + std::to_string(k))));
    lua_pop(L, 1);
  }
  if (lua_type(L, faces) != LUA_TTABLE)
    args.fail(3, "faces", "expected a list of faces {i, j, k, ...} (0-based vertex indices), got " +
                              describe_lua_value(L, faces));
  for (lua_Integer f = 1; f <= lua_Integer(lua_rawlen(L, faces)); ++f) {
    lua_rawgeti(L, faces, f);
    int face = lua_gettop(L);
    const std::string label = "face " + std::to_string(f);
    if (lua_type(L, face) != LUA_TTABLE || lua_rawlen(L, face) < 3)
      args.fail(3, "faces", label + ": expected a list of at least 3 vertex indices, got " +
                                (lua_type(L, face) == LUA_TTABLE
                                     ? "a table of " + std::to_string(lua_rawlen(L, face)) + " elements"
                                     : describe_lua_value(L, face)));
    std::vector<uint32_t> polygon;
    for (lua_Integer k = 1; k <= lua_Integer(lua_rawlen(L, face)); ++k) {
      lua_rawgeti(L, face, k);
      double index = lua_type(L, -1) == LUA_TNUMBER ? lua_tonumber(L, -1) : -1;
      std::string got = describe_lua_value(L, -1);
      lua_pop(L, 1);
      if (!(index >= 0 && index < double(mesh.positions.size()) && index == std::floor(index)))
        args.fail(3, "faces", label + ": vertex index " +
                                  (got == "a number" ? format_lua_number(index) : got) +
                                  " out of range (the mesh has " +
                                  std::to_string(mesh.positions.size()) +
                                  " vertices; indices are 0-based)");
      polygon.push_back(uint32_t(index));
    }
    lua_pop(L, 1);
    for (size_t k = 1; k + 1 < polygon.size(); ++k)
      mesh.triangles.emplace_back(polygon[0], polygon[k], polygon[k + 1]);
  }
  if (mesh.triangles.empty()) args.fail(3, "faces", "the mesh has no faces");
  return mesh;
}

int gr_mesh(LuaSceneBuilder& b, lua_State* L) {
  LuaArgs args(L, "gr.mesh");
  std::string name = args.string(1, "name");
  std::vector<int32_t> meshes;
  if (lua_type(L, args.stack_index(2)) == LUA_TTABLE) {
    meshes.push_back(int32_t(b.scene.meshes.size()));
    b.scene.meshes.push_back(read_inline_mesh(args, b.filename + ":" + name));
  } else {
    meshes = load_mesh(b, args, args.string(2, "objfile"));
  }
  add_node(b, args, LuaNodeKind::mesh).meshes = std::move(meshes);
  return 1;
}

int gr_joint(LuaSceneBuilder& b, lua_State* L) {
  LuaArgs args(L, "gr.joint");
  glm::mat4 joint(1.0f);
  for (int n = 2; n <= 3; ++n) {
    const char* what = n == 2 ? "x range" : "y range";
    glm::dvec3 range = args.vec3(n, what, "{min, init, max}");
    if (!(range.x <= range.y && range.y <= range.z))
      args.fail(n, what, "expected min <= init <= max, got {" + format_lua_number(range.x) + ", " +
                             format_lua_number(range.y) + ", " + format_lua_number(range.z) + "}");
    joint = joint * axis_rotation(n - 2, range.y); // Rx(x init) * Ry(y init)
  }
  add_node(b, args, LuaNodeKind::joint).joint = joint;
  return 1;
}

// ---- gr.render ---------------------------------------------------------------------

int gr_render(LuaSceneBuilder& b, lua_State* L) {
  LuaArgs args(L, "gr.render");
  int32_t root = args.handle(1, "root", lua_node_type);
  std::string file = args.string(2, "filename");
  if (file.empty()) args.fail(2, "filename", "must not be empty");
  // output goes only where the user asked: beside the working directory, not
  // wherever a script names (vkray -o overrides it)
  if (std::filesystem::path(file).is_absolute())
    args.fail(2, "filename", "must be a file name relative to the working directory, not the "
                             "absolute path '" + file.substr(0, 200) + "'");
  for (const auto& part : std::filesystem::path(file))
    if (part == "..")
      args.fail(2, "filename", "must not leave the working directory ('..' in '" +
                                   file.substr(0, 200) + "')");
  uint32_t width = args.positive_integer(3, "width");
  uint32_t height = args.positive_integer(4, "height");
  glm::dvec3 eye = args.vec3(5, "eye");
  glm::dvec3 view = args.vec3(6, "view");
  glm::dvec3 up = args.vec3(7, "up");
  if (!(glm::length(view) > 0)) args.fail(6, "view", "must be a nonzero direction");
  if (!(glm::length(up) > 0)) args.fail(7, "up", "must be a nonzero vector");
  if (glm::length(glm::cross(glm::normalize(up), glm::normalize(view))) < 1e-5)
    args.fail(7, "up", "must not be parallel to view");
  double fov = args.number(8, "fov");
  if (!(fov > 0 && fov < 180))
    args.fail(8, "fov", "must be in (0, 180) degrees, got " + format_lua_number(fov));
  glm::vec3 ambient = args.color(9, "ambient");

  // the lights: a Lua list of gr.light
  int list = args.stack_index(10);
  if (lua_type(L, list) != LUA_TTABLE)
    args.fail(10, "lights", "expected a list of lights (gr.light), got " + describe_lua_value(L, list));
  std::vector<Light> lights;
  auto count = lua_rawlen(L, list);
  for (lua_Integer k = 1; k <= lua_Integer(count); ++k) {
    lua_rawgeti(L, list, k);
    auto* h = static_cast<LuaHandle*>(luaL_testudata(L, -1, lua_light_type));
    std::string got = h ? "" : describe_lua_value(L, -1);
    lua_pop(L, 1);
    if (!h)
      args.fail(10, "lights", "element " + std::to_string(k) + " is " + got +
                                  ", expected a light (gr.light)");
    lights.push_back(b.lights[size_t(h->index)]);
  }

  LuaLocation at = lua_location(L, b);
  if (b.render_at.line) { // checked like the first, rendered by nobody (docs/cs488-lua.md)
    b.ignored_renders.push_back(at);
    return 0;
  }
  Scene& scene = b.scene;
  scene.camera.position = glm::vec3(eye);
  scene.camera.forward = glm::vec3(glm::normalize(view));
  scene.camera.up = glm::vec3(glm::normalize(up));
  scene.camera.model = CameraModel::fov;
  scene.camera.fov_y_degrees = float(fov);
  scene.settings.width = width;
  scene.settings.height = height;
  scene.output = file;
  scene.ambient_light = ambient;
  scene.lights = std::move(lights);

  // geometry without a material gets a default, added only when used
  auto default_material = int32_t(scene.materials.size());
  try {
    flatten_nodes(b.graph, root, default_material, scene, std::size_t(max_instances()));
  } catch (const InputError& e) {
    args.fail(1, "root", e.what());
  }
  if (std::any_of(scene.shapes.begin(), scene.shapes.end(),
                  [&](const Shape& s) { return s.material == default_material; })) {
    Material m;
    m.name = "CS488 default (no set_material)";
    m.diffuse = m.ambient = glm::vec3(0.8f);
    m.specular = glm::vec3(0);
    scene.materials.push_back(m);
  }
  b.render_at = at;
  return 0;
}

// ---- Node methods ------------------------------------------------------------------

/// The node a method is called on (argument 0 in messages: self).
LuaNode& self_node(LuaSceneBuilder& b, lua_State* L, const char* method) {
  auto* h = static_cast<LuaHandle*>(luaL_testudata(L, 1, lua_node_type));
  if (!h)
    throw InputError(std::string("node:") + method + ": called on " + describe_lua_value(L, 1) +
                     ", not a node (call it with a colon: node:" + method + "(...))");
  return b.graph.nodes[size_t(h->index)];
}

int node_add_child(LuaSceneBuilder& b, lua_State* L) {
  LuaNode& parent = self_node(b, L, "add_child");
  int32_t parent_index = int32_t(&parent - b.graph.nodes.data());
  LuaArgs args(L, "node:add_child", 2);
  int32_t child = args.handle(1, "child", lua_node_type);
  // a node never added under another cannot be below `child`: no walk, so a
  // chain built bottom-up takes linear time, not quadratic. A walk is
  // charged to the step budget (io/lua_budget.h): a script that makes one
  // long walk after another stops at its budget, not hours later.
  uint64_t visited = 0;
  const bool cycle = (parent.has_parent || child == parent_index) &&
                     b.graph.reaches(child, parent_index, visited);
  charge_lua_steps(L, visited);
  if (cycle)
    args.fail(1, "child",
              "adding " + in_quotes(b.graph.nodes[size_t(child)].name) + " under " +
                  in_quotes(parent.name) + " would make a cycle (" + in_quotes(parent.name) + " is " +
                  (child == parent_index ? "that node itself" : "below it") + ")");
  parent.children.push_back(child);
  b.graph.nodes[size_t(child)].has_parent = true;
  return 0;
}

int node_set_material(LuaSceneBuilder& b, lua_State* L) {
  LuaNode& node = self_node(b, L, "set_material");
  LuaArgs args(L, "node:set_material", 2);
  int32_t material = args.handle(1, "material", lua_material_type);
  if (node.kind == LuaNodeKind::transform || node.kind == LuaNodeKind::joint)
    args.fail(in_quotes(node.name) + " is a " + (node.kind == LuaNodeKind::joint ? "joint" : "transform") +
              " node; only geometry nodes (sphere, cube, nh_sphere, nh_box, mesh) take a material");
  node.material = material;
  return 0;
}

glm::vec3 xyz(const LuaArgs& args) {
  return {float(args.number(1, "x")), float(args.number(2, "y")), float(args.number(3, "z"))};
}

int node_translate(LuaSceneBuilder& b, lua_State* L) {
  LuaNode& node = self_node(b, L, "translate");
  glm::vec3 t = xyz(LuaArgs(L, "node:translate", 2));
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(t, 1);
  node.matrix = m * node.matrix;
  return 0;
}

int node_scale(LuaSceneBuilder& b, lua_State* L) {
  LuaNode& node = self_node(b, L, "scale");
  LuaArgs args(L, "node:scale", 2);
  glm::vec3 s = xyz(args);
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k)
    if (s[k] == 0) args.fail(k + 1, names[k], "must be nonzero (a zero scale flattens the node)");
  glm::mat4 m(1.0f);
  m[0][0] = s.x;
  m[1][1] = s.y;
  m[2][2] = s.z;
  node.matrix = m * node.matrix;
  return 0;
}

int node_rotate(LuaSceneBuilder& b, lua_State* L) {
  LuaNode& node = self_node(b, L, "rotate");
  LuaArgs args(L, "node:rotate", 2);
  std::string axis = args.string(1, "axis");
  std::string lower = axis;
  for (char& c : lower) c = char(std::tolower((unsigned char)c));
  if (lower != "x" && lower != "y" && lower != "z")
    args.fail(1, "axis", "expected 'x', 'y' or 'z' (any case), got '" + axis + "'");
  double degrees = args.number(2, "degrees");
  node.matrix = axis_rotation(lower[0] - 'x', degrees) * node.matrix;
  return 0;
}

// ---- Unknown names ---------------------------------------------------------------

const char* gr_names = "cube, joint, light, material, mesh, nh_box, nh_sphere, node, render, sphere";
const char* node_method_names = "add_child, rotate, scale, set_material, translate";

/// gr's __index: only reached for names gr does not have.
int gr_unknown(lua_State* L) {
  const char* key = luaL_tolstring(L, 2, nullptr);
  return luaL_error(L, "gr.%s: unknown function (gr has: %s)", key, gr_names);
}

/// A node's __index: its methods (upvalue 1), or an error naming them.
int node_index(lua_State* L) {
  lua_pushvalue(L, 2);
  if (lua_rawget(L, lua_upvalueindex(1)) != LUA_TNIL) return 1;
  const char* key = luaL_tolstring(L, 2, nullptr);
  return luaL_error(L, "node:%s: unknown method (a node has: %s)", key, node_method_names);
}

const luaL_Reg gr_functions[] = {
    {"material", entry<gr_material>}, {"light", entry<gr_light>},
    {"node", entry<gr_node>},         {"sphere", entry<gr_sphere>},
    {"cube", entry<gr_cube>},         {"nh_sphere", entry<gr_nh_sphere>},
    {"nh_box", entry<gr_nh_box>},     {"mesh", entry<gr_mesh>},
    {"joint", entry<gr_joint>},       {"render", entry<gr_render>},
    {nullptr, nullptr}};

const luaL_Reg node_methods[] = {
    {"add_child", entry<node_add_child>}, {"set_material", entry<node_set_material>},
    {"translate", entry<node_translate>}, {"scale", entry<node_scale>},
    {"rotate", entry<node_rotate>},       {nullptr, nullptr}};

} // namespace

void open_gr(lua_State* L, LuaSceneBuilder& builder) {
  // nodes: methods through __index
  luaL_newmetatable(L, lua_node_type);
  lua_newtable(L);
  lua_pushlightuserdata(L, &builder);
  luaL_setfuncs(L, node_methods, 1);
  lua_pushcclosure(L, node_index, 1);
  lua_setfield(L, -2, "__index");
  lua_pop(L, 1);
  // materials and lights: opaque
  luaL_newmetatable(L, lua_material_type);
  luaL_newmetatable(L, lua_light_type);
  lua_pop(L, 2);
  // gr
  lua_newtable(L);
  lua_pushlightuserdata(L, &builder);
  luaL_setfuncs(L, gr_functions, 1);
  lua_newtable(L);
  lua_pushcfunction(L, gr_unknown);
  lua_setfield(L, -2, "__index");
  lua_setmetatable(L, -2);
  lua_setglobal(L, "gr");
}

} // namespace vkray
