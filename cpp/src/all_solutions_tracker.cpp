// Predictor-corrector path tracking for the parameter homotopy (see all_solutions/homotopy.hpp).
// Predictor: Hermite extrapolation through the last three accepted points and their tangents
// dx/ds = -F_x^-1 F_s (degree 5; degree 3 with two points; RK4 for the first step). Corrector: up to
// three Newton steps at the new s, which must contract; the tangent reuses the last factorisation.
// Step size: from the first correction (the predictor error, O(h^(2m)) with m points), halved on a
// rejected step. Allocation-free: fixed-size types only.

#include <algorithm>
#include <cmath>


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
  // dF/ds at (x, s), given the leg terms w_i at x (evaluate_split computes them).
  StudyVector dF_ds(const StudyVector& x, const detail::Quat* legs, double s) const noexcept {
    StudyVector Fs = StudyVector::Zero();
    const Complex* e = x.data();
    const Complex ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
    const Complex dt = dtau(s);
    for (int i = 0; i < 6; ++i) {
      const detail::Quat& w = legs[i];
      detail::Quat dw;
      detail::leg_map(e, delta.platform[i] - delta.base[i], delta.platform[i] + delta.base[i], dw);
      const Complex d = 2.0 * (w[0] * dw[0] + w[1] * dw[1] + w[2] * dw[2] + w[3] * dw[3]) - delta.length_sq[i] * ee;
      Fs[1 + i] = dt * d;
    }
    return Fs;
  }
  // Velocity dx/ds; false when F_x is singular.
  bool velocity(const StudyVector& x, double s, StudyVector& v) const noexcept {
    StudyVector F;
    detail::SplitMatrix J;
    std::array<detail::Quat, 6> legs;
    detail::evaluate_split(detail::leg_table(at(s)), chart, x, F, J, legs.data());
    detail::LuFactor lu;
    if (!lu.factor(J)) return false;
    v = -dF_ds(x, legs.data(), s);
    lu.solve(v);
    return true;
  }
};

// The last accepted points with their tangents; the predictor is the Hermite interpolation
// polynomial through them (degree 3 from two points, 5 from three), evaluated ahead.
struct History {
  static constexpr int kMax = 3;
  std::array<double, kMax> s{};
  std::array<StudyVector, kMax> x, v;
  int count = 0;

  void push(double si, const StudyVector& xi, const StudyVector& vi) noexcept {
    if (count == kMax) {
      for (int k = 1; k < kMax; ++k) {
        s[k - 1] = s[k];
        x[k - 1] = x[k];
        v[k - 1] = v[k];
      }
      --count;
    }
    s[count] = si;
    x[count] = xi;
    v[count] = vi;
    ++count;
  }

  StudyVector extrapolate(double t) const noexcept {
    // Newton divided differences on the doubled nodes z = (s0, s0, s1, s1, ...).
    const int n = 2 * count;
    std::array<double, 2 * kMax> z{};
    std::array<StudyVector, 2 * kMax> q;  // q[i] holds the current column of the table
    for (int i = 0; i < count; ++i) {
      z[2 * i] = z[2 * i + 1] = s[i];
      q[2 * i] = q[2 * i + 1] = x[i];
    }
    StudyVector result = q[0];
    double w = 1.0;
    std::array<StudyVector, 2 * kMax> next;
    for (int j = 1; j < n; ++j) {
      for (int i = n - 1; i >= j; --i) {
        if (j == 1 && z[i] == z[i - 1]) {
          next[i] = v[i / 2];
        } else {
          next[i] = (q[i] - q[i - 1]) * (1.0 / (z[i] - z[i - j]));  // one division, not sixteen
        }
      }
      for (int i = j; i < n; ++i) q[i] = next[i];
      w *= (t - z[j - 1]);
      result += w * q[j];
    }
    return result;
  }
};

double relative(const StudyVector& dx, const StudyVector& x) noexcept { return dx.norm() / (1.0 + x.norm()); }

