// IK and Jacobian + metrics per pose, against a hand-inlined baseline in the same run.
// Usage: bench_geometry [poses=1000] [repeats=300]
#include <cstdlib>
#include <random>
#include <vector>

#include "bench_timing.hpp"
#include "hexapod/hexapod.hpp"

using namespace hexapod;

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 1000;
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 300;
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const GuidewayHexapod guideway = GuidewayHexapod::paper_type2();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Pose> poses1(n), poses2(n);
  for (int k = 0; k < n; ++k) {
    Vector6d tw;
    tw << 5 * u(rng), 5 * u(rng), 5 * u(rng), 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng);
    poses1[k] = retract(stewart.home_pose(), tw);
    poses2[k] = retract(guideway.home_pose(), tw);
  }
  std::vector<LegVector> out(n);
  std::vector<Matrix6d> jac(n);
  std::printf("poses per batch: %d, repeats: %d\n", n, repeats);

  // Baseline: the formula of eq. 15 written inline, no status, no checks.
  const Anchors b = stewart.base_anchors(), p = stewart.platform_anchors();
  const bench::Summary baseline = bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) {
      for (int i = 0; i < kNumLegs; ++i) out[k][i] = (poses1[k].rotation * p.col(i) + poses1[k].translation - b.col(i)).norm();
    }
    bench::keep(out);
  }, n, repeats);
  bench::print_row("baseline: inline |t + R p_i - b_i|", baseline);
  bench::print_row("StewartPlatform::inverse_kinematics", bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) stewart.inverse_kinematics(poses1[k], out[k]);
    bench::keep(out);
  }, n, repeats), baseline.median);
  bench::print_row("GuidewayHexapod::inverse_kinematics", bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) guideway.inverse_kinematics(poses2[k], out[k]);
    bench::keep(out);
  }, n, repeats), baseline.median);
  bench::print_row("StewartPlatform::jacobian", bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) stewart.jacobian(poses1[k], jac[k]);
    bench::keep(jac);
  }, n, repeats), baseline.median);
  double sink = 0.0;
  bench::print_row("Stewart jacobian + kinematic_metrics (SVD)", bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) {
      stewart.jacobian(poses1[k], jac[k]);
      sink += kinematic_metrics(jac[k], 25.0).condition_number;
    }
    bench::keep(sink);
  }, n, repeats / 3 + 1), baseline.median);
  bench::print_row("Guideway jacobian + kinematic_metrics (SVD)", bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) {
      guideway.jacobian(poses2[k], jac[k]);
      sink += kinematic_metrics(jac[k], 30.0).condition_number;
    }
    bench::keep(sink);
  }, n, repeats / 3 + 1), baseline.median);
  return 0;
}
