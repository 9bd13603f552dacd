// IK, FK, trackers and validate_move in the user's frames (framed.hpp): zero allocations.
#include <doctest/doctest.h>

#include <cmath>
#include <hexapod/hexapod.hpp>

#include "alloc_counter.hpp"

using namespace hexapod;

// The noexcept of these entry points is checked at compile time in tests/cpp/test_realtime_signatures.cpp.

TEST_CASE("framed IK, FK, tracker cycles and validate_move do not allocate (both types)") {
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const GuidewayHexapod guideway = GuidewayHexapod::paper_type2();
  Frames frames;
  frames.T_base_user = pose_from_xyz_rpy((Vector6d() << 5.0, -3.0, 1.0, 0.1, -0.2, 0.3).finished());
  frames.T_platform_tool = pose_from_xyz_rpy((Vector6d() << 1.0, 0.5, 4.0, 0.05, 0.0, -0.1).finished());
  frames.p_tool_pivot = Vector3d(0.5, 0.0, 2.0);
  const Pose start1 = frames.user_tool_from_platform(stewart.home_pose());
  const Pose start2 = frames.user_tool_from_platform(guideway.home_pose());
  const ForwardKinematics fk(stewart);
  const GuidewayForwardKinematics gfk(guideway);
  StewartTracker tracker(stewart, stewart.home_pose());
  GuidewayTracker gtracker(guideway, guideway.home_pose());
  FkOptions options;
  options.max_iterations = 30;
  MoveOptions move_options;
  move_options.min_sigma = 1e-3;
  double checksum = 0.0;
  int answers = 0;
  constexpr int kCalls = 2000;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCalls; ++k) {
    Vector6d twist;
    twist << 1e-3 * (k % 17), -1e-3 * (k % 13), 1e-3 * (k % 7), 1e-4 * (k % 5), 1e-4 * (k % 3), -1e-4 * (k % 11);
    const Pose T1 = retract(start1, twist), T2 = retract(start2, 0.3 * twist);
    LegVector q, s;
    inverse_kinematics(stewart, frames, T1, q);
    inverse_kinematics(guideway, frames, T2, s);
    FramedFkResult r;
    answers += has_answer(solve(fk, frames, q, start1, r));
    answers += has_answer(solve(fk, frames, q, start1, options, r));
    answers += has_answer(solve(gfk, frames, s, start2, r));
    answers += has_answer(solve(gfk, frames, s, start2, options, r));
    checksum += r.T_user_tool.translation.sum();
    FramedTrackResult t;
    answers += has_answer(update(tracker, frames, q, t));
    answers += has_answer(update(gtracker, frames, s, t));
    checksum += t.T_user_tool.translation.sum() + t.prediction_user_tool.translation.sum();
    if (k % 500 == 0) {
      reset(tracker, frames, T1);
      reset(gtracker, frames, T2);
    }
    if (k % 20 == 0) {
      answers += validate_move(stewart, frames, start1, T1, move_options).status == Status::Ok;
      answers += validate_move(guideway, frames, start2, T2, move_options).status == Status::Ok;
    }
  }
  CHECK(counter.count() == 0);
  CHECK(answers == 6 * kCalls + 2 * (kCalls / 20));
  CHECK(std::isfinite(checksum));
}
