// All assembly modes: Dietmaier's 40-real-solution platform, random generic instances, special
// designs against dense multi-start Newton, bad input.

#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include <Eigen/LU>

#include "hexapod/all_solutions/homotopy.hpp"
#include "hexapod/all_solutions/solve_all.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/presets.hpp"
#include "all_solutions/reference_solutions.hpp"

using namespace hexapod;
using all_solutions::Complex;
using all_solutions::StudyMatrix;
using all_solutions::StudyVector;
using test::circle;
using test::make_platform;
using test::max_residual;
using test::multistart_newton;

namespace {

int samples(int default_count) {
  const char* env = std::getenv("HEXAPOD_TEST_SAMPLES");
  return env ? std::max(1, std::atoi(env)) : default_count;
}

// Every solution of one list has a match in the other.
void check_same_set(const std::vector<AssemblyMode>& modes, const std::vector<Pose>& reference) {
  for (const Pose& T : reference) {
    bool matched = false;
    for (const AssemblyMode& m : modes) matched = matched || pose_error(m.T_base_tool, T).norm() < 1e-6;
    CHECK_MESSAGE(matched, "multi-start Newton found a solution solve_all missed: " << T.translation.transpose());
  }
}

}  // namespace

TEST_CASE("study system: Jacobian matches central finite differences") {
  const auto& S = all_solutions::stored_start_system();
  std::mt19937 rng(3);
  std::normal_distribution<double> n;
  StudyVector x;
  for (int k = 0; k < 8; ++k) x[k] = Complex(n(rng), n(rng));
  StudyVector F;
  StudyMatrix J;
  all_solutions::evaluate_with_jacobian(S.parameters, S.chart, x, F, J);
  CHECK((F - all_solutions::evaluate(S.parameters, S.chart, x)).norm() < 1e-12);
  const double h = 1e-6;
  for (int k = 0; k < 8; ++k) {
    StudyVector xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const StudyVector d = (all_solutions::evaluate(S.parameters, S.chart, xp) -
                           all_solutions::evaluate(S.parameters, S.chart, xm)) / (2 * h);
    CHECK((d - J.col(k)).norm() < 1e-6 * (1 + J.col(k).norm()));
  }
}

TEST_CASE("8x8 complex LU (solve_linear) agrees with Eigen, pivoting included") {
  std::mt19937 rng(5);
  std::normal_distribution<double> n;
  const int count = samples(50) * 4;
  for (int trial = 0; trial < count; ++trial) {
    StudyMatrix A = StudyMatrix::NullaryExpr([&] { return Complex(n(rng), n(rng)); });
    // Every fourth matrix has zeros where an unpivoted elimination would divide by them.
    if (trial % 4 == 1) A.row(0).head<4>().setZero();
    if (trial % 4 == 2) A.diagonal().setZero();
    if (trial % 4 == 3) A.col(0).head<7>().setZero();
    const StudyVector b = StudyVector::NullaryExpr([&] { return Complex(n(rng), n(rng)); });
    const StudyVector reference = Eigen::PartialPivLU<StudyMatrix>(A).solve(b);
    StudyMatrix A_copy = A;
    StudyVector y = b;
    REQUIRE(all_solutions::solve_linear(A_copy, y));
    CHECK((y - reference).norm() <= 1e-10 * (1.0 + reference.norm()));
    CHECK((A * y - b).norm() <= 1e-10 * (1.0 + b.norm()));
  }
  StudyMatrix singular = StudyMatrix::Identity();
  singular(5, 5) = 0.0;
  StudyVector b = StudyVector::Ones();
  CHECK_FALSE(all_solutions::solve_linear(singular, b));
}

TEST_CASE("stored start system: 40 distinct solutions of a complex instance") {
  const auto& S = all_solutions::stored_start_system();
  REQUIRE(S.solutions.size() == 40u);
  for (std::size_t i = 0; i < S.solutions.size(); ++i) {
    CHECK(all_solutions::evaluate(S.parameters, S.chart, S.solutions[i]).norm() < 1e-10);
    for (std::size_t j = 0; j < i; ++j) CHECK((S.solutions[i] - S.solutions[j]).norm() > 1e-6);
  }
}

