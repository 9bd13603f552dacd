#pragma once
// Validation of a sampled trajectory (poses with times): every segment between consecutive samples is
// a straight move (validate_move(), certified), plus leg speed and acceleration limits on the
// divided differences of the leg positions (strut lengths, or slider travels u = s * guide_length).

#include <limits>
#include <vector>

#include "hexapod/move_validation.hpp"

namespace hexapod {

struct TrajectoryLimits {
  MoveOptions move{};  ///< constraints checked along every segment
  /// |q_i(t_k+1) - q_i(t_k)| / (t_k+1 - t_k) must not exceed this (infinite: no limit).
  double max_leg_speed = std::numeric_limits<double>::infinity();
  /// |second divided difference| at each interior sample must not exceed this.
  double max_leg_acceleration = std::numeric_limits<double>::infinity();
};

/// first_violation is a time: the violating pose's time along its segment for constraints; the
/// segment's start for LegSpeed; the sample's time for LegAcceleration. clean_until likewise.
/// Set-up path: throws InvalidOptions for mismatched sizes, non-increasing times, bad limits.
MoveValidation validate_trajectory(const StewartPlatform& model, const std::vector<Pose>& poses,
                                   const std::vector<double>& times, const TrajectoryLimits& limits = {});
MoveValidation validate_trajectory(const GuidewayHexapod& model, const std::vector<Pose>& poses,
                                   const std::vector<double>& times, const TrajectoryLimits& limits = {});

}  // namespace hexapod