// Newton at fixed parameters: up to max_iterations, until a step is below tolerance. Returns the
// last relative step (HUGE_VAL on failure), so that a caller can tell quadratic convergence stopped
// by rounding (a tiny last step above a tinier tolerance) from a slow one.
double newton(const StudyParameters& P, const StudyVector& chart, StudyVector& x, int max_iterations, double tolerance,
              double first_step_limit) noexcept {
  double r = HUGE_VAL;
  const detail::LegTable legs = detail::leg_table(P);
  for (int k = 0; k < max_iterations; ++k) {
    StudyVector F;
    detail::SplitMatrix J;
    detail::evaluate_split(legs, chart, x, F, J);
    detail::LuFactor lu;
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

// |e.e| / |x|^2: about 1 / (1 + |t|^2) for a pose with translation t (normalised units).
double infinity_measure(const StudyVector& x) noexcept {
  return std::abs(x.head<4>().cwiseProduct(x.head<4>()).sum()) / x.squaredNorm();
}

void classify_end(const StudyParameters& P, const StudyVector& chart, const PathTrackerOptions& options,
                  PathResult& result) noexcept {
  const StudyVector& x = result.x;
  StudyVector F;
  detail::SplitMatrix J;
  detail::evaluate_split(detail::leg_table(P), chart, x, F, J);
  double norm_sq = 0.0, inverse_norm_sq = 0.0;  // Frobenius norms of J and J^-1
  for (int r = 0; r < 8; ++r)
    for (int k = 0; k < 8; ++k) norm_sq += J.re[r][k] * J.re[r][k] + J.im[r][k] * J.im[r][k];
  detail::LuFactor lu;
  result.condition = HUGE_VAL;
  if (lu.factor(J)) {
    for (int k = 0; k < 8; ++k) {  // column k of J^-1
      StudyVector column = StudyVector::Unit(k);
      lu.solve(column);
      inverse_norm_sq += column.squaredNorm();
    }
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

PathResult track_path(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                      Complex gamma, const StudyVector& x0, const PathTrackerOptions& options) noexcept {
  Homotopy H{start, {}, chart, gamma};
  for (int i = 0; i < 6; ++i) {
    H.delta.base[i] = target.base[i] - start.base[i];
    H.delta.platform[i] = target.platform[i] - start.platform[i];
    H.delta.length_sq[i] = target.length_sq[i] - start.length_sq[i];
  }
  PathResult result;
  StudyVector x = x0, v;
  double s = 0.0;
  History history;
  double h = options.initial_step;
  if (!H.velocity(x, s, v)) {
    result.x = x;
    return result;
  }
  history.push(s, x, v);
  while (s < 1.0) {
    if (result.steps >= options.max_steps || h < options.min_step) break;
    ++result.steps;
    h = std::min(h, 1.0 - s);
    const double s1 = (s + h >= 1.0) ? 1.0 : s + h;
    const double dh = s1 - s;
    // Predictor: cubic Hermite extrapolation through the last two points and tangents; RK4 for
    // the first step.
    StudyVector xp;
    bool ok = true;
    if (history.count >= 2) {
      xp = history.extrapolate(s1);
    } else {
      StudyVector k2, k3, k4;
      ok = H.velocity(x + 0.5 * dh * v, s + 0.5 * dh, k2) && H.velocity(x + 0.5 * dh * k2, s + 0.5 * dh, k3) &&
           H.velocity(x + dh * k3, s1, k4);
      xp = x + (dh / 6.0) * (v + 2.0 * k2 + 2.0 * k3 + k4);
    }
    // Corrector: Newton at s1; the first correction measures the predictor error.
    double first = 0.0, last = HUGE_VAL;
    StudyVector v1;
    if (ok) {
      const StudyParameters P = H.at(s1);
      const detail::LegTable legs_P = detail::leg_table(P);
      detail::LuFactor lu;
      StudyVector x_factored;
      std::array<detail::Quat, 6> legs;  // at x_factored
      bool converged = false;
      for (int k = 0; k < 3 && ok && !converged; ++k) {
        StudyVector F;
        detail::SplitMatrix J;
        detail::evaluate_split(legs_P, chart, xp, F, J, legs.data());
        if (!lu.factor(J)) {
          ok = false;
          break;
        }
        x_factored = xp;
        StudyVector dx = -F;
        lu.solve(dx);
        xp += dx;
        const double r = relative(dx, xp);
        if (!std::isfinite(r)) ok = false;
        if (k == 0) {
          first = r;
          if (r > options.max_first_correction) ok = false;
          converged = r <= options.single_newton_tolerance;
        } else if (r > 0.25 * last && r > 1e-13) {
          ok = false;  // not contracting: we are not in the basin of this path
        } else {
          // Quadratic convergence: the next correction, i.e. the error left after this one, would be
          // about r (r / last)^2.
          const double q = r / last;
          converged = r * q * q <= options.corrector_tolerance;
        }
        last = r;
      }
      ok = ok && converged;
      if (ok) {  // tangent at the new point, from the last factorisation
        v1 = -H.dF_ds(x_factored, legs.data(), s1);
        lu.solve(v1);
      }
    }
    if (!ok) {
      h *= 0.5;
      continue;
    }
    const double order = history.count >= 2 ? 2.0 * history.count : 4.0;
    x = xp;
    v = v1;
    s = s1;
    history.push(s, x, v);
    // e.e -> 0 close to the target: the pose runs to infinity. (Earlier on, a complex path may pass
    // close to the null cone e.e = 0 and come back.)
    if (s > 0.999 && infinity_measure(x) < 1e-5 * options.infinity_ratio) {
      result.x = x;
      result.end = PathEnd::AtInfinity;
      return result;
    }
    const double factor = first > 0.0 ? 0.8 * std::pow(options.predictor_target / first, 1.0 / order) : 2.0;
    h = std::min(dh * std::clamp(factor, 0.5, 2.0), options.max_step);
  }
  result.x = x;
  const StudyParameters P1 = H.at(1.0);
  if (s >= 1.0) {
    // Refine at the target. A nonsingular end point converges quadratically from the tracking
    // accuracy; one that does not is singular (or on its way to infinity) whatever its condition
    // number says.
    StudyVector xr = x;
    const bool refined = newton(P1, chart, xr, 4, options.end_tolerance, 1e-2) <= options.end_converged;
    if (refined) result.x = xr;
    classify_end(P1, chart, options, result);
    if (!refined && result.end == PathEnd::Finite) result.end = PathEnd::Singular;
    return result;
  }
  // The tracker stalled. With e.e small this is a path running to infinity; close to the target it
  // is the signature of a singular end point; otherwise a failure.
  if (infinity_measure(x) < options.stall_infinity_ratio) {
    result.end = PathEnd::AtInfinity;
  } else if (s > 1.0 - 1e-4) {
    classify_end(P1, chart, options, result);
    if (result.end == PathEnd::Finite) result.end = PathEnd::Singular;
  } else {
    result.end = PathEnd::Failed;
  }
  return result;
}

}  // namespace hexapod::all_solutions
