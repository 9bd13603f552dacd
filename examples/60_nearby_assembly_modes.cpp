// When a forward-kinematics tracker flags an ambiguous branch (e.g. near a singularity), ask for the
// nearby assembly modes: every real solution for the measured lengths, sorted by distance from the
// current estimate. The gap to the second one says how close the nearest other branch is.
#include <cstdio>

#include "hexapod/hexapod.hpp"

int main() {
  using namespace hexapod;
  const StewartPlatform platform = StewartPlatform::paper_type1();
  // The current pose estimate of the tracker, and the lengths measured there.
  Pose current = platform.home_pose();
  current.translation += Vector3d(3.0, -2.0, 0.0);
  current.rotation = rotation_from_rpy(Vector3d(0.05, -0.1, 0.2));
  LegVector lengths;
  platform.inverse_kinematics(current, lengths);

  const std::vector<NearbyAssemblyMode> modes = nearby_assembly_modes(platform, lengths, current);
  std::printf("%zu assembly modes for these lengths\n", modes.size());
  for (const NearbyAssemblyMode& m : modes) {
    const Vector3d& t = m.mode.T_base_tool.translation;
    std::printf("  distance %9.4f  t = (%8.3f, %8.3f, %8.3f)  sigma_min %.4f\n", m.distance, t.x(), t.y(), t.z(),
                m.mode.sigma_min);
  }
  if (modes.size() < 2 || modes[0].distance > 1e-6) return 1;  // the current branch must come first
  std::printf("nearest other branch: %.4f length units away\n", modes[1].distance);
  return 0;
}
