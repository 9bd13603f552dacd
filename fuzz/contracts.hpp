#pragma once
// Contract checks shared by the fuzz targets: what every answer of the real-time path must satisfy.
#include <algorithm>
#include <cmath>

#include "fuzz_input.hpp"
#include "hexapod/constraints.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/options.hpp"
#include "hexapod/metrics.hpp"
#include "hexapod/status.hpp"

namespace hexapod::fuzz {

inline bool is_defined(Status s) {
  switch (s) {
    case Status::Ok: case Status::MaxIterations: case Status::NearSingular: case Status::BranchJump:
    case Status::InvalidInput: case Status::Unreachable: case Status::SingularJacobian: case Status::Unsupported:
      return true;
  }
  return false;
}

/// A finite pose the real-time path may refuse as out of domain: entries beyond 1e100, or so far
/// from the mechanism (relative to its size) that double precision cannot resolve the struts.
inline bool is_huge(const Pose& T, double size = 1.0) {
  return T.translation.cwiseAbs().maxCoeff() > 1e12 * size || T.rotation.cwiseAbs().maxCoeff() > 1e100;
}

/// Whether call() throws InvalidOptions (the answer to options no answer can honour).
template <class Call>
bool throws_invalid_options(Call call) {
  try {
    call();
  } catch (const InvalidOptions&) {
    return true;
  }
  return false;
}

inline bool is_defined(Constraint c) { return static_cast<int>(c) >= 0 && static_cast<int>(c) <= 6; }

/// Metrics contract: NaN everywhere for non-finite J or a bad characteristic length; otherwise
/// descending non-negative singular values, sigma_min/max their ends, kappa = max/min (>= 1, or
/// infinity when sigma_min == 0), manipulability their product (non-negative; may overflow to inf).
inline void check_metrics(const Matrix6d& J, double characteristic_length, const KinematicMetrics& m) {
  const bool valid_input = J.allFinite() && characteristic_length > 0.0 && std::isfinite(characteristic_length);
  if (!valid_input) {
    HEXAPOD_FUZZ_CHECK(m.singular_values.array().isNaN().all());
    HEXAPOD_FUZZ_CHECK(std::isnan(m.condition_number) && std::isnan(m.sigma_min) && std::isnan(m.sigma_max) &&
                       std::isnan(m.manipulability));
    return;
  }
  // Dividing finite columns by a tiny length may overflow: the metrics must then say so with NaN
  // or infinity, never with a finite wrong value. Below the overflow edge everything is finite.
  Matrix6d scaled = J;
  scaled.rightCols<3>() /= characteristic_length;
  if (!scaled.allFinite() || scaled.cwiseAbs().maxCoeff() > 1e150) {
    const bool flagged = !m.singular_values.allFinite() || !std::isfinite(m.condition_number) ||
                         !std::isfinite(m.sigma_max) || m.sigma_max > 1e150;
    HEXAPOD_FUZZ_CHECK(flagged);
    return;
  }
  HEXAPOD_FUZZ_CHECK(m.singular_values.allFinite());
  HEXAPOD_FUZZ_CHECK((m.singular_values.array() >= 0.0).all());
  for (int i = 0; i + 1 < kNumLegs; ++i) HEXAPOD_FUZZ_CHECK(m.singular_values[i] >= m.singular_values[i + 1]);
  HEXAPOD_FUZZ_CHECK(m.sigma_max == m.singular_values[0] && m.sigma_min == m.singular_values[kNumLegs - 1]);
  if (m.sigma_min > 0.0) {
    HEXAPOD_FUZZ_CHECK(m.condition_number >= 1.0);
  } else {
    HEXAPOD_FUZZ_CHECK(std::isinf(m.condition_number));
  }
  HEXAPOD_FUZZ_CHECK(m.manipulability >= 0.0 && !std::isnan(m.manipulability));
  // sigma_max bounds every entry and the Frobenius norm bounds sigma_max.
  const double biggest = scaled.cwiseAbs().maxCoeff();
  const double fro = biggest > 0.0 ? biggest * (scaled / biggest).norm() : 0.0;  // no underflow
  HEXAPOD_FUZZ_CHECK(m.sigma_max <= fro * (1.0 + 1e-9) + 1e-300);
  HEXAPOD_FUZZ_CHECK(m.sigma_max >= biggest * (1.0 - 1e-9));
}

/// FK contract of both solvers (ForwardKinematics, GuidewayForwardKinematics): bounded work and, for
/// an answer, a finite rigid pose whose reported residual meets the tolerance in units of `unit`.
/// Newton-type methods stop at max_iterations; the line-search and pattern-search methods are stopped
/// by max_evaluations (their iteration count may pass max_iterations: found by fuzz_fk, e.g.
/// SquaredQuaternion + SteepestDescent: 5001 iterations for max_iterations 50).
inline void check_fk_result(const FkOptions& options, bool options_ok, Status status, const FkResult& out,
                            double unit) {
  HEXAPOD_FUZZ_CHECK(is_defined(status) && status == out.status);
  if (!options_ok) HEXAPOD_FUZZ_CHECK(status == Status::InvalidInput);
  if (options_ok) {
    HEXAPOD_FUZZ_CHECK(out.evaluations <= options.max_evaluations + 2);
    const bool newton = options.algorithm == Algorithm::NewtonRaphson ||
                        options.algorithm == Algorithm::NewtonConstantJacobian ||
                        options.algorithm == Algorithm::LevenbergMarquardt;
    if (newton) HEXAPOD_FUZZ_CHECK(out.iterations <= options.max_iterations);
  }
  if (status == Status::Ok || status == Status::NearSingular) {
    HEXAPOD_FUZZ_CHECK(out.T_base_platform.is_finite());
    HEXAPOD_FUZZ_CHECK(rotation_defect(out.T_base_platform.rotation) < 1e-9);
    HEXAPOD_FUZZ_CHECK(std::isfinite(out.residual_norm) && out.residual_norm >= 0.0);
    // Converged (residual_tolerance) or accepted after a stall (accept_tolerance).
    HEXAPOD_FUZZ_CHECK(out.residual_norm <=
                       std::max(options.residual_tolerance, options.accept_tolerance) * unit * (1.0 + 1e-6));
    if (options.compute_sigma_min) HEXAPOD_FUZZ_CHECK(std::isfinite(out.sigma_min) && out.sigma_min >= 0.0);
  }
}

}  // namespace hexapod::fuzz
