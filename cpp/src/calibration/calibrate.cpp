#include "hexapod/calibration/calibrate.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "calibration/problem.hpp"
#include "calibration/rank.hpp"
#include "number_text.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/fk/guideway_fk.hpp"

namespace hexapod {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using detail::ParametrisationOf;
using detail::Problem;

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

void validate(const std::vector<Pose>& poses, const std::vector<LegVector>& readings, const CalibrationOptions& o) {
  if (poses.size() != readings.size())
    throw InvalidGeometry("measured_poses and measured_lengths differ in number (" + std::to_string(poses.size()) +
                          " poses, " + std::to_string(readings.size()) + " length sets)");
  if (poses.empty()) throw InvalidGeometry("measured_poses is empty");
  for (std::size_t k = 0; k < poses.size(); ++k) {
    if (!poses[k].is_finite() || rotation_defect(poses[k].rotation) > 1e-6)
      throw InvalidGeometry("measured_poses[" + std::to_string(k) + "] is not a rigid pose (non-finite, or its rotation "
                            "is not orthonormal with det +1 within 1e-6)");
    if (!readings[k].allFinite()) throw InvalidGeometry("measured_lengths[" + std::to_string(k) + "] is not finite");
  }
  auto bad = [](const char* name, double value, const char* rule) {
    throw InvalidOptions(std::string("CalibrationOptions.") + name + " " + rule + " (got " + number(value) + ")");
  };
  if (o.residual != CalibrationResidual::Lengths && o.residual != CalibrationResidual::Poses)
    bad("residual", static_cast<int>(o.residual), "must be Lengths or Poses");
  if (o.residual == CalibrationResidual::Poses) {
    if (!(o.position_noise > 0.0) || !std::isfinite(o.position_noise))
      bad("position_noise", o.position_noise, "must be finite and > 0 with the Poses residual");
    if (!(o.rotation_noise > 0.0) || !std::isfinite(o.rotation_noise))
      bad("rotation_noise", o.rotation_noise, "must be finite and > 0 with the Poses residual");
  }
  if (o.loss != CalibrationLoss::Linear && o.loss != CalibrationLoss::Huber && o.loss != CalibrationLoss::Cauchy)
    bad("loss", static_cast<int>(o.loss), "must be Linear, Huber or Cauchy");
  if (!std::isnan(o.loss_scale) && !(o.loss_scale > 0.0 && std::isfinite(o.loss_scale)))
    bad("loss_scale", o.loss_scale, "must be finite and > 0 (or NaN for the automatic scale)");
  if (o.max_iterations < 1) bad("max_iterations", o.max_iterations, "must be >= 1");
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance)) bad("tolerance", o.tolerance, "must be finite and >= 0");
  if (!(o.rank_tolerance > 0.0 && o.rank_tolerance < 1.0)) bad("rank_tolerance", o.rank_tolerance, "must lie in (0, 1)");
  if (o.num_worst < 0) bad("num_worst", o.num_worst, "must be >= 0");
}

double weighted_cost(const VectorXd& r, const VectorXd& w) {
  double cost = 0.0;
  for (int k = 0; k < w.size(); ++k) cost += w[k] * r.segment<6>(6 * k).squaredNorm();
  return cost;
}

VectorXd row_weights(const VectorXd& w) {
  VectorXd rows(6 * w.size());
  for (int k = 0; k < w.size(); ++k) rows.segment<6>(6 * k).setConstant(std::sqrt(w[k]));
  return rows;
}

/// Levenberg-Marquardt with Marquardt's diagonal scaling. Returns iterations; message on failure.
template <class P>
int levenberg_marquardt(const Problem<P>& problem, const VectorXd& w, VectorXd& z, bool& hit_limit, std::string& message) {
  VectorXd r, r_trial;
  MatrixXd J, J_trial;
  message = problem.evaluate(z, r, &J);
  if (!message.empty()) return 0;
  const VectorXd sw = row_weights(w);
  double cost = weighted_cost(r, w), lambda = 1e-3;
  hit_limit = true;
  int it = 0;
  for (; it < problem.options.max_iterations; ++it) {
    const MatrixXd Jw = sw.asDiagonal() * J;
    const MatrixXd A = Jw.transpose() * Jw;
    const VectorXd g = Jw.transpose() * sw.cwiseProduct(r);
    const VectorXd D = A.diagonal().cwiseMax(1e-12 * A.diagonal().maxCoeff());
    bool accepted = false;
    while (lambda < 1e20) {
      MatrixXd damped = A;
      damped.diagonal() += lambda * D;
      const VectorXd step = -damped.ldlt().solve(g);
      if (!step.allFinite()) { lambda *= 10.0; continue; }
      const VectorXd z_trial = z + step;
      if (problem.evaluate(z_trial, r_trial, &J_trial).empty()) {
        const double trial = weighted_cost(r_trial, w);
        if (trial < cost) {
          const bool small = cost - trial <= problem.options.tolerance * cost || step.norm() <= 1e-14 * std::max(1.0, z.norm());
          z = z_trial, r = r_trial, J = J_trial, cost = trial;
          lambda = std::max(lambda / 10.0, 1e-12);
          accepted = true;
          if (small) { hit_limit = false; return it + 1; }
          break;
        }
      }
      lambda *= 10.0;
    }
    if (!accepted) { hit_limit = false; return it; }  // no step lowers the cost: a minimum to rounding
  }
  return it;
}

