// Every formulation's analytic Jacobian against central finite differences (white-box: the
// formulations live in a private header), and F2's constants against the leg equations.
#include <doctest/doctest.h>

#include <random>

#include "fk/build_model.hpp"
#include "fk/canonical.hpp"
#include "fk/formulations.hpp"
#include "fk_test_util.hpp"

using namespace hexapod;
using namespace hexapod::detail;

namespace {

template <class P>
double jacobian_error(const P& problem, const typename P::State& x) {
  typename P::Vec r, rp, rm;
  typename P::Mat J, fd;
  REQUIRE(problem.jacobian(x, r, J));
  const double h = 1e-6;
  for (int k = 0; k < P::N; ++k) {
    typename P::Vec e = P::Vec::Zero();
    e[k] = h;
    typename P::State xp, xm;
    problem.plus(x, e, xp);
    problem.plus(x, -e, xm);
    problem.residual(xp, rp);
    problem.residual(xm, rm);
    fd.col(k) = (rp - rm) / (2 * h);
  }
  return (J - fd).cwiseAbs().maxCoeff() / std::max(1.0, J.cwiseAbs().maxCoeff());
}

FkModel model_of(const StewartPlatform& platform) {
  FkModel m;
  build_fk_model(platform.base_anchors(), platform.platform_anchors(), platform.min_length(), platform.max_length(),
                 platform.characteristic_length(), true, m);
  return m;
}

}  // namespace

TEST_CASE("analytic Jacobians match central differences") {
  for (const StewartPlatform& platform : {fk_test::industrial_hexapod(), StewartPlatform::paper_type1()}) {
    const FkModel m = model_of(platform);
    REQUIRE(m.canonical.supported);
    std::mt19937_64 rng(31);
    const Pose home = platform.home_pose();
    for (int k = 0; k < fk_test::samples(50); ++k) {
      const Pose truth = fk_test::random_pose(rng, home, 0.1 * platform.characteristic_length(), 0.3);
      const Pose x = fk_test::random_pose(rng, truth, 0.05 * platform.characteristic_length(), 0.1);
      LegVector q;
      platform.inverse_kinematics(truth, q);
      const LengthSO3Problem so3{m, q};
      const SquaredRpyProblem rpy{m, q};
      const SquaredQuaternionProblem quat{m, q};
      const CanonicalProblem canonical(m, q);
      CHECK(jacobian_error(so3, so3.state(x)) < 1e-7);
      CHECK(jacobian_error(rpy, rpy.state(x)) < 1e-7);
      CHECK(jacobian_error(quat, quat.state(x)) < 1e-7);
      CHECK(jacobian_error(canonical, canonical.state(x)) < 1e-7);
      // The SO(3) Jacobian is the platform's J_q_x.
      Vector6d r;
      Matrix6d J, J_platform;
      so3.jacobian(x, r, J);
      platform.jacobian(x, J_platform);
      CHECK((J - J_platform).cwiseAbs().maxCoeff() < 1e-14);
    }
  }
}

TEST_CASE("F2's residuals vanish at the true pose (constants of PAPER.md 3.2)") {
  for (const StewartPlatform& platform : {fk_test::industrial_hexapod(), StewartPlatform::paper_type1()}) {
    const FkModel m = model_of(platform);
    std::mt19937_64 rng(32);
    for (int k = 0; k < fk_test::samples(100); ++k) {
      const Pose truth = fk_test::random_pose(rng, platform.home_pose(), 0.2 * platform.characteristic_length(), 0.3);
      LegVector q;
      platform.inverse_kinematics(truth, q);
      const CanonicalProblem canonical(m, q);
      // The unknowns X3 read off the truth; t_x, t_y, n_y then come from the three linear legs.
      const Vector6d x = canonical.state(truth);
      Vector6d r;
      canonical.residual(x, r);
      CHECK(r.cwiseAbs().maxCoeff() < 1e-12 * std::max(1.0, q.squaredNorm()));
      CHECK(pose_error(canonical.pose(x), truth).norm() < 1e-12 * std::max(1.0, q.maxCoeff()));
    }
  }
}
