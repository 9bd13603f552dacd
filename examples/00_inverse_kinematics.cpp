// Inverse kinematics, Jacobian and metrics of the paper's type-1 platform along a short motion.
#include <hexapod/hexapod.hpp>

#include <cstdio>

int main() {
  using namespace hexapod;
  const StewartPlatform platform = StewartPlatform::paper_type1();  // set-up: validates, may throw
  const Pose home = platform.home_pose();
  LegVector lengths;
  Matrix6d J_q_x;
  for (int k = 0; k <= 4; ++k) {
    Vector6d xyz_rpy = xyz_rpy_from_pose(home);
    xyz_rpy[0] += 2.0 * k;   // 2 length units per step along x
    xyz_rpy[5] += 0.05 * k;  // and 0.05 rad of yaw
    const Pose pose = pose_from_xyz_rpy(xyz_rpy);
    const Status status = platform.inverse_kinematics(pose, lengths);  // real-time safe
    if (status == Status::InvalidInput || platform.jacobian(pose, J_q_x) != Status::Ok) return 1;
    const KinematicMetrics m = kinematic_metrics(J_q_x, platform.characteristic_length());
    std::printf("x=%5.1f yaw=%4.2f  q=[%6.2f %6.2f %6.2f %6.2f %6.2f %6.2f]  %-11s kappa=%.3f sigma_min=%.3f\n",
                xyz_rpy[0], xyz_rpy[5], lengths[0], lengths[1], lengths[2], lengths[3], lengths[4], lengths[5],
                to_string(status), m.condition_number, m.sigma_min);
  }
  return 0;
}
