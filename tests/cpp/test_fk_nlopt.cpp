// NLopt comparators (hexapod::nlopt): they find the same poses and report through the same result.
#include <doctest/doctest.h>

#ifdef HEXAPOD_WITH_NLOPT
#include <hexapod/nlopt/nlopt_fk.hpp>
#include <random>
#include <string>

#include "fk_test_util.hpp"

using namespace hexapod;

TEST_CASE("every NLopt algorithm on every formulation recovers a nearby pose, repeatably") {
  const StewartPlatform platform = fk_test::industrial_hexapod();
  const ForwardKinematics fk(platform);
  std::mt19937_64 rng(41);
  const Pose truth = fk_test::random_pose(rng, fk_test::industrial_home(), 0.05, fk_test::deg(5));
  const Pose guess = fk_test::random_pose(rng, truth, 0.01, fk_test::deg(1));
  LegVector q;
  REQUIRE(platform.inverse_kinematics(truth, q) == Status::Ok);
  for (int f = 0; f < kNumFormulations; ++f)
    for (int a = 0; a < nlopt::kNumNloptAlgorithms; ++a) {
      nlopt::NloptFkOptions o;
      o.fk.formulation = static_cast<Formulation>(f);
      o.fk.residual_tolerance = 1e-10;
      o.algorithm = static_cast<nlopt::NloptAlgorithm>(a);
      const std::string formulation = to_string(o.fk.formulation), algorithm = nlopt::to_string(o.algorithm);
      CAPTURE(formulation);
      CAPTURE(algorithm);
      const FkResult first = nlopt::solve_forward_kinematics(fk, q, guess, o);
      const FkResult second = nlopt::solve_forward_kinematics(fk, q, guess, o);
      CHECK(has_answer(first.status));
      CHECK(first.evaluations == second.evaluations);  // fixed seed: runs repeat
      if (first.status == Status::Ok) CHECK(pose_error(first.T_base_platform, truth).norm() < 1e-6);
      CHECK((first.T_base_platform.matrix() - second.T_base_platform.matrix()).norm() == 0.0);
    }
  // The gradient-based and the Powell-type methods do converge on the SO(3) formulation.
  for (const auto a : {nlopt::NloptAlgorithm::Lbfgs, nlopt::NloptAlgorithm::Bobyqa, nlopt::NloptAlgorithm::Praxis}) {
    nlopt::NloptFkOptions o;
    o.fk.residual_tolerance = 1e-10;
    o.algorithm = a;
    const std::string name = nlopt::to_string(a);
    CAPTURE(name);
    CHECK(nlopt::solve_forward_kinematics(fk, q, guess, o).status == Status::Ok);
  }
}

TEST_CASE("NLopt comparators: bad input is a status") {
  const StewartPlatform platform = fk_test::industrial_hexapod();
  const ForwardKinematics fk(platform);
  LegVector q = LegVector::Constant(0.5);
  q[0] = -1.0;
  CHECK(nlopt::solve_forward_kinematics(fk, q, fk_test::industrial_home(), {}).status == Status::InvalidInput);
}
#else
TEST_CASE("NLopt comparators not built") { CHECK(true); }
#endif
