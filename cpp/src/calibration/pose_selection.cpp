#include "hexapod/calibration/pose_selection.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "calibration/parametrisation.hpp"
#include "calibration/rank.hpp"
#include "hexapod/errors.hpp"

namespace hexapod {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

double default_radius(const StewartPlatform& m) { return 0.3 * (m.max_length() - m.min_length()); }
double default_radius(const GuidewayHexapod& m) { return 0.3 * m.guide_lengths().mean(); }

template <class Model>
std::vector<Pose> candidates_impl(const Model& model, const CandidateOptions& o) {
  if (o.count < 1) throw InvalidOptions("CandidateOptions.count must be >= 1 (got " + std::to_string(o.count) + ")");
  if (!(o.max_angle >= 0.0) || !(o.max_angle <= M_PI / 2))
    throw InvalidOptions("CandidateOptions.max_angle must lie in [0, pi/2] (got " + std::to_string(o.max_angle) + ")");
  const double radius = std::isnan(o.radius) ? default_radius(model) : o.radius;
  if (!(radius >= 0.0) || !std::isfinite(radius))
    throw InvalidOptions("CandidateOptions.radius must be finite and >= 0 (got " + std::to_string(radius) + ")");
  const Pose home = model.home_pose();
  std::mt19937_64 random(o.seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<Pose> poses;
  const long tries = 200L * o.count;
  for (long t = 0; t < tries && static_cast<int>(poses.size()) < o.count; ++t) {
    Vector6d x;
    for (int i = 0; i < 6; ++i) x[i] = unit(random) * (i < 3 ? radius : o.max_angle);
    Pose T = pose_from_xyz_rpy(x);
    T.translation += home.translation;
    if (model.check_constraints(T) == Constraint::None) poses.push_back(T);
  }
  if (poses.empty())
    throw InvalidOptions("calibration_candidates: no feasible pose found in " + std::to_string(tries) +
                         " tries around the home pose; reduce radius or max_angle");
  return poses;
}


/// The 6 x n block of each pose (free parameters only).
template <class Model>
std::vector<MatrixXd> pose_blocks(const Model& model, const std::vector<Pose>& poses,
                                  const std::vector<std::string>& free_parameters) {
  using P = typename detail::ParametrisationOf<Model>::Type;
  const std::vector<int> free =
      detail::free_parameters_of<P>(free_parameters);
  std::vector<MatrixXd> blocks;
  detail::ReadingJacobian J;
  LegVector q;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!poses[k].is_finite() || rotation_defect(poses[k].rotation) > 1e-6)
      throw InvalidGeometry("poses[" + std::to_string(k) + "] is not a rigid pose");
    if (!P::readings(model, poses[k], q, J))
      throw InvalidGeometry("poses[" + std::to_string(k) + "] gives no leg readings on this model");
    MatrixXd block(6, static_cast<int>(free.size()));
    for (std::size_t j = 0; j < free.size(); ++j) block.col(static_cast<int>(j)) = J.col(free[j]);
    blocks.push_back(block);
  }
  return blocks;
}

CalibrationDesign design_of(const std::vector<MatrixXd>& blocks, const std::vector<int>& indices, double tolerance) {
  const int n = static_cast<int>(blocks.front().cols());
  MatrixXd J(6 * static_cast<int>(indices.size()), n);
  for (std::size_t k = 0; k < indices.size(); ++k) J.middleRows<6>(6 * static_cast<int>(k)) = blocks[indices[k]];
  CalibrationDesign d;
  d.indices = indices;
  d.singular_values = detail::singular_values_of(J);
  const double largest = d.singular_values[0];
  d.sigma_min = d.singular_values.size() == n ? d.singular_values[n - 1] : 0.0;
  d.identifiable = d.sigma_min > tolerance * largest;
  d.condition_number = d.sigma_min > 0.0 ? largest / d.sigma_min : HUGE_VAL;
  d.log_det = 0.0;
  for (int i = 0; i < n; ++i) d.log_det += i < d.singular_values.size() ? 2.0 * std::log(d.singular_values[i]) : -HUGE_VAL;
  d.observability_index = std::exp(d.log_det / (2.0 * n));
  return d;
}

/// log det(I + B A^-1 B^T) from the Cholesky factor of A.
double gain(const Eigen::LLT<MatrixXd>& A, const MatrixXd& B) {
  const MatrixXd X = A.matrixL().solve(B.transpose());
  Matrix6d M = Matrix6d::Identity() + X.transpose() * X;
  return 2.0 * Eigen::LLT<Matrix6d>(M).matrixL().toDenseMatrix().diagonal().array().log().sum();
}

