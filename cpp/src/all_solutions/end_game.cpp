// How a path ends (see all_solutions/path_tracker.hpp, docs/all_solutions.md §4 "End game"): Newton
// refinement at the target and the classification of the end point as finite, at infinity,
// singular or failed.

#include <cmath>

#include "all_solutions/path_tracker_internal.hpp"

namespace hexapod::all_solutions::detail {
namespace {

double relative(const StudyVector& dx, const StudyVector& x) noexcept { return dx.norm() / (1.0 + x.norm()); }

// Newton at fixed parameters: up to max_iterations, until a step is below tolerance. Returns the
// last relative step (HUGE_VAL on failure), so that a caller can tell quadratic convergence stopped
// by rounding (a tiny last step above a tinier tolerance) from a slow one.
double newton(const StudyParameters& P, const StudyVector& chart, StudyVector& x, int max_iterations, double tolerance,
              double first_step_limit) noexcept {
  double r = HUGE_VAL;
  const LegTable legs = leg_table(P);
  for (int k = 0; k < max_iterations; ++k) {
    StudyVector F;
    SplitMatrix J;
    evaluate_split(legs, chart, x, F, J);
    LuFactor lu;
    if (!lu.factor(J)) return HUGE_VAL;
    StudyVector dx = -F;
    lu.solve(dx);
    x += dx;
    r = relative(dx, x);
    if (!std::isfinite(r) || (k == 0 && r > first_step_limit)) return HUGE_VAL;
    if (r <= tolerance) break;
  }
  return r;
}

void classify_end(const StudyParameters& P, const StudyVector& chart, const PathTrackerOptions& options,
                  PathResult& result) noexcept {
  const StudyVector& x = result.x;
  StudyVector F;
  SplitMatrix J;
  evaluate_split(leg_table(P), chart, x, F, J);
  double norm_sq = 0.0, inverse_norm_sq = 0.0;  // Frobenius norms of J and J^-1
  for (int r = 0; r < 8; ++r)
    for (int k = 0; k < 8; ++k) norm_sq += J.re[r][k] * J.re[r][k] + J.im[r][k] * J.im[r][k];
  LuFactor lu;
  result.condition = HUGE_VAL;
  if (lu.factor(J)) {
    inverse_norm_sq = lu.inverse_norm_sq();
    result.condition = std::sqrt(norm_sq * inverse_norm_sq);
    if (!std::isfinite(result.condition)) result.condition = HUGE_VAL;
  }
  // A point on the component at infinity (e = 0, g.g = 0) is singular: a nonsingular end point is a
  // finite solution however large its (complex) translation.
  const bool singular = result.condition > options.singular_condition;
  if (!(infinity_measure(x) > options.infinity_ratio) && (singular || !(infinity_measure(x) > 1e-14))) {
    result.end = PathEnd::AtInfinity;
  } else if (singular) {
    result.end = PathEnd::Singular;
  } else {
    result.end = PathEnd::Finite;
  }
}

}  // namespace

double infinity_measure(const StudyVector& x) noexcept {
  // sqrt(norm) instead of abs (hypot, 1 % of a solve); |e.e|^2 overflows only beyond |x| ~ 1e77.
  const Complex ee = x.head<4>().cwiseProduct(x.head<4>()).sum();
  const double ee_sq = std::norm(ee);
  return (ee_sq < HUGE_VAL ? std::sqrt(ee_sq) : std::abs(ee)) / x.squaredNorm();
}

PathResult end_refined(const StudyParameters& target, const StudyVector& chart, const PathTrackerOptions& options,
                       const StudyVector& x, bool refined, int steps) noexcept {
  PathResult result;
  result.x = x;
  result.steps = steps;
  classify_end(target, chart, options, result);
  if (!refined && result.end == PathEnd::Finite) result.end = PathEnd::Singular;
  return result;
}

PathResult end_path(const StudyParameters& target, const StudyVector& chart, const PathTrackerOptions& options,
                    const StudyVector& x, double s, int steps) noexcept {
  if (s >= 1.0) {
    StudyVector xr = x;
    const bool refined = newton(target, chart, xr, kRefineIterations, options.end_tolerance, kRefineFirstStep) <=
                         options.end_converged;
    return end_refined(target, chart, options, refined ? xr : x, refined, steps);
  }
  PathResult result;
  result.x = x;
  result.steps = steps;
  // The tracker stalled. With e.e small this is a path running to infinity; close to the target it
  // is the signature of a singular end point; otherwise a failure.
  if (infinity_measure(x) < options.stall_infinity_ratio) {
    result.end = PathEnd::AtInfinity;
  } else if (s > 1.0 - 1e-4) {
    classify_end(target, chart, options, result);
    if (result.end == PathEnd::Finite) result.end = PathEnd::Singular;
  } else {
    result.end = PathEnd::Failed;
  }
  return result;
}

}  // namespace hexapod::all_solutions::detail
