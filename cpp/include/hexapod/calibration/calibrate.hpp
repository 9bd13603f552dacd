#pragma once
// Kinematic calibration: the joint positions and sensor offsets of a real machine identified from
// measured poses and the leg readings at them (docs/calibration.md).
//
// Levenberg-Marquardt on the inverse-kinematics residuals q_model(T_k) - q_measured_k (the standard
// method), or optionally on forward-kinematics pose residuals weighted by the pose-measurement noise.
// Analytic Jacobians, parameters scaled by the geometry's size, an optional robust loss, and a
// rank test that reports the unidentifiable parameter combinations instead of solving.
// Set-up path: allocates, throws InvalidGeometry / InvalidOptions; not real-time.

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

#include "hexapod/guideway.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod {

/// What is minimised.
enum class CalibrationResidual : int {
  Lengths = 0,  ///< IK residuals: predicted minus measured readings (reading units)
  Poses = 1,    ///< FK residuals: pose from the measured readings minus the measured pose, each
                ///< component divided by its measurement noise (position_noise, rotation_noise)
};

/// Loss on each pose's residual (iteratively reweighted least squares).
enum class CalibrationLoss : int { Linear = 0, Huber = 1, Cauchy = 2 };

enum class CalibrationStatus : int {
  Ok = 0,
  MaxIterations = 1,    ///< the iteration limit was reached; the model is the last accepted step
  RankDeficient = -1,   ///< not solved: some parameter combinations are unidentifiable (see message)
  FkFailed = -2,        ///< Poses residual: forward kinematics failed at some pose (see message)
};
const char* to_string(CalibrationStatus status) noexcept;

struct CalibrationOptions {
  /// Parameters to identify: full names ("base_anchors[0].x"), a leg's point ("platform_anchors[3]"),
  /// groups ("base_anchors", "platform_anchors", "length_offsets"; guideway: "guide_start",
  /// "guide_end", "strut_length") or "all"; a leading '-' removes ("all", "-length_offsets").
  /// Empty: all 42 for the Stewart platform; for the guideway hexapod everything but the offsets.
  /// Only removals ({"-length_offsets"}): the default set minus those.
  std::vector<std::string> free_parameters;
  CalibrationResidual residual = CalibrationResidual::Lengths;
  /// Poses residual: standard deviation of a measured position coordinate (length unit) and of a
  /// measured rotation (radians, per axis). Both must be > 0 then.
  double position_noise = std::numeric_limits<double>::quiet_NaN();
  double rotation_noise = std::numeric_limits<double>::quiet_NaN();
  CalibrationLoss loss = CalibrationLoss::Linear;
  /// Robust loss: a pose whose RMS residual exceeds loss_scale is down-weighted. NaN: 2.5 times the
  /// noise estimated robustly (median pose RMS / 0.944) from the current residuals, each round.
  double loss_scale = std::numeric_limits<double>::quiet_NaN();
  int max_iterations = 100;      ///< Levenberg-Marquardt iterations (per reweighting round)
  double tolerance = 1e-12;      ///< stop when a step changes the cost by less than this fraction
  /// A singular value of the identification Jacobian below rank_tolerance times the largest one
  /// marks an unidentifiable combination (the problem is then reported, not solved).
  double rank_tolerance = 1e-6;
  int num_worst = 5;             ///< how many of the worst poses to name
};

/// Everything a user needs to judge a calibration. Vectors over parameters follow parameter_names.
template <class Model>
struct CalibrationResult {
  Model model;  ///< the calibrated model (the nominal one when the problem was not solved)
  CalibrationStatus status = CalibrationStatus::Ok;
  std::string message;                       ///< empty when Ok
  std::vector<std::string> parameter_names;  ///< the free parameters
  Eigen::VectorXd nominal_parameters;        ///< their nominal values
  Eigen::VectorXd parameters;                ///< their identified values
  Eigen::VectorXd std;                       ///< standard deviations from the residual covariance
  Eigen::MatrixXd covariance;                ///< sigma^2 (J^T W J)^-1 of the free parameters
  /// Singular values (descending) of the identification Jacobian d(residuals)/d(free parameters),
  /// at the nominal model when RankDeficient, otherwise at the solution.
  Eigen::VectorXd singular_values;
  /// One line per unidentifiable combination: "+0.707 base_anchors[0].z +0.707 platform_anchors[0].z".
  std::vector<std::string> unidentifiable;
  Eigen::MatrixXd null_space;                ///< its basis, one column per combination
  double rms_before = 0, rms_after = 0;      ///< RMS of the residual entries (residual units)
  double max_before = 0, max_after = 0;      ///< largest |residual entry|
  double noise_estimate = 0;                 ///< sqrt(weighted SSR / (m - n)) at the solution
  Eigen::MatrixXd residuals_before, residuals_after;  ///< N x 6
  Eigen::VectorXd weights;                   ///< N robust weights (1 for the linear loss)
  std::vector<int> worst_poses;              ///< poses with the largest residual after, largest first
  int iterations = 0;
  explicit CalibrationResult(const Model& nominal) : model(nominal) {}
};

/// Every parameter name of the model type (42 for the Stewart platform, 61 for the guideway hexapod).
std::vector<std::string> calibration_parameter_names(const StewartPlatform& model);
std::vector<std::string> calibration_parameter_names(const GuidewayHexapod& model);

/// Identifies the free parameters from N measured poses (T_base_tool, the measurement defining the
/// base and tool frames) and the N leg readings (strut lengths / slider readings) taken there.
/// Throws InvalidGeometry for bad measurements (sizes differ, non-finite, not rigid) and
/// InvalidOptions for bad options, each naming the item.
CalibrationResult<StewartPlatform> calibrate(const StewartPlatform& nominal, const std::vector<Pose>& measured_poses,
                                             const std::vector<LegVector>& measured_lengths,
                                             const CalibrationOptions& options = {});
CalibrationResult<GuidewayHexapod> calibrate(const GuidewayHexapod& nominal, const std::vector<Pose>& measured_poses,
                                             const std::vector<LegVector>& measured_lengths,
                                             const CalibrationOptions& options = {});

}  // namespace hexapod
