// Forward kinematics: IK -> FK round trips for every formulation x algorithm, bad-input statuses.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "fk_test_util.hpp"

using namespace hexapod;
using fk_test::industrial_hexapod;
using fk_test::industrial_home;
using fk_test::random_pose;

namespace {

struct RoundTrip {
  int failures = 0;
  int solved = 0;
  double worst_error = 0.0;
  int worst_iterations = 0;
};

RoundTrip round_trips(const StewartPlatform& platform, const Pose& home, double dt, double da, const FkOptions& options,
                      int count, unsigned seed, double tolerance) {
  const ForwardKinematics fk(platform, options);
  std::mt19937_64 rng(seed);
  RoundTrip out;
  for (int k = 0; k < count; ++k) {
    const Pose truth = random_pose(rng, home, dt, da);
    LegVector q;
    if (platform.inverse_kinematics(truth, q) != Status::Ok) continue;
    FkResult result;
    fk.solve(q, home, result);
    ++out.solved;
    const double error = pose_error(result.T_base_platform, truth).cwiseAbs().maxCoeff();
    if (result.status != Status::Ok || !(error <= tolerance)) ++out.failures;
    if (result.status == Status::Ok) out.worst_error = std::max(out.worst_error, error);
    out.worst_iterations = std::max(out.worst_iterations, result.iterations);
  }
  return out;
}

}  // namespace

TEST_CASE("Newton on SO(3) recovers random poses of the industrial hexapod to 1e-12") {
  const RoundTrip r = round_trips(industrial_hexapod(), industrial_home(), 0.1, fk_test::deg(15), FkOptions{},
                                  fk_test::samples(2000), 1, 1e-12);
  CHECK(r.failures == 0);
  CHECK(r.worst_error <= 1e-12);
  CHECK(r.worst_iterations <= 10);
  MESSAGE("industrial, length_so3 + NR: " << r.solved << " round trips, worst pose error " << r.worst_error << ", worst iterations "
                                                            << r.worst_iterations);
}

TEST_CASE("Newton on SO(3) recovers random poses of paper type 1") {
  const StewartPlatform platform = StewartPlatform::paper_type1();
  const RoundTrip r =
      round_trips(platform, platform.home_pose(), 8.0, fk_test::deg(12), FkOptions{}, fk_test::samples(2000), 2, 1e-11);
  CHECK(r.failures == 0);
  MESSAGE("paper type 1, length_so3 + NR: " << r.solved << " round trips, worst pose error " << r.worst_error);
}

TEST_CASE("every formulation with Newton-Raphson recovers nearby poses") {
  for (const Formulation f : {Formulation::LengthSO3, Formulation::SquaredRpy, Formulation::Canonical,
                              Formulation::SquaredQuaternion}) {
    const std::string name = to_string(f);
    CAPTURE(name);
    FkOptions options;
    options.formulation = f;
    const RoundTrip r = round_trips(industrial_hexapod(), industrial_home(), 0.05, fk_test::deg(8), options,
                                    fk_test::samples(300), 3, 1e-11);
    CHECK(r.failures == 0);
  }
}

TEST_CASE("every algorithm converges from a close start on F1 and on SO(3)") {
  for (const Formulation f : {Formulation::LengthSO3, Formulation::SquaredRpy, Formulation::Canonical,
                              Formulation::SquaredQuaternion})
    for (int a = 0; a < kNumAlgorithms; ++a) {
      FkOptions options;
      options.formulation = f;
      options.algorithm = static_cast<Algorithm>(a);
      options.max_iterations = 2000;
      options.max_evaluations = 200000;
      options.residual_tolerance = 1e-10;
      const std::string name = to_string(f);
    CAPTURE(name);
      CAPTURE(to_string(options.algorithm));
      const StewartPlatform platform = industrial_hexapod();
      const ForwardKinematics fk(platform, options);
      std::mt19937_64 rng(4 + a);
      int failures = 0;
      const int count = fk_test::samples(20);
      for (int k = 0; k < count; ++k) {
        const Pose truth = random_pose(rng, industrial_home(), 0.05, fk_test::deg(5));
        const Pose guess = random_pose(rng, truth, 0.005, fk_test::deg(0.5));
        LegVector q;
        REQUIRE(platform.inverse_kinematics(truth, q) == Status::Ok);
        FkResult result;
        fk.solve(q, guess, result);
        const double error = pose_error(result.T_base_platform, truth).norm();
        if (result.status != Status::Ok || !(error <= 1e-6)) ++failures;
      }
      CHECK(failures == 0);
    }
}

TEST_CASE("F2 handles paper type 1 through the change of frames and removes the mirror") {
  const StewartPlatform platform = StewartPlatform::paper_type1();
  const ForwardKinematics fk(platform);
  CHECK(fk.supports(Formulation::Canonical));
  FkOptions options;
  options.formulation = Formulation::Canonical;
  const RoundTrip r = round_trips(platform, platform.home_pose(), 5.0, fk_test::deg(10), options,
                                  fk_test::samples(300), 5, 1e-10);
  CHECK(r.failures == 0);
  // Starting from the mirror image of the truth still returns the truth (t_z >= 0 side).
  const Pose truth = platform.home_pose();
  Pose mirror = truth;
  mirror.translation.z() = -truth.translation.z();
  LegVector q;
  platform.inverse_kinematics(truth, q);
  FkResult result;
  fk.solve(q, mirror, options, result);
  CHECK(result.status == Status::Ok);
  CHECK(pose_error(result.T_base_platform, truth).norm() < 1e-9);
}

