// bench_common.h — what every benchmark of vkray_bench shares: clocks, the
// fastest and the median of repeated runs, a thread pool loop over chunks of
// work, peak memory, and the figures one measurement gives.
#pragma once

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

#include <sys/resource.h>

namespace vkray::bench {

using Clock = std::chrono::steady_clock;

/// Milliseconds from `start` to now.
inline double ms_since(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// The median of `values` (the mean of the middle two for an even count); 0 when empty.
inline double median(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

/// Calls `work(begin, end)` on `threads` threads (the caller's among them)
/// for consecutive chunks of [0, count) of at most `chunk` items, handed out
/// through an atomic counter so that uneven chunks balance.
inline void parallel_chunks(uint32_t threads, size_t count, size_t chunk,
                            const std::function<void(size_t, size_t)>& work) {
  std::atomic<size_t> next{0};
  auto run = [&] {
    for (size_t begin; (begin = next.fetch_add(chunk)) < count;)
      work(begin, std::min(count, begin + chunk));
  };
  std::vector<std::jthread> pool;
  for (uint32_t i = 1; i < threads; ++i) pool.emplace_back(run);
  run();
}

/// The process's peak resident memory so far (getrusage ru_maxrss), in MiB.
inline double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0; // Linux reports KiB
}

/// The smallest of `values`; 0 when empty.
inline double minimum(const std::vector<double>& values) {
  return values.empty() ? 0 : *std::min_element(values.begin(), values.end());
}

/// One back end tracing one ray set over its timed repetitions. The
/// headline is the fastest pass: on a shared machine other load only ever
/// slows a pass down, so the fastest is the least disturbed; the median is
/// kept beside it.
struct Throughput {
  double ms = 0;               ///< fastest pass over the rays
  double mrays_per_s = 0;      ///< rays / ms
  double median_ms = 0;        ///< median pass
  double median_mrays_per_s = 0;
  std::vector<double> runs_ms; ///< every timed pass, in order
};

/// Throughput from the pass times of `rays` rays.
inline Throughput throughput(size_t rays, std::vector<double> runs_ms) {
  auto mrays = [rays](double ms) { return ms > 0 ? double(rays) / (ms * 1e3) : 0; };
  Throughput t;
  t.ms = minimum(runs_ms);
  t.mrays_per_s = mrays(t.ms);
  t.median_ms = median(runs_ms);
  t.median_mrays_per_s = mrays(t.median_ms);
  t.runs_ms = std::move(runs_ms);
  return t;
}

/// Times `repetitions` rounds of the passes in `passes`, one pass of each
/// per round in turn, so that a burst of load on a shared machine slows all
/// of them alike; a pass returns its own time in ms, or a negative number to
/// be timed by the host clock. The ith Throughput is passes[i]'s.
inline std::vector<Throughput> measure_interleaved(size_t rays, uint32_t repetitions,
                                                   const std::vector<std::function<double()>>& passes) {
  std::vector<std::vector<double>> runs(passes.size());
  for (uint32_t r = 0; r < repetitions; ++r) {
    for (size_t i = 0; i < passes.size(); ++i) {
      auto start = Clock::now();
      double ms = passes[i]();
      runs[i].push_back(ms >= 0 ? ms : ms_since(start));
    }
  }
  std::vector<Throughput> out;
  for (std::vector<double>& r : runs) out.push_back(throughput(rays, std::move(r)));
  return out;
}

} // namespace vkray::bench
