// detail::smallest_singular_value (the FK's default sigma_min: Laguerre on the tridiagonalised
// A^T A, the full SVD as fallback) against a long-double SVD of the same matrix: both paths,
// clustered and graded spectra down to kappa 1e8, the hexapod's near-singular poses, random
// geometries, the edge cases; and FkResult::sigma_min of every formulation and of the guideway FK.
#include <doctest/doctest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <random>

#include "hexapod/hexapod.hpp"
#include "singular_values.hpp"
#include "smallest_singular_value.hpp"

using namespace hexapod;

namespace {

using Matrix6l = Eigen::Matrix<long double, 6, 6>;

long double reference_min(const Matrix6d& A) {
  return Eigen::JacobiSVD<Matrix6l>(A.cast<long double>()).singularValues()[5];
}
double relative_error(double s, const Matrix6d& A) {
  const long double r = reference_min(A);
  return static_cast<double>(std::abs((s - r) / r));
}
/// ||A||_F / sigma_min: the fast path answers up to kFastPathRatio.
double frobenius_ratio(const Matrix6d& A) { return static_cast<double>(A.norm() / reference_min(A)); }

Matrix6d random_orthogonal(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Matrix6d X;
  for (int k = 0; k < 36; ++k) X.data()[k] = g(rng);
  return Eigen::HouseholderQR<Matrix6d>(X).householderQ();
}

/// Spectra that make inverse iteration and Laguerre slow: a cluster at the bottom (pairs and
/// triples, exact or split by 1e-6 .. 1e-3), all equal, graded, one small value.
Vector6d spectrum(int kind, double kappa, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Vector6d s;
  for (int i = 0; i < 6; ++i) s[i] = std::pow(kappa, u(rng));  // in [1, kappa]
  s[0] = 1.0;
  s[1] = kappa;
  switch (kind % 6) {
    case 0: s[2] = 1.0 + 1e-6 * u(rng); break;
    case 1: s[2] = 1.0, s[3] = 1.0 + 1e-3 * u(rng); break;
    case 2: s.setConstant(kappa), s[0] = 1.0; break;
    case 3: for (int i = 0; i < 6; ++i) s[i] = std::pow(kappa, i / 5.0); break;
    case 4: s[2] = 1.0; break;  // an exact pair
    default: break;
  }
  return s;
}

}  // namespace

TEST_CASE("smallest_singular_value: the fast path to <= 4e-12 relative (kappa up to ~60), any spectrum") {
  std::mt19937_64 rng(20261217);
  double worst = 0.0;
  int fast = 0;
  for (double kappa : {1.0, 1.5, 3.0, 10.0, 25.0, 40.0}) {
    for (int k = 0; k < 120; ++k) {
      const Matrix6d A = random_orthogonal(rng) * spectrum(k, kappa, rng).asDiagonal() * random_orthogonal(rng).transpose();
      fast += frobenius_ratio(A) <= detail::kFastPathRatio;
      worst = std::max(worst, relative_error(detail::smallest_singular_value(A), A));
    }
  }
  CHECK(fast >= 600);  // (almost) all of them on the fast path
  CHECK(worst <= 4e-12);
  CHECK(worst > 0.0);  // the comparison is not vacuous
}

TEST_CASE("smallest_singular_value: well-conditioned random matrices to <= 1e-13, as the SVD") {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    Matrix6d A;
    for (int i = 0; i < 36; ++i) A.data()[i] = g(rng) + (i % 7 == 0 ? 4.0 : 0.0);
    if (frobenius_ratio(A) > 10.0) continue;
    worst = std::max(worst, relative_error(detail::smallest_singular_value(A), A));
  }
  CHECK(worst <= 1e-13);
}

TEST_CASE("smallest_singular_value: beyond the fast path, the SVD's digits (<= 1e-8 down to kappa 1e8)") {
  std::mt19937_64 rng(11);
  for (double kappa : {1e2, 1e4, 1e6, 1e8}) {
    double worst = 0.0;
    for (int k = 0; k < 60; ++k) {
      const Matrix6d A = random_orthogonal(rng) * spectrum(k, kappa, rng).asDiagonal() * random_orthogonal(rng).transpose();
      const double s = detail::smallest_singular_value(A);
      worst = std::max(worst, relative_error(s, A));
      if (frobenius_ratio(A) > 1.01 * detail::kFastPathRatio) CHECK(s == detail::singular_values(A)[5]);
    }
    CAPTURE(kappa);
    CHECK(worst <= 1e-8);
  }
}

