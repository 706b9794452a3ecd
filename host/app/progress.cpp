// progress.cpp — see progress.h.
#include "app/progress.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "core/file.h"

namespace vkray::app {

namespace {

std::atomic<int> g_signal{0};
std::atomic<bool> g_bar_drawn{false}; ///< a progress bar ends the line stderr is on

/// Writes `text` to stderr from a signal handler (write(2) is async-signal-safe).
void write_now(const char* text) {
  size_t length = 0;
  while (text[length] != '\0') ++length;
  while (length > 0) {
    const ssize_t n = ::write(STDERR_FILENO, text, length);
    if (n <= 0) return;
    text += n;
    length -= size_t(n);
  }
}

extern "C" void on_signal(int signal) {
  // a second Ctrl-C: out at once, no temporary file left (only async-signal-safe calls here)
  if (g_signal.exchange(signal) != 0) {
    remove_temporary_files_now();
    _exit(128 + signal);
  }
  // the first: say at once that it was heard, since the samples in flight may take a while
  if (g_bar_drawn.load()) write_now("\n");
  write_now("vkray: stopping after the samples in flight, then writing the image reached "
            "(Ctrl-C again quits at once, writing nothing)\n");
}

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

/// "12.3 s", "4 min 05 s", "1 h 02 min".
std::string duration_text(double s) {
  char text[32];
  if (!std::isfinite(s)) return "?";
  if (s < 60) std::snprintf(text, sizeof(text), "%.1f s", s);
  else if (s < 3600) std::snprintf(text, sizeof(text), "%d min %02d s", int(s) / 60, int(s) % 60);
  else std::snprintf(text, sizeof(text), "%d h %02d min", int(s) / 3600, int(s) / 60 % 60);
  return text;
}

} // namespace

ProgressStyle progress_style(bool quiet) {
  if (quiet) return ProgressStyle::none;
  return isatty(STDERR_FILENO) ? ProgressStyle::bar : ProgressStyle::lines;
}

Progress::Progress(uint32_t first_spp, uint32_t total_spp, uint64_t pixels, ProgressStyle style)
    : first_(first_spp), total_(total_spp), last_done_(first_spp), pixels_(pixels), style_(style),
      start_(Clock::now()), last_draw_(start_), last_update_(start_) {}

void Progress::update(double done) {
  const Clock::time_point now = Clock::now();
  // the sample rate of this batch, smoothed
  const double dt = seconds_between(last_update_, now);
  if (dt > 0 && done > last_done_) {
    const double rate = (done - last_done_) * double(pixels_) / dt;
    rate_ema_ = rate_ema_ > 0 ? 0.3 * rate + 0.7 * rate_ema_ : rate;
  }
  last_update_ = now;
  last_done_ = done;

  if (style_ == ProgressStyle::none) return;
  const double since_draw = seconds_between(last_draw_, now);
  // a terminal: the first update at once, then five a second; a log: every five seconds
  if (style_ == ProgressStyle::bar ? drawn_ && since_draw < 0.2 : since_draw < 5.0) return;
  if (done >= total_ && !drawn_) return; // a short render needs no progress line
  last_draw_ = now;

  const double elapsed = seconds_between(start_, now);
  const double fraction = total_ > first_ ? (done - first_) / double(total_ - first_) : 1.0;
  const double left = rate_ema_ > 0 ? (total_ - done) * double(pixels_) / rate_ema_ : NAN;
  char figures_text[64];
  if (done == std::floor(done)) std::snprintf(figures_text, sizeof(figures_text), "%.0f/%u spp", done, total_);
  else std::snprintf(figures_text, sizeof(figures_text), "%.2f/%u spp", done, total_);
  const std::string figures = figures_text;
  char rate[32];
  std::snprintf(rate, sizeof(rate), "%.2f Msamples/s", rate_ema_ / 1e6);
  if (style_ == ProgressStyle::bar) {
    constexpr int width = 30;
    const int filled = std::clamp(int(fraction * width), 0, width);
    std::string bar = std::string(size_t(filled), '#') + std::string(size_t(width - filled), '-');
    std::fprintf(stderr, "\rvkray: [%s] %3.0f%%  %s  %s  %s, ETA %s   ", bar.c_str(), 100 * fraction,
                 figures.c_str(), rate, duration_text(elapsed).c_str(), duration_text(left).c_str());
  } else {
    std::fprintf(stderr, "vkray: rendering %s %3.0f%%  %s  %s, ETA %s\n", figures.c_str(),
                 100 * fraction, rate, duration_text(elapsed).c_str(), duration_text(left).c_str());
  }
  std::fflush(stderr);
  drawn_ = true;
  g_bar_drawn = style_ == ProgressStyle::bar;
}

void Progress::finish() {
  if (drawn_ && style_ == ProgressStyle::bar) std::fputc('\n', stderr);
  drawn_ = false;
  g_bar_drawn = false;
}

void install_interrupt_handler() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

int interrupt_signal() { return g_signal.load(); }

} // namespace vkray::app
