// load_scene.cpp — picks the importer for a scene file by its extension.
#include "io/load_scene.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "core/error.h"
#include "io/gltf_scene.h"
#include "io/json_scene.h"
#include "io/lua_scene.h"
#include "io/xml_scene.h"

namespace vkray {

Scene load_scene(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".json") return load_json_scene(path);
  if (extension == ".lua") return load_lua_scene(path);
  if (extension == ".gltf" || extension == ".glb") return load_gltf_scene(path);
  if (extension == ".xml") return load_xml_scene(path);
  const std::string supported = "supported: .json, .gltf, .glb, .lua (CS488), .xml (CENG795)";
  if (extension.empty())
    throw InputError(path.string() +
                     ": unsupported scene format: the file name has no extension (" + supported +
                     ")");
  throw InputError(path.string() + ": unsupported scene format '" + path.extension().string() +
                   "' (" + supported + ")");
}

} // namespace vkray
