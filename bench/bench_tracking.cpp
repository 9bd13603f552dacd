// Per-cycle latency of the tracker on the semi-regular industrial hexapod (see bench/README.md,
// "Tracking latency"). Baseline in the same run: a plain Newton loop (ForwardKinematics::solve
// seeded with the previous solution, no monitor, no sigma_min).
// Usage: bench_tracking [cycles] [--json OUT SOURCE_DIR] (the performance record of ctest -L perf).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/LU>
#include <hexapod/hexapod.hpp>

#include "perf_record.hpp"

using namespace hexapod;
using Clock = std::chrono::steady_clock;

namespace {

/// A smooth 6-DOF motion around home at 1 kHz (a few mm and degrees, periods 1-3 s).
Pose motion(const Pose& home, double t) {
  Vector6d twist;
  twist << 0.02 * std::sin(2.1 * t), 0.02 * std::cos(1.7 * t), 0.015 * std::sin(3.1 * t),
      0.05 * std::sin(1.3 * t), 0.04 * std::cos(2.3 * t), 0.06 * std::sin(0.9 * t);
  return retract(home, twist);
}

struct Stats {
  double min, median, p99, p999, max;
};

Stats stats(std::vector<double>& ns) {
  std::sort(ns.begin(), ns.end());
  auto at = [&](double q) { return ns[static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1))]; };
  return {ns.front(), at(0.5), at(0.99), at(0.999), ns.back()};
}

void print(const char* name, const Stats& s, const Stats& base) {
  std::printf("%-34s min %6.3f  median %6.3f  p99 %6.3f  p99.9 %6.3f  max %7.2f us   (median x%.2f, p99.9 x%.2f)\n",
              name, s.min / 1e3, s.median / 1e3, s.p99 / 1e3, s.p999 / 1e3, s.max / 1e3, s.median / base.median,
              s.p999 / base.p999);
}

}  // namespace

