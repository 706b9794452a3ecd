// xml_reader.cpp — see xml_reader.h.
#include "io/xml_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <cctype>
#include <optional>

#include "core/error.h"

namespace vkray {

namespace {

std::string_view trim(std::string_view s) {
  const char* space = " \t\r\n";
  size_t first = s.find_first_not_of(space);
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(space) - first + 1);
}

std::vector<std::string_view> tokens(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    size_t start = i;
    while (i < s.size() && !std::isspace(static_cast<unsigned char>(s[i]))) ++i;
    if (i > start) out.push_back(s.substr(start, i - start));
  }
  return out;
}

/// A finite float, or nullopt.
std::optional<float> to_float(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0;
  auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value) ||
      std::fabs(value) > 3.4e38)
    return std::nullopt;
  return float(value);
}

} // namespace

XmlFile::XmlFile(std::string text, std::string filename, std::filesystem::path directory)
    : text_(std::move(text)), filename_(std::move(filename)), directory_(std::move(directory)) {
  line_starts_.push_back(0);
  for (size_t i = 0; i < text_.size(); ++i)
    if (text_[i] == '\n') line_starts_.push_back(i + 1);
  pugi::xml_parse_result result =
      document_.load_buffer(text_.data(), text_.size(), pugi::parse_default, pugi::encoding_utf8);
  if (!result) {
    std::string reason = result.description();
    throw InputError(filename_ + ":" + std::to_string(line_of(result.offset)) +
                     ": malformed XML: " + reason);
  }
}

int XmlFile::line_of(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  // the end of the file is on its last line, not after its final newline
  if (!text_.empty() && size_t(offset) >= text_.size()) offset = std::ptrdiff_t(text_.size() - 1);
  auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), size_t(offset));
  return int(it - line_starts_.begin());
}

std::string XmlFile::element_path(pugi::xml_node node) {
  std::vector<std::string> steps;
  for (; node && node.type() == pugi::node_element; node = node.parent()) {
    std::string step = node.name();
    if (pugi::xml_attribute id = node.attribute("id")) step += std::string("[id=") + id.value() + "]";
    steps.push_back(step);
  }
  std::string path;
  for (auto it = steps.rbegin(); it != steps.rend(); ++it) path += (path.empty() ? "" : "/") + *it;
  return path;
}

std::string XmlFile::where(pugi::xml_node node) const {
  return filename_ + ":" + std::to_string(line_of(node.offset_debug())) + ": " +
         element_path(node) + ": ";
}

void XmlFile::fail(pugi::xml_node node, std::string_view problem) const {
  throw InputError(where(node) + std::string(problem));
}

void XmlFile::warn(pugi::xml_node node, std::string_view problem) {
  warnings_.push_back(where(node) + std::string(problem));
}

void XmlFile::expect_children(pugi::xml_node node,
                              std::initializer_list<const char*> allowed) const {
  for (pugi::xml_node child : node.children()) {
    if (child.type() != pugi::node_element) continue;
    if (std::any_of(allowed.begin(), allowed.end(),
                    [&](const char* a) { return std::strcmp(a, child.name()) == 0; }))
      continue;
    std::string list;
    for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
    fail(child, "unknown element <" + std::string(child.name()) + "> (expected one of: " +
                    (list.empty() ? "none" : list) + ")");
  }
}

pugi::xml_node XmlFile::required(pugi::xml_node node, const char* name) const {
  pugi::xml_node child = node.child(name);
  if (!child) fail(node, "missing <" + std::string(name) + ">");
  return child;
}

std::vector<float> XmlFile::floats(pugi::xml_node node) const {
  std::vector<float> out;
  for (std::string_view token : tokens(node.child_value())) {
    std::optional<float> value = to_float(token);
    if (!value) fail(node, "expected a number, got '" + std::string(token) + "'");
    out.push_back(*value);
  }
  return out;
}

std::vector<float> XmlFile::floats(pugi::xml_node node, size_t count) const {
  std::vector<float> out = floats(node);
  if (out.size() != count)
    fail(node, "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") +
                   ", got " + std::to_string(out.size()));
  return out;
}

float XmlFile::number(pugi::xml_node node) const { return floats(node, 1)[0]; }

glm::vec3 XmlFile::vec3(pugi::xml_node node) const {
  std::vector<float> v = floats(node, 3);
  return {v[0], v[1], v[2]};
}

glm::vec4 XmlFile::vec4(pugi::xml_node node) const {
  std::vector<float> v = floats(node, 4);
  return {v[0], v[1], v[2], v[3]};
}

std::vector<int64_t> XmlFile::integers(pugi::xml_node node) const {
  std::vector<int64_t> out;
  for (std::string_view token : tokens(node.child_value())) {
    int64_t value = 0;
    std::string_view t = token;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (error != std::errc() || end != t.data() + t.size())
      fail(node, "expected an integer, got '" + std::string(token) + "'");
    out.push_back(value);
  }
  return out;
}

int64_t XmlFile::integer(pugi::xml_node node) const {
  std::vector<int64_t> v = integers(node);
  if (v.size() != 1) fail(node, "expected 1 integer, got " + std::to_string(v.size()));
  return v[0];
}

bool XmlFile::boolean(pugi::xml_node node) const {
  std::string t = text(node);
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  fail(node, "expected true or false, got '" + t + "'");
}

std::string XmlFile::text(pugi::xml_node node) const {
  return std::string(trim(node.child_value()));
}

float XmlFile::number_attribute(pugi::xml_node node, const char* name, float fallback) const {
  pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  std::optional<float> value = to_float(trim(a.value()));
  if (!value)
    fail(node, "attribute " + std::string(name) + ": expected a number, got '" + a.value() + "'");
  return *value;
}

int64_t XmlFile::integer_attribute(pugi::xml_node node, const char* name, int64_t fallback) const {
  pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  std::string_view t = trim(a.value());
  int64_t value = 0;
  auto [end, error] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (t.empty() || error != std::errc() || end != t.data() + t.size())
    fail(node, "attribute " + std::string(name) + ": expected an integer, got '" + a.value() + "'");
  return value;
}

bool XmlFile::boolean_attribute(pugi::xml_node node, const char* name, bool fallback) const {
  pugi::xml_attribute a = node.attribute(name);
  if (!a) return fallback;
  std::string_view t = trim(a.value());
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  fail(node, "attribute " + std::string(name) + ": expected true or false, got '" + a.value() + "'");
}

} // namespace vkray
