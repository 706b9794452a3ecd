// file.cpp — see file.h.
#include "core/file.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/error.h"

namespace vkray {

namespace {

std::ifstream open_input(const std::filesystem::path& path, const std::string& filename) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error))
    throw InputError(filename + ": cannot open file: it is a directory");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::string reason = errno != 0 ? std::string(": ") + std::strerror(errno) : "";
    throw InputError(filename + ": cannot open file" + reason);
  }
  return in;
}

} // namespace

void check_input_file(const std::filesystem::path& path, const std::string& filename) {
  open_input(path, filename);
}

std::string read_input_file(const std::filesystem::path& path, const std::string& filename) {
  std::ifstream in = open_input(path, filename);
  std::string data{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw InputError(filename + ": cannot read file");
  return data;
}

} // namespace vkray
