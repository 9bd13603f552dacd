// Kinematic evaluation cost: paper type 1 / type 2 working area, wall time vs threads, grid step
// and orientation count. Usage: bench_workspace [repeats=3] [--paper [--step S] [--json OUT SOURCE_DIR]]
// (see bench/README.md). --paper: only the paper configuration as `hexapod evaluate` runs it (grid
// step S, default 1), the full scan (prune_outside = false, the baseline) and the pruned one
// alternating in the same run; --json writes the performance record (ctest -L perf).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include <hexapod/hexapod.hpp>

#include "perf_record.hpp"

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

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

bool identical(const WorkspaceResult& a, const WorkspaceResult& b) {
  return a.limit == b.limit && same_bits(a.condition_number, b.condition_number) && same_bits(a.sigma_min, b.sigma_min) &&
         same_bits(a.manipulability, b.manipulability) && a.spun_orientations == b.spun_orientations;
}

/// Full scan vs pruned scan, alternating (so that both see the same load), best-of-N wall times.
template <class Hexapod>
void paper_row(const char* label, const Hexapod& hexapod, int repeats, double step, std::vector<bench::Record>& records) {
  WorkspaceOptions full, pruned;  // the defaults are the paper configuration
  full.threads = pruned.threads = 2;
  full.step = pruned.step = step;
  full.prune_outside = false;
  Timing a{}, b{};
  std::vector<double> wall_a, wall_b, cpu_a, cpu_b;
  for (int r = 0; r < repeats; ++r) {
    for (int which = 0; which < 2; ++which) {
      const Timing t = time_runs(hexapod, which == 0 ? full : pruned, 1);
      (which == 0 ? wall_a : wall_b).push_back(t.min);
      (which == 0 ? cpu_a : cpu_b).push_back(t.cpu_median);
      (which == 0 ? a : b).last = t.last;
    }
  }
  auto best = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
  const WorkspaceResult& r = b.last;
  std::printf("%s: full scan (baseline) wall best %.3f s, cpu best %.3f s | pruned wall best %.3f s, cpu best %.3f s"
              " | ratio wall %.2fx, cpu %.2fx | bit-identical: %s\n",
              label, best(wall_a), best(cpu_a), best(wall_b), best(cpu_b), best(wall_a) / best(wall_b),
              best(cpu_a) / best(cpu_b), identical(a.last, b.last) ? "yes" : "NO");
  std::printf("  volume %.17g, kappa %.17g, sigma_min %.17g, det_j %.17g (means; %zu inside of %zu)\n", r.volume,
              r.condition_number_summary.mean, r.sigma_min_summary.mean, r.manipulability_summary.mean, r.inside_count,
              r.size());
  char figure[160];
  std::snprintf(figure, sizeof figure, "%s paper configuration, step %g, 2 threads: pruned, best wall per run", label, step);
  records.push_back({figure, 1e9 * best(wall_b), "full scan (prune_outside = false)", 1e9 * best(wall_a)});
  std::snprintf(figure, sizeof figure, "%s paper configuration, step %g, 2 threads: pruned, best CPU per run", label, step);
  records.push_back({figure, 1e9 * best(cpu_b), "full scan (prune_outside = false)", 1e9 * best(cpu_a)});
  if (!identical(a.last, b.last)) records.push_back({std::string(label) + ": RESULTS DIFFER", 0.0, "full scan", 0.0});
}

/// The paper presets as `hexapod evaluate` runs them: TABLE I geometry with the evaluation's
/// assumed strut diameter 1 (EvaluationSettings.assumed_strut_diameter), default options.
int paper_configuration(int repeats, double step, const std::string& json_path, const std::string& source_dir) {
  StewartParameters p1;
  p1.strut_diameter = 1.0;
  GuidewayParameters p2;
  p2.strut_diameter = 1.0;
  std::printf("-- paper configuration (step %g, 49 orientations, strut diameter 1), 2 threads, %d alternating repeats;"
              " load average before: %s --\n", step, repeats, load_average().c_str());
  std::vector<bench::Record> records;
  paper_row("type 1", StewartPlatform::from_parameters(p1), repeats, step, records);
  paper_row("type 2", GuidewayHexapod::from_parameters(p2), repeats, step, records);
  std::printf("load average after: %s\n", load_average().c_str());
  if (json_path.empty()) return 0;
  const bool ok = bench::write_records(json_path, "bench_workspace", source_dir, records);
  std::printf("record: %s\n", ok ? json_path.c_str() : "NOT WRITTEN");
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  if (argc > 2 && std::strcmp(argv[2], "--paper") == 0) {
    double step = 1.0;
    std::string json_path, source_dir = ".";
    for (int k = 3; k < argc; ++k) {
      if (std::strcmp(argv[k], "--step") == 0 && k + 1 < argc) {
        step = std::atof(argv[++k]);
      } else if (std::strcmp(argv[k], "--json") == 0 && k + 2 < argc) {
        json_path = argv[k + 1], source_dir = argv[k + 2];
        k += 2;
      } else {
        std::fprintf(stderr, "usage: bench_workspace [repeats] --paper [--step S] [--json OUT SOURCE_DIR]\n");
        return 2;
      }
    }
    if (!(step > 0.0)) {
      std::fprintf(stderr, "--step must be > 0\n");
      return 2;
    }
    return paper_configuration(repeats, step, json_path, source_dir);
  }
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
