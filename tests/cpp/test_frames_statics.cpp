// Frames and pivot against hand-built cases; leg velocities and forces (duality, finite differences,
// virtual work); trajectory peaks and trajectory validation.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "hexapod/errors.hpp"
#include "hexapod/frames.hpp"
#include "hexapod/trajectory_validation.hpp"
#include "hexapod/velocity_statics.hpp"
#include "test_support.hpp"

using namespace hexapod;
using namespace hexapod::test;

namespace {

Matrix3d rot_z(double angle) { return so3_exp(Vector3d(0.0, 0.0, angle)); }

Frames hand_built_frames() {
  Frames f;
  f.T_base_user.translation = Vector3d(1.0, 2.0, 3.0);
  f.T_base_user.rotation = rot_z(M_PI / 2);
  f.T_platform_tool.translation = Vector3d(0.0, 0.0, 5.0);
  f.p_tool_pivot = Vector3d(1.0, 0.0, 0.0);
  return f;
}

}  // namespace

TEST_CASE("frames: hand-built conversions") {
  const Frames f = hand_built_frames();
  // Tool at the user origin, axes aligned with the user's: the tool sits at (1, 2, 3), turned 90 deg
  // about z; the platform 5 below it along the tool's z (= base z).
  const Pose platform = f.platform_from_user_tool(Pose::identity());
  CHECK((platform.translation - Vector3d(1.0, 2.0, -2.0)).norm() < 1e-15);
  CHECK((platform.rotation - rot_z(M_PI / 2)).norm() < 1e-15);
  CHECK(pose_error(f.user_tool_from_platform(platform), Pose::identity()).norm() < 1e-15);
  CHECK((f.base_tool_from_platform(platform).translation - Vector3d(1.0, 2.0, 3.0)).norm() < 1e-15);
  CHECK(pose_error(f.platform_from_base_tool(f.base_tool_from_platform(platform)), platform).norm() < 1e-15);
  // Tool at user (1, 0, 0): user x is base y.
  Pose T_user_tool;
  T_user_tool.translation = Vector3d(1.0, 0.0, 0.0);
  CHECK((f.platform_from_user_tool(T_user_tool).translation - Vector3d(1.0, 3.0, -2.0)).norm() < 1e-15);
  // The pivot: tool (1, 0, 0) -> platform (1, 0, 5) -> base (1, 2, -2) + Rz90 (1, 0, 5) = (1, 3, 3).
  CHECK((f.pivot_in_platform() - Vector3d(1.0, 0.0, 5.0)).norm() < 1e-15);
  CHECK((f.pivot_in_base(platform) - Vector3d(1.0, 3.0, 3.0)).norm() < 1e-15);
}

TEST_CASE("frames: relative moves about the pivot in base, user and tool axes") {
  const Frames f = hand_built_frames();
  const Pose platform = f.platform_from_user_tool(Pose::identity());
  const Vector3d pivot = f.pivot_in_base(platform);
  Pose turn;
  turn.rotation = so3_exp(Vector3d(0.3, 0.0, 0.0));  // about the frame's x axis
  for (const Frame frame : {Frame::Base, Frame::User, Frame::Tool}) {
    const Pose moved = f.displace(platform, turn, frame);
    CHECK((f.pivot_in_base(moved) - pivot).norm() < 1e-14);  // the pivot stays put
    const Vector3d axis = frame == Frame::Base ? Vector3d::UnitX() : Vector3d::UnitY();  // user x = tool x = base y
    CHECK((moved.rotation * platform.rotation.transpose() - so3_exp(0.3 * axis)).norm() < 1e-14);
  }
  Pose shift;
  shift.translation = Vector3d(1.0, 0.0, 0.0);
  CHECK((f.displace(platform, shift, Frame::Base).translation - platform.translation - Vector3d::UnitX()).norm() < 1e-15);
  CHECK((f.displace(platform, shift, Frame::User).translation - platform.translation - Vector3d::UnitY()).norm() < 1e-15);
  CHECK(std::string(to_string(Frame::Tool)) == "tool");
}

TEST_CASE("frames: twists and wrenches referred to the pivot") {
  const Frames f = hand_built_frames();
  Pose platform = f.platform_from_user_tool(Pose::identity());
  Vector6d pivot_twist, pivot_wrench;
  pivot_twist << 0.1, -0.2, 0.3, 0.05, 0.02, -0.04;
  pivot_wrench << 3.0, 1.0, -2.0, 0.5, -0.1, 0.2;
  for (const Frame frame : {Frame::Base, Frame::User, Frame::Tool}) {
    const Vector6d x = f.platform_twist(platform, pivot_twist, frame);
    // Finite differences: the pivot moves with the commanded velocity (in the frame's axes).
    const double h = 1e-6;
    const Pose ahead = retract(platform, h * x), behind = retract(platform, -h * x);
    const Vector3d pivot_velocity = (f.pivot_in_base(ahead) - f.pivot_in_base(behind)) / (2 * h);
    const Matrix3d A = frame == Frame::Base ? Matrix3d::Identity()
                                            : frame == Frame::User ? f.T_base_user.rotation : Matrix3d(platform.rotation * f.T_platform_tool.rotation);
    CHECK((pivot_velocity - A * pivot_twist.head<3>()).norm() < 1e-8);
    CHECK((x.tail<3>() - A * pivot_twist.tail<3>()).norm() < 1e-15);
    // Power is the same whichever point the twist and wrench refer to.
    const Vector6d w = f.platform_wrench(platform, pivot_wrench, frame);
    CHECK(w.dot(x) == doctest::Approx(pivot_wrench.dot(pivot_twist)).epsilon(1e-12));
  }
}

