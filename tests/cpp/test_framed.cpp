// IK, FK, trackers and validate_move in the user's frames (framed.hpp) against the algebra done by
// hand (4x4 matrices), on hand-built and random frames, both hexapod types; IK -> FK round trips.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "hexapod/framed.hpp"
#include "test_support.hpp"

using namespace hexapod;
using namespace hexapod::test;

namespace {

double pose_gap(const Pose& a, const Pose& b) {
  return std::max((a.translation - b.translation).norm(), (a.rotation - b.rotation).norm());
}

/// T_base_platform = T_base_user T_user_tool T_platform_tool^-1, with 4x4 matrices.
Pose by_hand(const Frames& f, const Pose& T_user_tool) {
  const Eigen::Matrix4d M = f.T_base_user.matrix() * T_user_tool.matrix() * f.T_platform_tool.matrix().inverse();
  return pose_from_matrix(M);
}

Frames random_frames(std::mt19937_64& rng, double size) {
  Frames f;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  f.T_base_user.rotation = random_rotation(rng);
  f.T_base_user.translation = Vector3d(u(rng), u(rng), u(rng)) * size;
  f.T_platform_tool.rotation = so3_exp(Vector3d(u(rng), u(rng), u(rng)) * 0.4);
  f.T_platform_tool.translation = Vector3d(u(rng), u(rng), u(rng)) * 0.3 * size;
  f.p_tool_pivot = Vector3d(u(rng), u(rng), u(rng)) * 0.2 * size;
  return f;
}

template <class Model, class Fk>
void round_trips(const Model& model, const Fk& fk, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double size = model.characteristic_length();
  const int n = sample_count(50);
  for (int k = 0; k < n; ++k) {
    const Frames frames = random_frames(rng, size);
    const Pose T_base_platform = random_pose_near(rng, model.home_pose(), 0.05 * size, 0.05);
    const Pose T_user_tool = frames.user_tool_from_platform(T_base_platform);
    // IK of the tool pose in the user frame = IK of the platform pose done by hand.
    LegVector framed, plain;
    REQUIRE(inverse_kinematics(model, frames, T_user_tool, framed) == model.inverse_kinematics(by_hand(frames, T_user_tool), plain));
    CHECK((framed - plain).cwiseAbs().maxCoeff() < 1e-9 * size);
    // FK from a perturbed guess in the user frame finds the tool pose back, in the user frame.
    FramedFkResult r;
    const Pose guess = frames.user_tool_from_platform(retract(T_base_platform, Vector6d::Constant(1e-3 * size)));
    REQUIRE(has_answer(solve(fk, frames, framed, guess, r)));
    CHECK(pose_gap(r.T_user_tool, T_user_tool) < 1e-8 * size);
    CHECK(pose_gap(r.fk.T_base_platform, T_base_platform) < 1e-8 * size);
    // The answer is the solver's, converted: the same as solving the hand-converted problem.
    FkResult direct;
    fk.solve(framed, by_hand(frames, guess), direct);
    CHECK(pose_gap(direct.T_base_platform, r.fk.T_base_platform) < 1e-12 * size);
    CHECK(direct.iterations == r.fk.iterations);
    FkOptions options;
    options.max_iterations = 1;
    FramedFkResult one;
    solve(fk, frames, framed, guess, options, one);
    CHECK(one.fk.iterations <= 1);
  }
}

template <class Model, class Tracker>
void track_in_frames(const Model& model, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double size = model.characteristic_length();
  Frames frames = random_frames(rng, size);
  const Pose start = frames.user_tool_from_platform(model.home_pose());
  Tracker tracker(model, model.home_pose());
  REQUIRE(reset(tracker, frames, start));
  CHECK(pose_gap(tracker.pose(), model.home_pose()) < 1e-12 * size);
  FramedTrackResult r;
  for (int k = 1; k <= 200; ++k) {
    if (k == 100) frames.p_tool_pivot += Vector3d(1.0, 2.0, 3.0), frames.T_platform_tool.translation.z() += 2.0;  // a tool change
    // A slow motion of the tool, written in the user frame.
    const double t = 1e-3 * k;
    Vector6d twist;
    twist << 0.02 * size * std::sin(t), 0.01 * size * t, 0.0, 0.05 * t, 0.0, 0.1 * std::sin(2.0 * t);
    const Pose target = retract(frames.user_tool_from_platform(model.home_pose()), twist);
    LegVector q;
    REQUIRE(inverse_kinematics(model, frames, target, q) == Status::Ok);
    REQUIRE(has_answer(update(tracker, frames, q, r)));
    CHECK(pose_gap(r.T_user_tool, target) < 1e-8 * size);
    CHECK(pose_gap(r.T_user_tool, frames.user_tool_from_platform(r.track.T_base_platform)) < 1e-12 * size);
    CHECK(pose_gap(r.prediction_user_tool, frames.user_tool_from_platform(r.track.prediction)) < 1e-12 * size);
  }
}

template <class Model>
void moves_in_frames(const Model& model, uint64_t seed) {
  std::mt19937_64 rng(seed);
  const double size = model.characteristic_length();
  for (int k = 0; k < sample_count(20); ++k) {
    const Frames frames = random_frames(rng, size);
    const Pose from = random_pose_near(rng, model.home_pose(), 0.05 * size, 0.05);
    const Pose to = random_pose_near(rng, model.home_pose(), 0.3 * size, 0.3);
    const Pose from_ut = frames.user_tool_from_platform(from), to_ut = frames.user_tool_from_platform(to);
    MoveOptions options;
    options.min_sigma = 1e-2;
    options.pivot = Vector3d(1e3, 0.0, 0.0);  // replaced by the frames' pivot
    const MoveValidation framed = validate_move(model, frames, from_ut, to_ut, options);
    options.pivot = frames.pivot_in_platform();
    const MoveValidation plain = validate_move(model, by_hand(frames, from_ut), by_hand(frames, to_ut), options);
    CHECK(framed.feasible == plain.feasible);
    CHECK(framed.reason == plain.reason);
    CHECK(framed.leg == plain.leg);
    CHECK(framed.evaluations == plain.evaluations);
    if (!plain.feasible) CHECK(std::abs(framed.first_violation - plain.first_violation) < 1e-9);
    // A trajectory of tool poses in the user frame, likewise.
    TrajectoryLimits limits;
    limits.move = options;
    limits.max_leg_speed = 50.0 * size;
    const std::vector<double> times = {0.0, 0.5, 1.0};
    const Pose middle = frames.user_tool_from_platform(StraightMove::between(from, to, Vector3d::Zero()).at(0.5));
    const MoveValidation framed_path = validate_trajectory(model, frames, {from_ut, middle, to_ut}, times, limits);
    const MoveValidation plain_path =
        validate_trajectory(model, {by_hand(frames, from_ut), by_hand(frames, middle), by_hand(frames, to_ut)}, times, limits);
    CHECK(framed_path.feasible == plain_path.feasible);
    CHECK(framed_path.reason == plain_path.reason);
    CHECK(framed_path.evaluations == plain_path.evaluations);
    // The straight move between tool poses in the user frame about the tool-frame pivot is the
    // straight move between the platform poses about the same point in the platform frame.
    const StraightMove tool_move = StraightMove::between(from_ut, to_ut, frames.p_tool_pivot);
    const StraightMove platform_move = StraightMove::between(from, to, frames.pivot_in_platform());
    for (const double s : {0.0, 0.25, 0.5, 0.9, 1.0})
      CHECK(pose_gap(frames.platform_from_user_tool(tool_move.at(s)), platform_move.at(s)) < 1e-10 * size);
  }
}

}  // namespace

