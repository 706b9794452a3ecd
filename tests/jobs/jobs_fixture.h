// jobs_fixture.h — the CLI tests of rendering as a job (label "jobs"): a
// fresh folder per test, vkray run in it (hostile/hostile_run.h), a child
// that is sent signals once it renders, and the film files and EXR headers
// it writes.
#pragma once

#include <chrono>
#include <csignal>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include "hostile/hostile_run.h"
#include "render/film_file.h"

namespace vkray::jobs {

namespace fs = std::filesystem;
using hostile::Outcome;

/// The shipped Cornell box (path traced), small.
inline std::string cornell_box() { return std::string(VKRAY_SOURCE_DIR) + "/scenes/cornell-box.json"; }

/// The arguments of a render of the Cornell box on `device` at `size`² pixels and `spp`
/// (lavapipe under the validation layer: any message fails the run with exit 1).
inline std::vector<std::string> box_args(const std::string& device, uint32_t size, uint32_t spp) {
  std::vector<std::string> a{"render", cornell_box(), "--device", device,
                             "--width", std::to_string(size), "--height", std::to_string(size),
                             "--spp", std::to_string(spp), "--quiet"};
  if (device != "cpu") a.push_back("--validate");
  return a;
}

inline std::vector<std::string> operator+(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

/// A string attribute of an image file's header ("" when absent).
inline std::string header_attribute(const fs::path& path, const std::string& name) {
  auto in = OIIO::ImageInput::open(path.string());
  if (!in) {
    OIIO::geterror();
    return "";
  }
  std::string value = in->spec().get_string_attribute(name);
  in->close();
  return value;
}

/// Whether two films hold the same floats, bit for bit (memcmp: -0 and NaN count).
inline bool same_bits(const Film& a, const Film& b) {
  return a.width == b.width && a.height == b.height && a.sums.size() == b.sums.size() &&
         std::memcmp(a.sums.data(), b.sums.data(), a.sums.size() * sizeof(glm::vec4)) == 0 &&
         a.aov_sums.size() == b.aov_sums.size() &&
         std::memcmp(a.aov_sums.data(), b.aov_sums.data(), a.aov_sums.size() * sizeof(glm::vec4)) == 0;
}

/// How a child sent signals ended: as hostile::Outcome, and whether the
/// signals were sent (the child reached its render loop).
struct SignalledRun {
  Outcome outcome;
  bool sent = false;
  double stop_seconds = 0; ///< from the first signal to the child's exit
};

/// Runs `vkray ARGS` in `cwd`; once its stderr shows the render loop started
/// (the "N spp, ... integrator" line) and `delay_s` more have passed, sends
/// each of `signals`, 20 ms apart; kills it after `timeout_s`.
/// What vkray prints to stderr when a first SIGINT or SIGTERM reaches it.
inline const std::string heard_signal = "vkray: stopping after the samples in flight";

/// Polls `file` until it holds `text` or `child` has exited (its status left to reap).
inline void wait_for_text(const fs::path& file, const std::string& text, pid_t child) {
  while (hostile::read_all(file).find(text) == std::string::npos) {
    siginfo_t info{};
    if (::waitid(P_PID, id_t(child), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == child)
      return;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

inline SignalledRun run_and_signal(const std::vector<std::string>& args, const fs::path& cwd,
                                   const std::vector<int>& signals, double delay_s, double timeout_s = 120) {
  const fs::path err_file = cwd / "child.err", out_file = cwd / "child.out";
  hostile::Limits limits;
  limits.address_space = 0; // lavapipe maps much more than it uses
  const pid_t child = hostile::spawn_vkray(args, cwd, limits, out_file, err_file);
  SignalledRun run;
  const auto start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point started{}, signalled{};
  int raw = 0;
  for (;;) {
    if (::waitpid(child, &raw, WNOHANG) == child) break;
    const auto now = std::chrono::steady_clock::now();
    if (!run.sent) {
      if (started == std::chrono::steady_clock::time_point{} &&
          hostile::read_all(err_file).find(" integrator") != std::string::npos)
        started = now;
      if (started != std::chrono::steady_clock::time_point{} &&
          std::chrono::duration<double>(now - started).count() >= delay_s) {
        signalled = now;
        for (size_t k = 0; k < signals.size(); ++k) {
          ::kill(child, signals[k]);
          // the next once the child says it heard this one: two signals sent
          // a fixed time apart raced the first's batch under load (the child
          // wrote its image and exited before the second came), and two sent
          // at once may merge into one pending signal
          if (k + 1 < signals.size()) wait_for_text(err_file, heard_signal, child);
        }
        run.sent = true;
      }
    }
    if (std::chrono::duration<double>(now - start).count() > timeout_s) {
      run.outcome.timed_out = true;
      ::kill(child, SIGKILL);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  if (run.sent)
    run.stop_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - signalled).count();
  if (WIFEXITED(raw)) run.outcome.status = WEXITSTATUS(raw);
  if (WIFSIGNALED(raw)) run.outcome.signal = WTERMSIG(raw);
  run.outcome.out = hostile::read_all(out_file);
  run.outcome.err = hostile::read_all(err_file);
  fs::remove(out_file);
  fs::remove(err_file);
  return run;
}

/// A fresh folder per test, removed after it.
class JobsTest : public ::testing::Test {
protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "." + info->name();
    for (char& c : name)
      if (c == '/') c = '_';
    dir = fs::temp_directory_path() / ("vkray-jobs-" + std::to_string(::getpid())) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  Outcome vkray(const std::vector<std::string>& args, double timeout_s = 300) const {
    hostile::Limits limits;
    limits.timeout_s = timeout_s;
    limits.address_space = 0; // lavapipe maps much more than it uses
    return hostile::run_vkray(args, dir, limits);
  }
  fs::path dir;
};

/// The same, once per device: "cpu" (the C++ reference) and "lavapipe".
class JobsDeviceTest : public JobsTest, public ::testing::WithParamInterface<std::string> {};

} // namespace vkray::jobs
