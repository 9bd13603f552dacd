#pragma once
// Leg velocities and forces: the Jacobian's two dualities.
//
// Twists and wrenches follow the Jacobians' convention: base axes, referred to the platform-frame
// origin (velocity of that point; moment about it). Frames::platform_twist() / platform_wrench()
// convert from a pivot point and user or tool axes. "Leg" rates are strut length rates for the
// Stewart type and slider travel rates (length units, u = s * guide_length) for the guideway type.
//   leg rates   qdot = J x              twist = J^-1 qdot
//   wrench      w = J^T f               f = J^-T w
// w is the wrench the legs together exert on the platform; f_i > 0 pushes the platform away from
// the base along strut i (Stewart) or drives slider i towards its guideway's end (guideway, the
// force along the guideway by virtual work). To hold a load whose wrench is w_load, the legs exert
// w = -w_load (e.g. a weight m g at the origin: w = (0, 0, m g, 0, 0, 0)).

#include <vector>

#include "hexapod/guideway.hpp"
#include "hexapod/status.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod {

/// Inverse maps refuse (SingularJacobian, outputs untouched) when the Jacobian's reciprocal condition
/// estimate is below this; they answer with NearSingular below 1e-8.
inline constexpr double kSingularRcond = 1e-13;

// Real-time safe: no allocation, no exceptions (every function below the trajectory section).
Status leg_rates_from_twist(const StewartPlatform& model, const Pose& T, const Vector6d& twist, LegVector& leg_rates) noexcept;
Status leg_rates_from_twist(const GuidewayHexapod& model, const Pose& T, const Vector6d& twist, LegVector& leg_rates) noexcept;
Status twist_from_leg_rates(const StewartPlatform& model, const Pose& T, const LegVector& leg_rates, Vector6d& twist) noexcept;
Status twist_from_leg_rates(const GuidewayHexapod& model, const Pose& T, const LegVector& leg_rates, Vector6d& twist) noexcept;
Status leg_forces_from_wrench(const StewartPlatform& model, const Pose& T, const Vector6d& wrench, LegVector& leg_forces) noexcept;
Status leg_forces_from_wrench(const GuidewayHexapod& model, const Pose& T, const Vector6d& wrench, LegVector& leg_forces) noexcept;
Status wrench_from_leg_forces(const StewartPlatform& model, const Pose& T, const LegVector& leg_forces, Vector6d& wrench) noexcept;
Status wrench_from_leg_forces(const GuidewayHexapod& model, const Pose& T, const LegVector& leg_forces, Vector6d& wrench) noexcept;

// --- along a sampled trajectory (set-up path: takes vectors, throws InvalidOptions) ---

/// Peaks of |leg speed|, |leg acceleration| and |leg force| along poses sampled at strictly
/// increasing times. Speeds are the divided differences of the leg positions between consecutive
/// samples (the mean speed over each interval, reported at the interval's midpoint time);
/// accelerations the second divided differences at the interior samples; forces J^-T w at every
/// sample for the constant wrench w (e.g. a payload's weight). A leg of -1 means "not available"
/// (fewer than 2 or 3 samples, or a singular/unreachable pose: status then tells).
struct TrajectoryPeaks {
  double peak_speed = 0.0, speed_time = 0.0;
  int speed_leg = -1;
  double peak_acceleration = 0.0, acceleration_time = 0.0;
  int acceleration_leg = -1;
  double peak_force = 0.0, force_time = 0.0;
  int force_leg = -1;
  /// Ok; Unreachable / SingularJacobian with `bad_sample` the first sample where IK or J failed.
  Status status = Status::Ok;
  int bad_sample = -1;
};
TrajectoryPeaks trajectory_peaks(const StewartPlatform& model, const std::vector<Pose>& poses,
                                 const std::vector<double>& times, const Vector6d& wrench = Vector6d::Zero());
TrajectoryPeaks trajectory_peaks(const GuidewayHexapod& model, const std::vector<Pose>& poses,
                                 const std::vector<double>& times, const Vector6d& wrench = Vector6d::Zero());

}  // namespace hexapod
