#pragma once
// Set-up path: the paper's dynamic simulation. True pose -> IK lengths -> tracker -> error per
// coordinate, one cycle per sample (T = 1 ms for the paper's runs).

#include <vector>

#include "hexapod/tracking/tracker.hpp"
#include "hexapod/tracking/trajectory.hpp"

namespace hexapod {

/// One row per cycle k = 1 .. n-1 (the tracker starts at the known pose truth[0]).
struct TrackingRun {
  std::vector<double> time;            ///< k * period
  std::vector<Pose> estimate;          ///< the tracker's answer
  std::vector<Vector6d> error;         ///< coordinate_error_deg(estimate, truth): x y z [len], alpha beta gamma [deg]
  std::vector<TrackStatus> status;
  std::vector<int> iterations;
  std::vector<double> sigma_min;
  std::vector<double> disagreement;
  std::vector<double> allowed_disagreement;
  /// Cycles with error > wrong_branch_error (any coordinate) and status Ok: silent wrong branch.
  int silent_wrong = 0;
  /// Cycles with error > wrong_branch_error, any status.
  int wrong = 0;
  /// Cycles whose status is not Ok.
  int flagged = 0;
  double max_error = 0.0;
  int max_iterations = 0;
};

inline constexpr double kWrongBranchError = 1e-6;

/// Runs a StewartTracker along `truth` (sampled at `period`). Throws InvalidGeometry for fewer
/// than two poses or a pose whose lengths are out of stroke (the run would not test tracking).
TrackingRun simulate_tracking(const StewartPlatform& platform, const std::vector<Pose>& truth, double period,
                              const TrackerOptions& options = {}, double wrong_branch_error = kWrongBranchError);

/// The same for the guideway hexapod: true pose -> slider parameters s (its IK, on its branch) ->
/// GuidewayTracker. Throws InvalidGeometry for fewer than two poses or a pose with a slider off
/// its guideway.
TrackingRun simulate_tracking(const GuidewayHexapod& hexapod, const std::vector<Pose>& truth, double period,
                              const TrackerOptions& options = {}, double wrong_branch_error = kWrongBranchError);

}  // namespace hexapod
