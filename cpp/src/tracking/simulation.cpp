#include "hexapod/tracking/simulation.hpp"

#include <algorithm>
#include <string>

#include "hexapod/errors.hpp"

namespace hexapod {

namespace {

/// The loop for either hexapod type: `Model::inverse_kinematics` gives the measured joint values
/// (strut lengths or slider parameters) that `Tracker::update` turns back into a pose.
template <class Tracker, class Model>
TrackingRun simulate(const Model& model, const std::vector<Pose>& truth, double period, const TrackerOptions& options,
                     double wrong_branch_error, const char* range) {
  if (truth.size() < 2) throw InvalidGeometry("truth must hold at least two poses (got " + std::to_string(truth.size()) + ")");
  std::vector<LegVector> lengths(truth.size());
  for (std::size_t k = 0; k < truth.size(); ++k)
    if (model.inverse_kinematics(truth[k], lengths[k]) != Status::Ok)
      throw InvalidGeometry("truth[" + std::to_string(k) + "] is " + range + " or not finite");
  Tracker tracker(model, truth[0], options);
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

}  // namespace

TrackingRun simulate_tracking(const StewartPlatform& platform, const std::vector<Pose>& truth, double period,
                              const TrackerOptions& options, double wrong_branch_error) {
  return simulate<StewartTracker>(platform, truth, period, options, wrong_branch_error, "out of stroke");
}

TrackingRun simulate_tracking(const GuidewayHexapod& hexapod, const std::vector<Pose>& truth, double period,
                              const TrackerOptions& options, double wrong_branch_error) {
  return simulate<GuidewayTracker>(hexapod, truth, period, options, wrong_branch_error,
                                   "off a guideway (a slider parameter outside [0, 1])");
}

}  // namespace hexapod
