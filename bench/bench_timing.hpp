#pragma once
// Tiny timing helpers for the chrono benchmarks: repeat a batch, report min / median / p99 / max.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

namespace hexapod::bench {

struct Summary {
  double min, median, p99, max;  // nanoseconds per item
};

inline Summary summarize(std::vector<double> samples) {
  std::sort(samples.begin(), samples.end());
  auto at = [&](double q) { return samples[static_cast<size_t>(q * (samples.size() - 1))]; };
  return {samples.front(), at(0.5), at(0.99), samples.back()};
}

/// Runs `batch()` (which processes `items` items) `repeats` times; per-item nanoseconds.
template <class F>
Summary time_per_item(F batch, int items, int repeats) {
  std::vector<double> samples;
  samples.reserve(repeats);
  batch();  // warm-up
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    batch();
    const auto stop = std::chrono::steady_clock::now();
    samples.push_back(std::chrono::duration<double, std::nano>(stop - start).count() / items);
  }
  return summarize(samples);
}

inline void print_row(const char* name, const Summary& s, double baseline_median = 0.0) {
  std::printf("%-44s min %8.1f  median %8.1f  p99 %8.1f  max %8.1f ns", name, s.min, s.median, s.p99, s.max);
  if (baseline_median > 0.0) std::printf("   (%.2fx baseline)", s.median / baseline_median);
  std::printf("\n");
}

/// Keeps the optimiser from discarding a computed value.
template <class T>
inline void keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

}  // namespace hexapod::bench
