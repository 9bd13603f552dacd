// The one Newton core (cpp/src/fk/newton.hpp, white-box): its two loops agree on the answer, the
// tracker's loop always steps and keeps the factorisation of its last step, the FK's hands back
// r and J at the answer, and normalising the rotation columns changes the step by rounding only.
#include <doctest/doctest.h>

#include <random>

#include "fk/build_model.hpp"
#include "fk/formulations.hpp"
#include "fk/newton.hpp"
#include "hexapod/hexapod.hpp"

using namespace hexapod;
using namespace hexapod::detail;

namespace {

struct Fixture {
  StewartPlatform platform = StewartPlatform::paper_type1();
  FkModel model;
  Pose truth, guess;
  LegVector q;
  Fixture() {
    build_fk_model(platform.base_anchors(), platform.platform_anchors(), platform.min_length(), platform.max_length(),
                   platform.characteristic_length(), false, model);
    Vector6d x;
    x << 0.3, -0.2, 7.5, 0.1, -0.05, 0.2;
    truth = pose_from_xyz_rpy(x);
    platform.inverse_kinematics(truth, q);
    Vector6d nudge;
    nudge << 0.01, -0.02, 0.015, 0.01, 0.005, -0.01;
    guess = retract(truth, nudge);
  }
};

SolverSettings tight() {
  SolverSettings s;
  s.residual_tolerance = 1e-12;
  return s;
}

}  // namespace

TEST_CASE("newton core: both loops reach the same root; the FK's loop returns r and J at the answer") {
  const Fixture f;
  const LengthSO3Problem problem{f.model, f.q};
  Pose a = f.guess, b = f.guess;
  SolverCounters ca, cb;
  NewtonState<LengthSO3Problem> sa, sb;
  NewtonRules step_then_test;
  step_then_test.loop = NewtonLoop::StepThenTest;
  CHECK(newton(problem, a, tight(), NewtonRules{}, ca, sa) == SolverExit::Converged);
  CHECK(newton(problem, b, tight(), step_then_test, cb, sb) == SolverExit::Converged);
  CHECK(pose_error(a, f.truth).norm() < 1e-10);
  CHECK(pose_error(b, f.truth).norm() < 1e-10);
  REQUIRE(sa.at_answer.valid);
  Vector6d r;
  Matrix6d J;
  REQUIRE(problem.jacobian(a, r, J));
  CHECK(sa.at_answer.J == J);
  CHECK(sa.at_answer.r == r);
  CHECK(sa.error == r.cwiseAbs().maxCoeff());
  CHECK_FALSE(sb.at_answer.valid);  // the tracker's loop spends no Jacobian on the answer
  CHECK(sb.factorised);
  CHECK(cb.evaluations == 3 * cb.iterations);  // one Jacobian per step, one residual after it
}

TEST_CASE("newton core: the tracker's loop steps once even from the exact answer, keeping that factorisation") {
  const Fixture f;
  const LengthSO3Problem problem{f.model, f.q};
  Pose x = f.truth;
  SolverCounters c;
  NewtonState<LengthSO3Problem> st;
  NewtonRules rules;
  rules.loop = NewtonLoop::StepThenTest;
  rules.rotation_scale = f.platform.characteristic_length();
  CHECK(newton(problem, x, tight(), rules, c, st) == SolverExit::Converged);
  CHECK(c.iterations == 1);
  REQUIRE(st.factorised);
  Vector6d r;
  Matrix6d J;
  REQUIRE(problem.jacobian(f.truth, r, J));
  J.rightCols<3>() /= rules.rotation_scale;  // normalised coordinates
  CHECK((st.J - J).cwiseAbs().maxCoeff() == 0.0);
  CHECK((st.lu.reconstructedMatrix() - J).cwiseAbs().maxCoeff() < 1e-14);
  // The FK's loop tests first: no step from the exact answer.
  Pose y = f.truth;
  SolverCounters cf;
  NewtonState<LengthSO3Problem> sf;
  CHECK(newton(problem, y, tight(), NewtonRules{}, cf, sf) == SolverExit::Converged);
  CHECK(cf.iterations == 0);
}

TEST_CASE("newton core: normalised rotation columns change the iterates by rounding only; bounds hold") {
  const Fixture f;
  const LengthSO3Problem problem{f.model, f.q};
  SolverSettings one = tight();
  one.max_iterations = 1;
  Pose plain = f.guess, scaled = f.guess;
  SolverCounters c1, c2;
  NewtonState<LengthSO3Problem> s1, s2;
  NewtonRules rules;
  CHECK(newton(problem, plain, one, rules, c1, s1) == SolverExit::MaxIterations);
  rules.rotation_scale = f.platform.characteristic_length();
  CHECK(newton(problem, scaled, one, rules, c2, s2) == SolverExit::MaxIterations);
  CHECK(c1.iterations == 1);
  CHECK(pose_error(plain, scaled).norm() < 1e-13);
  // A singular system is reported, not stepped through: a guess with the platform in the base plane
  // of a planar 6-6 has J with zero z rows.
  Pose flat = f.truth;
  flat.translation.z() = 0.0;
  flat.rotation.setIdentity();
  Pose x = flat;
  SolverCounters c3;
  NewtonState<LengthSO3Problem> s3;
  CHECK(newton(problem, x, tight(), NewtonRules{}, c3, s3) == SolverExit::Singular);
}

// Issue 15, item 6: LengthSO3Problem computes the six legs at once; each leg's operations are those
// of the per-leg Eigen expressions (the lane kernels repeat them), so r and J are the same bits.
TEST_CASE("length residuals and Jacobian of all legs at once equal the per-leg expressions bit for bit") {
  Fixture f;
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    Vector6d x;
    x << u(rng), u(rng), 7.5 + u(rng), 0.5 * u(rng), 0.5 * u(rng), 0.5 * u(rng);
    const Pose T = pose_from_xyz_rpy(x);
    const LengthSO3Problem problem{f.model, f.q};
    Vector6d r, r_only;
    Matrix6d J;
    REQUIRE(problem.jacobian(T, r, J));
    REQUIRE(problem.residual(T, r_only));
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d rotated = T.rotation * f.model.platform.col(i);
      const Vector3d strut = rotated + T.translation - f.model.base.col(i);
      const double length = strut.norm();
      const Vector3d w = strut / length;
      const Vector3d m = rotated.cross(w);
      CHECK(r[i] == length - f.q[i]);
      CHECK(r_only[i] == r[i]);
      for (int k2 = 0; k2 < 3; ++k2) {
        CHECK(J(i, k2) == w[k2]);
        CHECK(J(i, 3 + k2) == m[k2]);
      }
    }
  }
  // A strut of (nearly) zero length is non-finite for the solver: J is not tested entry by entry.
  Pose collapsed;
  collapsed.translation = f.model.base.col(0) - f.model.platform.col(0) + Vector3d(1e-160, 0.0, 0.0);
  Vector6d r;
  Matrix6d J;
  const LegVector q = LegVector::Ones();
  CHECK_FALSE((LengthSO3Problem{f.model, q}.jacobian(collapsed, r, J)));
}
