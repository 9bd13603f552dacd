// detail::singular_values (one-sided Jacobi, no U/V) against a long-double SVD of the same
// matrix: the digits of the SVD on well-conditioned matrices, sigma_min to 1e-8 down to kappa 1e8,
// the hexapod's near-singular poses, and the edge cases (zero, rank-deficient, tiny, huge, NaN).
#include <doctest/doctest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>

#include "hexapod/hexapod.hpp"
#include "singular_values.hpp"

using namespace hexapod;

namespace {

using Matrix6l = Eigen::Matrix<long double, 6, 6>;
using Vector6l = Eigen::Matrix<long double, 6, 1>;

Vector6l reference(const Matrix6d& A) { return Eigen::JacobiSVD<Matrix6l>(A.cast<long double>()).singularValues(); }

Matrix6d random_orthogonal(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Matrix6d X;
  for (int k = 0; k < 36; ++k) X.data()[k] = g(rng);
  return Eigen::HouseholderQR<Matrix6d>(X).householderQ();
}

/// Largest relative error of sigma_min, and of the others scaled by sigma_i / sigma_max.
struct Errors {
  double sigma_min = 0.0, scaled = 0.0;
};
Errors errors(const Matrix6d& A) {
  const Vector6d s = detail::singular_values(A);
  const Vector6l r = reference(A);
  Errors e;
  for (int i = 0; i < 6; ++i) {
    const double rel = static_cast<double>(std::abs((s[i] - r[i]) / r[i]));
    e.scaled = std::max(e.scaled, rel * static_cast<double>(r[i] / r[0]));
    if (i == 5) e.sigma_min = rel;
  }
  return e;
}

}  // namespace

TEST_CASE("singular_values: the SVD's digits on well-conditioned matrices, descending") {
  std::mt19937_64 rng(20261217);
  std::normal_distribution<double> g;
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    Matrix6d A;
    for (int i = 0; i < 36; ++i) A.data()[i] = g(rng);
    const Vector6l r = reference(A);
    if (r[0] > 100.0 * r[5]) continue;  // well-conditioned only here
    const Vector6d s = detail::singular_values(A);
    for (int i = 0; i < 6; ++i) worst = std::max(worst, static_cast<double>(std::abs((s[i] - r[i]) / r[i])));
    for (int i = 0; i < 5; ++i) CHECK(s[i] >= s[i + 1]);
  }
  CHECK(worst <= 1e-12);
  CHECK(worst > 0.0);  // the comparison is not vacuous
}

TEST_CASE("singular_values: sigma_min to 1e-8 relative down to kappa 1e8, graded and clustered spectra") {
  std::mt19937_64 rng(7);
  for (double kappa : {1e2, 1e4, 1e6, 1e8}) {
    double worst_min = 0.0, worst_scaled = 0.0;
    for (int k = 0; k < 200; ++k) {
      Vector6d sigma;
      switch (k % 3) {
        case 0: for (int i = 0; i < 6; ++i) sigma[i] = std::pow(kappa, -i / 5.0); break;  // graded
        case 1: sigma << 1, 1, 1, 1, 1, 1 / kappa; break;                                   // one small
        default: sigma << 1, 0.5, 0.5, 2 / kappa, 1.5 / kappa, 1 / kappa; break;           // clusters
      }
      const Matrix6d A = random_orthogonal(rng) * sigma.asDiagonal() * random_orthogonal(rng).transpose();
      const Errors e = errors(A);
      worst_min = std::max(worst_min, e.sigma_min);
      worst_scaled = std::max(worst_scaled, e.scaled);
    }
    CAPTURE(kappa);
    CHECK(worst_min <= 1e-8);
    CHECK(worst_scaled <= 1e-14);  // every value to the SVD's absolute accuracy (eps sigma_max)
  }
}

