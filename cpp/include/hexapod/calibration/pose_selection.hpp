#pragma once
// Where to measure before measuring: candidate poses in the working area and a D-optimal choice of
// K of them that maximises the identifiability of the calibration parameters (docs/calibration.md).
// Set-up path: allocates, throws InvalidOptions / InvalidGeometry; not real-time.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "hexapod/guideway.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod {

/// Random feasible poses around the home pose (check_constraints() == None).
struct CandidateOptions {
  int count = 500;
  /// Largest roll, pitch and yaw (radians), each drawn uniformly in [-max_angle, max_angle].
  double max_angle = 0.2617993877991494;  // 15 deg
  /// Half-width of the box of positions around the home pose. NaN: 0.3 of the stroke
  /// (max_length - min_length) for the Stewart platform, 0.3 of the mean guideway length otherwise.
  double radius = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t seed = 1;
};

std::vector<Pose> calibration_candidates(const StewartPlatform& model, const CandidateOptions& options = {});
std::vector<Pose> calibration_candidates(const GuidewayHexapod& model, const CandidateOptions& options = {});

/// How well a set of poses identifies the free parameters (IK-residual Jacobian at the model).
struct CalibrationDesign {
  std::vector<int> indices;          ///< the chosen poses (indices into the candidates), in choice order
  Eigen::VectorXd singular_values;   ///< of the stacked identification Jacobian, descending
  double log_det = 0.0;              ///< log det(J^T J): the D-optimality criterion (-inf if singular)
  double observability_index = 0.0;  ///< (prod sigma_i)^(1/n): the geometric mean singular value
  double sigma_min = 0.0;
  double condition_number = 0.0;     ///< sigma_max / sigma_min (inf if singular)
  bool identifiable = false;         ///< sigma_min > rank_tolerance * sigma_max
};

/// The design of the given poses (all of them, indices 0..N-1). free_parameters as in
/// CalibrationOptions (empty = the default set).
CalibrationDesign calibration_design(const StewartPlatform& model, const std::vector<Pose>& poses,
                                     const std::vector<std::string>& free_parameters = {}, double rank_tolerance = 1e-6);
CalibrationDesign calibration_design(const GuidewayHexapod& model, const std::vector<Pose>& poses,
                                     const std::vector<std::string>& free_parameters = {}, double rank_tolerance = 1e-6);

/// K of the candidates chosen greedily for the largest det(J^T J), then improved by exchanges
/// (Fedorov) until no swap raises it. Throws InvalidOptions when k is not in [1, candidates].
CalibrationDesign select_calibration_poses(const StewartPlatform& model, const std::vector<Pose>& candidates, int k,
                                           const std::vector<std::string>& free_parameters = {});
CalibrationDesign select_calibration_poses(const GuidewayHexapod& model, const std::vector<Pose>& candidates, int k,
                                           const std::vector<std::string>& free_parameters = {});

}  // namespace hexapod
