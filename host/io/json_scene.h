// json_scene.h — the native JSON scene format, version 1.
//
// The format is documented in docs/scene-format.md and described by the JSON
// Schema scenes/schema.json. Every error throws vkray::InputError with one
// message "FILE: JSON_PATH: problem", or "FILE:LINE:COLUMN: malformed JSON:
// reason" when the text is not JSON.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "scene/scene.h"

namespace vkray {

/// Reads and parses the JSON scene file at `path`; messages name the file as
/// `path` spells it. A missing or unreadable file: "FILE: cannot open file: reason".
Scene load_json_scene(const std::filesystem::path& path);

/// Parses the JSON scene `text`; `filename` is the name that messages give it.
Scene parse_json_scene(std::string_view text, const std::string& filename);

} // namespace vkray
