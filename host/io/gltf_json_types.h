// gltf_json_types.h — the JSON types of the glTF fields the importer reads,
// checked before tinygltf parses the file: tinygltf silently ignores an
// optional field of the wrong type ("translation": "abc", "mesh": "zero").
#pragma once

#include <string>

namespace vkray::gltf {

/// Checks `json_text` (a .gltf file, or a .glb file's JSON chunk): node
/// references and transforms, scene node lists, primitive attributes,
/// indices, materials and modes, material factors and texture indices, have
/// the JSON types glTF 2.0 gives them. Throws InputError
/// "NAME: PATH: expected TYPE, got JSON" for the first that does not; leaves
/// malformed JSON to tinygltf's message.
void check_json_types(const std::string& json_text, const std::string& name);

/// The JSON chunk of the .glb file `bytes` (glTF 2.0 section 4.4: a 12-byte
/// header, then a chunk of length and type "JSON"), or "" when it has none
/// (tinygltf then says what is wrong).
std::string glb_json_chunk(const std::string& bytes);

} // namespace vkray::gltf