int main(int argc, char** argv) {
  const int cycles = argc > 1 ? std::max(1, std::atoi(argv[1])) : 1000000;
  const std::string json_path = argc > 4 && std::string(argv[2]) == "--json" ? argv[3] : "";
  const std::string source_dir = argc > 4 ? argv[4] : ".";
  std::vector<bench::Record> records;
  const StewartPlatform platform = industrial_hexapod();
  const Pose home = industrial_home();
  // Lengths precomputed: the loop times only the tracker.
  std::vector<LegVector> lengths(static_cast<std::size_t>(cycles));
  for (int k = 0; k < cycles; ++k) platform.inverse_kinematics(motion(home, 1e-3 * k), lengths[static_cast<std::size_t>(k)]);
  std::vector<double> ns(static_cast<std::size_t>(cycles));
  double checksum = 0.0;

  auto run = [&](auto&& cycle) {
    for (int k = 0; k < cycles; ++k) {
      const auto t0 = Clock::now();
      checksum += cycle(lengths[static_cast<std::size_t>(k)]);
      const auto t1 = Clock::now();
      ns[static_cast<std::size_t>(k)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
    return stats(ns);
  };

  // Baseline: plain Newton from the previous solution.
  FkOptions plain;
  plain.compute_sigma_min = false;
  plain.check_stroke = false;
  const ForwardKinematics fk(platform, plain);
  Pose previous = motion(home, 0.0);
  FkResult fr;
  const Stats base = run([&](const LegVector& q) {
    fk.solve(q, previous, fr);
    previous = fr.T_base_platform;
    return fr.residual_norm;
  });

  // Second baseline: a bare Newton step loop (IK + Jacobian + LU, no checks), from the previous solution.
  Pose bare_pose = motion(home, 0.0);
  const Stats bare = run([&](const LegVector& q) {
    Matrix6d J;
    LegVector l;
    double err = 0.0;
    for (int it = 0; it < 6; ++it) {
      platform.inverse_kinematics(bare_pose, l);
      err = (l - q).cwiseAbs().maxCoeff();
      if (err < 1e-13 && it > 0) break;
      platform.jacobian(bare_pose, J);
      const Vector6d dx = J.partialPivLu().solve(q - l);
      bare_pose = retract(bare_pose, dx);
    }
    return err;
  });

  std::printf("semi-regular industrial hexapod, %d cycles at 1 kHz, home z = %.3f\n", cycles, home.translation.z());
  print("plain Newton (previous solution)", base, base);
  print("bare Newton step loop", bare, base);
  for (const auto& [name, predictor, guard] :
       {std::tuple{"tracker quadratic, guarded", Predictor::Quadratic, true},
        std::tuple{"tracker linear (eq. 22), guarded", Predictor::Linear, true},
        std::tuple{"tracker previous, guarded", Predictor::Previous, true},
        std::tuple{"tracker quadratic, monitor only", Predictor::Quadratic, false}}) {
    TrackerOptions options;
    options.predictor = predictor;
    options.guard_branch = guard;
    StewartTracker tracker(platform, motion(home, 0.0), options);
    TrackResult r;
    int flagged = 0, worst_iterations = 0;
    TrackStatus last_flag = TrackStatus::Ok;
    const Stats s = run([&](const LegVector& q) {
      const TrackStatus status = tracker.update(q, r);
      if (status != TrackStatus::Ok) ++flagged, last_flag = status;
      worst_iterations = std::max(worst_iterations, r.iterations);
      return r.residual_norm;
    });
    print(name, s, base);
    if (predictor == Predictor::Quadratic && guard)
      records.push_back({"tracker (default), median", s.median, "plain Newton from the previous solution, median",
                         base.median});
    std::printf("   worst Newton iterations in a cycle: %d; cycles not ok: %d%s%s\n", worst_iterations, flagged,
                flagged ? ", last: " : "", flagged ? to_string(last_flag) : "");
  }

  // Each cycle's own work, without the machine's interruptions: the default tracker's cycle k timed
  // kRepeats times, each from a copy of the state before it, the fastest kept. A timer interrupt or a
  // preemption lands in one repetition, rarely in all, so p99.9 here is that of the work an isolated
  // real-time core would see; the wall-clock p99.9 above includes whatever this machine does meanwhile
  // (the baselines' too).
  {
    constexpr int kRepeats = 5;
    StewartTracker tracker(platform, motion(home, 0.0));
    TrackResult r;
    std::vector<double> fastest(static_cast<std::size_t>(cycles));
    for (int k = 0; k < cycles; ++k) {
      double best = HUGE_VAL;
      for (int rep = 0; rep < kRepeats; ++rep) {
        StewartTracker trial = tracker;
        const auto t0 = Clock::now();
        trial.update(lengths[static_cast<std::size_t>(k)], r);
        const auto t1 = Clock::now();
        best = std::min(best, std::chrono::duration<double, std::nano>(t1 - t0).count());
      }
      tracker.update(lengths[static_cast<std::size_t>(k)], r);
      checksum += r.residual_norm;
      fastest[static_cast<std::size_t>(k)] = best;
    }
    const Stats work = stats(fastest);
    print("tracker default, per-cycle work", work, base);
    records.push_back({"tracker (default) per-cycle work, p99.9", work.p999, "the same, median", work.median});
    std::printf("   (each cycle the fastest of %d runs from the same state: interrupts and preemption left out)\n",
                kRepeats);
  }

  // Movement B on the division-point preset: the guard's extra solves at the two division points.
  {
    const StewartPlatform b = division_point_hexapod();
    std::vector<LegVector> qb(4001);
    for (int k = 0; k <= 4000; ++k) b.inverse_kinematics(paper_trajectory_pose(PaperTrajectory::B, 1e-3 * k), qb[k]);
    StewartTracker tracker(b, paper_trajectory_pose(PaperTrajectory::B, 0.0));
    TrackResult r;
    std::vector<double> all, flagged;
    const int repeats = std::max(1, cycles / 4000 / 4);
    for (int rep = 0; rep < repeats; ++rep) {
      tracker.reset(paper_trajectory_pose(PaperTrajectory::B, 0.0));
      for (int k = 1; k <= 4000; ++k) {
        const auto t0 = Clock::now();
        tracker.update(qb[k], r);
        const auto t1 = Clock::now();
        const double dt = std::chrono::duration<double, std::nano>(t1 - t0).count();
        all.push_back(dt);
        if (r.solves > 1) flagged.push_back(dt);
      }
    }
    std::printf("movement B, division-point preset, quadratic guarded, %d runs of 4000 cycles:\n", repeats);
    print("  all cycles", stats(all), base);
    if (!flagged.empty()) print("  cycles with guard re-solves", stats(flagged), base);
  }
  std::printf("checksum %.3g\n", checksum);
  if (!json_path.empty()) {
    const bool ok = bench::write_records(json_path, "bench_tracking", source_dir, records);
    std::printf("\nrecord: %s\n", ok ? json_path.c_str() : "NOT WRITTEN");
    return ok ? 0 : 1;
  }
  return 0;
}
