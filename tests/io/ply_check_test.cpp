// ply_check_test.cpp — check_ply(): well-formed PLY passes; each malformed
// header or data gives its message, with the line for text.
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/ply_check.h"

namespace vkray {
namespace {

const std::string header_start = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                                 "property float y\nproperty float z\n";
const std::string face_header = "element face 1\nproperty list uchar int vertex_indices\n";
const std::string triangle_data = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
/// A well-formed ascii triangle; its data starts on line 10.
const std::string triangle = header_start + face_header + "end_header\n" + triangle_data;

/// The message of the InputError that check_ply(`data`) throws ("" if none).
std::string check_error(const std::string& data) {
  try {
    check_ply(data, "m.ply");
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(PlyCheck, AcceptsWellFormedFiles) {
  EXPECT_EQ(check_error(triangle), "");
  // CRLF, comments, other elements and types, '+' signs, blank lines at the end
  EXPECT_EQ(
      check_error(
          "ply\r\nformat ascii 1.0\r\ncomment hi\r\nobj_info x\r\nelement vertex 3\r\n"
          "property double x\r\nproperty float32 y\r\nproperty float z\r\nproperty uint8 red\r\n"
          "element face 1\r\nproperty list uint8 uint32 vertex_index\r\nelement edge 1\r\n"
          "property int16 a\r\nend_header\r\n0 0 0 255\r\n+1 0 1e-3 0\r\n 0\t1 0 7 \r\n"
          "3 0 1 2\r\n-7\r\n\r\n \n"),
      "");
  EXPECT_EQ(check_error("ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
                        "property float y\nproperty float z\nend_header\n"),
            "");
}

TEST(PlyCheck, HeaderErrors) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "m.ply: not a PLY file (the first line is not \"ply\")"},
      {"PLY\n", "m.ply: not a PLY file (the first line is not \"ply\")"},
      {"ply\nformat ascii 1.0\nelement vertex 3\npro",
       "m.ply: the header has no end_header line (truncated?)"},
      {"ply\nformat ascii 1.0\n", "m.ply: the header has no end_header line (truncated?)"},
      {"ply\nformat ascii 2.0\n",
       "m.ply:2: expected \"format ascii|binary_little_endian|binary_big_endian 1.0\""},
      {"ply\nformat text 1.0\n", "m.ply:2: unknown format 'text'"},
      {"ply\nformat ascii 1.0\nformat ascii 1.0\n", "m.ply:3: a second format line"},
      {"ply\nformat ascii 1.0\nproperty float x\n", "m.ply:3: a property before any element"},
      {"ply\nformat ascii 1.0\nelement vertex -1\n",
       "m.ply:3: element count '-1' is not a number up to 2^32 - 1"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty real x\n",
       "m.ply:4: unknown property type 'real'"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty list float int x\n",
       "m.ply:4: a list's count type must be an integer type"},
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float x\n",
       "m.ply:5: a second property 'x' in element 'vertex'"},
      {"ply\nformat ascii 1.0\nelement face 1\nproperty list uchar float vertex_indices\n",
       "m.ply:4: face vertex indices must have an integer type"},
      {"ply\nformat ascii 1.0\n\n", "m.ply:3: blank line in the header"},
      {"ply\nformat ascii 1.0\nbogus\n", "m.ply:3: unknown header keyword 'bogus'"},
      {"ply\nformat ascii 1.0\n\x01\xff\n", "m.ply:3: unknown header keyword '\\x01\\xff'"},
      // the fuzzer's find: assimp reads "\v\vuchar" as another header, and asserts
      {"ply\nformat ascii 1.0\nelement vertex 3\nproperty \v\vuchar red\n",
       "m.ply:4: a control character (code 11) in the header"},
      {"ply\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
       "m.ply: the header has no format line"},
      {"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n",
       "m.ply: no \"vertex\" element with x, y and z properties"},
      {header_start + "element face 1\nend_header\n", "m.ply: element 'face' has no properties"},
  };
  for (const auto& [data, message] : cases)
    EXPECT_EQ(check_error(data), message) << data;
}

