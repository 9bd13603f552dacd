// ForwardKinematics::solve_batch on SIMD lanes against the scalar loop of solve() in the same run
// (bench/README.md, "FK in lanes"). Industrial hexapod, 1000 seeded poses as in bench_fk
// (|x|, |y| <= 0.1, |z - 0.5| <= 0.1, angles within +-15 deg):
//   cold:       every row from home (BatchGuesses::One);
//   trajectory: a smooth 1000-pose path, each row's guess the previous row's pose — as an explicit
//               array (BatchGuesses::PerRow: lanes) and as a warm start from the previous answer
//               (BatchGuesses::WarmStart: sequential, the scalar loop);
// each with sigma_min (the default options) and without. Every kernel the CPU runs (baseline =
// SSE2, AVX2, AVX-512), passes interleaved so that load on the machine hits all alike, each timed in
// thread CPU time (CLOCK_THREAD_CPUTIME_ID: the machine is shared, wall time counts the others' slices).
// Usage: bench_fk_lanes [repeats=30] [--kernels avx512,avx2,baseline] [--json OUT SOURCE_DIR] (ctest -L perf)
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <hexapod/hexapod.hpp>
#include <hexapod/presets.hpp>

#include "bench_timing.hpp"
#include "fk/solve_batch.hpp"
#include "perf_record.hpp"

using namespace hexapod;

namespace {

double deg(double d) { return d * 3.14159265358979323846 / 180.0; }

double thread_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * double(t.tv_sec) + double(t.tv_nsec);
}

struct Variant {
  std::string name;
  const detail::fk_lanes::LaneKernels* kernels;  // null: the scalar loop
  BatchGuesses guesses;
  std::vector<double> samples;  // ns per set, one per pass
};

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string json_path, source_dir = ".";
  int repeats = 30;
  std::string wanted = "baseline,avx2,avx512";
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--kernels" && k + 1 < args.size()) {
      wanted = "," + args[++k] + ",";
    } else if (args[k] == "--json" && k + 2 < args.size()) {
      json_path = args[k + 1], source_dir = args[k + 2];
      k += 2;
    } else {
      repeats = std::max(1, std::atoi(args[k].c_str()));
    }
  }
  const StewartPlatform platform = industrial_hexapod();
  Pose home;
  home.translation.z() = 0.5;
  constexpr int kPoses = 1000;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<LegVector> random_lengths(kPoses), path_lengths(kPoses);
  std::vector<Pose> previous_pose(kPoses);
  for (int k = 0; k < kPoses; ++k) {
    Vector6d x;
    x << 0.1 * u(rng), 0.1 * u(rng), 0.5 + 0.1 * u(rng), deg(15) * u(rng), deg(15) * u(rng), deg(15) * u(rng);
    platform.inverse_kinematics(pose_from_xyz_rpy(x), random_lengths[k]);
  }
  for (int k = 0; k < kPoses; ++k) {  // a smooth path, 1 ms steps of a slow 6-DOF motion
    const double s = 2.0 * 3.14159265358979323846 * k / kPoses;
    Vector6d x;
    x << 0.08 * std::sin(s), 0.06 * std::sin(2 * s), 0.5 + 0.05 * std::cos(s), deg(10) * std::sin(3 * s),
        deg(8) * std::cos(2 * s), deg(12) * std::sin(s);
    const Pose T = pose_from_xyz_rpy(x);
    platform.inverse_kinematics(T, path_lengths[k]);
    if (k + 1 < kPoses) previous_pose[k + 1] = T;
  }
  previous_pose[0] = home;

  std::vector<const detail::fk_lanes::LaneKernels*> kernels;
  for (const char* name : {"baseline", "avx2", "avx512"})
    if (const auto* k = detail::fk_lanes::fk_lane_kernels_named(name))
      if (wanted.find(name) != std::string::npos) kernels.push_back(k);
  std::printf("FK in lanes: industrial hexapod, %d length sets per pass, %d passes; ns per set; machine %s\n",
              kPoses, repeats, bench::machine_name().c_str());
  std::vector<bench::Record> records;
  std::vector<FkResult> results(kPoses);
  for (const bool sigma : {false, true}) {
    FkOptions o;
    o.compute_sigma_min = sigma;
    const ForwardKinematics fk(platform, o);
    for (const bool trajectory : {false, true}) {
      const std::vector<LegVector>& q = trajectory ? path_lengths : random_lengths;
      const Pose* guesses = trajectory ? previous_pose.data() : &home;
      const BatchGuesses independent = trajectory ? BatchGuesses::PerRow : BatchGuesses::One;
      std::vector<Variant> variants;
      variants.push_back({"scalar loop", nullptr, independent, {}});
      for (const auto* k : kernels) variants.push_back({std::string("lanes ") + k->name, k, independent, {}});
      if (trajectory) variants.push_back({"warm start (scalar, sequential)", nullptr, BatchGuesses::WarmStart, {}});
      for (int pass = -1; pass < repeats; ++pass)  // pass -1 warms up
        for (Variant& v : variants) {
          const double start = thread_ns();
          detail::solve_batch(fk.model(), q.data(), q.size(), guesses, v.guesses, o, results.data(), v.kernels);
          const double stop = thread_ns();
          bench::keep(results);
          if (pass >= 0) v.samples.push_back((stop - start) / kPoses);
        }
      std::printf("--- %s, %s\n", trajectory ? "trajectory (guess: previous pose)" : "cold (home)",
                  sigma ? "default options (sigma_min)" : "no sigma_min");
      const double scalar = bench::summarize(variants[0].samples).median;
      for (const Variant& v : variants) {
        const bench::Summary s = bench::summarize(v.samples);
        bench::print_row(v.name.c_str(), s, scalar);
        if (v.kernels || v.guesses == BatchGuesses::WarmStart)
          records.push_back({std::string(trajectory ? "trajectory, " : "cold, ") + (sigma ? "sigma_min, " : "no sigma_min, ") +
                                 v.name,
                             s.median, "scalar loop", scalar});
      }
    }
  }
  if (!json_path.empty()) {
    const bool ok = bench::write_records(json_path, "bench_fk_lanes", source_dir, records);
    std::printf("\nrecord: %s\n", ok ? json_path.c_str() : "NOT WRITTEN");
    return ok ? 0 : 1;
  }
  return 0;
}