TEST_CASE("leg velocities and forces: duality, finite differences and virtual work (both types)") {
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const GuidewayHexapod guideway = GuidewayHexapod::paper_type2();
  Vector6d twist, wrench;
  twist << 0.3, -0.1, 0.2, 0.01, -0.02, 0.015;
  wrench << 5.0, -3.0, 40.0, 10.0, 20.0, -5.0;
  auto check_model = [&](const auto& model, auto positions) {
    const Pose T = retract(model.home_pose(), Vector6d::Constant(0.01));
    LegVector rates, forces;
    Vector6d back;
    REQUIRE(leg_rates_from_twist(model, T, twist, rates) == Status::Ok);
    const double h = 1e-6;
    const LegVector fd = (positions(retract(T, h * twist)) - positions(retract(T, -h * twist))) / (2 * h);
    CHECK((rates - fd).norm() < 1e-6 * (1.0 + rates.norm()));
    REQUIRE(twist_from_leg_rates(model, T, rates, back) == Status::Ok);
    CHECK((back - twist).norm() < 1e-12);
    REQUIRE(leg_forces_from_wrench(model, T, wrench, forces) == Status::Ok);
    REQUIRE(wrench_from_leg_forces(model, T, forces, back) == Status::Ok);
    CHECK((back - wrench).norm() < 1e-9 * wrench.norm());
    CHECK(forces.dot(rates) == doctest::Approx(wrench.dot(twist)).epsilon(1e-10));  // virtual work
    // Bad input.
    Vector6d nan_twist = twist;
    nan_twist[0] = std::nan("");
    CHECK(leg_rates_from_twist(model, T, nan_twist, rates) == Status::InvalidInput);
  };
  check_model(stewart, [&](const Pose& T) {
    LegVector q;
    stewart.inverse_kinematics(T, q);
    return q;
  });
  check_model(guideway, [&](const Pose& T) {
    LegVector s;
    guideway.inverse_kinematics(T, s);
    return LegVector(s.cwiseProduct(guideway.guide_lengths()));
  });
}

TEST_CASE("inverse maps refuse at a singular pose") {
  // The 3-3 paper platform rotated by 90 deg about z at home height is the classic singularity.
  const StewartPlatform model = StewartPlatform::paper_type1();
  Pose T = model.home_pose();
  T.rotation = rot_z(M_PI / 2);
  Vector6d out = Vector6d::Constant(7.0);
  const Status s = twist_from_leg_rates(model, T, LegVector::Ones(), out);
  CHECK((s == Status::SingularJacobian || s == Status::NearSingular));
  if (s == Status::SingularJacobian) CHECK(out == Vector6d::Constant(7.0));
}

TEST_CASE("trajectory peaks and validation on a line at constant speed") {
  const StewartPlatform model = StewartPlatform::paper_type1();
  const Pose home = model.home_pose();
  std::vector<Pose> poses;
  std::vector<double> times;
  for (int k = 0; k <= 100; ++k) {
    Pose T = home;
    T.translation.z() += 0.1 * k;  // 10 length units per second along z
    poses.push_back(T);
    times.push_back(0.01 * k);
  }
  Vector6d weight = Vector6d::Zero();
  weight[2] = 100.0;
  const TrajectoryPeaks peaks = trajectory_peaks(model, poses, times, weight);
  CHECK(peaks.status == Status::Ok);
  CHECK(peaks.peak_speed <= 10.0 + 1e-9);  // a strut can never lengthen faster than the platform moves
  CHECK(peaks.peak_speed > 5.0);
  CHECK(peaks.speed_leg >= 0);
  CHECK(peaks.force_leg >= 0);
  CHECK(peaks.peak_force > 100.0 / 6.0);
  CHECK(peaks.acceleration_leg >= 0);
  TrajectoryLimits limits;
  CHECK(validate_trajectory(model, poses, times, limits).feasible);
  limits.max_leg_speed = 0.5 * peaks.peak_speed;
  const MoveValidation slow = validate_trajectory(model, poses, times, limits);
  CHECK_FALSE(slow.feasible);
  CHECK(slow.reason == MoveLimit::LegSpeed);
  CHECK(slow.first_violation == 0.0);
  // Far enough up, the struts reach their maximum length: the time of the crossing is reported.
  limits = TrajectoryLimits{};
  for (auto& T : poses) T.translation.z() += 20.0;
  const MoveValidation high = validate_trajectory(model, poses, times, limits);
  CHECK_FALSE(high.feasible);
  CHECK(high.reason == MoveLimit::MaxStroke);
  CHECK(high.first_violation > 0.0);
  CHECK(high.first_violation < 1.0);
  times[3] = times[2];
  CHECK_THROWS_AS(validate_trajectory(model, poses, times, limits), InvalidOptions);
  CHECK_THROWS_AS(trajectory_peaks(model, poses, std::vector<double>(3, 0.0)), InvalidOptions);
}
