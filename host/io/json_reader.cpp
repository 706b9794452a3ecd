// json_reader.cpp — strict JSON parsing (a SAX handler that builds the
// document and tracks the JSON path of each value) and JsonReader.
#include "io/json_reader.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <unordered_set>

#include "core/error.h"

namespace vkray {

namespace {

bool is_identifier(std::string_view key) {
  if (key.empty() || std::isdigit(static_cast<unsigned char>(key[0]))) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
  });
}

std::string append_key(const std::string& path, std::string_view key) {
  if (is_identifier(key)) return path.empty() ? std::string(key) : path + "." + std::string(key);
  return path + "[" + Json(std::string(key)).dump() + "]";
}

std::string append_index(const std::string& path, std::size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

/// (line, column), both 1-based, of the `position`-th character of `text`
/// (the one nlohmann last read; one past the end for the end of input).
std::pair<std::size_t, std::size_t> line_column(std::string_view text, std::size_t position) {
  std::size_t index = std::min(position == 0 ? 0 : position - 1, text.size());
  std::string_view before = text.substr(0, index);
  std::size_t line = 1 + static_cast<std::size_t>(std::count(before.begin(), before.end(), '\n'));
  std::size_t line_start = before.rfind('\n');
  std::size_t column = line_start == std::string_view::npos ? index + 1 : index - line_start;
  return {line, column};
}

/// nlohmann's reason without its "[json.exception.x.n] parse error at ...: " prefix.
std::string parse_reason(const nlohmann::json::exception& error) {
  std::string_view what = error.what();
  if (what.starts_with("[json.exception.")) {
    std::size_t close = what.find("] ");
    if (close != std::string_view::npos) what.remove_prefix(close + 2);
  }
  if (what.starts_with("parse error")) {
    std::size_t colon = what.find(": ");
    if (colon != std::string_view::npos) what.remove_prefix(colon + 2);
  }
  return std::string(what);
}

/// Builds the document like nlohmann's own DOM parser, and also rejects
/// duplicate keys, naming their JSON path.
class StrictBuilder {
public:
  using number_integer_t = Json::number_integer_t;
  using number_unsigned_t = Json::number_unsigned_t;
  using number_float_t = Json::number_float_t;
  using string_t = Json::string_t;
  using binary_t = Json::binary_t;

  explicit StrictBuilder(const std::string& filename) : filename_(filename) {}

  Json& root() { return root_; }
  /// Set when parse_error() was called.
  std::optional<std::pair<std::size_t, std::string>> error;

  bool null() { return add(Json(nullptr)); }
  bool boolean(bool value) { return add(Json(value)); }
  bool number_integer(number_integer_t value) { return add(Json(value)); }
  bool number_unsigned(number_unsigned_t value) { return add(Json(value)); }
  bool number_float(number_float_t value, const string_t&) { return add(Json(value)); }
  bool string(string_t& value) { return add(Json(std::move(value))); }
  bool binary(binary_t& value) { return add(Json::binary(std::move(value))); }
  bool start_object(std::size_t) { return open(Json::object()); }
  bool start_array(std::size_t) { return open(Json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(string_t& key) {
    Frame& frame = frames_.back();
    if (!frame.keys.insert(key).second)
      throw_input_error(filename_, append_key(path_of_open(frames_.size() - 1), key),
                        "duplicate key");
    frame.key = std::move(key);
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::json::exception& ex) {
    // A number that overflows is reported after it was read: point at its start.
    if (ex.id == 406 && position >= last_token.size()) position -= last_token.size() - 1;
    error.emplace(position, parse_reason(ex));
    return false;
  }

private:
  struct Frame {
    Json* value;
    std::string key;                      // objects: the key being read
    std::unordered_set<std::string> keys; // objects: the keys seen so far
  };

  /// The path of the open container frames_[n - 1] (the root if n == 0).
  std::string path_of_open(std::size_t n) const {
    std::string result;
    for (std::size_t i = 0; i < n; ++i) {
      const Frame& frame = frames_[i]; // its child frames_[i + 1] is already inserted
      result = frame.value->is_object() ? append_key(result, frame.key)
                                        : append_index(result, frame.value->size() - 1);
    }
    return result;
  }

  Json* insert(Json value) {
    if (frames_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& top = frames_.back();
    if (top.value->is_array()) {
      top.value->push_back(std::move(value));
      return &top.value->back();
    }
    Json& slot = (*top.value)[top.key];
    slot = std::move(value);
    return &slot;
  }

  bool add(Json value) {
    insert(std::move(value));
    return true;
  }

  bool open(Json container) {
    // Only the innermost open container ever grows, so these pointers stay valid.
    frames_.push_back(Frame{insert(std::move(container)), {}, {}});
    return true;
  }

  bool close() {
    frames_.pop_back();
    return true;
  }

  const std::string& filename_;
  Json root_;
  std::vector<Frame> frames_;
};

} // namespace

void check_json_nesting(std::string_view text, const std::string& filename) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i; // the escaped character cannot end the string
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_json_nesting) {
        auto [line, column] = line_column(text, i + 1);
        throw InputError(filename + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": the JSON nests arrays and objects more than " +
                         std::to_string(max_json_nesting) + " deep");
      }
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
}

Json parse_json_document(std::string_view text, const std::string& filename) {
  check_json_nesting(text, filename);
  StrictBuilder builder(filename);
  bool ok =
      Json::sax_parse(text.begin(), text.end(), &builder, nlohmann::json::input_format_t::json,
                      /*strict=*/true, /*ignore_comments=*/false);
  if (!ok || builder.error) {
    auto [position, reason] = builder.error.value_or(
        std::pair<std::size_t, std::string>{text.size(), "unexpected end of input"});
    auto [line, column] = line_column(text, position);
    throw InputError(filename + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": malformed JSON: " + reason);
  }
  return std::move(builder.root());
}

void throw_input_error(const std::string& filename, const std::string& path,
                       std::string_view problem) {
  std::string message = filename + ": ";
  if (!path.empty()) message += path + ": ";
  message += problem;
  throw InputError(message);
}

namespace {

template <typename Float> std::string shortest(Float value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value < 0 ? "-inf" : "inf";
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc{} ? std::string(buffer, end) : std::to_string(value);
}

} // namespace

std::string format_number(double value) { return shortest(value); }
std::string format_number(float value) { return shortest(value); }

std::string describe_json(const Json& value) {
  switch (value.type()) {
  case Json::value_t::null: return "null";
  case Json::value_t::boolean: return value.get<bool>() ? "boolean true" : "boolean false";
  case Json::value_t::string: {
    std::string text = value.dump();
    if (text.size() > 42) text = text.substr(0, 38) + "...\"";
    return "string " + text;
  }
  case Json::value_t::number_integer:
  case Json::value_t::number_unsigned: return "number " + value.dump();
  case Json::value_t::number_float: return "number " + format_number(value.get<double>());
  case Json::value_t::object: return "an object";
  case Json::value_t::array:
    return value.empty() ? "an empty array"
                         : "an array of " + std::to_string(value.size()) +
                               (value.size() == 1 ? " element" : " elements");
  default: return value.type_name();
  }
}

// ---- JsonReader ----------------------------------------------------------------

JsonReader::JsonReader(const Json& value, const std::string& filename)
    : value_(&value), filename_(&filename) {}

JsonReader::JsonReader(const Json& value, const std::string& filename, std::string path)
    : value_(&value), filename_(&filename), path_(std::move(path)) {}

void JsonReader::fail(std::string_view problem) const {
  throw_input_error(*filename_, path_.empty() ? "(root)" : path_, problem);
}

void JsonReader::expect_object() const {
  if (!value_->is_object()) fail("expected an object, got " + describe_json(*value_));
}

void JsonReader::expect_array() const {
  if (!value_->is_array()) fail("expected an array, got " + describe_json(*value_));
}

double JsonReader::as_finite_number() const {
  if (!value_->is_number()) fail("expected a number, got " + describe_json(*value_));
  double number = value_->get<double>();
  if (!std::isfinite(number)) fail("must be a finite number, got " + format_number(number));
  return number;
}

float JsonReader::as_float() const {
  double number = as_finite_number();
  if (std::abs(number) > std::numeric_limits<float>::max())
    fail("number too large for single precision, got " + format_number(number));
  return static_cast<float>(number);
}

uint32_t JsonReader::as_uint32(uint32_t min, uint32_t max) const {
  if (!value_->is_number()) fail("expected an integer, got " + describe_json(*value_));
  if (value_->is_number_float()) {
    double number = as_finite_number();
    if (number != std::floor(number)) fail("must be an integer, got " + format_number(number));
    if (number < min) fail("must be >= " + std::to_string(min) + ", got " + format_number(number));
    if (number > max) fail("must be <= " + std::to_string(max) + ", got " + format_number(number));
    return static_cast<uint32_t>(number);
  }
  if (value_->is_number_integer() && !value_->is_number_unsigned()) { // negative
    auto number = value_->get<int64_t>();
    if (number < 0 || static_cast<uint64_t>(number) < min)
      fail("must be >= " + std::to_string(min) + ", got " + std::to_string(number));
  }
  auto number = value_->get<uint64_t>();
  if (number < min) fail("must be >= " + std::to_string(min) + ", got " + std::to_string(number));
  if (number > max) fail("must be <= " + std::to_string(max) + ", got " + std::to_string(number));
  return static_cast<uint32_t>(number);
}

bool JsonReader::as_bool() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + describe_json(*value_));
  return value_->get<bool>();
}