TEST_CASE("F2 on a non-planar platform is Unsupported") {
  StewartGeometry g = industrial_hexapod().geometry();
  g.platform_anchors(2, 3) = 0.05;
  const StewartPlatform platform(g);
  const ForwardKinematics fk(platform);
  CHECK_FALSE(fk.supports(Formulation::Canonical));
  FkOptions options;
  options.formulation = Formulation::Canonical;
  LegVector q;
  platform.inverse_kinematics(industrial_home(), q);
  FkResult result;
  CHECK(fk.solve(q, industrial_home(), options, result) == Status::Unsupported);
  CHECK(fk.solve(q, industrial_home(), result) == Status::Ok);  // the other formulations still work
}

TEST_CASE("bad input gives a defined status") {
  const StewartPlatform platform = industrial_hexapod();
  const ForwardKinematics fk(platform);
  const Pose home = industrial_home();
  LegVector q;
  REQUIRE(platform.inverse_kinematics(home, q) == Status::Ok);
  FkResult result;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const double bad : {nan, inf, -inf, -0.5, 0.0}) {
    LegVector b = q;
    b[2] = bad;
    CHECK(fk.solve(b, home, result) == Status::InvalidInput);
    CHECK(result.status == Status::InvalidInput);
  }
  SUBCASE("outside the stroke") {
    LegVector b = q;
    b[0] = 0.95;
    CHECK(fk.solve(b, home, result) == Status::Unreachable);
  }
  SUBCASE("no real solution") {
    // Struts far too short: joints 1 and 2 are 0.155 apart on the platform, 0.707 on the base.
    FkOptions options;
    options.check_stroke = false;
    CHECK(fk.solve(LegVector::Constant(0.05), home, options, result) == Status::Unreachable);
  }
  SUBCASE("non-finite or non-rigid initial guess") {
    Pose guess = home;
    guess.translation.x() = nan;
    CHECK(fk.solve(q, guess, result) == Status::InvalidInput);
    guess = home;
    guess.rotation(0, 0) = 2.0;
    CHECK(fk.solve(q, guess, result) == Status::InvalidInput);
  }
  SUBCASE("initial guess at a singular pose: platform in the base plane") {
    Pose guess = home;
    guess.translation.z() = 0.0;
    for (const Formulation f : {Formulation::LengthSO3, Formulation::SquaredRpy, Formulation::SquaredQuaternion}) {
      FkOptions options;
      options.formulation = f;
      const std::string name = to_string(f);
    CAPTURE(name);
      CHECK(fk.solve(q, guess, options, result) == Status::SingularJacobian);
    }
  }
  SUBCASE("bad options") {
    FkOptions options;
    options.max_iterations = 0;
    CHECK(fk.solve(q, home, options, result) == Status::InvalidInput);
    options = FkOptions{};
    options.residual_tolerance = nan;
    CHECK(fk.solve(q, home, options, result) == Status::InvalidInput);
    CHECK_THROWS_AS(ForwardKinematics(platform, options), InvalidGeometry);
  }
  SUBCASE("non-convergence is a status: one iteration is not enough from far away") {
    FkOptions options;
    options.max_iterations = 1;
    std::mt19937_64 rng(9);
    const Pose truth = random_pose(rng, home, 0.1, 0.2);
    LegVector qt;
    platform.inverse_kinematics(truth, qt);
    CHECK(fk.solve(qt, home, options, result) == Status::MaxIterations);
    CHECK(result.iterations == 1);
  }
}

TEST_CASE("the result reports residual and sigma_min at the answer") {
  const StewartPlatform platform = industrial_hexapod();
  const ForwardKinematics fk(platform);
  std::mt19937_64 rng(11);
  const Pose truth = random_pose(rng, industrial_home(), 0.1, 0.2);
  LegVector q;
  platform.inverse_kinematics(truth, q);
  FkResult result;
  REQUIRE(fk.solve(q, industrial_home(), result) == Status::Ok);
  CHECK(result.residual_norm <= 1e-13);
  Matrix6d J;
  platform.jacobian(truth, J);
  CHECK(result.sigma_min == doctest::Approx(kinematic_metrics(J, platform.characteristic_length()).sigma_min));
  CHECK(result.evaluations >= result.iterations);
  const FkResult same = solve_forward_kinematics(platform, q, industrial_home());
  CHECK(same.status == Status::Ok);
  CHECK(pose_error(same.T_base_platform, result.T_base_platform).norm() < 1e-15);
}

TEST_CASE("NearSingular is reported from sigma_min; compute_sigma_min = false skips it") {
  const StewartPlatform platform = industrial_hexapod();
  const ForwardKinematics fk(platform);
  LegVector q;
  platform.inverse_kinematics(industrial_home(), q);
  FkOptions options;
  options.near_singular_sigma = 1e6;  // every answer is "near singular" against this threshold
  FkResult result;
  CHECK(fk.solve(q, industrial_home(), options, result) == Status::NearSingular);
  CHECK(has_answer(result.status));
  CHECK(pose_error(result.T_base_platform, industrial_home()).norm() < 1e-12);
  options.compute_sigma_min = false;
  CHECK(fk.solve(q, industrial_home(), options, result) == Status::Ok);
  CHECK(std::isnan(result.sigma_min));
}
