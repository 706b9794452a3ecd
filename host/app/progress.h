// progress.h — the progress line on stderr, and Ctrl-C.
#pragma once

#include <chrono>
#include <cstdint>

namespace vkray::app {

/// One line, rewritten in place on a terminal, at most a few times a second.
class Progress {
public:
  explicit Progress(uint32_t total_spp);
  /// Reports `done` of the total samples per pixel.
  void update(uint32_t done);
  /// Ends the line (if one was drawn).
  void finish();

private:
  uint32_t total_;
  bool tty_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_, last_;
};

/// Installs a SIGINT/SIGTERM handler that only sets a flag.
void install_interrupt_handler();
/// True once Ctrl-C (or SIGTERM) has arrived.
bool interrupted();

} // namespace vkray::app
