// lua_api.h — the CS488 `gr` table and node methods (docs/cs488-lua.md),
// bound to Lua 5.4 through its C API.
//
// The functions fill a LuaSceneBuilder as the script runs: gr.material and
// gr.light append to the scene's materials and the builder's lights, node
// constructors append to the node graph (io/lua_nodes.h), and the first
// gr.render call fills the camera, the image size, the ambient light, the
// lights and the shapes (the tree under root flattened at that moment).
#pragma once

#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include <lua.hpp>

#include "io/lua_nodes.h"
#include "scene/scene.h"

namespace vkray {

/// A line of the script or of a module it requires (io/lua_modules.h).
struct LuaLocation {
  std::string file; ///< as the user spelled it
  int line = 0;     ///< 0: none
};

struct LuaSceneBuilder {
  std::string filename;          ///< the script, as the user spelled it
  std::filesystem::path base_dir; ///< mesh paths are relative to it
  Scene scene;
  LuaNodes graph;
  std::vector<Light> lights;     ///< every gr.light, by handle index
  /// gr.mesh files by canonical path: their meshes in scene.meshes
  std::unordered_map<std::string, std::vector<int32_t>> mesh_files;
  LuaLocation render_at;         ///< the gr.render call rendered; line 0: none yet
  std::vector<LuaLocation> ignored_renders; ///< later gr.render calls
  /// the names of the modules require has loaded (or tried to), by chunk
  /// number K of "=vkray-cs488-module-K" (io/lua_modules.h)
  std::vector<std::string> modules;
};

/// Registers the global `gr` and the metatables of nodes, materials and
/// lights in `L`; `builder` must outlive the state.
void open_gr(lua_State* L, LuaSceneBuilder& builder);

} // namespace vkray