std::string JsonReader::as_string() const {
  if (!value_->is_string()) fail("expected a string, got " + describe_json(*value_));
  return value_->get<std::string>();
}

std::string JsonReader::as_enum(std::initializer_list<std::string_view> choices) const {
  std::string value = as_string();
  if (std::find(choices.begin(), choices.end(), value) != choices.end()) return value;
  std::string list;
  for (std::string_view choice : choices)
    list += (list.empty() ? "" : ", ") + std::string(choice);
  fail("unknown value " + Json(value).dump() + " (expected one of: " + list + ")");
}

void JsonReader::expect_array_of(std::size_t n, std::string_view what) const {
  if (!value_->is_array() || value_->size() != n)
    fail("expected an array of " + std::to_string(n) + " " + std::string(what) + ", got " +
         describe_json(*value_));
}

glm::vec3 JsonReader::as_vec3() const {
  expect_array_of(3, "numbers");
  return {element(0).as_float(), element(1).as_float(), element(2).as_float()};
}

glm::vec3 JsonReader::as_color() const {
  glm::vec3 color = as_vec3();
  for (int i = 0; i < 3; ++i)
    if (color[i] < 0) element(i).fail("must be >= 0, got " + format_number(color[i]));
  return color;
}

JsonReader JsonReader::element(std::size_t i) const {
  return JsonReader((*value_)[i], *filename_, append_index(path_, i));
}

