// fuzz_target.h — what each importer's fuzz target shares (README.md).
//
// A target defines LLVMFuzzerTestOneInput() and calls fuzz_importer() with
// the importer on the input: an InputError is the importer rejecting bad
// input, as it should; anything else (another exception, a crash, a hang, a
// leak, a sanitizer report) is a bug, and escapes to libFuzzer, or to the
// seed replay driver (replay_main.cpp) when the target is built without it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include <unistd.h>

#include "core/error.h"

namespace vkray::fuzz {

/// Runs `import` and swallows the InputError with which it rejects bad input.
/// The importers' memory limits are those of VKRAY_MAX_MEMORY=512M unless a
/// target set its own (core/limits.h): at the default 8 GiB an image header
/// may declare 268M pixels, and an image of 10,000,000 x 20 (a 23-byte PPM
/// header fuzz.image found) was read into 3.2 GB, past libFuzzer's
/// -rss_limit_mb=2048; at 512M the limit is 16.7M pixels.
template <typename Import> int fuzz_importer(Import&& import) {
  static const bool budget = ::setenv("VKRAY_MAX_MEMORY", "512M", 0) == 0;
  (void)budget;
  try {
    import();
  } catch (const InputError&) {
  }
  return 0;
}

/// The input as a string.
inline std::string_view text_of(const uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// For importers that read a path: a folder of this process under the
/// temporary directory, where the input is written as one file. Files
/// placed beside it (an OBJ's MTL library) are found as the importer would
/// find them beside a real file.
class InputFile {
public:
  /// The input will be written to "<tmp>/vkray-fuzz-NAME-PID/input.EXTENSION".
  InputFile(const std::string& name, const std::string& extension)
      : dir_(std::filesystem::temp_directory_path() /
             ("vkray-fuzz-" + name + "-" + std::to_string(::getpid()))),
        path_(dir_ / ("input." + extension)) {
    std::filesystem::create_directories(dir_);
  }
  ~InputFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  /// Copies `file` into the folder (once, before fuzzing).
  void add_beside(const std::filesystem::path& file) const {
    std::filesystem::copy_file(file, dir_ / file.filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
  /// Writes the input; returns its path.
  const std::filesystem::path& write(const uint8_t* data, std::size_t size) const {
    std::ofstream(path_, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path_;
  }

private:
  std::filesystem::path dir_, path_;
};

} // namespace vkray::fuzz
