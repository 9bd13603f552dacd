// Reliability round 2 (issue 20) in C++: tracker options validated wherever they change and capped
// in the loops, the joining thread pool, solve_all_batch's num_threads and cancel flag, the work
// budget of solve_all and its reason, nearby modes' max_distance, the smallest geometry size.

#include <doctest/doctest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <type_traits>

#include <hexapod/hexapod.hpp>

#include "hexapod/all_solutions/solve_all.hpp"
#include "hexapod/errors.hpp"
#include "thread_pool.hpp"

using namespace hexapod;

namespace {
LegVector lengths_of(const StewartPlatform& s, const Pose& T) {
  LegVector q;
  s.inverse_kinematics(T, q);
  return q;
}
}  // namespace

// The gap counts rejected cycles: 32 bits overflowed after ~25 days of rejected input at 1 kHz.
static_assert(std::is_same_v<decltype(detail::TrackerState::gap), std::int64_t>);

TEST_CASE("tracker set_options validates, keeps the tracker on error and applies valid options") {
  const StewartPlatform s = division_point_hexapod();
  const Pose T0 = paper_trajectory_pose(PaperTrajectory::A, 0.0);
  StewartTracker tracker(s, T0);
  TrackResult r;
  for (int k = 1; k <= 4; ++k) REQUIRE(tracker.update(lengths_of(s, paper_trajectory_pose(PaperTrajectory::A, 1e-3 * k)), r) == TrackStatus::Ok);
  TrackerOptions bad = tracker.options();
  bad.max_iterations = -1;
  CHECK_THROWS_WITH_AS(tracker.set_options(bad), "TrackerOptions.max_iterations must be in [1, 100] (got -1)", InvalidGeometry);
  bad = tracker.options();
  bad.sigma_iterations = 2147483647;
  CHECK_THROWS_WITH_AS(tracker.set_options(bad), "TrackerOptions.sigma_iterations must be in [0, 20] (got 2147483647)",
                       InvalidGeometry);
  CHECK(tracker.options().max_iterations == 6);
  TrackerOptions one = tracker.options();
  one.max_iterations = 1;
  tracker.set_options(one);
  CHECK(tracker.update(lengths_of(s, paper_trajectory_pose(PaperTrajectory::A, 5e-3)), r) == TrackStatus::Ok);
  CHECK(r.iterations == 1);

  GuidewayTracker guide(GuidewayHexapod::paper_type2(), GuidewayHexapod::paper_type2().home_pose());
  CHECK_THROWS_AS(guide.set_options(bad), InvalidGeometry);
}

TEST_CASE("run_threads joins every worker, rethrows a worker's exception and shares the work") {
  std::atomic<bool> stop{false};
  std::atomic<int> next{0}, done{0};
  const unsigned ran = detail::run_threads(4, stop, [&](unsigned) {
    for (int i = next++; i < 100; i = next++) ++done;
  });
  CHECK(ran == 4);
  CHECK(done == 100);
  std::atomic<bool> stop2{false};
  CHECK_THROWS_WITH_AS(detail::run_threads(3, stop2,
                                           [&](unsigned id) {
                                             if (id == 1) throw std::runtime_error("worker 1");
                                           }),
                       "worker 1", std::runtime_error);
  CHECK(stop2);
  CHECK(detail::thread_count(0, 5) >= 1);
  CHECK(detail::thread_count(1000, 3) == 3);
  CHECK(detail::thread_count(5000, 10000) == 1024);
}

TEST_CASE("solve_all_batch checks num_threads and stops on its cancel flag without a partial answer") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  const std::vector<LegVector> rows(3, lengths_of(s, s.home_pose()));
  CHECK_THROWS_WITH_AS(solve_all_batch(s, rows, 65), "num_threads must be in [0, 64] (0 = all cores; got 65)", InvalidOptions);
  CHECK_THROWS_AS(solve_all_batch(s, rows, -1), InvalidOptions);
  const std::atomic<bool> cancelled{true};
  CHECK(solve_all_batch(s, rows, 2, {}, &cancelled).empty());
  const std::atomic<bool> running{false};
  const auto results = solve_all_batch(s, rows, 2, {}, &running);
  REQUIRE(results.size() == 3);
  CHECK(results[2].solutions.size() == results[0].solutions.size());
}

