// ply_check.cpp — the PLY header parser and data walker behind check_ply().
#include "io/ply_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/error.h"

namespace vkray {

namespace {

/// The PLY types, in the order of `type_infos`.
enum class Type { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct TypeInfo {
  std::string_view name, alias;
  std::size_t size;
  bool is_signed, is_integer;
};
constexpr TypeInfo type_infos[] = {
    {"char", "int8", 1, true, true},      {"uchar", "uint8", 1, false, true},
    {"short", "int16", 2, true, true},    {"ushort", "uint16", 2, false, true},
    {"int", "int32", 4, true, true},      {"uint", "uint32", 4, false, true},
    {"float", "float32", 4, true, false}, {"double", "float64", 8, true, false}};

const TypeInfo& info(Type type) { return type_infos[static_cast<std::size_t>(type)]; }
std::size_t type_size(Type type) { return info(type).size; }
bool is_integer(Type type) { return info(type).is_integer; }

int64_t type_min(Type type) {
  return info(type).is_signed ? -(int64_t{1} << (8 * type_size(type) - 1)) : 0;
}
int64_t type_max(Type type) {
  return (int64_t{1} << (8 * type_size(type) - (info(type).is_signed ? 1 : 0))) - 1;
}

struct Property {
  std::string name;
  Type type = Type::float32; ///< the value's type, or each list item's
  bool is_list = false;
  Type count_type = Type::uint8;
  bool is_face_indices = false; ///< face.vertex_indices: checked against the vertex count
};

struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, little_endian, big_endian };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  uint64_t vertex_count = 0;
  std::size_t data_offset = 0; ///< the byte after the end_header line
  std::size_t data_line = 1;   ///< that byte's line number
};

[[noreturn]] void fail(const std::string& filename, std::size_t line, const std::string& problem) {
  throw InputError(filename + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " +
                   problem);
}

/// `text` in quotes for a message: at most 40 characters, odd bytes as \xNN.
std::string quoted(std::string_view text) {
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < 40; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      constexpr char hex[] = "0123456789abcdef";
      out += {'\\', 'x', hex[c >> 4], hex[c & 15]};
    }
  }
  return out + (text.size() > 40 ? "...'" : "'");
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  constexpr std::string_view spaces = " \t\r\v\f";
  std::size_t pos = line.find_first_not_of(spaces);
  while (pos != std::string_view::npos) {
    std::size_t end = std::min(line.find_first_of(spaces, pos), line.size());
    words.push_back(line.substr(pos, end - pos));
    pos = line.find_first_not_of(spaces, end);
  }
  return words;
}

/// Reads the text of `data` line by line, counting lines from 1.
class LineReader {
public:
  LineReader(std::string_view data, std::size_t offset, std::size_t line)
      : data_(data), pos_(offset), line_(line - 1) {}
  /// The next line without its '\n', or nullopt at the end of the data.
  std::optional<std::string_view> next() {
    if (pos_ >= data_.size()) return std::nullopt;
    std::size_t end = std::min(data_.find('\n', pos_), data_.size());
    std::string_view text = data_.substr(pos_, end - pos_);
    ended_ = end < data_.size();
    pos_ = std::min(end + 1, data_.size());
    ++line_;
    return text;
  }
  /// Did the last line end with '\n' (rather than with the data)?
  bool ended() const { return ended_; }
  std::size_t line() const { return line_; }
  std::size_t offset() const { return pos_; }

private:
  std::string_view data_;
  std::size_t pos_;
  std::size_t line_;
  bool ended_ = true;
};

std::optional<Type> parse_type(std::string_view word) {
  for (std::size_t i = 0; i < std::size(type_infos); ++i)
    if (word == type_infos[i].name || word == type_infos[i].alias) return static_cast<Type>(i);
  return std::nullopt;
}

Type expect_type(std::string_view word, const std::string& filename, std::size_t line) {
  if (auto type = parse_type(word)) return *type;
  fail(filename, line, "unknown property type " + quoted(word));
}