TEST_CASE("singular_values: near-singular hexapod poses (normalised J of paper type 1)") {
  // Walk the platform towards a singular pose: rotate about z until J loses rank. Every pose is
  // checked against the long-double SVD, down to kappa ~ 1e8 and beyond.
  const StewartPlatform hexapod = StewartPlatform::paper_type1();
  const double length = hexapod.characteristic_length();
  int near_singular = 0;
  for (double angle = 0.0; angle < 3.2; angle += 0.01) {
    Pose T = hexapod.home_pose();
    T.rotation = Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix();
    Matrix6d J;
    if (hexapod.jacobian(T, J) != Status::Ok) continue;
    J.rightCols<3>() /= length;
    const Vector6l r = reference(J);
    const double kappa = static_cast<double>(r[0] / r[5]);
    if (kappa > 1e10) continue;
    near_singular += kappa > 1e3;
    const Errors e = errors(J);
    CAPTURE(angle);
    CAPTURE(kappa);
    CHECK(e.sigma_min <= std::max(1e-12, 1e-16 * kappa));
    CHECK(e.scaled <= 1e-14);
  }
  CHECK(near_singular > 0);  // the walk did come near the singularity
}

TEST_CASE("singular_values: edge cases") {
  CHECK(detail::singular_values(Matrix6d::Zero()) == Vector6d::Zero());
  CHECK(detail::singular_values(Matrix6d::Identity()).isApprox(Vector6d::Ones(), 1e-15));
  Vector6d d;
  d << 3, -7, 0, 1e-3, 2, 0;  // diagonal: |d| sorted, exact zeros stay zero
  Vector6d expected;
  expected << 7, 3, 2, 1e-3, 0, 0;
  CHECK(detail::singular_values(Matrix6d(d.asDiagonal())) == expected);
  std::mt19937_64 rng(3);
  const Matrix6d A = random_orthogonal(rng) * Vector6d(Vector6d::LinSpaced(6, 6, 1)).asDiagonal() *
                     random_orthogonal(rng).transpose();
  for (double scale : {1e-250, 1e250, 1e-300, 1e300}) {  // scaled exactly by powers of two inside: no over/underflow
    const Vector6d s = detail::singular_values(A * scale);
    CHECK(s.isApprox(Vector6d::LinSpaced(6, 6, 1) * scale, 1e-13));
  }
  // Subnormal and near-overflow matrices: the power-of-two scaling itself must not overflow.
  const Vector6d tiny = detail::singular_values(Matrix6d::Identity() * 4e-310);
  CHECK(tiny.isApprox(Vector6d::Constant(4e-310), 1e-3));  // a subnormal has few digits
  const Vector6d huge = detail::singular_values(Matrix6d::Identity() * 1.5e308);
  CHECK(huge.isApprox(Vector6d::Constant(1.5e308), 1e-15));
  Matrix6d rank_five = A;
  rank_five.col(2) = rank_five.col(0) + rank_five.col(1);
  const Vector6d s = detail::singular_values(rank_five);
  CHECK(s[5] <= 1e-14 * s[0]);
  Matrix6d bad = A;
  bad(3, 4) = std::numeric_limits<double>::quiet_NaN();
  CHECK(detail::singular_values(bad).array().isNaN().all());
  bad(3, 4) = std::numeric_limits<double>::infinity();
  CHECK(detail::singular_values(bad).array().isNaN().all());
}

TEST_CASE("singular_values: columns of widely different scales (found by fuzz_metrics)") {
  // Entries of order 1 next to columns of order 1e-149 and 1e-300: a Householder reflector of
  // the tiny columns would be built from subnormal squares (|v|^2 rounding to 0 gave NaN).
  Matrix6d A = Matrix6d::Zero();
  A.row(2) << 0, -0.99, 0, 1e-294, 1e-294, 0;
  A.row(1) << 0, 1e-300, 1e-300, 0, 0, -3.7e-149;
  A.row(4) << 1e-300, 0, -1, -1e6, -1e6, -1e6;
  A.row(5) << -1, -1, -1, -1e6, -1e6, -1e6;
  const Vector6d s = detail::singular_values(A);
  REQUIRE(s.allFinite());
  const Vector6l expected = reference(A);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(s[i] - static_cast<double>(expected[i])) <= 1e-14 * s[0]);
  for (int i = 3; i < 6; ++i) CHECK(std::abs(s[i]) <= 1e-14 * s[0]);  // below the absolute accuracy
  for (int i = 0; i + 1 < 6; ++i) CHECK(s[i] >= s[i + 1]);
}
