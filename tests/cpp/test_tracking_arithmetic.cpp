// The tracker's own arithmetic (issue 15, item 6): its LU (tracking/cycle_lu.hpp) against Eigen's,
// its small-angle maps (tracking/small_motion.hpp) against pose.cpp's, to rounding; and the FK's
// series coefficients (fk/so3_retract.hpp) against sin / cos.
#include <doctest/doctest.h>

#include <Eigen/LU>
#include <cmath>
#include <random>

#include "fk/newton.hpp"
#include "fk/so3_retract.hpp"
#include "hexapod/hexapod.hpp"
#include "tracking/cycle_lu.hpp"
#include "tracking/small_motion.hpp"

using namespace hexapod;
using namespace hexapod::detail;

TEST_CASE("the tracker's LU solves like Eigen's PartialPivLU, with the same pivots, and flags singular J") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int k = 0; k < 2000; ++k) {
    Matrix6d A;
    Vector6d b;
    for (int i = 0; i < 36; ++i) A.data()[i] = u(rng);
    for (int i = 0; i < 6; ++i) b[i] = u(rng);
    A.diagonal().array() += 3.0 * (k % 2);  // half of them diagonally dominant, half not
    const Eigen::PartialPivLU<Matrix6d> eigen(A);
    CycleLu ours;
    ours.compute(A);
    const Vector6d x = ours.solve(b), reference = eigen.solve(b);
    worst = std::max(worst, (x - reference).norm() / reference.norm());
    for (int i = 0; i < 6; ++i) {
      CHECK(std::abs(ours.matrixLU()(i, i)) == doctest::Approx(std::abs(eigen.matrixLU()(i, i))).epsilon(1e-10));
      CHECK(ours.inverse_pivots()[i] * ours.matrixLU()(i, i) == doctest::Approx(1.0).epsilon(1e-15));
    }
    CHECK((A * x - b).cwiseAbs().maxCoeff() <= 1e-12);
  }
  CHECK(worst <= 1e-11);
  Matrix6d singular = Matrix6d::Identity();
  singular.col(4) = singular.col(1);
  CycleLu lu;
  lu.compute(singular);
  CHECK(lu_is_singular(lu));
  lu.compute(Matrix6d::Identity());
  CHECK_FALSE(lu_is_singular(lu));
}

TEST_CASE("the cycle's so3_exp, so3_log and reprojection agree with pose.cpp's to rounding") {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double angle : {0.0, 1e-12, 1e-8, 1e-5, 1e-3, 9.9e-3, 1.01e-2, 0.3, 2.0}) {
    for (int k = 0; k < 50; ++k) {
      const Vector3d w = angle * Vector3d(u(rng), u(rng), u(rng)).normalized();
      const Matrix3d R = so3_exp(w), ours = small_so3_exp(w);
      CHECK((ours - R).cwiseAbs().maxCoeff() <= 1e-15);
      CHECK((small_so3_log(R) - so3_log(R)).norm() <= 1e-15 * std::max(1e-3, angle));
      Pose a, b;
      a.rotation = R;
      a.translation = Vector3d(u(rng), u(rng), u(rng));
      b.rotation = so3_exp(Vector3d(u(rng), u(rng), u(rng)));
      CHECK((small_pose_error(a, a) - pose_error(a, a)).norm() <= 1e-15);
      CHECK((small_retract(b, pose_error(a, b)).matrix() - retract(b, pose_error(a, b)).matrix()).cwiseAbs().maxCoeff() <=
            1e-14);
    }
  }
  CHECK_FALSE(small_so3_log(Matrix3d::Constant(std::nan(""))).allFinite());
}

TEST_CASE("the FK's retraction coefficients: series below 0.1 rad, sin / cos above, refused for huge angles") {
  for (const double theta : {1e-9, 1e-6, 1e-4, 1e-2, 0.05, 0.0999, 0.1001, 1.0, 3.0}) {
    double a = 0.0, b = 0.0;
    REQUIRE(so3_exp_coefficients(theta * theta, a, b));
    CHECK(a == doctest::Approx(std::sin(theta) / theta).epsilon(4e-16));
    const double t2 = theta * theta;  // 1 - cos cancels below 0.1 rad: the reference is its series there
    const double reference = theta > 0.1 ? (1.0 - std::cos(theta)) / t2 : 0.5 - t2 / 24.0 + t2 * t2 / 720.0 - t2 * t2 * t2 / 40320.0 + t2 * t2 * t2 * t2 / 3628800.0;
    CHECK(b == doctest::Approx(reference).epsilon(theta > 0.1 ? 1e-13 : 1e-15));
  }
  double a = 0.0, b = 0.0;
  CHECK_FALSE(so3_exp_coefficients(1e16, a, b));
  CHECK_FALSE(so3_exp_coefficients(std::nan(""), a, b));
  Pose T;
  Vector6d twist;
  twist << 0.1, 0.2, 0.3, 0.02, -0.03, 0.01;
  CHECK((so3_retract(T, twist).matrix() - retract(T, twist).matrix()).cwiseAbs().maxCoeff() <= 1e-15);
}