TEST(PlyCheck, AsciiDataErrors) {
  const std::string head = header_start + face_header + "end_header\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0 0 0\n1 0 0\n", "m.ply: the data ends after 2 of the 3 'vertex' elements (truncated?)"},
      {"0 0 0\n1 0 0\n0 1 0\n",
       "m.ply: the data ends after 0 of the 1 'face' elements (truncated?)"},
      {"0 0 0\n\n1 0 0\n0 1 0\n3 0 1 2\n",
       "m.ply:11: blank line in the data (one element per line)"},
      {"0 0 0\n1 0\n0 1 0\n3 0 1 2\n",
       "m.ply:11: too few values for element 'vertex' (property 'z' is missing)"},
      {"0 0 0 1 0 0\n0 1 0\n3 0 1 2\n",
       "m.ply:10: more values than element 'vertex' has properties (one element per line)"},
      {"0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n", "m.ply:11: 'x' is not a finite number"},
      {"0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", "m.ply:11: 'nan' is not a finite number"},
      {"0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", "m.ply:13: '2.5' is not an integer"},
      {"0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n", "m.ply:13: 256 is out of range for its type"},
      {"0 0 0\n1 0 0\n0 1 0\n2 0 1\n", "m.ply:13: a face with 2 vertices (fewer than 3)"},
      {"0 0 0\n1 0 0\n0 1 0\n3 0 1 -1\n",
       "m.ply:13: vertex index -1 is out of range (the file has 3 vertices)"},
      {"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 0 0\n", "m.ply:14: data after the last element"},
  };
  for (const auto& [data, message] : cases)
    EXPECT_EQ(check_error(head + data), message) << data;
}

/// A binary triangle file with the face's list count `count` and then `tail`.
std::string binary_triangle(char count, const std::string& tail, bool big_endian = false) {
  std::string data =
      std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list char ushort vertex_indices\nend_header\n";
  data += std::string(36, '\0'); // three vertices at the origin
  data += count;
  return data + tail;
}

TEST(PlyCheck, BinaryDataErrors) {
  const std::string indices_le("\0\0\1\0\2\0", 6), indices_be("\0\0\0\1\0\2", 6);
  EXPECT_EQ(check_error(binary_triangle(3, indices_le)), "");
  EXPECT_EQ(check_error(binary_triangle(3, indices_be, true)), "");
  EXPECT_EQ(check_error(binary_triangle(3, indices_le.substr(0, 5))),
            "m.ply: the data ends after 0 of the 1 'face' elements (truncated?)");
  EXPECT_EQ(check_error(binary_triangle(3, indices_le).substr(0, 180)),
            "m.ply: the data ends after 0 of the 3 'vertex' elements (truncated?)");
  EXPECT_EQ(check_error(binary_triangle(3, indices_le + "xy")),
            "m.ply: 2 bytes after the last element (the data does not match the header)");
  EXPECT_EQ(check_error(binary_triangle(-1, "")),
            "m.ply: 'face' element 0 (counting from 0): negative list count -1");
  EXPECT_EQ(check_error(binary_triangle(0, "")),
            "m.ply: face 0 (counting from 0) has 0 vertices (fewer than 3)");
  EXPECT_EQ(
      check_error(binary_triangle(3, std::string("\0\0\1\0\3\0", 6))),
      "m.ply: face 0 (counting from 0): vertex index 3 is out of range (the file has 3 vertices)");
  EXPECT_EQ(
      check_error(binary_triangle(3, std::string("\0\0\0\1\0\3", 6), true)),
      "m.ply: face 0 (counting from 0): vertex index 3 is out of range (the file has 3 vertices)");
}

} // namespace
} // namespace vkray
