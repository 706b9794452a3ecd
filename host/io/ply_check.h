// ply_check.h — structural checking of PLY files before assimp reads them.
//
// Debian 12's assimp 5.2.5 PLY reader loops forever on a truncated header,
// aborts (ai_assert) or crashes on truncated or inconsistent data, and reads
// a header-only file as zero-filled vertices. check_ply() walks the whole
// file as its header describes it, so that only well-formed files reach
// assimp.
#pragma once

#include <string>
#include <string_view>

namespace vkray {

/// Checks that the PLY file `data` is complete and consistent, or throws
/// InputError "FILE:LINE: problem" (header and ascii data) or "FILE:
/// problem" (binary data). It wants:
///  - a PLY 1.0 header: "ply", one "format ascii|binary_little_endian|
///    binary_big_endian 1.0", then element, property, comment and obj_info
///    lines up to "end_header"; a "vertex" element with x, y and z;
///  - exactly the values the header declares, nothing more: ascii, one
///    element per line, no blank line but at the end; binary, byte for byte;
///  - every integer (list counts included) in its type's range, no negative
///    list count, and each face's vertex_indices (or vertex_index) list
///    with at least 3 indices, each naming one of the vertices.
void check_ply(std::string_view data, const std::string& filename);

} // namespace vkray
