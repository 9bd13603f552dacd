// IK, Jacobians and metrics of both hexapod types: zero allocations over many thousand calls.
#include <doctest/doctest.h>

#include <hexapod/hexapod.hpp>

#include "alloc_counter.hpp"

using namespace hexapod;

TEST_CASE("geometry entry points do not allocate") {
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const GuidewayHexapod guideway = GuidewayHexapod::paper_type2();
  const Pose home1 = stewart.home_pose(), home2 = guideway.home_pose();
  LegVector q, s;
  Anchors directions;
  Matrix6d J;
  double checksum = 0.0;
  int ok = 0;
  constexpr int kCalls = 20000;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCalls; ++k) {
    Vector6d twist;
    twist << 1e-4 * (k % 17), -1e-4 * (k % 13), 1e-4 * (k % 7), 1e-5 * (k % 5), 1e-5 * (k % 3), -1e-5 * (k % 11);
    const Pose T1 = retract(home1, twist), T2 = retract(home2, twist);
    ok += stewart.inverse_kinematics(T1, q) == Status::Ok;
    ok += stewart.inverse_kinematics(T1, q, directions) == Status::Ok;
    ok += stewart.jacobian(T1, J) == Status::Ok;
    checksum += kinematic_metrics(J, stewart.characteristic_length()).condition_number;
    ok += stewart.check_constraints(T1) == Constraint::None;
    ok += guideway.inverse_kinematics(T2, s) == Status::Ok;
    ok += guideway.jacobian(T2, J) == Status::Ok;
    checksum += kinematic_metrics(J).manipulability + guideway.slider_points(s).sum();
    ok += guideway.check_constraints(T2) == Constraint::None;
    const Vector6d x = xyz_rpy_from_pose(T1);
    checksum += pose_error(pose_from_xyz_rpy(x), T1).norm() + so3_log(T1.rotation).sum() +
                quaternion_from_rotation(T2.rotation).sum() + to_string(Status::Ok)[0];
  }
  CHECK(counter.count() == 0);
  CHECK(ok == 7 * kCalls);
  CHECK(std::isfinite(checksum));
}
