// json_reader.h — strict, path-aware reading of JSON input files.
//
// parse_json_document() parses text with nlohmann::json, rejecting malformed
// JSON, numbers that overflow a double and duplicate keys. JsonReader wraps
// one value of the document with its JSON path ("shapes[2].radius") and
// fetches fields with type checks; every failure throws vkray::InputError
// with one message "FILE: PATH: problem".
#pragma once

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace vkray {

/// A JSON document; objects keep their keys in file order.
using Json = nlohmann::ordered_json;

/// Parses `text` as one strict JSON document (no comments, no trailing
/// commas, no duplicate keys). Throws InputError "FILE:LINE:COLUMN: malformed
/// JSON: reason", or "FILE: PATH: duplicate key".
Json parse_json_document(std::string_view text, const std::string& filename);

/// The deepest nesting of arrays and objects a JSON text may have (a scene's
/// node hierarchy takes two levels per node: core/limits.h max_hierarchy_depth).
inline constexpr std::size_t max_json_nesting = 2 * 1000 + 64;

/// Throws InputError "FILENAME:LINE:COLUMN: the JSON nests arrays and objects
/// more than N deep" where `text` first passes max_json_nesting. A linear
/// scan before any parser builds a tree: nlohmann parses iteratively, but the
/// readers that walk the tree (tinygltf's extras, vkray's nodes) recurse.
void check_json_nesting(std::string_view text, const std::string& filename);

/// Throws InputError "FILE: PATH: problem" ("FILE: problem" if PATH is empty).
[[noreturn]] void throw_input_error(const std::string& filename, const std::string& path,
                                    std::string_view problem);

/// The shortest decimal form of `value` that reads back the same ("1.5", "inf").
std::string format_number(double value);
/// The same for a float: 0.3f prints as "0.3", not as the double it widens to.
std::string format_number(float value);

/// One value of a JSON document with its file name and JSON path. It refers
/// to the document and the file name, which must outlive it.
class JsonReader {
public:
  /// The document's root value; its path prints as "(root)".
  JsonReader(const Json& value, const std::string& filename);

  const Json& json() const { return *value_; }
  const std::string& filename() const { return *filename_; }
  /// The JSON path: "camera.position[1]"; empty for the root.
  const std::string& path() const { return path_; }

  /// Throws InputError "FILE: PATH: problem".
  [[noreturn]] void fail(std::string_view problem) const;

  // ---- This value, converted ----------------------------------------------

  /// Fails unless this is an object.
  void expect_object() const;
  /// Fails unless this is an array.
  void expect_array() const;
  /// A finite number that fits a float.
  float as_float() const;
  /// An integer in [min, max]; 2.0 counts as an integer, 2.5 does not.
  uint32_t as_uint32(uint32_t min = 0, uint32_t max = UINT32_MAX) const;
  /// A string.
  std::string as_string() const;
  /// true or false.
  bool as_bool() const;
  /// A string that is one of `choices`.
  std::string as_enum(std::initializer_list<std::string_view> choices) const;
  /// An array of exactly 3 finite numbers.
  glm::vec3 as_vec3() const;
  /// An array of 3 finite numbers, none negative (colours, intensities).
  glm::vec3 as_color() const;

  // ---- Arrays ------------------------------------------------------------------

  /// Fails unless this is an array of exactly `n` elements; `what` names
  /// them in the message ("numbers" → "expected an array of 3 numbers").
  void expect_array_of(std::size_t n, std::string_view what) const;
  /// The number of elements of this array.
  std::size_t size() const { return value_->size(); }
  /// Element `i` of this array, with path "PATH[i]".
  JsonReader element(std::size_t i) const;

  // ---- Objects -----------------------------------------------------------------

  /// Fails unless this is an object whose keys are all in `allowed`; the
  /// message names the first unknown key and lists the allowed ones.
  void expect_keys(std::span<const std::string_view> allowed) const;
  void expect_keys(std::initializer_list<std::string_view> allowed) const {
    expect_keys(std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }
  /// Does this object have `key`?
  bool has(std::string_view key) const;
  /// Member `key`, which must exist: "PATH.key: missing required field".
  JsonReader required(std::string_view key) const;
  /// Member `key`, if present (null counts as present, and then fails to convert).
  std::optional<JsonReader> optional(std::string_view key) const;
  /// All members of this object in file order.
  std::vector<std::pair<std::string, JsonReader>> members() const;

  /// Member `key` as a float, or `fallback` if absent.
  float optional_float(std::string_view key, float fallback) const;
  /// Member `key` as an integer in [min, max], or `fallback` if absent.
  uint32_t optional_uint32(std::string_view key, uint32_t fallback, uint32_t min = 0,
                           uint32_t max = UINT32_MAX) const;
  /// Member `key` as a vec3, or `fallback` if absent.
  glm::vec3 optional_vec3(std::string_view key, glm::vec3 fallback) const;
  /// Member `key` as a colour, or `fallback` if absent.
  glm::vec3 optional_color(std::string_view key, glm::vec3 fallback) const;

  /// The path of member `key` of this object: "PATH.key" or PATH["odd key"].
  std::string member_path(std::string_view key) const;

private:
  JsonReader(const Json& value, const std::string& filename, std::string path);
  double as_finite_number() const;

  const Json* value_;
  const std::string* filename_;
  std::string path_;
};

/// A short description of a value for messages: `string "NaN"`, `number 1.5`, `an array`.
std::string describe_json(const Json& value);

/// The number at `reader`, which must be > 0.
float positive_float(const JsonReader& reader);

} // namespace vkray