TEST_CASE("normalised_sigma_min: near-singular and random hexapod poses, as kinematic_metrics") {
  // Paper type 1 rotated about z towards its singularity (kappa to 1e10), then random 6-6 geometries
  // at random poses: against the long-double SVD and kinematic_metrics (the full SVD).
  const StewartPlatform hexapod = StewartPlatform::paper_type1();
  const double length = hexapod.characteristic_length();
  int near_singular = 0;
  for (double angle = 0.0; angle < 3.2; angle += 0.01) {
    Pose T = hexapod.home_pose();
    T.rotation = Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix();
    Matrix6d J;
    if (hexapod.jacobian(T, J) != Status::Ok) continue;
    const double s = detail::normalised_sigma_min(J, length);
    Matrix6d scaled = J;
    scaled.rightCols<3>() /= length;
    const long double r = reference_min(scaled);
    const double kappa = static_cast<double>(Eigen::JacobiSVD<Matrix6l>(scaled.cast<long double>()).singularValues()[0] / r);
    if (kappa > 1e10) continue;
    near_singular += kappa > 1e3;
    CAPTURE(angle);
    CAPTURE(kappa);
    CHECK(relative_error(s, scaled) <= std::max(4e-12, 1e-16 * kappa));
    CHECK(s == doctest::Approx(kinematic_metrics(J, length).sigma_min).epsilon(std::max(4e-12, 1e-16 * kappa)));
  }
  CHECK(near_singular > 0);

  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 200; ++k) {
    Anchors base, platform;
    for (int i = 0; i < 6; ++i) {
      const double a = 2.0 * M_PI * (i + 0.3 * u(rng)) / 6.0, b = a + 0.5 * u(rng);
      base.col(i) << 1.0 * std::cos(a), 1.0 * std::sin(a), 0.05 * u(rng);
      platform.col(i) << 0.5 * std::cos(b), 0.5 * std::sin(b), 0.05 * u(rng);
    }
    Pose T;
    T.translation << 0.2 * u(rng), 0.2 * u(rng), 1.0 + 0.3 * u(rng);
    T.rotation = pose_from_xyz_rpy((Vector6d() << 0, 0, 0, 0.3 * u(rng), 0.3 * u(rng), 0.5 * u(rng)).finished()).rotation;
    Matrix6d J;
    for (int i = 0; i < 6; ++i) {  // J_q_x rows (w_i, (R p_i) x w_i), as StewartPlatform::jacobian
      const Vector3d rotated = T.rotation * platform.col(i);
      const Vector3d w = (rotated + T.translation - base.col(i)).normalized();
      J.row(i) << w.transpose(), rotated.cross(w).transpose();
    }
    Matrix6d scaled = J;
    scaled.rightCols<3>() /= 0.5;
    const long double r = reference_min(scaled);
    const double kappa = static_cast<double>(Eigen::JacobiSVD<Matrix6l>(scaled.cast<long double>()).singularValues()[0] / r);
    const double e = relative_error(detail::normalised_sigma_min(J, 0.5), scaled);
    CAPTURE(kappa);
    CHECK(e <= std::max(4e-12, 1e-16 * kappa));
    worst = std::max(worst, e);
  }
  CHECK(worst > 0.0);
}

