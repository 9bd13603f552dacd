// A 1 kHz controller loop: measured strut lengths in, platform pose out, every cycle judged.
// Set-up (may allocate) happens once before the loop; the loop itself never allocates or throws.
#include <cmath>
#include <cstdio>
#include <limits>

#include <hexapod/hexapod.hpp>

int main() {
  using namespace hexapod;
  const StewartPlatform platform = semi_regular_hexapod();
  const Pose home = semi_regular_home();
  TrackerOptions options;                  // quadratic prediction, branch guard on
  StewartTracker tracker(platform, home, options);

  int ok = 0, flagged = 0;
  double worst = 0.0;
  TrackResult result;
  for (int k = 1; k <= 2000; ++k) {        // 2 s at 1 kHz
    const double t = 1e-3 * k;
    // Stand-in for the sensors: lengths of a known motion (a real loop reads encoders here).
    Vector6d twist;
    twist << 0.02 * std::sin(2.0 * t), 0.01 * std::cos(1.5 * t) - 0.01, 0.01 * std::sin(3.0 * t), 0.05 * std::sin(t),
        0.0, 0.03 * std::sin(2.5 * t);
    const Pose truth = retract(home, twist);
    LegVector lengths;
    platform.inverse_kinematics(truth, lengths);
    if (k == 1000) lengths[3] = std::numeric_limits<double>::quiet_NaN();  // a sensor glitch

    switch (tracker.update(lengths, result)) {
      case TrackStatus::Ok: ++ok; break;
      case TrackStatus::NearSingular:      // answer usable, but the branch is ambiguous: slow down
      case TrackStatus::BranchJump:        // answer not trusted: stop and re-home
      case TrackStatus::Stalled:           // sensor frozen: hold
      default: ++flagged; continue;        // negative statuses: no new answer this cycle
    }
    worst = std::max(worst, pose_error(result.T_base_platform, truth).norm());
  }
  std::printf("ok cycles %d, flagged %d, worst pose error %.2e\n", ok, flagged, worst);
  return (ok == 1999 && flagged == 1 && worst < 1e-9) ? 0 : 1;
}
