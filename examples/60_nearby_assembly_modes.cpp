// When the tracker flags an ambiguous branch (NearSingular / BranchJump), ask for the nearby assembly
// modes: every real forward-kinematics solution for the measured lengths, sorted by distance from the
// tracker's answer. The gap to the second one says how close the nearest other branch is.
// Movement B on the division-point platform crosses the singular surface, where two branches merge.
#include <cstdio>

#include "hexapod/hexapod.hpp"
#include "hexapod/tracking/presets.hpp"
#include "hexapod/tracking/tracker.hpp"
#include "hexapod/tracking/trajectory.hpp"

int main() {
  using namespace hexapod;
  const StewartPlatform platform = division_point_hexapod();
  const std::vector<Pose> truth = sample_paper_trajectory(PaperTrajectory::B);
  StewartTracker tracker(platform, truth.front());
  TrackResult r;
  LegVector lengths;
  double far_gap = -1.0;  // the same gap away from the singularity, for comparison
  for (std::size_t k = 0; k < truth.size(); ++k) {
    platform.inverse_kinematics(truth[k], lengths);
    tracker.update(lengths, r);
    if (k == 0) {
      const std::vector<NearbyAssemblyMode> modes = nearby_assembly_modes(platform, lengths, r.T_base_platform);
      if (modes.size() >= 2) far_gap = modes[1].distance;
    }
    if (r.status != TrackStatus::NearSingular && r.status != TrackStatus::BranchJump) continue;
    // Set-up path call (allocates, ~10 ms): not for every cycle, only when the monitor warns.
    const std::vector<NearbyAssemblyMode> modes = nearby_assembly_modes(platform, lengths, r.T_base_platform);
    std::printf("cycle %zu: tracker says %s (sigma_min %.2e); %zu assembly modes for these lengths:\n", k,
                to_string(r.status), r.sigma_min, modes.size());
    for (std::size_t i = 0; i < modes.size() && i < 4; ++i) {
      const Vector3d& t = modes[i].mode.T_base_tool.translation;
      std::printf("  distance %10.3e  t = (%7.3f, %7.3f, %7.3f)  sigma_min %.2e\n", modes[i].distance, t.x(), t.y(),
                  t.z(), modes[i].mode.sigma_min);
    }
    if (modes.size() < 2 || modes[0].distance > 1e-6) return 1;  // the tracker's branch comes first
    std::printf("nearest other branch: %.3e length units away (at the start of the motion: %.3f)\n",
                modes[1].distance, far_gap);
    return 0;
  }
  std::printf("the tracker never flagged an ambiguous branch\n");
  return 1;
}