TEST_CASE("solve_all rejects acceptance tolerances that would accept no end point or every one") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  const LegVector q = lengths_of(s, s.home_pose());
  for (const double bad : {0.0, -1e-9, -HUGE_VAL, HUGE_VAL, std::nan("")}) {
    AllSolutionsOptions o;
    o.max_residual = bad;
    CHECK_THROWS_AS(solve_all(s, q, o), InvalidOptions);
    CHECK_THROWS_AS(solve_all_batch(s, {q}, 1, o), InvalidOptions);
    CHECK_THROWS_AS(nearby_assembly_modes(s, q, s.home_pose(), HUGE_VAL, o), InvalidOptions);
    o = {};
    o.imaginary_tolerance = bad;
    CHECK_THROWS_AS(solve_all(s, q, o), InvalidOptions);
  }
  AllSolutionsOptions o;
  o.imaginary_tolerance = -HUGE_VAL;
  CHECK_THROWS_WITH_AS(solve_all(s, q, o), "imaginary_tolerance must be finite and > 0 (got -inf)", InvalidOptions);
}

TEST_CASE("solve_all: the work budget bounds the path-tracker steps and says so") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  const LegVector q = lengths_of(s, s.home_pose());
  AllSolutionsOptions small;
  small.max_path_steps = 300;
  const AllSolutionsResult r = solve_all(s, q, small);
  CHECK(r.report.path_steps <= 300);
  CHECK(r.report.budget_exhausted);
  CHECK(r.status == Status::MaxIterations);
  CHECK(r.report.reason.rfind("the work budget ran out (max_path_steps = 300", 0) == 0);
  const AllSolutionsResult full = solve_all(s, q);
  CHECK(full.status == Status::Ok);
  CHECK_FALSE(full.report.budget_exhausted);
  CHECK(full.report.path_steps <= kDefaultMaxPathSteps);
  const AllSolutionsResult far = solve_all(s, 1e6 * q);
  CHECK(far.report.reason.find("times the anchors' size") != std::string::npos);
}

TEST_CASE("nearby_assembly_modes refuses a NaN or negative max_distance") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  const LegVector q = lengths_of(s, s.home_pose());
  CHECK_THROWS_WITH_AS(nearby_assembly_modes(s, q, s.home_pose(), std::nan("")),
                       "max_distance must be >= 0 (infinity = every mode; got nan)", InvalidOptions);
  CHECK_THROWS_AS(nearby_assembly_modes(s, q, s.home_pose(), -1.0), InvalidOptions);
}

TEST_CASE("a geometry below kMinGeometrySize is out of range, not coincident; above it, exact") {
  StewartParameters p;
  p.base_radius = 2e-200, p.platform_radius = 1e-200, p.min_length = 0.0, p.max_length = 1e-199;
  CHECK_THROWS_WITH_AS(StewartPlatform::from_parameters(p),
                       doctest::Contains("below the smallest accepted geometry size 1e-180 (out of range"), InvalidGeometry);
  p.base_radius = 2e-175, p.platform_radius = 1e-175, p.max_length = 1e-174;
  const StewartPlatform tiny = StewartPlatform::from_parameters(p);  // was: "legs share the anchor"
  Pose T;
  T.translation.z() = 2e-175;
  LegVector q;
  CHECK(tiny.inverse_kinematics(T, q) == Status::Ok);
  CHECK(q.allFinite());
  CHECK((q.array() > 1e-176).all());
}

TEST_CASE("sample_paper_trajectory is capped at kMaxTrajectorySamples") {
  CHECK_THROWS_WITH_AS(sample_paper_trajectory(PaperTrajectory::A, 1e-3, 1e5),
                       doctest::Contains("more than the largest accepted 10000000"), InvalidGeometry);
  CHECK(sample_paper_trajectory(PaperTrajectory::A, 1e-3, 0.01).size() == 11);
}