template <class Model>
CalibrationDesign select_impl(const Model& model, const std::vector<Pose>& candidates, int k,
                              const std::vector<std::string>& free_parameters) {
  if (candidates.empty()) throw InvalidOptions("select_calibration_poses: candidates is empty");
  if (k < 1 || k > static_cast<int>(candidates.size()))
    throw InvalidOptions("select_calibration_poses: k must lie in [1, " + std::to_string(candidates.size()) +
                         "] (got " + std::to_string(k) + ")");
  const std::vector<MatrixXd> blocks = pose_blocks(model, candidates, free_parameters);
  const int n = static_cast<int>(blocks.front().cols());
  double trace = 0.0;
  for (const MatrixXd& B : blocks) trace += B.squaredNorm();
  // A small ridge keeps the first picks (fewer equations than parameters) comparable.
  const double ridge = 1e-9 * trace / (static_cast<double>(blocks.size()) * n) + 1e-300;
  MatrixXd A = ridge * MatrixXd::Identity(n, n);
  std::vector<int> chosen;
  std::vector<bool> used(candidates.size(), false);
  for (int pick = 0; pick < k; ++pick) {
    const Eigen::LLT<MatrixXd> llt(A);
    int best = -1;
    double best_gain = -HUGE_VAL;
    for (std::size_t c = 0; c < blocks.size(); ++c) {
      if (used[c]) continue;
      const double g = gain(llt, blocks[c]);
      if (g > best_gain) best_gain = g, best = static_cast<int>(c);
    }
    used[best] = true;
    chosen.push_back(best);
    A += blocks[best].transpose() * blocks[best];
  }
  // Exchanges: swap a chosen pose for an unused one while that raises det(A).
  for (int pass = 0; pass < 5; ++pass) {
    bool improved = false;
    for (std::size_t p = 0; p < chosen.size(); ++p) {
      const MatrixXd& out = blocks[chosen[p]];
      const MatrixXd without = A - out.transpose() * out;
      const Eigen::LLT<MatrixXd> llt(without);
      if (llt.info() != Eigen::Success) continue;
      const double current = gain(llt, out);
      int best = -1;
      double best_gain = current + 1e-9 * std::max(1.0, std::abs(current));
      for (std::size_t c = 0; c < blocks.size(); ++c) {
        if (used[c]) continue;
        const double g = gain(llt, blocks[c]);
        if (g > best_gain) best_gain = g, best = static_cast<int>(c);
      }
      if (best < 0) continue;
      used[chosen[p]] = false;
      used[best] = true;
      chosen[p] = best;
      A = without + blocks[best].transpose() * blocks[best];
      improved = true;
    }
    if (!improved) break;
  }
  return design_of(blocks, chosen, 1e-6);
}

template <class Model>
CalibrationDesign design_impl(const Model& model, const std::vector<Pose>& poses,
                              const std::vector<std::string>& free_parameters, double tolerance) {
  if (poses.empty()) throw InvalidOptions("calibration_design: poses is empty");
  if (!(tolerance > 0.0 && tolerance < 1.0))
    throw InvalidOptions("calibration_design: rank_tolerance must lie in (0, 1) (got " + std::to_string(tolerance) + ")");
  std::vector<int> all(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) all[k] = static_cast<int>(k);
  return design_of(pose_blocks(model, poses, free_parameters), all, tolerance);
}

}  // namespace

std::vector<Pose> calibration_candidates(const StewartPlatform& model, const CandidateOptions& options) {
  return candidates_impl(model, options);
}
std::vector<Pose> calibration_candidates(const GuidewayHexapod& model, const CandidateOptions& options) {
  return candidates_impl(model, options);
}
CalibrationDesign calibration_design(const StewartPlatform& model, const std::vector<Pose>& poses,
                                     const std::vector<std::string>& free_parameters, double rank_tolerance) {
  return design_impl(model, poses, free_parameters, rank_tolerance);
}
CalibrationDesign calibration_design(const GuidewayHexapod& model, const std::vector<Pose>& poses,
                                     const std::vector<std::string>& free_parameters, double rank_tolerance) {
  return design_impl(model, poses, free_parameters, rank_tolerance);
}
CalibrationDesign select_calibration_poses(const StewartPlatform& model, const std::vector<Pose>& candidates, int k,
                                           const std::vector<std::string>& free_parameters) {
  return select_impl(model, candidates, k, free_parameters);
}
CalibrationDesign select_calibration_poses(const GuidewayHexapod& model, const std::vector<Pose>& candidates, int k,
                                           const std::vector<std::string>& free_parameters) {
  return select_impl(model, candidates, k, free_parameters);
}

}  // namespace hexapod