TEST_CASE("Dietmaier's platform: 40 distinct real assembly modes") {
  const StewartPlatform platform = dietmaier_platform();
  const LegVector L = dietmaier_lengths();
  const AllSolutionsResult result = solve_all(platform, L);
  CHECK(result.status == Status::Ok);
  CHECK(result.report.complete);
  CHECK(result.report.num_finite == 40);
  CHECK(result.report.num_real == 40);
  REQUIRE(result.solutions.size() == 40u);
  for (const AssemblyMode& m : result.solutions) {
    CHECK(max_residual(platform, m.T_base_tool, L) <= 1e-10);
    CHECK(m.residual_norm <= 1e-10);
  }
  for (std::size_t i = 0; i < result.solutions.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      CHECK(pose_error(result.solutions[i].T_base_tool, result.solutions[j].T_base_tool).norm() > 1e-6);
}

TEST_CASE("random generic geometries: 40 finite complex solutions, every real one found") {
  std::mt19937 rng(20261213);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  // 40 instances include number 33, whose paths 2 and 13 jumped onto one end point in the first
  // round of the eight-lane tracker (December 2026): the retry along the same homotopy separates them.
  const int count = samples(40);
  int complete = 0;
  for (int s = 0; s < count; ++s) {
    Anchors b = Anchors::NullaryExpr([&] { return u(rng); });
    Anchors p = Anchors::NullaryExpr([&] { return 0.6 * u(rng); });
    const StewartPlatform platform = make_platform(b, p);
    Pose T;
    T.translation = Vector3d(0.2 * u(rng), 0.2 * u(rng), 1.0 + 0.3 * u(rng));
    T.rotation = rotation_from_quaternion(Eigen::Vector4d(1.0, 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)));
    LegVector L;
    platform.inverse_kinematics(T, L);
    const AllSolutionsResult result = solve_all(platform, L);
    complete += result.report.complete;
    CHECK_MESSAGE(result.report.num_finite == 40, "instance " << s);
    // The pose the lengths came from is among the solutions.
    bool found = false;
    for (const AssemblyMode& m : result.solutions) found = found || pose_error(m.T_base_tool, T).norm() < 1e-7;
    CHECK(found);
    CHECK(result.report.num_real % 2 == 0);  // complex solutions come in conjugate pairs
  }
  CHECK(complete == count);
}

TEST_CASE("bad input: defined results") {
  const StewartPlatform platform = dietmaier_platform();
  LegVector L = dietmaier_lengths();
  SUBCASE("NaN and Inf lengths") {
    L[2] = std::nan("");
    CHECK(solve_all(platform, L).status == Status::InvalidInput);
    L[2] = HUGE_VAL;
    CHECK(solve_all(platform, L).status == Status::InvalidInput);
  }
  SUBCASE("non-positive lengths") {
    L[0] = -1.0;
    CHECK(solve_all(platform, L).status == Status::InvalidInput);
    L[0] = 0.0;
    CHECK(solve_all(platform, L).status == Status::InvalidInput);
  }
  SUBCASE("lengths with no real solution: zero real, not an error") {
    L << 10, 0.1, 10, 0.1, 10, 0.1;  // legs 0 and 1 share no anchors but cannot be this different
    const AllSolutionsResult result = solve_all(platform, L);
    CHECK(result.status == Status::Ok);
    CHECK(result.solutions.empty());
    CHECK(result.report.num_real == 0);
    CHECK(result.report.num_finite == 40);
  }
  SUBCASE("degenerate geometry: three legs on one anchor is rejected when the platform is built") {
    Anchors b = platform.base_anchors();
    b.col(1) = b.col(0);
    b.col(2) = b.col(0);
    CHECK_THROWS_AS(make_platform(b, platform.platform_anchors()), InvalidGeometry);
  }
  SUBCASE("extreme length / anchor ratios: a defined result, no spurious solution") {
    const StewartPlatform paper = StewartPlatform::paper_type1();  // anchors at radius 25..50
    for (double length : {1e-6, 1e6, 1e12}) {
      const LegVector Lx = LegVector::Constant(length);
      const AllSolutionsResult result = solve_all(paper, Lx);
      // 1e6 takes 90,000 path steps unbounded: the work budget (80,000) ends it (status MaxIterations).
      CHECK((result.status == Status::Ok || result.status == Status::MaxIterations));
      CHECK(result.report.budget_exhausted == (result.status == Status::MaxIterations));
      CHECK_FALSE(result.report.complete);
      CHECK_FALSE(result.report.reason.empty());
      for (const AssemblyMode& m : result.solutions) CHECK(max_residual(paper, m.T_base_tool, Lx) <= 1e-9 * length);
    }
    CHECK(solve_all(paper, LegVector::Constant(1e-6)).solutions.empty());  // too short to reach
  }
  SUBCASE("nearby modes from a non-finite pose: empty") {
    Pose T;
    T.translation[0] = std::nan("");
    CHECK(nearby_assembly_modes(platform, dietmaier_lengths(), T).empty());
  }
}

