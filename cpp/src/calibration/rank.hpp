#pragma once
// Internal: the identifiability of a calibration problem from the SVD of its Jacobian, and the
// unidentifiable parameter combinations in readable form. Set-up path.

#include <Eigen/Core>
#include <string>
#include <vector>

namespace hexapod::detail {

struct RankReport {
  Eigen::VectorXd singular_values;  ///< descending; min(m, n) of them
  Eigen::MatrixXd V;                ///< n x n right singular vectors
  Eigen::MatrixXd null_space;       ///< n x k basis (reduced to one leading parameter per column)
  std::vector<std::string> combinations;  ///< one line per null_space column
  int rank = 0;
};

/// The singular values of J, descending. The calibration code's one SVD class, JacobiSVD (accurate;
/// J is tall and thin, so its QR preconditioner does most of the work): Eigen's BDCSVD took g++ and
/// clang about a minute per translation unit to compile, in each of the three CI builds.
Eigen::VectorXd singular_values_of(const Eigen::MatrixXd& J);

/// Singular values below tolerance * the largest (or a zero Jacobian) count as rank defects.
RankReport rank_report(const Eigen::MatrixXd& J, double tolerance, const std::vector<std::string>& names);

/// The user-facing explanation of a rank-deficient design.
std::string rank_message(const RankReport& report, int num_parameters, int num_poses);

/// "+0.707 base_anchors[0].z +0.707 platform_anchors[0].z": the largest entries of v.
std::string combination_text(const Eigen::VectorXd& v, const std::vector<std::string>& names);

}  // namespace hexapod::detail