void JsonReader::expect_keys(std::span<const std::string_view> allowed) const {
  expect_object();
  for (const auto& [key, value] : value_->items()) {
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string list;
    for (std::string_view name : allowed)
      list += (list.empty() ? "" : ", ") + std::string(name);
    throw_input_error(*filename_, member_path(key), "unknown key (expected one of: " + list + ")");
  }
}

bool JsonReader::has(std::string_view key) const {
  expect_object();
  return value_->contains(key);
}

JsonReader JsonReader::required(std::string_view key) const {
  if (auto member = optional(key)) return *member;
  throw_input_error(*filename_, member_path(key), "missing required field");
}

std::optional<JsonReader> JsonReader::optional(std::string_view key) const {
  expect_object();
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonReader(*it, *filename_, member_path(key));
}

std::vector<std::pair<std::string, JsonReader>> JsonReader::members() const {
  expect_object();
  std::vector<std::pair<std::string, JsonReader>> result;
  for (const auto& [key, value] : value_->items())
    result.emplace_back(key, JsonReader(value, *filename_, member_path(key)));
  return result;
}

float JsonReader::optional_float(std::string_view key, float fallback) const {
  auto member = optional(key);
  return member ? member->as_float() : fallback;
}

uint32_t JsonReader::optional_uint32(std::string_view key, uint32_t fallback, uint32_t min,
                                     uint32_t max) const {
  auto member = optional(key);
  return member ? member->as_uint32(min, max) : fallback;
}

glm::vec3 JsonReader::optional_vec3(std::string_view key, glm::vec3 fallback) const {
  auto member = optional(key);
  return member ? member->as_vec3() : fallback;
}

glm::vec3 JsonReader::optional_color(std::string_view key, glm::vec3 fallback) const {
  auto member = optional(key);
  return member ? member->as_color() : fallback;
}

std::string JsonReader::member_path(std::string_view key) const { return append_key(path_, key); }

float positive_float(const JsonReader& reader) {
  float value = reader.as_float();
  if (!(value > 0)) reader.fail("must be > 0, got " + format_number(value));
  return value;
}

} // namespace vkray
