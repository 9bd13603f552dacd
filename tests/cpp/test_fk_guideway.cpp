// Guideway hexapod forward kinematics: slider IK -> FK round trips through the equivalent 6-6.
#include <doctest/doctest.h>

#include <limits>
#include <random>

#include "fk_test_util.hpp"

using namespace hexapod;

TEST_CASE("guideway FK inverts the slider IK of paper type 2") {
  const GuidewayHexapod hexapod = GuidewayHexapod::paper_type2();
  const GuidewayForwardKinematics fk(hexapod);
  const Pose home = hexapod.home_pose();
  std::mt19937_64 rng(21);
  int failures = 0, solved = 0;
  double worst = 0.0;
  const int count = fk_test::samples(2000);
  for (int k = 0; k < count; ++k) {
    const Pose truth = fk_test::random_pose(rng, home, 5.0, fk_test::deg(10));
    LegVector s;
    if (hexapod.inverse_kinematics(truth, s) != Status::Ok) continue;
    FkResult result;
    fk.solve(s, home, result);
    ++solved;
    const double error = pose_error(result.T_base_platform, truth).cwiseAbs().maxCoeff();
    if (result.status != Status::Ok || !(error <= 1e-10)) ++failures;
    worst = std::max(worst, error);
    // And back: the answer's slider IK reproduces s.
    LegVector s_back;
    hexapod.inverse_kinematics(result.T_base_platform, s_back);
    CHECK((s_back - s).cwiseAbs().maxCoeff() < 1e-10);
  }
  CHECK(solved > count / 2);
  CHECK(failures == 0);
  MESSAGE("guideway round trips: " << solved << ", worst pose error " << worst);
}

TEST_CASE("guideway FK with other formulations, and the canonical one on coplanar sliders") {
  const GuidewayHexapod hexapod = GuidewayHexapod::paper_type2();
  const GuidewayForwardKinematics fk(hexapod);
  const Pose home = hexapod.home_pose();
  std::mt19937_64 rng(22);
  const Pose truth = fk_test::random_pose(rng, home, 2.0, fk_test::deg(5));
  LegVector s;
  REQUIRE(hexapod.inverse_kinematics(truth, s) == Status::Ok);
  for (const Formulation f : {Formulation::SquaredRpy, Formulation::SquaredQuaternion}) {
    FkOptions options;
    options.formulation = f;
    FkResult result;
    CHECK(fk.solve(s, home, options, result) == Status::Ok);
    CHECK(pose_error(result.T_base_platform, truth).norm() < 1e-9);
  }
  FkOptions canonical;
  canonical.formulation = Formulation::Canonical;
  FkResult result;
  CHECK(fk.solve(s, home, canonical, result) == Status::Unsupported);  // slider points at different heights
  LegVector s_home;
  REQUIRE(hexapod.inverse_kinematics(home, s_home) == Status::Ok);
  if ((s_home.array() - s_home[0]).abs().maxCoeff() < 1e-12) {  // symmetric home: all sliders level
    CHECK(fk.solve(s_home, truth, canonical, result) == Status::Ok);
    CHECK(pose_error(result.T_base_platform, home).norm() < 1e-9);
  }
}

TEST_CASE("guideway FK bad input") {
  const GuidewayHexapod hexapod = GuidewayHexapod::paper_type2();
  const GuidewayForwardKinematics fk(hexapod);
  const Pose home = hexapod.home_pose();
  LegVector s;
  REQUIRE(hexapod.inverse_kinematics(home, s) == Status::Ok);
  FkResult result;
  LegVector bad = s;
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  CHECK(fk.solve(bad, home, result) == Status::InvalidInput);
  bad = s;
  bad[4] = 1.2;
  CHECK(fk.solve(bad, home, result) == Status::Unreachable);
  Pose guess = home;
  guess.translation.z() = std::numeric_limits<double>::infinity();
  CHECK(fk.solve(s, guess, result) == Status::InvalidInput);
}
