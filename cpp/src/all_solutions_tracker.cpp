// Predictor-corrector path tracking for the parameter homotopy (see all_solutions/homotopy.hpp).
// Predictor: classical RK4 on dx/ds = -F_x^-1 F_s. Corrector: up to three Newton steps at the new
// s. Step size: halved on a failed step, doubled after three successes in a row.

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include "all_solutions_internal.hpp"

namespace hexapod::all_solutions {
namespace {

struct Homotopy {
  const StudyParameters& start;
  StudyParameters delta;  // target - start
  const StudyVector& chart;
  Complex gamma;

  Complex tau(double s) const noexcept { return s / (s + gamma * (1.0 - s)); }
  Complex dtau(double s) const noexcept {
    const Complex d = s + gamma * (1.0 - s);
    return gamma / (d * d);
  }
  StudyParameters at(double s) const noexcept {
    const Complex t = tau(s);
    StudyParameters P;
    for (int i = 0; i < 6; ++i) {
      P.base[i] = start.base[i] + t * delta.base[i];
      P.platform[i] = start.platform[i] + t * delta.platform[i];
      P.length_sq[i] = start.length_sq[i] + t * delta.length_sq[i];
    }
    return P;
  }
  // dF/ds at (x, s).
  StudyVector dF_ds(const StudyVector& x, const StudyParameters& P, double s) const noexcept {
    StudyVector Fs = StudyVector::Zero();
    const Complex* e = x.data();
    const Complex* g = x.data() + 4;
    const Complex ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
    const Complex zero[4] = {0.0, 0.0, 0.0, 0.0};
    const Complex dt = dtau(s);
    for (int i = 0; i < 6; ++i) {
      detail::Quat w, dw;
      detail::leg_terms(e, g, P.base[i], P.platform[i], w);
      detail::leg_terms(e, zero, delta.base[i], delta.platform[i], dw);
      const Complex d = 2.0 * (w[0] * dw[0] + w[1] * dw[1] + w[2] * dw[2] + w[3] * dw[3]) - delta.length_sq[i] * ee;
      Fs[1 + i] = dt * d;
    }
    return Fs;
  }
  // Velocity dx/ds; false when F_x is singular.
  bool velocity(const StudyVector& x, double s, StudyVector& v) const noexcept {
    const StudyParameters P = at(s);
    StudyVector F;
    StudyMatrix J;
    evaluate_with_jacobian(P, chart, x, F, J);
    v = -dF_ds(x, P, s);
    return solve_linear(J, v);
  }
};

double relative(const StudyVector& dx, const StudyVector& x) noexcept { return dx.norm() / (1.0 + x.norm()); }

// Newton at fixed parameters: up to max_iterations; true when the last step is below tolerance.
bool newton(const StudyParameters& P, const StudyVector& chart, StudyVector& x, int max_iterations, double tolerance,
            double first_step_limit) noexcept {
  for (int k = 0; k < max_iterations; ++k) {
    StudyVector F;
    StudyMatrix J;
    evaluate_with_jacobian(P, chart, x, F, J);
    StudyVector dx = -F;
    if (!solve_linear(J, dx)) return false;
    x += dx;
    const double r = relative(dx, x);
    if (!std::isfinite(r)) return false;
    if (k == 0 && r > first_step_limit) return false;
    if (r <= tolerance) return true;
  }
  return false;
}

void classify_end(const StudyParameters& P, const StudyVector& chart, const TrackerOptions& options,
                  PathResult& result) noexcept {
  const StudyVector& x = result.x;
  const Complex ee = x.head<4>().cwiseProduct(x.head<4>()).sum();
  const double scale = x.squaredNorm();
  StudyVector F;
  StudyMatrix J;
  evaluate_with_jacobian(P, chart, x, F, J);
  const Eigen::PartialPivLU<StudyMatrix> lu(J);
  const StudyMatrix inverse = lu.inverse();
  result.condition = J.norm() * inverse.norm();
  if (!std::isfinite(result.condition)) result.condition = HUGE_VAL;
  if (!(std::abs(ee) > options.infinity_ratio * scale)) {
    result.end = PathEnd::AtInfinity;
  } else if (result.condition > options.singular_condition) {
    result.end = PathEnd::Singular;
  } else {
    result.end = PathEnd::Finite;
  }
}

}  // namespace

PathResult track_path(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                      Complex gamma, const StudyVector& x0, const TrackerOptions& options) noexcept {
  Homotopy H{start, {}, chart, gamma};
  for (int i = 0; i < 6; ++i) {
    H.delta.base[i] = target.base[i] - start.base[i];
    H.delta.platform[i] = target.platform[i] - start.platform[i];
    H.delta.length_sq[i] = target.length_sq[i] - start.length_sq[i];
  }
  PathResult result;
  StudyVector x = x0;
  double s = 0.0;
  double h = options.initial_step;
  int successes = 0;
  while (s < 1.0) {
    if (result.steps >= options.max_steps || h < options.min_step) break;
    ++result.steps;
    h = std::min(h, 1.0 - s);
    const double s1 = (s + h >= 1.0) ? 1.0 : s + h;
    StudyVector k1, k2, k3, k4;
    bool ok = H.velocity(x, s, k1) && H.velocity(x + 0.5 * h * k1, s + 0.5 * h, k2) &&
              H.velocity(x + 0.5 * h * k2, s + 0.5 * h, k3) && H.velocity(x + h * k3, s1, k4);
    StudyVector xp = x;
    if (ok) {
      xp += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      ok = newton(H.at(s1), chart, xp, 3, options.corrector_tolerance, 1e-3);
    }
    if (!ok) {
      h *= 0.5;
      successes = 0;
      continue;
    }
    x = xp;
    s = s1;
    if (++successes >= 3) {
      h = std::min(2.0 * h, 0.25);
      successes = 0;
    }
  }
  result.x = x;
  const StudyParameters P1 = H.at(1.0);
  if (s >= 1.0) {
    // Refine at the target; a singular end point does not converge quadratically, which is fine.
    StudyVector xr = x;
    if (newton(P1, chart, xr, 4, options.end_tolerance, 1e-2)) result.x = xr;
    classify_end(P1, chart, options, result);
    return result;
  }
  // The tracker stalled. Close to the target this is the signature of a singular end point or of
  // a path running to infinity (e.e -> 0); earlier it is a failure.
  if (s > 1.0 - 1e-4) {
    classify_end(P1, chart, options, result);
    if (result.end == PathEnd::Finite) result.end = PathEnd::Singular;
  } else {
    result.end = PathEnd::Failed;
  }
  return result;
}

}  // namespace hexapod::all_solutions