TEST_CASE("framed IK against a hand-built case") {
  const StewartPlatform model = StewartPlatform::paper_type1();
  Frames frames;
  // User frame 10 along base x, turned 90 degrees about z; tool 5 above the platform origin.
  frames.T_base_user.rotation = so3_exp(Vector3d(0.0, 0.0, M_PI / 2));
  frames.T_base_user.translation = Vector3d(10.0, 0.0, 0.0);
  frames.T_platform_tool.translation = Vector3d(0.0, 0.0, 5.0);
  Pose T_user_tool;
  T_user_tool.translation = Vector3d(1.0, 0.0, model.home_pose().translation.z() + 5.0);
  // By hand: the tool at (10, 1, z + 5) in the base frame, turned 90 degrees; the platform origin 5 below it.
  Pose expected;
  expected.rotation = frames.T_base_user.rotation;
  expected.translation = Vector3d(10.0, 1.0, model.home_pose().translation.z());
  LegVector framed, plain;
  inverse_kinematics(model, frames, T_user_tool, framed);
  model.inverse_kinematics(expected, plain);
  CHECK((framed - plain).cwiseAbs().maxCoeff() < 1e-12);
  // A non-finite pose is InvalidInput, outputs as the model's IK writes them.
  Pose bad = T_user_tool;
  bad.translation.x() = std::nan("");
  CHECK(inverse_kinematics(model, frames, bad, framed) == Status::InvalidInput);
}

TEST_CASE("framed IK and FK equal the algebra by hand; IK -> FK round trips in frames (both types)") {
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  round_trips(stewart, ForwardKinematics(stewart), 1801);
  const GuidewayHexapod guideway = GuidewayHexapod::paper_type2();
  round_trips(guideway, GuidewayForwardKinematics(guideway), 1802);
}

TEST_CASE("framed tracker cycles follow a tool path given in the user frame, through a tool change (both types)") {
  track_in_frames<StewartPlatform, StewartTracker>(StewartPlatform::paper_type1(), 1803);
  track_in_frames<GuidewayHexapod, GuidewayTracker>(GuidewayHexapod::paper_type2(), 1804);
}

TEST_CASE("framed validate_move is validate_move of the platform poses about the frames' pivot (both types)") {
  moves_in_frames(StewartPlatform::paper_type1(), 1805);
  moves_in_frames(GuidewayHexapod::paper_type2(), 1806);
}
