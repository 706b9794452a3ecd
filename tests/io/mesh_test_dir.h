// mesh_test_dir.h — for the mesh file tests: a fixture with a fresh
// directory to write files into, and a binary PLY written byte by byte.
#pragma once

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "core/error.h"
#include "io/mesh_file.h"

namespace vkray {

/// A fresh directory per test (and process), removed afterwards.
class MeshFileTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("vkray_mesh_file_test_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Writes `bytes` to DIR/name and returns that path.
  std::filesystem::path write(const std::string& name, const std::string& bytes) {
    const std::filesystem::path path = dir_ / name;
    std::filesystem::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }

  /// The message of the InputError that loading `path` throws ("" if none).
  static std::string load_error(const std::filesystem::path& path) {
    try {
      load_mesh_file(path);
    } catch (const InputError& error) {
      return error.what();
    }
    return "";
  }

  std::filesystem::path dir_;
};

/// A binary PLY, written byte by byte: 5 vertices (x y z u v), a quad and a triangle.
inline std::string binary_ply(bool big_endian) {
  std::string bytes =
      std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\n"
      "property float u\nproperty float v\nelement face 2\n"
      "property list uchar uint vertex_indices\nend_header\n";
  auto put32 = [&](uint32_t word) {
    for (int i = 0; i < 4; ++i)
      bytes += static_cast<char>(word >> (big_endian ? 24 - 8 * i : 8 * i));
  };
  const float vertices[5][5] = {{0, 0, 0, 0, 0},
                                {1, 0, 0, 1, 0},
                                {1, 1, 0, 1, 1},
                                {0, 1, 0, 0, 1},
                                {0.1f, 0.2f, 0.3f, 0.5f, 0.5f}};
  for (const auto& vertex : vertices)
    for (float value : vertex)
      put32(std::bit_cast<uint32_t>(value));
  bytes += '\4';
  for (uint32_t i : {0, 1, 2, 3})
    put32(i);
  bytes += '\3';
  for (uint32_t i : {0, 1, 4})
    put32(i);
  return bytes;
}

} // namespace vkray
