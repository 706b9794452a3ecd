// obj_check.h — the face indices of an OBJ file checked before assimp reads
// it.
//
// Debian 12's assimp 5.2.5 OBJ reader refuses a position index out of range
// but takes texture-coordinate (vt) and normal (vn) indices out of range
// without a word, and the mesh renders with whatever it made of them.
// check_obj_indices() reads the v, vt, vn and f lines (Wavefront OBJ: a face
// corner is v, v/vt, v//vn or v/vt/vn, each index 1-based, or negative to
// count back from the last one defined so far) and refuses any index that
// names nothing (positions: assimp's own message). One pass over the text:
// linear in its size.
#pragma once

#include <string>
#include <string_view>

namespace vkray {

/// Throws InputError "FILE:LINE: face corner N: the vt index 5 names no
/// texture coordinate (the file has 1)" (or vn) for the first index out
/// of range, 0 included.
void check_obj_indices(std::string_view text, const std::string& filename);

} // namespace vkray
