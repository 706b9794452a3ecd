// xml_scene.h — CENG795 XML scenes (METU Advanced Ray Tracing, the 2019 and
// 2021 forms), read through pugixml into the scene model. The conventions
// and the element-by-element mapping are in docs/ceng795-xml.md.
//
// Every error throws vkray::InputError "FILE:LINE: ELEMENT_PATH: problem"
// (or "FILE:LINE: malformed XML: reason"). An element vkray reads but cannot
// honour yet is never dropped in silence: it is named in a warning.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace vkray {

struct XmlSceneImport {
  Scene scene;
  /// "FILE:LINE: ELEMENT_PATH: what vkray does instead", one per element.
  std::vector<std::string> warnings;
};

/// Parses the CENG795 scene `text`; `filename` names it in messages and
/// relative paths (PLY files, images) resolve against `directory`.
XmlSceneImport parse_xml_scene(std::string text, const std::string& filename,
                               const std::filesystem::path& directory);

/// Reads the file at `path` (missing: "FILE: cannot open file: reason") and
/// prints the warnings to stderr ("vkray: warning: ...").
Scene load_xml_scene(const std::filesystem::path& path);

} // namespace vkray
