// run_vkray.h — the vkray executable run as a user runs it, for the CLI tests:
// its exit status, stdout and stderr.
#pragma once

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#ifndef VKRAY_EXECUTABLE
#error "VKRAY_EXECUTABLE must name the vkray binary"
#endif

namespace vkray::test {

struct VkrayRun {
  int status = -1;  ///< the exit status; -1 if vkray did not exit normally
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `vkray ARGS` (ARGS as shell words), in the folder `cwd` when one is
/// given, with `env` ("NAME=value ...") before the command, capturing stdout
/// and stderr.
inline VkrayRun run_vkray(const std::string& args, const std::filesystem::path& cwd = {},
                          const std::string& env = {}) {
  namespace fs = std::filesystem;
  static int count = 0;
  const fs::path err_file = fs::temp_directory_path() / ("vkray-run-" + std::to_string(::getpid()) + "-" +
                                                         std::to_string(count++) + ".err");
  std::string command = (env.empty() ? "" : env + " ") + std::string(VKRAY_EXECUTABLE) + " " + args +
                        " 2>'" + err_file.string() + "'";
  if (!cwd.empty()) command = "cd '" + cwd.string() + "' && " + command;
  VkrayRun run;
  std::array<char, 4096> buffer;
  FILE* pipe = ::popen(command.c_str(), "r");
  for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;) run.out.append(buffer.data(), n);
  const int raw = ::pclose(pipe);
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  if (FILE* f = std::fopen(err_file.c_str(), "r")) {
    for (size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), f)) > 0;) run.err.append(buffer.data(), n);
    std::fclose(f);
  }
  fs::remove(err_file);
  return run;
}

} // namespace vkray::test
