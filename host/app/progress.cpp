// progress.cpp — see progress.h.
#include "app/progress.h"

#include <atomic>
#include <csignal>
#include <cstdio>

#include <unistd.h>

namespace vkray::app {

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_signal(int) { g_interrupted.store(true); }
double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
} // namespace

Progress::Progress(uint32_t total_spp)
    : total_(total_spp), tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

void Progress::update(uint32_t done) {
  double since_last = seconds_since(last_);
  // a terminal gets a live line; a log gets a line every few seconds
  if (tty_ ? since_last < 0.2 : since_last < 5.0) return;
  if (done >= total_ && !drawn_) return; // a short render needs no progress line
  last_ = std::chrono::steady_clock::now();
  double elapsed = seconds_since(start_);
  double fraction = total_ ? double(done) / total_ : 1.0;
  double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
  std::fprintf(stderr, "%svkray: rendering %u/%u spp %3.0f%%  %.1f s, %.1f s left%s",
               tty_ ? "\r" : "", done, total_, 100 * fraction, elapsed, eta, tty_ ? "  " : "\n");
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (drawn_ && tty_) std::fputc('\n', stderr);
  drawn_ = false;
}

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}

bool interrupted() { return g_interrupted.load(); }

} // namespace vkray::app
