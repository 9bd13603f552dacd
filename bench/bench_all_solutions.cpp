// All assembly modes: timing of solve_all on Dietmaier's platform (40 real solutions), the
// completeness count over seeded random generic instances, special designs, and the batch form
// on 1 vs 2 threads. Baseline in the same run: dense multi-start Newton (real arithmetic).
//   bench_all_solutions [random_instances=1000] [repeats=200] [--json OUT SOURCE_DIR] (ctest -L perf)

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <time.h>
#include <vector>

#include <Eigen/LU>

#include "hexapod/all_solutions/homotopy.hpp"
#include "hexapod/all_solutions/solve_all.hpp"
#include "hexapod/presets.hpp"
#include "all_solutions/reference_solutions.hpp"
#include "perf_record.hpp"

using namespace hexapod;
using Clock = std::chrono::steady_clock;

namespace {

struct Stats {
  double min, median, p99, max;
};

Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))]; };
  return {v.front(), at(0.5), at(0.99), v.back()};
}

void print(const char* name, const Stats& s) {
  std::printf("%-44s min %8.3f  median %8.3f  p99 %8.3f  max %8.3f ms\n", name, s.min, s.median, s.p99, s.max);
}

// CPU time of this thread: what a solve costs on a core of its own. The machine is shared (load
// averages of 8-10 on 2 cores during our runs), so wall-clock medians mostly measure the queue.
double thread_cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

using test::circle;
using test::make_platform;

// Baseline: the distinct real solutions that Newton from `starts` random poses reaches.
int multistart_newton(const StewartPlatform& platform, const LegVector& L, int starts) {
  return static_cast<int>(test::multistart_newton(platform, L, starts, 1).size());
}

void report_design(const char* name, const StewartPlatform& platform, const LegVector& L) {
  const AllSolutionsResult r = solve_all(platform, L);
  const int reference = multistart_newton(platform, L, 20000);
  std::printf("%-34s finite %2d  real %2d  at-infinity %2d  singular %2d  failed %2d  attempts %d  complete %s"
              "  | multi-start Newton (20000 starts): %d real\n",
              name, r.report.num_finite, r.report.num_real, r.report.num_at_infinity, r.report.num_singular,
              r.report.num_failed, r.report.attempts, r.report.complete ? "yes" : "no", reference);
}

}  // namespace