TEST_CASE("special designs: fewer finite solutions, the same real ones as dense multi-start Newton") {
  const int starts = samples(20) * 150;
  SUBCASE("semi-regular planar industrial hexapod") {
    const double base_deg[6] = {-15, 15, 105, 135, 225, 255}, plat_deg[6] = {-45, 45, 75, 165, 195, 285};
    const StewartPlatform platform = make_platform(circle(0.5, base_deg), circle(0.3, plat_deg));
    Pose T;
    T.translation = Vector3d(0, 0, 0.5);
    for (int variant = 0; variant < 2; ++variant) {
      if (variant == 1) {
        T.translation = Vector3d(0.03, -0.02, 0.45);
        T.rotation = rotation_from_quaternion(Eigen::Vector4d(1.0, 0.05, -0.03, 0.08));
      }
      LegVector L;
      platform.inverse_kinematics(T, L);
      const AllSolutionsResult result = solve_all(platform, L);
      CHECK(result.report.num_failed == 0);
      CHECK_FALSE(result.report.complete);
      CHECK(result.report.num_finite == 28);  // measured; the other 12 paths end at infinity
      CHECK(result.report.num_at_infinity > 0);
      for (const AssemblyMode& m : result.solutions) CHECK(max_residual(platform, m.T_base_tool, L) < 1e-10);
      const std::vector<Pose> reference = multistart_newton(platform, L, starts, 7u + variant);
      check_same_set(result.solutions, reference);
      CHECK(result.solutions.size() >= reference.size());
    }
  }
  SUBCASE("3-3 octahedral platforms: 16 finite solutions") {
    const double tri_b[6] = {0, 0, 120, 120, 240, 240}, tri_p[6] = {-60, 60, 60, 180, 180, 300};
    const StewartPlatform octa = make_platform(circle(0.5, tri_b), circle(0.3, tri_p));
    Pose T;
    T.translation = Vector3d(0.03, -0.02, 0.45);
    T.rotation = rotation_from_quaternion(Eigen::Vector4d(1.0, 0.05, -0.03, 0.08));
    const StewartPlatform paper = StewartPlatform::paper_type1();
    for (int variant = 0; variant < 2; ++variant) {
      const StewartPlatform& platform = variant == 0 ? octa : paper;
      const Pose P = variant == 0 ? T : paper.home_pose();
      LegVector L;
      platform.inverse_kinematics(P, L);
      const AllSolutionsResult result = solve_all(platform, L);
      CHECK(result.report.num_finite == 16);
      CHECK(result.report.num_failed == 0);
      bool found = false;
      for (const AssemblyMode& m : result.solutions) found = found || pose_error(m.T_base_tool, P).norm() < 1e-7;
      CHECK(found);
      check_same_set(result.solutions, multistart_newton(platform, L, starts, 11u));
    }
  }
}

TEST_CASE("batch and nearby assembly modes") {
  const StewartPlatform platform = dietmaier_platform();
  std::vector<LegVector> lengths(5, dietmaier_lengths());
  lengths[3][0] = std::nan("");
  const std::vector<AllSolutionsResult> results = solve_all_batch(platform, lengths, 2);
  REQUIRE(results.size() == 5u);
  CHECK(results[3].status == Status::InvalidInput);
  const AllSolutionsResult single = solve_all(platform, dietmaier_lengths());
  AllSolutionsOptions two;
  two.num_threads = 2;
  const AllSolutionsResult threaded = solve_all(platform, dietmaier_lengths(), two);
  REQUIRE(threaded.solutions.size() == single.solutions.size());
  for (std::size_t i = 0; i < single.solutions.size(); ++i)
    CHECK(threaded.solutions[i].T_base_tool.matrix() == single.solutions[i].T_base_tool.matrix());  // bit-identical
  for (int k : {0, 1, 2, 4}) {
    REQUIRE(results[k].solutions.size() == single.solutions.size());
    for (std::size_t i = 0; i < single.solutions.size(); ++i)
      CHECK(pose_error(results[k].solutions[i].T_base_tool, single.solutions[i].T_base_tool).norm() < 1e-12);
  }
  // From one solution, the nearest mode is itself, then the others by increasing distance.
  const Pose current = single.solutions[7].T_base_tool;
  const std::vector<NearbyAssemblyMode> nearby = nearby_assembly_modes(platform, dietmaier_lengths(), current);
  REQUIRE(nearby.size() == 40u);
  CHECK(nearby[0].distance < 1e-9);
  for (std::size_t i = 1; i < nearby.size(); ++i) CHECK(nearby[i].distance >= nearby[i - 1].distance);
  const std::vector<NearbyAssemblyMode> close = nearby_assembly_modes(platform, dietmaier_lengths(), current, 0.5);
  CHECK(close.size() < nearby.size());
  for (const NearbyAssemblyMode& m : close) CHECK(m.distance <= 0.5);
}
