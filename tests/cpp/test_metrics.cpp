#include <doctest/doctest.h>

#include <hexapod/hexapod.hpp>
#include <Eigen/Eigenvalues>
#include <limits>

#include "test_support.hpp"

using namespace hexapod;

TEST_CASE("metrics of a known matrix") {
  Vector6d d;
  d << 4.0, 1.0, 2.0, 0.5, 8.0, 3.0;
  const Matrix6d J = d.asDiagonal();
  const KinematicMetrics m = kinematic_metrics(J);
  CHECK(m.sigma_max == doctest::Approx(8.0));
  CHECK(m.sigma_min == doctest::Approx(0.5));
  CHECK(m.condition_number == doctest::Approx(16.0));
  CHECK(m.manipulability == doctest::Approx(4.0 * 1.0 * 2.0 * 0.5 * 8.0 * 3.0));
  // normalisation divides the rotational columns: 0.5, 8, 3 -> 0.25, 4, 1.5
  const KinematicMetrics n = kinematic_metrics(J, 2.0);
  CHECK(n.sigma_max == doctest::Approx(4.0));
  CHECK(n.sigma_min == doctest::Approx(0.25));
  CHECK(n.manipulability == doctest::Approx(m.manipulability / 8.0));
}

TEST_CASE("metrics agree with the eigenvalues of J^T J and with |det J| on random Jacobians") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  std::mt19937_64 rng(9);
  for (int k = 0; k < 200; ++k) {
    Matrix6d J;
    REQUIRE(s.jacobian(test::random_pose_near(rng, s.home_pose(), 10.0, 0.4), J) == Status::Ok);
    const KinematicMetrics m = kinematic_metrics(J);
    CHECK(m.manipulability == doctest::Approx(std::abs(J.determinant())).epsilon(1e-10));
    Eigen::SelfAdjointEigenSolver<Matrix6d> eig(J.transpose() * J);
    CHECK(m.sigma_min == doctest::Approx(std::sqrt(eig.eigenvalues()[0])).epsilon(1e-6));
    CHECK(m.condition_number >= 1.0);
  }
}

TEST_CASE("a singular Jacobian has infinite condition number; NaN input gives NaN, not garbage") {
  Matrix6d J = Matrix6d::Identity();
  J(5, 5) = 0.0;
  const KinematicMetrics m = kinematic_metrics(J);
  CHECK(m.sigma_min == 0.0);
  CHECK(std::isinf(m.condition_number));
  J(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(kinematic_metrics(J).condition_number));
  CHECK(std::isnan(kinematic_metrics(Matrix6d::Identity(), 0.0).sigma_min));
}