int main(int argc, char** argv) {
  const int instances = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 200;
  const std::string json_path = argc > 5 && std::string(argv[3]) == "--json" ? argv[4] : "";
  const std::string source_dir = argc > 5 ? argv[5] : ".";

  std::printf("path tracker kernels: %s (HEXAPOD_LANE_KERNELS=baseline|avx2|avx512 chooses)\n\n",
              all_solutions::path_tracker_kernels());
  const StewartPlatform dietmaier = dietmaier_platform();
  const LegVector L = dietmaier_lengths();

  // --- Dietmaier: solve_all vs multi-start Newton ---
  std::vector<double> t_solve, t_solve2, t_newton, cpu_solve, cpu_newton;
  AllSolutionsResult r;
  AllSolutionsOptions two;
  two.num_threads = 2;
  for (int k = 0; k < repeats; ++k) {  // interleaved, so that both see the same machine load
    auto t0 = Clock::now();
    const double c0 = thread_cpu_ms();
    r = solve_all(dietmaier, L);
    cpu_solve.push_back(thread_cpu_ms() - c0);
    t_solve.push_back(ms_since(t0));
    t0 = Clock::now();
    const AllSolutionsResult r2 = solve_all(dietmaier, L, two);
    t_solve2.push_back(ms_since(t0));
    if (r2.solutions.size() != r.solutions.size()) std::printf("2-thread result differs!\n");
  }
  int newton_real = 0;
  for (int k = 0; k < std::max(5, repeats / 20); ++k) {
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_ms();
    newton_real = multistart_newton(dietmaier, L, 2000);
    cpu_newton.push_back(thread_cpu_ms() - c0);
    t_newton.push_back(ms_since(t0));
  }
  std::printf("Dietmaier 1998: %d real, %d finite complex, complete %s\n", r.report.num_real, r.report.num_finite,
              r.report.complete ? "yes" : "no");
  const Stats s_solve = stats(t_solve), s_newton = stats(t_newton);
  print("solve_all (Dietmaier)", s_solve);
  print("solve_all (Dietmaier), num_threads = 2", stats(t_solve2));
  char name[80];
  std::snprintf(name, sizeof name, "baseline: multi-start Newton, 2000 starts (%d real)", newton_real);
  print(name, s_newton);
  std::printf("ratio baseline / solve_all (median): %.1f\n", s_newton.median / s_solve.median);
  const Stats c_solve = stats(cpu_solve), c_newton = stats(cpu_newton);
  print("thread CPU time: solve_all (Dietmaier)", c_solve);
  print("thread CPU time: baseline", c_newton);
  std::printf("ratio baseline / solve_all (median CPU time): %.1f\n\n", c_newton.median / c_solve.median);

  // --- random generic instances ---
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> t_random, cpu_random;
  int complete = 0, retried = 0, real_total = 0;
  std::vector<int> misses;
  for (int s = 0; s < instances; ++s) {
    const Anchors bb = Anchors::NullaryExpr([&] { return u(rng); });
    const Anchors pp = Anchors::NullaryExpr([&] { return 0.6 * u(rng); });
    const StewartPlatform platform = make_platform(bb, pp);
    Pose T;
    T.translation = Vector3d(0.2 * u(rng), 0.2 * u(rng), 1.0 + 0.3 * u(rng));
    T.rotation = rotation_from_quaternion(Eigen::Vector4d(1.0, 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)));
    LegVector Lr;
    platform.inverse_kinematics(T, Lr);
    const auto t0 = Clock::now();
    const double c0 = thread_cpu_ms();
    const AllSolutionsResult rr = solve_all(platform, Lr);
    cpu_random.push_back(thread_cpu_ms() - c0);
    t_random.push_back(ms_since(t0));
    complete += rr.report.complete;
    retried += rr.report.attempts > 1;
    real_total += rr.report.num_real;
    if (!rr.report.complete) misses.push_back(s);
  }
  std::printf("random generic instances: %d / %d with 40 finite complex solutions (%d needed a retry), "
              "mean %.2f real\n",
              complete, instances, retried, instances ? double(real_total) / instances : 0.0);
  for (int m : misses) std::printf("  miss: instance %d\n", m);
  if (instances) {
    print("solve_all (random instances)", stats(t_random));
    print("thread CPU time: solve_all (random instances)", stats(cpu_random));
  }
  std::printf("\n");

  // --- special designs ---
  const double base_deg[6] = {-15, 15, 105, 135, 225, 255}, plat_deg[6] = {-45, 45, 75, 165, 195, 285};
  const StewartPlatform semi = make_platform(circle(0.5, base_deg), circle(0.3, plat_deg));
  Pose home;
  home.translation = Vector3d(0, 0, 0.5);
  LegVector Ls;
  semi.inverse_kinematics(home, Ls);
  report_design("semi-regular planar, home", semi, Ls);
  Pose tilted;
  tilted.translation = Vector3d(0.03, -0.02, 0.45);
  tilted.rotation = rotation_from_quaternion(Eigen::Vector4d(1.0, 0.05, -0.03, 0.08));
  semi.inverse_kinematics(tilted, Ls);
  report_design("semi-regular planar, tilted pose", semi, Ls);
  const double tri_b[6] = {0, 0, 120, 120, 240, 240}, tri_p[6] = {-60, 60, 60, 180, 180, 300};
  const StewartPlatform octa = make_platform(circle(0.5, tri_b), circle(0.3, tri_p));
  octa.inverse_kinematics(tilted, Ls);
  report_design("3-3 octahedral, tilted pose", octa, Ls);
  const StewartPlatform paper = StewartPlatform::paper_type1();
  paper.inverse_kinematics(paper.home_pose(), Ls);
  report_design("paper type 1 (3-3), home", paper, Ls);
  std::printf("\n");

  // --- batch: 1 vs 2 threads ---
  std::vector<LegVector> batch;
  std::normal_distribution<double> n(0.0, 0.01);
  for (int k = 0; k < 2 * repeats; ++k) batch.push_back(L + LegVector::NullaryExpr([&] { return n(rng); }));
  for (int threads : {1, 2}) {
    const auto t0 = Clock::now();
    const auto results = solve_all_batch(dietmaier, batch, threads);
    const double ms = ms_since(t0);
    std::printf("solve_all_batch, %zu length sets, %d thread(s): %.1f ms total, %.3f ms per set\n", batch.size(),
                threads, ms, ms / batch.size());
  }
  if (!json_path.empty()) {
    const std::vector<bench::Record> records = {
        {"solve_all, Dietmaier's 40 real modes, thread CPU median", 1e6 * c_solve.median,
         "multi-start Newton, 2000 starts, thread CPU median", 1e6 * c_newton.median}};
    const bool ok = bench::write_records(json_path, "bench_all_solutions", source_dir, records);
    std::printf("\nrecord: %s\n", ok ? json_path.c_str() : "NOT WRITTEN");
    return ok ? 0 : 1;
  }
  return 0;
}
