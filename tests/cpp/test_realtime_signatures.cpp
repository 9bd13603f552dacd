// Compile-time check that every public real-time entry point (doc comment "Real-time safe: no
// allocation, no exceptions.") is noexcept, in one place per header. The allocation counts of the
// same entry points are tests/cpp/realtime/. A new real-time function belongs in this list.
#include <doctest/doctest.h>

#include <utility>

#include "hexapod/all_solutions/path_tracker.hpp"
#include "hexapod/hexapod.hpp"

using namespace hexapod;

namespace {

template <class T>
T& ref() noexcept;  // unevaluated operands only: a T without constructing one
template <class T>
const T& cref() noexcept;

// pose.hpp
static_assert(noexcept(Pose::identity()));
static_assert(noexcept(cref<Pose>().transform(cref<Vector3d>())));
static_assert(noexcept(cref<Pose>().inverse()));
static_assert(noexcept(cref<Pose>() * cref<Pose>()));
static_assert(noexcept(cref<Pose>().matrix()));
static_assert(noexcept(cref<Pose>().is_finite()));
static_assert(noexcept(pose_from_matrix(cref<Eigen::Matrix4d>())));
static_assert(noexcept(is_rigid_matrix(cref<Eigen::Matrix4d>())));
static_assert(noexcept(rotation_defect(cref<Matrix3d>())));
static_assert(noexcept(nearest_rotation(cref<Matrix3d>())));
static_assert(noexcept(rotation_from_rpy(cref<Vector3d>())));
static_assert(noexcept(rpy_from_rotation(cref<Matrix3d>())));
static_assert(noexcept(pose_from_xyz_rpy(cref<Vector6d>())));
static_assert(noexcept(xyz_rpy_from_pose(cref<Pose>())));
static_assert(noexcept(rotation_from_quaternion(cref<Eigen::Vector4d>())));
static_assert(noexcept(quaternion_from_rotation(cref<Matrix3d>())));
static_assert(noexcept(so3_exp(cref<Vector3d>())));
static_assert(noexcept(so3_log(cref<Matrix3d>())));
static_assert(noexcept(skew(cref<Vector3d>())));
static_assert(noexcept(retract(cref<Pose>(), cref<Vector6d>())));
static_assert(noexcept(pose_error(cref<Pose>(), cref<Pose>())));

// status.hpp, metrics.hpp, presets.hpp
static_assert(noexcept(to_string(Status::Ok)));
static_assert(noexcept(has_answer(Status::Ok)));
static_assert(noexcept(kinematic_metrics(cref<Matrix6d>())));
static_assert(noexcept(industrial_home()));
static_assert(noexcept(dietmaier_lengths()));

// stewart.hpp, guideway.hpp
static_assert(noexcept(cref<StewartPlatform>().inverse_kinematics(cref<Pose>(), ref<LegVector>())));
static_assert(noexcept(cref<StewartPlatform>().inverse_kinematics(cref<Pose>(), ref<LegVector>(), ref<Anchors>())));
static_assert(noexcept(cref<StewartPlatform>().jacobian(cref<Pose>(), ref<Matrix6d>())));
static_assert(noexcept(cref<StewartPlatform>().check_constraints(cref<Pose>())));
static_assert(noexcept(cref<GuidewayHexapod>().slider_points(cref<LegVector>())));
static_assert(noexcept(cref<GuidewayHexapod>().inverse_kinematics(cref<Pose>(), ref<LegVector>())));
static_assert(noexcept(cref<GuidewayHexapod>().jacobian(cref<Pose>(), ref<Matrix6d>())));
static_assert(noexcept(cref<GuidewayHexapod>().check_constraints(cref<Pose>())));

// fk/options.hpp, fk/forward_kinematics.hpp, fk/guideway_fk.hpp
static_assert(noexcept(to_string(Formulation::LengthSO3)));
static_assert(noexcept(to_string(Algorithm::NewtonRaphson)));
static_assert(noexcept(check_fk_options(cref<FkOptions>())));
static_assert(noexcept(cref<ForwardKinematics>().supports(Formulation::Canonical)));
static_assert(noexcept(cref<ForwardKinematics>().solve(cref<LegVector>(), cref<Pose>(), ref<FkResult>())));
static_assert(noexcept(cref<ForwardKinematics>().solve(cref<LegVector>(), cref<Pose>(), cref<FkOptions>(), ref<FkResult>())));
static_assert(noexcept(cref<GuidewayForwardKinematics>().solve(cref<LegVector>(), cref<Pose>(), ref<FkResult>())));
static_assert(noexcept(
    cref<GuidewayForwardKinematics>().solve(cref<LegVector>(), cref<Pose>(), cref<FkOptions>(), ref<FkResult>())));
// ForwardKinematics::solve_batch (fk/solve_batch.cpp)
static_assert(noexcept(cref<ForwardKinematics>().solve_batch(static_cast<const LegVector*>(nullptr), 0,
                                                              static_cast<const Pose*>(nullptr), BatchGuesses::One,
                                                              static_cast<FkResult*>(nullptr))));
static_assert(noexcept(cref<ForwardKinematics>().solve_batch(static_cast<const LegVector*>(nullptr), 0,
                                                              static_cast<const Pose*>(nullptr), BatchGuesses::One,
                                                              cref<FkOptions>(), static_cast<FkResult*>(nullptr))));

// tracking/tracker.hpp
static_assert(noexcept(to_string(TrackStatus::Ok)));
static_assert(noexcept(has_answer(TrackStatus::Ok)));
static_assert(noexcept(to_status(TrackStatus::Ok)));
static_assert(noexcept(ref<StewartTracker>().update(cref<LegVector>(), ref<TrackResult>())));
static_assert(noexcept(ref<StewartTracker>().reset(cref<Pose>())));
static_assert(noexcept(ref<GuidewayTracker>().update(cref<LegVector>(), ref<TrackResult>())));
static_assert(noexcept(ref<GuidewayTracker>().reset(cref<Pose>())));

// tracking/predictor.hpp, tracking/trajectory.hpp
static_assert(noexcept(to_string(Predictor::Quadratic)));
static_assert(noexcept(predictor_coefficients(Predictor::Quadratic)));
static_assert(noexcept(ref<PoseHistory>().reset(cref<Pose>())));
static_assert(noexcept(ref<PoseHistory>().push(cref<Pose>())));
static_assert(noexcept(ref<PoseHistory>().push(cref<Pose>(), cref<Vector6d>())));
static_assert(noexcept(predicted_increment(Predictor::Quadratic, cref<PoseHistory>())));
static_assert(noexcept(predict(Predictor::Quadratic, cref<PoseHistory>())));
static_assert(noexcept(paper_trajectory_xyz_rpy_deg(PaperTrajectory::B, 0.0)));
static_assert(noexcept(paper_trajectory_pose(PaperTrajectory::B, 0.0)));
static_assert(noexcept(trajectory_a(0.0)));
static_assert(noexcept(trajectory_b(0.0)));
static_assert(noexcept(coordinate_error_deg(cref<Pose>(), cref<Pose>())));

// all_solutions/path_tracker.hpp: noexcept and allocation-free, but NOT for a control cycle.
// (Arguments by reference: std::complex's constructors are not noexcept.)
namespace as = all_solutions;
static_assert(noexcept(as::track_path(cref<as::StudyParameters>(), cref<as::StudyParameters>(), cref<as::StudyVector>(),
                                      cref<as::Complex>(), cref<as::StudyVector>(), cref<as::PathTrackerOptions>())));
static_assert(noexcept(as::track_paths(cref<as::StudyParameters>(), cref<as::StudyParameters>(),
                                       cref<as::StudyVector>(), cref<as::Complex>(), nullptr, nullptr, 0,
                                       cref<as::PathTrackerOptions>())));
static_assert(noexcept(as::path_tracker_kernels()));

// The set-up paths validate and throw: they must not be noexcept.
static_assert(!noexcept(validate_fk_options(cref<FkOptions>())));
static_assert(!noexcept(validate_tracker_options(cref<TrackerOptions>())));
static_assert(!noexcept(ForwardKinematics(cref<StewartPlatform>())));

// framed.hpp (issue 16: IK/FK/trackers/validate_move in the user's frames)
static_assert(noexcept(inverse_kinematics(cref<StewartPlatform>(), cref<Frames>(), cref<Pose>(), ref<LegVector>())));
static_assert(noexcept(inverse_kinematics(cref<GuidewayHexapod>(), cref<Frames>(), cref<Pose>(), ref<LegVector>())));
static_assert(noexcept(solve(cref<ForwardKinematics>(), cref<Frames>(), cref<LegVector>(), cref<Pose>(), ref<FramedFkResult>())));
static_assert(noexcept(solve(cref<ForwardKinematics>(), cref<Frames>(), cref<LegVector>(), cref<Pose>(), cref<FkOptions>(),
                             ref<FramedFkResult>())));
static_assert(noexcept(solve(cref<GuidewayForwardKinematics>(), cref<Frames>(), cref<LegVector>(), cref<Pose>(),
                             ref<FramedFkResult>())));
static_assert(noexcept(solve(cref<GuidewayForwardKinematics>(), cref<Frames>(), cref<LegVector>(), cref<Pose>(),
                             cref<FkOptions>(), ref<FramedFkResult>())));
static_assert(noexcept(update(ref<StewartTracker>(), cref<Frames>(), cref<LegVector>(), ref<FramedTrackResult>())));
static_assert(noexcept(update(ref<GuidewayTracker>(), cref<Frames>(), cref<LegVector>(), ref<FramedTrackResult>())));
static_assert(noexcept(reset(ref<StewartTracker>(), cref<Frames>(), cref<Pose>())));
static_assert(noexcept(reset(ref<GuidewayTracker>(), cref<Frames>(), cref<Pose>())));
static_assert(noexcept(validate_move(cref<StewartPlatform>(), cref<Frames>(), cref<Pose>(), cref<Pose>(), cref<MoveOptions>())));
static_assert(noexcept(validate_move(cref<GuidewayHexapod>(), cref<Frames>(), cref<Pose>(), cref<Pose>(), cref<MoveOptions>())));

// frames.hpp (every function in it)
static_assert(noexcept(cref<Frames>().platform_from_user_tool(cref<Pose>())));
static_assert(noexcept(cref<Frames>().user_tool_from_platform(cref<Pose>())));
static_assert(noexcept(cref<Frames>().base_tool_from_platform(cref<Pose>())));
static_assert(noexcept(cref<Frames>().platform_from_base_tool(cref<Pose>())));
static_assert(noexcept(cref<Frames>().pivot_in_platform()));
static_assert(noexcept(cref<Frames>().pivot_in_base(cref<Pose>())));
static_assert(noexcept(cref<Frames>().displace(cref<Pose>(), cref<Pose>(), Frame::Tool)));
static_assert(noexcept(cref<Frames>().platform_twist(cref<Pose>(), cref<Vector6d>(), Frame::User)));
static_assert(noexcept(cref<Frames>().platform_wrench(cref<Pose>(), cref<Vector6d>(), Frame::Base)));
static_assert(noexcept(rotate_about(cref<Pose>(), cref<Matrix3d>(), cref<Vector3d>())));
static_assert(noexcept(to_string(Frame::User)));

// velocity_statics.hpp (everything above its trajectory section)
static_assert(noexcept(leg_rates_from_twist(cref<StewartPlatform>(), cref<Pose>(), cref<Vector6d>(), ref<LegVector>())));
static_assert(noexcept(leg_rates_from_twist(cref<GuidewayHexapod>(), cref<Pose>(), cref<Vector6d>(), ref<LegVector>())));
static_assert(noexcept(twist_from_leg_rates(cref<StewartPlatform>(), cref<Pose>(), cref<LegVector>(), ref<Vector6d>())));
static_assert(noexcept(twist_from_leg_rates(cref<GuidewayHexapod>(), cref<Pose>(), cref<LegVector>(), ref<Vector6d>())));
static_assert(noexcept(leg_forces_from_wrench(cref<StewartPlatform>(), cref<Pose>(), cref<Vector6d>(), ref<LegVector>())));
static_assert(noexcept(leg_forces_from_wrench(cref<GuidewayHexapod>(), cref<Pose>(), cref<Vector6d>(), ref<LegVector>())));
static_assert(noexcept(wrench_from_leg_forces(cref<StewartPlatform>(), cref<Pose>(), cref<LegVector>(), ref<Vector6d>())));
static_assert(noexcept(wrench_from_leg_forces(cref<GuidewayHexapod>(), cref<Pose>(), cref<LegVector>(), ref<Vector6d>())));

// move_validation.hpp and axis_limits.hpp
static_assert(noexcept(StraightMove::between(cref<Pose>(), cref<Pose>(), cref<Vector3d>())));
static_assert(noexcept(cref<StraightMove>().at(0.5)));
static_assert(noexcept(cref<StraightMove>().point_speed_bound(cref<Vector3d>())));
static_assert(noexcept(validate_move(cref<StewartPlatform>(), cref<Pose>(), cref<Pose>(), cref<MoveOptions>())));
static_assert(noexcept(validate_move(cref<GuidewayHexapod>(), cref<Pose>(), cref<Pose>(), cref<MoveOptions>())));
static_assert(noexcept(validate_move(cref<StewartPlatform>(), cref<StraightMove>(), cref<MoveOptions>())));
static_assert(noexcept(validate_move(cref<GuidewayHexapod>(), cref<StraightMove>(), cref<MoveOptions>())));
static_assert(noexcept(constraint_margins(cref<StewartPlatform>(), cref<Pose>(), cref<MoveOptions>())));
static_assert(noexcept(constraint_margins(cref<GuidewayHexapod>(), cref<Pose>(), cref<MoveOptions>())));
static_assert(noexcept(to_string(MoveLimit::MaxStroke)));
static_assert(noexcept(axis_limits(cref<StewartPlatform>(), cref<Pose>(), cref<MoveOptions>())));
static_assert(noexcept(axis_limits(cref<GuidewayHexapod>(), cref<Pose>(), cref<MoveOptions>())));

// constraints.hpp and workspace.hpp: the names of their enums
static_assert(noexcept(to_string(Constraint::None)));
static_assert(noexcept(to_string(PointLimit::Inside)));

}  // namespace

TEST_CASE("real-time entry points are noexcept (checked at compile time above)") { CHECK(true); }