TEST_CASE("smallest_singular_value: edge cases") {
  CHECK(detail::smallest_singular_value(Matrix6d::Zero()) == 0.0);
  CHECK(detail::smallest_singular_value(Matrix6d::Identity()) == doctest::Approx(1.0).epsilon(1e-15));
  Vector6d d;
  d << 3, -7, 0.5, 1e-3, 2, 4;
  CHECK(detail::smallest_singular_value(Matrix6d(d.asDiagonal())) == doctest::Approx(1e-3).epsilon(1e-14));
  d[2] = 0.0;  // exactly singular: 0 from the fallback
  CHECK(detail::smallest_singular_value(Matrix6d(d.asDiagonal())) == 0.0);
  std::mt19937_64 rng(3);
  const Matrix6d A = random_orthogonal(rng) * Vector6d(Vector6d::LinSpaced(6, 6, 1)).asDiagonal() *
                     random_orthogonal(rng).transpose();
  for (double scale : {1e-250, 1e250, 1e-300, 1e300, 1.0}) {  // power-of-two scaling inside
    CAPTURE(scale);
    CHECK(detail::smallest_singular_value(A * scale) == doctest::Approx(scale).epsilon(1e-13));
  }
  CHECK(detail::smallest_singular_value(Matrix6d::Identity() * 4e-310) == doctest::Approx(4e-310).epsilon(1e-3));
  CHECK(detail::smallest_singular_value(Matrix6d::Identity() * 1.5e308) == doctest::Approx(1.5e308).epsilon(1e-15));
  Matrix6d rank_five = A;
  rank_five.col(2) = rank_five.col(0) + rank_five.col(1);
  CHECK(detail::smallest_singular_value(rank_five) <= 1e-14 * 6.0);
  Matrix6d bad = A;
  bad(3, 4) = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(detail::smallest_singular_value(bad)));
  CHECK(std::isnan(detail::normalised_sigma_min(bad, 1.0)));
  bad(3, 4) = std::numeric_limits<double>::infinity();
  CHECK(std::isnan(detail::smallest_singular_value(bad)));
  CHECK(std::isnan(detail::normalised_sigma_min(A, 0.0)));
  CHECK(std::isnan(detail::normalised_sigma_min(A, -1.0)));
  CHECK(std::isnan(detail::normalised_sigma_min(A, std::numeric_limits<double>::infinity())));
  CHECK(std::isnan(detail::normalised_sigma_min(A * 1e300, 1e-300)));  // the scaled J overflows
  CHECK(std::isnan(kinematic_metrics(A * 1e300, 1e-300).sigma_min));  // the same rule
}

TEST_CASE("FkResult::sigma_min of every formulation and of the guideway FK: sigma_min of J_q_x at the answer") {
  const StewartPlatform platform = StewartPlatform::paper_type1();
  const double length = platform.characteristic_length();
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 20; ++k) {
    Pose truth = platform.home_pose();
    truth.translation += Vector3d(0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)) * platform.max_length();
    truth.rotation = pose_from_xyz_rpy((Vector6d() << 0, 0, 0, 0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)).finished()).rotation;
    LegVector q;
    if (platform.inverse_kinematics(truth, q) != Status::Ok) continue;
    for (int f = 0; f < kNumFormulations; ++f) {
      FkOptions o;
      o.formulation = static_cast<Formulation>(f);
      FkResult result;
      ForwardKinematics(platform, o).solve(q, platform.home_pose(), result);
      if (!has_answer(result.status)) continue;
      Matrix6d J;
      REQUIRE(platform.jacobian(result.T_base_platform, J) == Status::Ok);
      CAPTURE(f);
      CHECK(result.sigma_min == doctest::Approx(kinematic_metrics(J, length).sigma_min).epsilon(1e-11));
      ++checked;
    }
  }
  CHECK(checked >= 60);

  const GuidewayHexapod guideway = GuidewayHexapod::paper_type2();
  const GuidewayForwardKinematics gfk(guideway);
  const Pose home = guideway.home_pose();
  LegVector s;
  REQUIRE(guideway.inverse_kinematics(home, s) == Status::Ok);
  FkResult result;
  REQUIRE(has_answer(gfk.solve(s, home, result)));
  Matrix6d J;  // J_q_x of the equivalent 6-6 (slider points as base joints, struts of length l)
  for (int i = 0; i < 6; ++i) {
    const Vector3d rotated = result.T_base_platform.rotation * guideway.platform_anchors().col(i);
    const Vector3d w = (rotated + result.T_base_platform.translation - guideway.slider_points(s).col(i)).normalized();
    J.row(i) << w.transpose(), rotated.cross(w).transpose();
  }
  // (paper type 2 at home has exactly equal pairs of singular values: the split tridiagonal)
  CHECK(result.sigma_min == doctest::Approx(kinematic_metrics(J, guideway.characteristic_length()).sigma_min).epsilon(1e-11));
}
