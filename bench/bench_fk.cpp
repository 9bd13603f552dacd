// Forward-kinematics timing on the semi-regular industrial hexapod (issue 4, bench/README.md).
// 1000 seeded random poses (|x|, |y| <= 0.1, |z - 0.5| <= 0.1, angles within +-15 deg); cold start
// from home and warm start from the previous pose. Baseline in the same run: a plain Eigen Newton
// loop (exact Jacobian, SO(3) update, fixed tolerance) with no input checks and no result analysis.
// Usage: bench_fk [repeats=20] [--json OUT SOURCE_DIR] (the performance record of ctest -L perf)
#include <Eigen/LU>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <hexapod/hexapod.hpp>
#include <hexapod/presets.hpp>

#include "perf_record.hpp"

using namespace hexapod;
using Clock = std::chrono::steady_clock;

namespace {

double deg(double d) { return d * 3.14159265358979323846 / 180.0; }

/// The baseline: Newton with the exact Jacobian and the exponential-map update, nothing else.
int plain_newton(const Anchors& b, const Anchors& p, const LegVector& q, Pose& T) {
  for (int it = 0; it < 20; ++it) {
    Matrix6d J;
    Vector6d r;
    for (int i = 0; i < 6; ++i) {
      const Vector3d rp = T.rotation * p.col(i);
      const Vector3d s = rp + T.translation - b.col(i);
      const double l = s.norm();
      r[i] = l - q[i];
      const Vector3d w = s / l;
      J.row(i) << w.transpose(), rp.cross(w).transpose();
    }
    if (r.cwiseAbs().maxCoeff() < 1e-14) return it;
    const Vector6d dx = J.partialPivLu().solve(-r);
    T.translation += dx.head<3>();
    T.rotation = so3_exp(dx.tail<3>()) * T.rotation;
  }
  return -1;
}

struct Stats {
  double min, median, p99, max;
};

Stats stats(std::vector<double> ns) {
  std::sort(ns.begin(), ns.end());
  const auto at = [&](double f) { return ns[std::min(ns.size() - 1, static_cast<size_t>(f * ns.size()))]; };
  return {ns.front(), at(0.5), at(0.99), ns.back()};
}

void print(const char* name, const Stats& s, double baseline_median, int failures) {
  std::printf("%-44s %8.3f %8.3f %8.3f %9.3f   %5.2fx   %d\n", name, s.min / 1e3, s.median / 1e3, s.p99 / 1e3,
              s.max / 1e3, s.median / baseline_median, failures);
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const std::string json_path = argc > 4 && std::string(argv[2]) == "--json" ? argv[3] : "";
  const std::string source_dir = argc > 4 ? argv[4] : ".";
  std::vector<bench::Record> records;
  const StewartPlatform platform = industrial_hexapod();
  Pose home;
  home.translation.z() = 0.5;
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  constexpr int kPoses = 1000;
  std::vector<Pose> truth(kPoses);
  std::vector<LegVector> lengths(kPoses);
  for (int k = 0; k < kPoses; ++k) {
    Vector6d x;
    x << 0.1 * u(rng), 0.1 * u(rng), 0.5 + 0.1 * u(rng), deg(15) * u(rng), deg(15) * u(rng), deg(15) * u(rng);
    truth[k] = pose_from_xyz_rpy(x);
    platform.inverse_kinematics(truth[k], lengths[k]);
  }
  // Per solve: the time of one call, measured over `repeats` passes of the 1000 poses
  // (each sample = one pass / 1000 so that the clock's resolution does not matter).
  auto run = [&](auto&& solve_one, bool warm) {
    std::vector<double> per_call;
    int failures = 0;
    for (int rep = 0; rep < repeats; ++rep) {
      Pose previous = home;
      std::vector<double> pass(kPoses);
      for (int k = 0; k < kPoses; ++k) {
        const Pose guess = warm ? previous : home;
        Pose answer;
        const auto t0 = Clock::now();
        const bool ok = solve_one(lengths[k], guess, answer);
        const auto t1 = Clock::now();
        pass[k] = std::chrono::duration<double, std::nano>(t1 - t0).count();
        if (!ok || pose_error(answer, truth[k]).cwiseAbs().maxCoeff() > 1e-10) ++failures;
        previous = truth[k];
      }
      per_call.insert(per_call.end(), pass.begin(), pass.end());
    }
    return std::make_pair(stats(per_call), failures / repeats);
  };

  const Anchors& b = platform.base_anchors();
  const Anchors& p = platform.platform_anchors();
  auto baseline = [&](const LegVector& q, const Pose& guess, Pose& answer) {
    answer = guess;
    return plain_newton(b, p, q, answer) >= 0;
  };
  FkOptions with_sigma, no_sigma;
  no_sigma.compute_sigma_min = false;
  const ForwardKinematics fk(platform, with_sigma), fk_fast(platform, no_sigma);
  auto ours = [](const ForwardKinematics& solver) {
    return [&solver](const LegVector& q, const Pose& guess, Pose& answer) {
      FkResult result;
      solver.solve(q, guess, result);
      answer = result.T_base_platform;
      return result.status == Status::Ok;
    };
  };
  std::printf("forward kinematics, industrial hexapod, %d poses x %d repeats, times in microseconds per solve\n",
              kPoses, repeats);
  std::printf("%-44s %8s %8s %8s %9s   %6s   %s\n", "solver", "min", "median", "p99", "max", "ratio", "failures");
  for (const bool warm : {false, true}) {
    std::printf("--- %s start\n", warm ? "warm (previous pose)" : "cold (home)");
    const auto base = run(baseline, warm);
    print("baseline: plain Eigen Newton on SO(3)", base.first, base.first.median, base.second);
    const auto fast = run(ours(fk_fast), warm);
    print("ForwardKinematics NR length_so3, no sigma_min", fast.first, base.first.median, fast.second);
    const auto full = run(ours(fk), warm);
    print("ForwardKinematics NR length_so3 (default)", full.first, base.first.median, full.second);
    // Issue 15, item 2: the default (sigma_min) against the same solve without it, same run.
    std::printf("%-44s %8s %8.3f   (target <= 1.30x)\n", "  default / no sigma_min, median", "",
                full.first.median / fast.first.median);
    const std::string start = warm ? "warm" : "cold";
    records.push_back({start + " FK, no sigma_min", fast.first.median, start + " bare Newton loop", base.first.median});
    records.push_back({start + " FK, default (sigma_min)", full.first.median, start + " FK, no sigma_min",
                       fast.first.median});
    for (int f = 1; f < kNumFormulations; ++f) {
      FkOptions o = no_sigma;
      o.formulation = static_cast<Formulation>(f);
      const ForwardKinematics other(platform, o);
      const auto r = run(ours(other), warm);
      char name[64];
      std::snprintf(name, sizeof name, "ForwardKinematics NR %s, no sigma_min", to_string(o.formulation));
      print(name, r.first, base.first.median, r.second);
    }
  }
  if (!json_path.empty()) {
    const bool ok = bench::write_records(json_path, "bench_fk", source_dir, records);
    std::printf("\nrecord: %s\n", ok ? json_path.c_str() : "NOT WRITTEN");
    return ok ? 0 : 1;
  }
  return 0;
}
