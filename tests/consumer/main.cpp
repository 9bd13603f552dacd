// A controller-style consumer of the installed package: IK at the home pose of the paper preset.
#include <hexapod/hexapod.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const hexapod::StewartPlatform platform = hexapod::StewartPlatform::paper_type1();
  hexapod::LegVector lengths;
  const hexapod::Status status = platform.inverse_kinematics(platform.home_pose(), lengths);
  const double mid = 0.5 * (platform.min_length() + platform.max_length());
  std::printf("status=%s q0=%.12f\n", hexapod::to_string(status), lengths[0]);
  return status == hexapod::Status::Ok && std::abs(lengths.mean() - mid) < 1e-9 ? 0 : 1;
}
