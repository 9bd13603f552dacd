#include "hexapod/trajectory_validation.hpp"

#include <cmath>
#include <string>
#include <type_traits>

#include "hexapod/errors.hpp"

namespace hexapod {

namespace {

template <class Model>
MoveValidation check(const Model& model, const std::vector<Pose>& poses, const std::vector<double>& times,
                     const TrajectoryLimits& limits) {
  if (poses.size() != times.size())
    throw InvalidOptions("trajectory: " + std::to_string(poses.size()) + " poses but " + std::to_string(times.size()) + " times");
  if (poses.empty()) throw InvalidOptions("trajectory: no poses");
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k])) throw InvalidOptions("trajectory: times[" + std::to_string(k) + "] is not finite");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw InvalidOptions("trajectory: times must increase strictly (times[" + std::to_string(k) + "] = " +
                           std::to_string(times[k]) + " after " + std::to_string(times[k - 1]) + ")");
  }
  if (!(limits.max_leg_speed > 0.0)) throw InvalidOptions("max_leg_speed must be > 0 (got " + std::to_string(limits.max_leg_speed) + ")");
  if (!(limits.max_leg_acceleration > 0.0))
    throw InvalidOptions("max_leg_acceleration must be > 0 (got " + std::to_string(limits.max_leg_acceleration) + ")");
  MoveValidation out;
  out.status = Status::Ok;
  const size_t n = poses.size();
  auto positions = [&](size_t k) {
    LegVector q;
    model.inverse_kinematics(poses[k], q);
    if constexpr (std::is_same_v<Model, GuidewayHexapod>) q = q.cwiseProduct(model.guide_lengths());
    return q;
  };
  LegVector previous_rate = LegVector::Zero();
  for (size_t k = 0; k < n; ++k) {
    const size_t next = std::min(k + 1, n - 1);
    const MoveValidation segment = validate_move(model, poses[k], poses[next], limits.move);
    out.evaluations += segment.evaluations;
    const double dt = times[next] - times[k];
    if (!segment.feasible) {
      out.status = segment.status;
      out.reason = segment.reason;
      out.leg = segment.leg;
      out.other_leg = segment.other_leg;
      out.margin = segment.margin;
      out.first_violation = segment.status == Status::Ok ? times[k] + segment.first_violation * dt : std::nan("");
      out.clean_until = times[k] + segment.clean_until * dt;
      return out;
    }
    if (next == k) break;
    // Kinematic limits on the divided differences (positions are finite: the segment is feasible).
    const LegVector rate = (positions(next) - positions(k)) / dt;
    int leg = 0;
    const double speed = rate.cwiseAbs().maxCoeff(&leg);
    if (speed > limits.max_leg_speed) {
      out.reason = MoveLimit::LegSpeed;
      out.leg = leg;
      out.margin = limits.max_leg_speed - speed;
      out.first_violation = out.clean_until = times[k];
      return out;
    }
    if (k > 0) {
      const LegVector acceleration = (rate - previous_rate) / (0.5 * (times[next] - times[k - 1]));
      const double peak = acceleration.cwiseAbs().maxCoeff(&leg);
      if (peak > limits.max_leg_acceleration) {
        out.reason = MoveLimit::LegAcceleration;
        out.leg = leg;
        out.margin = limits.max_leg_acceleration - peak;
        out.first_violation = out.clean_until = times[k];
        return out;
      }
    }
    previous_rate = rate;
  }
  out.feasible = true;
  out.clean_until = times.back();
  return out;
}

}  // namespace

MoveValidation validate_trajectory(const StewartPlatform& model, const std::vector<Pose>& poses,
                                   const std::vector<double>& times, const TrajectoryLimits& limits) {
  return check(model, poses, times, limits);
}
MoveValidation validate_trajectory(const GuidewayHexapod& model, const std::vector<Pose>& poses,
                                   const std::vector<double>& times, const TrajectoryLimits& limits) {
  return check(model, poses, times, limits);
}

}  // namespace hexapod
