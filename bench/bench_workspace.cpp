// Kinematic evaluation cost: paper type 1 / type 2 working area, wall time vs threads, grid step
// and orientation count. Usage: bench_workspace [repeats=3] (see bench/README.md).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <thread>
#include <vector>

#include <hexapod/hexapod.hpp>

using namespace hexapod;

namespace {

struct Timing {
  double min, median, max;
  double cpu_median;  ///< process CPU time (all threads) of the median run: the work, free of load
  WorkspaceResult last;
};

template <class Hexapod>
Timing time_runs(const Hexapod& hexapod, const WorkspaceOptions& options, int repeats) {
  std::vector<double> seconds, cpu;
  Timing t{};
  for (int r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    t.last = evaluate_workspace(hexapod, options);
    cpu.push_back(static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC);
    seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(seconds.begin(), seconds.end());
  std::sort(cpu.begin(), cpu.end());
  t.cpu_median = cpu[cpu.size() / 2];
  t.min = seconds.front();
  t.median = seconds[seconds.size() / 2];
  t.max = seconds.back();
  return t;
}

void print(const char* label, const Timing& t) {
  const WorkspaceResult& r = t.last;
  std::printf("%-30s wall min %6.3f median %6.3f max %6.3f s, cpu %6.3f s | %zu pts, %d axes, V = %.0f, kappa %.3f\n",
              label, t.min, t.median, t.max, t.cpu_median, r.size(), r.orientations, r.volume,
              r.condition_number_summary.mean);
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  const GuidewayHexapod type2 = GuidewayHexapod::paper_type2();
  WorkspaceOptions options;  // defaults: step 1, 49 orientations, spin search on
  std::printf("hardware threads: %u, repeats: %d\n", std::thread::hardware_concurrency(), repeats);

  std::printf("\n-- target: type 1, step 1, 49 orientations --\n");
  WorkspaceOptions one = options;
  one.threads = 1;
  const Timing serial = time_runs(type1, one, repeats);
  print("type 1, 1 thread (baseline)", serial);
  WorkspaceOptions two = options;
  two.threads = 2;
  const Timing parallel = time_runs(type1, two, repeats);
  print("type 1, 2 threads", parallel);
  std::printf("speed-up (median wall) %.2fx; cpu/wall of the 2-thread run %.2f (2.0 = both cores busy)\n",
              serial.median / parallel.median, parallel.cpu_median / parallel.median);
  print("type 2, 2 threads", time_runs(type2, two, repeats));

  std::printf("\n-- cost vs 1/step (type 1, 49 orientations, 2 threads) --\n");
  for (double step : {4.0, 2.0, 1.0}) {
    WorkspaceOptions o = two;
    o.step = step;
    char label[64];
    std::snprintf(label, sizeof label, "step %.1f", step);
    print(label, time_runs(type1, o, repeats));
  }

  std::printf("\n-- cost vs orientations (type 1, step 2, 2 threads) --\n");
  for (int levels : {1, 3, 6}) {
    for (int azimuths : {8, 16, 32}) {
      WorkspaceOptions o = two;
      o.step = 2.0;
      o.tilt_levels = levels;
      o.azimuths = azimuths;
      char label[64];
      std::snprintf(label, sizeof label, "%d rings x %d azimuths", levels, azimuths);
      print(label, time_runs(type1, o, repeats));
    }
  }
  return 0;
}
