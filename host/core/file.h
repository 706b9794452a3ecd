// file.h — reading a whole input file, with the error a user can act on.
#pragma once

#include <filesystem>
#include <string>

namespace vkray {

/// Throws as read_input_file() does when `path` cannot be opened for reading.
void check_input_file(const std::filesystem::path& path, const std::string& filename);

/// The bytes of `path`; throws InputError "FILENAME: cannot open file: reason"
/// (or "cannot read file"), FILENAME being the path as the user gave it.
std::string read_input_file(const std::filesystem::path& path, const std::string& filename);

} // namespace vkray
