// obj_check.cpp — see obj_check.h.
#include "io/obj_check.h"

#include <array>
#include <charconv>
#include <cstdint>
#include <vector>

#include "core/error.h"

namespace vkray {

namespace {

struct Corner {
  std::array<int64_t, 3> index{}; ///< v, vt, vn as written; 0: absent
  std::array<bool, 3> given{};
};

struct PendingFace {
  std::size_t line = 0;
  std::vector<Corner> corners;
  std::array<int64_t, 3> defined{}; ///< v, vt, vn defined before the face
};

constexpr std::array<const char*, 3> kind_keyword = {"v", "vt", "vn"};
constexpr std::array<const char*, 3> kind_noun = {"vertex", "texture coordinate", "normal"};

/// Parses "v[/vt[/vn]]" or "v//vn"; false when it is not that.
bool parse_corner(std::string_view word, Corner& corner) {
  for (int k = 0; k < 3; ++k) {
    const std::size_t slash = word.find('/');
    const std::string_view part = word.substr(0, slash);
    if (!part.empty()) {
      const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), corner.index[k]);
      if (ec != std::errc{} || end != part.data() + part.size()) return false;
      corner.given[k] = true;
    } else if (k == 0) {
      return false;
    }
    if (slash == std::string_view::npos) return true;
    word.remove_prefix(slash + 1);
  }
  return false; // a fourth part
}

} // namespace

void check_obj_indices(std::string_view text, const std::string& filename) {
  std::array<int64_t, 3> count{};
  std::vector<PendingFace> faces;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    ++line_number;
    const auto next_word = [&line]() {
      const std::size_t first = line.find_first_not_of(" \t\r");
      if (first == std::string_view::npos) return std::string_view{};
      line.remove_prefix(first);
      const std::size_t last = std::min(line.find_first_of(" \t\r"), line.size());
      const std::string_view word = line.substr(0, last);
      line.remove_prefix(last);
      return word;
    };
    const std::string_view keyword = next_word();
    if (keyword == "v") ++count[0];
    else if (keyword == "vt") ++count[1];
    else if (keyword == "vn") ++count[2];
    else if (keyword == "f") {
      PendingFace face{line_number, {}, count};
      for (std::string_view word = next_word(); !word.empty(); word = next_word()) {
        Corner corner;
        if (!parse_corner(word, corner)) break; // assimp says what is wrong with it
        face.corners.push_back(corner);
      }
      faces.push_back(std::move(face));
    }
  }
  // positive indices may name what is defined later in the file; negative
  // ones count back from what is defined before the face
  for (const PendingFace& face : faces)
    for (std::size_t c = 0; c < face.corners.size(); ++c)
      for (int k = 1; k < 3; ++k) { // v: assimp's "a face's vertex index is out of range"
        if (!face.corners[c].given[k]) continue;
        const int64_t i = face.corners[c].index[k];
        const bool ok = i > 0 ? i <= count[k] : i < 0 && -i <= face.defined[k];
        if (!ok)
          throw InputError(filename + ":" + std::to_string(face.line) + ": face corner " +
                           std::to_string(c + 1) + ": the " + kind_keyword[k] + " index " +
                           std::to_string(i) + " names no " + kind_noun[k] + " (the file has " +
                           std::to_string(i > 0 ? count[k] : face.defined[k]) +
                           (i > 0 ? "" : " before it") + ")");
      }
}

} // namespace vkray
