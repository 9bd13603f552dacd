// Sensor offsets (length_offsets): IK returns readings, FK / tracker / all-solutions take readings,
// the stroke bounds the readings.
#include <doctest/doctest.h>

#include <random>

#include "hexapod/all_solutions/solve_all.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/fk/guideway_fk.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/tracking/tracker.hpp"
#include "test_support.hpp"

using namespace hexapod;

namespace {
const LegVector kOffsets = (LegVector() << 0.7, -0.4, 1.1, 0.0, -1.3, 0.25).finished();
}

TEST_CASE("Stewart: reading = geometric length + offset; the stroke bounds the readings") {
  const StewartPlatform plain = StewartPlatform::paper_type1();
  const StewartPlatform offset = plain.with_length_offsets(kOffsets);
  CHECK(plain.length_offsets().isZero());
  CHECK(offset.length_offsets() == kOffsets);
  const Pose T = plain.home_pose();
  LegVector q0, q1;
  Anchors w0, w1;
  plain.inverse_kinematics(T, q0, w0);
  offset.inverse_kinematics(T, q1, w1);
  CHECK((q1 - q0 - kOffsets).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((w1 - w0).cwiseAbs().maxCoeff() < 1e-15);  // directions are geometric
  // A geometric length of exactly max_length - 0.5 is in stroke without offsets, out with +0.7.
  StewartGeometry g = plain.geometry();
  g.min_length = 0.0;
  g.max_length = q0[0] + 0.5;
  g.length_offsets = kOffsets;
  LegVector q;
  CHECK(StewartPlatform(g).inverse_kinematics(T, q) == Status::Unreachable);
  CHECK(StewartPlatform(g).check_constraints(T) == Constraint::Stroke);
  g.length_offsets.setZero();
  CHECK(StewartPlatform(g).inverse_kinematics(T, q) == Status::Ok);
}

TEST_CASE("home poses put the mean reading mid-stroke") {
  const StewartPlatform offset = StewartPlatform::paper_type1().with_length_offsets(kOffsets);
  LegVector q;
  REQUIRE(offset.inverse_kinematics(offset.home_pose(), q) == Status::Ok);
  CHECK(q.mean() == doctest::Approx(0.5 * (offset.min_length() + offset.max_length())).epsilon(1e-12));
  const GuidewayHexapod guide = GuidewayHexapod::paper_type2().with_length_offsets(0.1 * kOffsets);
  REQUIRE(guide.inverse_kinematics(guide.home_pose(), q) == Status::Ok);
  CHECK(q.mean() == doctest::Approx(0.5).epsilon(1e-2));
}

TEST_CASE("Stewart: FK, tracker and solve_all take readings") {
  const StewartPlatform offset = StewartPlatform::paper_type1().with_length_offsets(kOffsets);
  std::mt19937_64 rng(3);
  const Pose home = offset.home_pose();
  const ForwardKinematics fk(offset);
  for (int k = 0; k < 20; ++k) {
    const Pose T = test::random_pose_near(rng, home, 5.0, 0.1);
    LegVector q;
    REQUIRE(offset.inverse_kinematics(T, q) == Status::Ok);
    FkResult r;
    REQUIRE(fk.solve(q, retract(T, Vector6d::Constant(0.01)), r) == Status::Ok);
    CHECK(pose_error(r.T_base_platform, T).norm() < 1e-9);
  }
  LegVector q_home;
  offset.inverse_kinematics(home, q_home);
  StewartTracker tracker(offset, home, TrackerOptions{});
  TrackResult tr;
  CHECK(tracker.update(q_home, tr) == TrackStatus::Ok);
  CHECK(pose_error(tr.T_base_platform, home).norm() < 1e-9);
  const AllSolutionsResult all = solve_all(offset, q_home);
  bool found = false;
  for (const AssemblyMode& mode : all.solutions) found = found || pose_error(mode.T_base_tool, home).norm() < 1e-7;
  CHECK(found);
}

TEST_CASE("Guideway: reading = (travel + offset) / guide length; FK takes readings") {
  const GuidewayHexapod plain = GuidewayHexapod::paper_type2();
  const GuidewayHexapod offset = plain.with_length_offsets(kOffsets);
  const Pose T = plain.home_pose();
  LegVector s0, s1;
  REQUIRE(plain.inverse_kinematics(T, s0) == Status::Ok);
  offset.inverse_kinematics(T, s1);
  CHECK(((s1 - s0).cwiseProduct(plain.guide_lengths()) - kOffsets).cwiseAbs().maxCoeff() < 1e-12);
  CHECK((offset.slider_points(s1) - plain.slider_points(s0)).cwiseAbs().maxCoeff() < 1e-12);
  const GuidewayForwardKinematics fk(offset);
  FkResult r;
  FkOptions o;
  o.check_stroke = false;
  REQUIRE(fk.solve(s1, retract(T, Vector6d::Constant(0.01)), o, r) == Status::Ok);
  CHECK(pose_error(r.T_base_platform, T).norm() < 1e-9);
  GuidewayTracker tracker(offset, T, TrackerOptions{});
  TrackResult tr;
  if ((s1.array() >= 0.0).all() && (s1.array() <= 1.0).all()) {
    CHECK(tracker.update(s1, tr) == TrackStatus::Ok);
    CHECK(pose_error(tr.T_base_platform, T).norm() < 1e-9);
  }
}

TEST_CASE("length_offsets are validated") {
  LegVector bad = LegVector::Zero();
  bad[3] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(StewartPlatform::paper_type1().with_length_offsets(bad),
                       doctest::Contains("length_offsets[3] must be finite"), InvalidGeometry);
  bad[3] = 1e200;
  CHECK_THROWS_AS(GuidewayHexapod::paper_type2().with_length_offsets(bad), InvalidGeometry);
}