Header parse_header(std::string_view data, const std::string& filename) {
  LineReader lines(data, 0, 1);
  auto first = lines.next();
  if (!first || split_words(*first) != std::vector<std::string_view>{"ply"})
    fail(filename, 0, "not a PLY file (the first line is not \"ply\")");
  Header header;
  bool have_format = false;
  std::unordered_set<std::string> element_names, property_names; // of the last element
  while (true) {
    auto text = lines.next();
    if (!text) fail(filename, 0, "the header has no end_header line (truncated?)");
    const std::size_t line = lines.line();
    if (!lines.ended()) fail(filename, 0, "the header has no end_header line (truncated?)");
    const std::vector<std::string_view> words = split_words(*text);
    if (words.empty()) fail(filename, line, "blank line in the header");
    const std::string_view keyword = words[0];
    // assimp splits header words on spaces and tabs only: another control
    // character (a vertical tab, say) would make it read another header than
    // this check does, and trip its asserts
    if (keyword == "format" || keyword == "element" || keyword == "property")
      for (char c : *text)
        if ((static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
          fail(filename, line, "a control character (code " + std::to_string(int(static_cast<unsigned char>(c))) +
                                   ") in the header");
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      if (words.size() != 1) fail(filename, line, "unexpected words after end_header");
      break;
    }
    if (keyword == "format") {
      if (have_format) fail(filename, line, "a second format line");
      if (words.size() != 3 || words[2] != "1.0")
        fail(filename, line,
             "expected \"format ascii|binary_little_endian|binary_big_endian 1.0\"");
      if (words[1] == "ascii")
        header.format = Format::ascii;
      else if (words[1] == "binary_little_endian")
        header.format = Format::little_endian;
      else if (words[1] == "binary_big_endian")
        header.format = Format::big_endian;
      else
        fail(filename, line, "unknown format " + quoted(words[1]));
      have_format = true;
    } else if (keyword == "element") {
      if (words.size() != 3) fail(filename, line, "expected \"element NAME COUNT\"");
      Element element{std::string(words[1]), 0, {}};
      auto [end, error] =
          std::from_chars(words[2].data(), words[2].data() + words[2].size(), element.count);
      if (error != std::errc() || end != words[2].data() + words[2].size() ||
          element.count > std::numeric_limits<uint32_t>::max())
        fail(filename, line,
             "element count " + quoted(words[2]) + " is not a number up to 2^32 - 1");
      // sets, not scans: a header of 100,000 names must stay linear
      if (!element_names.insert(element.name).second)
        fail(filename, line, "a second element " + quoted(words[1]));
      property_names.clear();
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail(filename, line, "a property before any element");
      Element& element = header.elements.back();
      Property property;
      if (words.size() == 5 && words[1] == "list") {
        property.is_list = true;
        property.count_type = expect_type(words[2], filename, line);
        property.type = expect_type(words[3], filename, line);
        if (!is_integer(property.count_type))
          fail(filename, line, "a list's count type must be an integer type");
      } else if (words.size() == 3) {
        property.type = expect_type(words[1], filename, line);
      } else {
        fail(filename, line,
             "expected \"property TYPE NAME\" or \"property list COUNT_TYPE TYPE NAME\"");
      }
      property.name = std::string(words.back());
      if (!property_names.insert(property.name).second)
        fail(filename, line,
             "a second property " + quoted(property.name) + " in element " + quoted(element.name));
      property.is_face_indices =
          element.name == "face" && property.is_list &&
          (property.name == "vertex_indices" || property.name == "vertex_index");
      if (property.is_face_indices && !is_integer(property.type))
        fail(filename, line, "face vertex indices must have an integer type");
      element.properties.push_back(std::move(property));
    } else {
      fail(filename, line, "unknown header keyword " + quoted(keyword));
    }
  }
  if (!have_format) fail(filename, 0, "the header has no format line");
  bool have_vertex = false;
  for (const Element& element : header.elements) {
    if (element.properties.empty())
      fail(filename, 0, "element " + quoted(element.name) + " has no properties");
    if (element.name != "vertex") continue;
    auto has = [&](std::string_view name) {
      return std::any_of(element.properties.begin(), element.properties.end(),
                         [&](const Property& p) { return p.name == name && !p.is_list; });
    };
    have_vertex = has("x") && has("y") && has("z");
    header.vertex_count = element.count;
  }
  if (!have_vertex) fail(filename, 0, "no \"vertex\" element with x, y and z properties");
  header.data_offset = lines.offset();
  header.data_line = lines.line() + 1;
  return header;
}

std::string face_index_problem(int64_t index, uint64_t vertex_count) {
  return "vertex index " + std::to_string(index) + " is out of range (the file has " +
         std::to_string(vertex_count) + " vertices)";
}

/// The ascii value `word` of type `type`; integers are returned, floats only checked.
int64_t parse_ascii(std::string_view word, Type type, const std::string& filename,
                    std::size_t line) {
  if (!word.empty() && word[0] == '+') word.remove_prefix(1);
  const char* end = word.data() + word.size();
  if (is_integer(type)) {
    int64_t value = 0;
    auto [stop, error] = std::from_chars(word.data(), end, value);
    if (error != std::errc() || stop != end || word.empty())
      fail(filename, line, quoted(word) + " is not an integer");
    if (value < type_min(type) || value > type_max(type))
      fail(filename, line, std::to_string(value) + " is out of range for its type");
    return value;
  }
  double value = 0;
  auto [stop, error] = std::from_chars(word.data(), end, value);
  if (error != std::errc() || stop != end || word.empty() || !std::isfinite(value))
    fail(filename, line, quoted(word) + " is not a finite number");
  return 0;
}

void check_ascii_data(std::string_view data, const Header& header, const std::string& filename) {
  // assimp misreads some blank lines (two in a row, or "\r\n"), so none may
  // come before the end of the data.
  LineReader lines(data, header.data_offset, header.data_line);
  for (const Element& element : header.elements) {
    for (uint64_t i = 0; i < element.count; ++i) {
      auto text = lines.next();
      if (!text)
        fail(filename, 0,
             "the data ends after " + std::to_string(i) + " of the " +
                 std::to_string(element.count) + " " + quoted(element.name) +
                 " elements (truncated?)");
      const std::vector<std::string_view> words = split_words(*text);
      if (words.empty())
        fail(filename, lines.line(), "blank line in the data (one element per line)");
      std::size_t w = 0;
      auto take = [&](Type type, const Property& property) {
        if (w >= words.size())
          fail(filename, lines.line(),
               "too few values for element " + quoted(element.name) + " (property " +
                   quoted(property.name) + " is missing)");
        return parse_ascii(words[w++], type, filename, lines.line());
      };
      for (const Property& property : element.properties) {
        if (!property.is_list) {
          take(property.type, property);
          continue;
        }
        const int64_t count = take(property.count_type, property);
        if (count < 0) fail(filename, lines.line(), "negative list count " + std::to_string(count));
        if (property.is_face_indices && count < 3)
          fail(filename, lines.line(),
               "a face with " + std::to_string(count) + " vertices (fewer than 3)");
        for (int64_t k = 0; k < count; ++k) {
          const int64_t value = take(property.type, property);
          if (property.is_face_indices &&
              (value < 0 || static_cast<uint64_t>(value) >= header.vertex_count))
            fail(filename, lines.line(), face_index_problem(value, header.vertex_count));
        }
      }
      if (w != words.size())
        fail(filename, lines.line(),
             "more values than element " + quoted(element.name) +
                 " has properties (one element per line)");
    }
  }
  while (auto text = lines.next())
    if (!split_words(*text).empty()) fail(filename, lines.line(), "data after the last element");
}

/// The integer of type `type` at `bytes`, stored in the file's byte order.
int64_t read_binary_integer(const char* bytes, Type type, bool big_endian) {
  const std::size_t size = type_size(type);
  uint64_t value = 0;
  for (std::size_t i = 0; i < size; ++i)
    value = value << 8 | static_cast<unsigned char>(bytes[big_endian ? i : size - 1 - i]);
  const uint64_t sign_bit = uint64_t{1} << (8 * size - 1);
  if (info(type).is_signed && (value & sign_bit) != 0)
    return static_cast<int64_t>(value) - static_cast<int64_t>(sign_bit << 1);
  return static_cast<int64_t>(value);
}

void check_binary_data(std::string_view data, const Header& header, const std::string& filename) {
  const bool big_endian = header.format == Format::big_endian;
  std::size_t pos = header.data_offset;
  for (const Element& element : header.elements) {
    auto truncated = [&](uint64_t complete) {
      fail(filename, 0,
           "the data ends after " + std::to_string(complete) + " of the " +
               std::to_string(element.count) + " " + quoted(element.name) +
               " elements (truncated?)");
    };
    const bool fixed = std::none_of(element.properties.begin(), element.properties.end(),
                                    [](const Property& p) { return p.is_list; });
    if (fixed) { // every element has the same size: no need to walk them
      std::size_t size = 0;
      for (const Property& property : element.properties)
        size += type_size(property.type);
      const uint64_t available = (data.size() - pos) / size;
      if (available < element.count) truncated(available);
      pos += static_cast<std::size_t>(element.count) * size;
      continue;
    }
    for (uint64_t i = 0; i < element.count; ++i) {
      for (const Property& property : element.properties) {
        const std::size_t size = type_size(property.type);
        if (!property.is_list) {
          if (data.size() - pos < size) truncated(i);
          pos += size;
          continue;
        }
        const std::size_t count_size = type_size(property.count_type);
        if (data.size() - pos < count_size) truncated(i);
        const int64_t count =
            read_binary_integer(data.data() + pos, property.count_type, big_endian);
        pos += count_size;
        if (count < 0)
          fail(filename, 0,
               quoted(element.name) + " element " + std::to_string(i) +
                   " (counting from 0): negative list count " + std::to_string(count));
        if (property.is_face_indices && count < 3)
          fail(filename, 0,
               "face " + std::to_string(i) + " (counting from 0) has " + std::to_string(count) +
                   " vertices (fewer than 3)");
        if (static_cast<uint64_t>(count) > (data.size() - pos) / size) truncated(i);
        for (int64_t k = 0; k < count; ++k, pos += size) {
          if (!property.is_face_indices) continue;
          const int64_t value = read_binary_integer(data.data() + pos, property.type, big_endian);
          if (value < 0 || static_cast<uint64_t>(value) >= header.vertex_count)
            fail(filename, 0,
                 "face " + std::to_string(i) +
                     " (counting from 0): " + face_index_problem(value, header.vertex_count));
        }
      }
    }
  }
  if (pos != data.size())
    fail(filename, 0,
         std::to_string(data.size() - pos) +
             " bytes after the last element (the data does not match the header)");
}

} // namespace

void check_ply(std::string_view data, const std::string& filename) {
  const Header header = parse_header(data, filename);
  if (header.format == Format::ascii)
    check_ascii_data(data, header, filename);
  else
    check_binary_data(data, header, filename);
}

} // namespace vkray
