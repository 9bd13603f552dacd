#include "hexapod/tracking/simulation.hpp"

#include <algorithm>
#include <string>

#include "hexapod/errors.hpp"

namespace hexapod {

TrackingRun simulate_tracking(const StewartPlatform& platform, const std::vector<Pose>& truth, double period,
                              const TrackerOptions& options, double wrong_branch_error) {
  if (truth.size() < 2) throw InvalidGeometry("truth must hold at least two poses (got " + std::to_string(truth.size()) + ")");
  std::vector<LegVector> lengths(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k)
    if (platform.inverse_kinematics(truth[k], lengths[k]) != Status::Ok)
      throw InvalidGeometry("truth[" + std::to_string(k) + "] is out of stroke or not finite");
  StewartTracker tracker(platform, truth[0], options);
  TrackingRun run;
  const std::size_t n = truth.size() - 1;
  for (auto* v : {&run.sigma_min, &run.disagreement, &run.allowed_disagreement, &run.time}) v->reserve(n);
  run.estimate.reserve(n);
  run.error.reserve(n);
  run.status.reserve(n);
  run.iterations.reserve(n);
  TrackResult r;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    tracker.update(lengths[k], r);
    const Vector6d e = coordinate_error_deg(r.T_base_platform, truth[k]);
    const double worst = e.cwiseAbs().maxCoeff();
    run.time.push_back(static_cast<double>(k) * period);
    run.estimate.push_back(r.T_base_platform);
    run.error.push_back(e);
    run.status.push_back(r.status);
    run.iterations.push_back(r.iterations);
    run.sigma_min.push_back(r.sigma_min);
    run.disagreement.push_back(r.disagreement);
    run.allowed_disagreement.push_back(r.allowed_disagreement);
    run.max_error = std::max(run.max_error, worst);
    run.max_iterations = std::max(run.max_iterations, r.iterations);
    run.wrong += worst > wrong_branch_error;
    run.silent_wrong += worst > wrong_branch_error && r.status == TrackStatus::Ok;
    run.flagged += r.status != TrackStatus::Ok;
  }
  return run;
}

}  // namespace hexapod
