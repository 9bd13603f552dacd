// A controller-style consumer of the installed package: IK at the home pose of the paper preset.
#include <hexapod/hexapod.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

#if !defined(HEXAPOD_VERSION) || !defined(HEXAPOD_VERSION_MAJOR) || !defined(HEXAPOD_VERSION_NUMBER)
#error "hexapod/version.hpp is not installed with the package"
#endif
#if HEXAPOD_VERSION_NUMBER < 100  // 0.1.0
#error "HEXAPOD_VERSION_NUMBER is older than the first release"
#endif

int main() {
  char expected[32];
  std::snprintf(expected, sizeof expected, "%d.%d.%d", HEXAPOD_VERSION_MAJOR, HEXAPOD_VERSION_MINOR, HEXAPOD_VERSION_PATCH);
  if (std::strcmp(expected, HEXAPOD_VERSION) != 0) return 2;
  const hexapod::StewartPlatform platform = hexapod::StewartPlatform::paper_type1();
  hexapod::LegVector lengths;
  const hexapod::Status status = platform.inverse_kinematics(platform.home_pose(), lengths);
  const double mid = 0.5 * (platform.min_length() + platform.max_length());
  std::printf("hexapod %s: status=%s q0=%.12f\n", HEXAPOD_VERSION, hexapod::to_string(status), lengths[0]);
  return status == hexapod::Status::Ok && std::abs(lengths.mean() - mid) < 1e-9 ? 0 : 1;
}
