// Singular values of the 6x6 normalised Jacobian: detail::singular_values (one-sided Jacobi, no
// U/V) against Eigen's JacobiSVD in the same run, plus the accuracy of both against a long-double
// SVD at condition numbers 1 .. 1e10.
// Usage: bench_singular_values [matrices=1000] [repeats=200] [--json OUT SOURCE_DIR] (ctest -L perf)
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>
#include <cstdlib>
#include <string>
#include <random>
#include <vector>

#include "bench_timing.hpp"
#include "perf_record.hpp"
#include "hexapod/hexapod.hpp"
#include "singular_values.hpp"

using namespace hexapod;

namespace {

using Matrix6l = Eigen::Matrix<long double, 6, 6>;

/// U diag(sigma) V^T with random orthogonal U, V and sigma spread log-uniformly over [1/kappa, 1].
Matrix6d with_condition(double kappa, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  auto orthogonal = [&] {
    Matrix6d X;
    for (int k = 0; k < 36; ++k) X.data()[k] = g(rng);
    return Matrix6d(Eigen::HouseholderQR<Matrix6d>(X).householderQ());
  };
  Vector6d sigma;
  for (int i = 0; i < 6; ++i) sigma[i] = std::pow(kappa, -i / 5.0);
  return orthogonal() * sigma.asDiagonal() * orthogonal().transpose();
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  std::string json_path, source_dir = ".";
  for (std::size_t k = 0; k < args.size(); ++k) {
    if (args[k] == "--json" && k + 2 < args.size()) {
      json_path = args[k + 1], source_dir = args[k + 2];
      args.erase(args.begin() + static_cast<long>(k), args.begin() + static_cast<long>(k) + 3);
      break;
    }
  }
  const int n = args.size() > 0 ? std::atoi(args[0].c_str()) : 1000;
  const int repeats = args.size() > 1 ? std::atoi(args[1].c_str()) : 200;
  const int accuracy_samples = json_path.empty() ? 2000 : 200;
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const double length = stewart.characteristic_length();
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Matrix6d> jacobians(n);
  for (int k = 0; k < n; ++k) {
    Vector6d tw;
    tw << 5 * u(rng), 5 * u(rng), 5 * u(rng), 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng);
    stewart.jacobian(retract(stewart.home_pose(), tw), jacobians[k]);
    jacobians[k].rightCols<3>() /= length;
  }
  std::printf("paper type 1 Jacobians (normalised), %d per batch, %d repeats\n", n, repeats);
  std::vector<Vector6d> out(n);
  const bench::Summary svd = bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) out[k] = Eigen::JacobiSVD<Matrix6d>(jacobians[k]).singularValues();
    bench::keep(out);
  }, n, repeats);
  bench::print_row("baseline: Eigen::JacobiSVD<Matrix6d> values", svd);
  const bench::Summary ours = bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) out[k] = detail::singular_values(jacobians[k]);
    bench::keep(out);
  }, n, repeats);
  bench::print_row("detail::singular_values (one-sided Jacobi)", ours, svd.median);
  const bench::Summary metrics = bench::time_per_item([&] {
    for (int k = 0; k < n; ++k) out[k][0] = kinematic_metrics(jacobians[k]).sigma_min;
    bench::keep(out);
  }, n, repeats);
  bench::print_row("kinematic_metrics", metrics, svd.median);
  bench::print_row("eig(J^T J), SelfAdjointEigenSolver", bench::time_per_item([&] {
    for (int k = 0; k < n; ++k)
      out[k] = Eigen::SelfAdjointEigenSolver<Matrix6d>(jacobians[k].transpose() * jacobians[k], Eigen::EigenvaluesOnly)
                   .eigenvalues();
    bench::keep(out);
  }, n, repeats), svd.median);

  std::printf("\naccuracy against a long-double JacobiSVD, %d random U diag V^T per kappa (max relative error)\n", accuracy_samples);
  for (double kappa : {1.0, 1e2, 1e4, 1e6, 1e8, 1e10}) {
    double ours_all = 0.0, ours_min = 0.0, eigen_all = 0.0, eigen_min = 0.0;
    for (int k = 0; k < accuracy_samples; ++k) {
      const Matrix6d A = with_condition(kappa, rng);
      const Eigen::Matrix<long double, 6, 1> ref = Eigen::JacobiSVD<Matrix6l>(A.cast<long double>()).singularValues();
      const Vector6d ours = detail::singular_values(A), eig = Eigen::JacobiSVD<Matrix6d>(A).singularValues();
      for (int i = 0; i < 6; ++i) {
        const double e1 = static_cast<double>(std::abs((ours[i] - ref[i]) / ref[i]));
        const double e2 = static_cast<double>(std::abs((eig[i] - ref[i]) / ref[i]));
        ours_all = std::max(ours_all, e1 / std::max(1.0, static_cast<double>(ref[0] / ref[i])));
        eigen_all = std::max(eigen_all, e2 / std::max(1.0, static_cast<double>(ref[0] / ref[i])));
        if (i == 5) ours_min = std::max(ours_min, e1), eigen_min = std::max(eigen_min, e2);
      }
    }
    std::printf("kappa %8.0e  sigma_min: ours %.2e  JacobiSVD %.2e   all (relative / (s_max/s_i)): ours %.2e  JacobiSVD %.2e\n",
                kappa, ours_min, eigen_min, ours_all, eigen_all);
  }
  if (!json_path.empty()) {
    const std::string baseline = "Eigen::JacobiSVD<Matrix6d> singular values";
    const bool ok = bench::write_records(json_path, "bench_singular_values", source_dir,
                                         {{"detail::singular_values", ours.median, baseline, svd.median},
                                          {"kinematic_metrics", metrics.median, baseline, svd.median}});
    std::printf("\nrecord: %s\n", ok ? json_path.c_str() : "NOT WRITTEN");
    return ok ? 0 : 1;
  }
  return 0;
}