/// Robust weights of the poses from their residuals.
VectorXd loss_weights(const VectorXd& r, const CalibrationOptions& o) {
  const int n = static_cast<int>(r.size() / 6);
  VectorXd e(n), w(n);
  for (int k = 0; k < n; ++k) e[k] = r.segment<6>(6 * k).norm() / std::sqrt(6.0);
  double s = o.loss_scale;
  if (std::isnan(s)) {
    std::vector<double> sorted(e.data(), e.data() + n);
    std::nth_element(sorted.begin(), sorted.begin() + n / 2, sorted.end());
    s = 2.5 * sorted[n / 2] / 0.944;  // median RMS of 6 unit normals: 0.944
  }
  for (int k = 0; k < n; ++k) {
    const double u = s > 0.0 ? e[k] / s : 0.0;
    w[k] = o.loss == CalibrationLoss::Huber ? (u <= 1.0 ? 1.0 : 1.0 / u) : 1.0 / (1.0 + u * u);
  }
  return w;
}

MatrixXd as_rows(const VectorXd& r) {
  const int n = static_cast<int>(r.size() / 6);
  MatrixXd m(n, 6);
  for (int k = 0; k < n; ++k) m.row(k) = r.segment<6>(6 * k).transpose();
  return m;
}

template <class Model>
CalibrationResult<Model> calibrate_impl(const Model& nominal, const std::vector<Pose>& poses,
                                        const std::vector<LegVector>& readings, const CalibrationOptions& o) {
  using P = typename ParametrisationOf<Model>::Type;
  validate(poses, readings, o);
  const std::vector<std::string> names = P::names();
  Problem<P> problem{nominal, poses, readings, o, {}, P::values(nominal), P::scale(nominal)};
  problem.free = detail::free_parameters_of<P>(o.free_parameters);
  const int n = problem.cols(), m = problem.rows();

  CalibrationResult<Model> result(nominal);
  for (int j : problem.free) result.parameter_names.push_back(names[j]);
  result.nominal_parameters.resize(n);
  for (int j = 0; j < n; ++j) result.nominal_parameters[j] = problem.theta0[problem.free[j]];
  result.parameters = result.nominal_parameters;
  result.std = VectorXd::Constant(n, std::numeric_limits<double>::quiet_NaN());
  result.weights = VectorXd::Ones(static_cast<int>(poses.size()));

  VectorXd z = VectorXd::Zero(n), r;
  MatrixXd J;
  std::string failure = problem.evaluate(z, r, &J);
  if (!failure.empty()) {
    result.status = CalibrationStatus::FkFailed;
    result.message = "at the nominal model: " + failure;
    return result;
  }
  // Readings so far off that the residuals overflow (e.g. 1e300) would give an "Ok" with an
  // infinite RMS (found by fuzz_calibration): refuse them here, naming the first such pose.
  if (!std::isfinite(r.squaredNorm())) {
    for (int k = 0; k < static_cast<int>(poses.size()); ++k)
      if (!std::isfinite(r.segment<6>(6 * k).squaredNorm()))
        throw InvalidGeometry("measured_lengths[" + std::to_string(k) + "] is out of range for this model (its "
                              "residual overflows; largest |reading| " + number(readings[k].cwiseAbs().maxCoeff()) + ")");
    throw InvalidGeometry("measured_lengths: the residuals overflow (readings out of range for this model)");
  }
  result.residuals_before = as_rows(r);
  result.rms_before = std::sqrt(r.squaredNorm() / m);
  result.max_before = r.cwiseAbs().maxCoeff();
  auto finish_residuals = [&](const VectorXd& residuals) {
    result.residuals_after = as_rows(residuals);
    result.rms_after = std::sqrt(residuals.squaredNorm() / m);
    result.max_after = residuals.cwiseAbs().maxCoeff();
    std::vector<int> order(poses.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
      return result.residuals_after.row(a).squaredNorm() > result.residuals_after.row(b).squaredNorm();
    });
    order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(o.num_worst)));
    result.worst_poses = order;
  };

  // Identifiability first, at the nominal model: a rank-deficient design is reported, not solved.
  const detail::RankReport nominal_rank = detail::rank_report(J / problem.scale, o.rank_tolerance, result.parameter_names);
  result.singular_values = nominal_rank.singular_values;
  if (!nominal_rank.combinations.empty()) {
    result.status = CalibrationStatus::RankDeficient;
    result.unidentifiable = nominal_rank.combinations;
    result.null_space = nominal_rank.null_space;
    result.message = detail::rank_message(nominal_rank, n, static_cast<int>(poses.size()));
    finish_residuals(r);
    return result;
  }

  // Levenberg-Marquardt, inside reweighting rounds for a robust loss.
  VectorXd w = result.weights;
  bool hit_limit = false;
  const int rounds = o.loss == CalibrationLoss::Linear ? 1 : 50;
  for (int round = 0; round < rounds; ++round) {
    result.iterations += levenberg_marquardt(problem, w, z, hit_limit, failure);
    if (!failure.empty()) {
      result.status = CalibrationStatus::FkFailed;
      result.message = failure;
      return result;
    }
    if (o.loss == CalibrationLoss::Linear) break;
    problem.evaluate(z, r, nullptr);
    const VectorXd w_new = loss_weights(r, o);
    const bool settled = (w_new - w).cwiseAbs().maxCoeff() < 1e-6;
    w = w_new;
    if (settled) break;
  }
  problem.evaluate(z, r, &J);
  result.weights = w;
  result.model = P::build(nominal, problem.full(z));
  for (int j = 0; j < n; ++j) result.parameters[j] = problem.theta0[problem.free[j]] + problem.scale * z[j];
  finish_residuals(r);

  // Covariance sigma^2 (J^T W J)^-1 from the SVD of the weighted Jacobian (parameter units).
  const MatrixXd Jw = row_weights(w).asDiagonal() * (J / problem.scale);
  const detail::RankReport final_rank = detail::rank_report(Jw, o.rank_tolerance, result.parameter_names);
  result.singular_values = final_rank.singular_values;
  const double dof = m - n;
  result.noise_estimate = dof > 0 ? std::sqrt(weighted_cost(r, w) / dof) : std::numeric_limits<double>::quiet_NaN();
  if (!final_rank.combinations.empty()) {  // full rank at the nominal, deficient at the solution
    result.status = CalibrationStatus::RankDeficient;
    result.unidentifiable = final_rank.combinations;
    result.null_space = final_rank.null_space;
    result.message = detail::rank_message(final_rank, n, static_cast<int>(poses.size())) + " (at the solution)";
    result.model = nominal;
    result.parameters = result.nominal_parameters;
    return result;
  }
  const Eigen::VectorXd inv_sigma = final_rank.singular_values.cwiseInverse();
  const MatrixXd Vs = final_rank.V * inv_sigma.asDiagonal();
  result.covariance = result.noise_estimate * result.noise_estimate * (Vs * Vs.transpose());
  result.std = result.covariance.diagonal().cwiseSqrt();
  if (hit_limit) {
    result.status = CalibrationStatus::MaxIterations;
    result.message = "max_iterations (" + std::to_string(o.max_iterations) + ") reached before convergence";
  }
  return result;
}

}  // namespace

const char* to_string(CalibrationStatus status) noexcept {
  switch (status) {
    case CalibrationStatus::Ok: return "ok";
    case CalibrationStatus::MaxIterations: return "max_iterations";
    case CalibrationStatus::RankDeficient: return "rank_deficient";
    case CalibrationStatus::FkFailed: return "fk_failed";
  }
  return "unknown";
}

std::vector<std::string> calibration_parameter_names(const StewartPlatform&) {
  return detail::StewartParametrisation::names();
}
std::vector<std::string> calibration_parameter_names(const GuidewayHexapod&) {
  return detail::GuidewayParametrisation::names();
}

CalibrationResult<StewartPlatform> calibrate(const StewartPlatform& nominal, const std::vector<Pose>& poses,
                                             const std::vector<LegVector>& lengths, const CalibrationOptions& options) {
  return calibrate_impl(nominal, poses, lengths, options);
}
CalibrationResult<GuidewayHexapod> calibrate(const GuidewayHexapod& nominal, const std::vector<Pose>& poses,
                                             const std::vector<LegVector>& lengths, const CalibrationOptions& options) {
  return calibrate_impl(nominal, poses, lengths, options);
}

}  // namespace hexapod
