#pragma once
// The hand-written forward-kinematics solvers, generic over a problem (fk/formulations.hpp).
// Private header; Newton itself, shared with the tracker and the all-modes polish, is fk/newton.hpp.
// Newton-type methods (NR, NR with a constant Jacobian, Levenberg-Marquardt) are
// bounded by max_iterations; the derivative-free and line-search methods (Hooke-Jeeves, steepest
// descent, Fletcher-Powell) by max_evaluations (and all by both). Fixed-size Eigen only: no solver
// allocates or throws. The scalar objective of the minimisers is F = r . r.

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "fk/newton.hpp"
#include "hexapod/pose.hpp"

namespace hexapod::detail {

/// Levenberg-Marquardt: (J^T J + lambda I) dx = -J^T r, lambda divided by 10 after a successful
/// step and multiplied by 10 after a failed one.
template <class P>
SolverExit levenberg_marquardt(const P& p, typename P::State& x, const SolverSettings& s,
                               SolverCounters& c) noexcept {
  using Vec = typename P::Vec;
  using Mat = typename P::Mat;
  Vec r, r_trial, dx, g;
  Mat J, A;
  typename P::State trial;
  if (!p.jacobian(x, r, J)) return SolverExit::NonFinite;
  c.evaluations += 2;
  double f = r.squaredNorm();
  double lambda = 1e-3 * (J.transpose() * J).diagonal().maxCoeff();
  Eigen::LDLT<Mat> ldlt;
  for (c.iterations = 0; c.iterations < s.max_iterations; ++c.iterations) {
    if (p.error(r) <= s.residual_tolerance) return SolverExit::Converged;
    A.noalias() = J.transpose() * J;
    g.noalias() = J.transpose() * r;
    bool accepted = false;
    while (!accepted) {
      if (c.evaluations >= s.max_evaluations) return SolverExit::MaxIterations;
      if (!(lambda < 1e300)) return stalled_exit(p.error(r), s);
      Mat damped = A;
      damped.diagonal().array() += lambda;
      ldlt.compute(damped);
      dx.noalias() = ldlt.solve(-g);
      if (!dx.allFinite()) return SolverExit::Singular;
      p.plus(x, dx, trial);
      ++c.evaluations;
      const bool ok = is_finite_state(trial) && p.residual(trial, r_trial);
      if (ok && r_trial.squaredNorm() < f) {
        accepted = true;
        lambda = std::max(0.1 * lambda, 1e-300);
      } else {
        lambda *= 10.0;
        if (dx.norm() <= s.step_tolerance) return stalled_exit(p.error(r), s);
      }
    }
    x = trial;
    if (!p.jacobian(x, r, J)) return SolverExit::NonFinite;
    c.evaluations += 2;
    f = r.squaredNorm();
    if (dx.norm() <= s.step_tolerance) {
      ++c.iterations;
      return stalled_exit(p.error(r), s);
    }
  }
  return p.error(r) <= s.residual_tolerance ? SolverExit::Converged : SolverExit::MaxIterations;
}

/// Backtracking line search with the Armijo condition along d from x (slope = g . d < 0).
/// On success x, r, f, alpha hold the accepted point. The first trial step is alpha.
template <class P>
bool armijo_search(const P& p, typename P::State& x, typename P::Vec& r, double& f, const typename P::Vec& g,
                   const typename P::Vec& d, double& alpha, const SolverSettings& s, SolverCounters& c) noexcept {
  const double slope = g.dot(d);
  if (!(slope < 0.0)) return false;
  typename P::State trial;
  typename P::Vec r_trial;
  for (int k = 0; k < 60 && c.evaluations < s.max_evaluations; ++k, alpha *= 0.5) {
    if (alpha * d.norm() <= s.step_tolerance) return false;
    p.plus(x, alpha * d, trial);
    ++c.evaluations;
    if (!is_finite_state(trial) || !p.residual(trial, r_trial)) continue;
    const double f_trial = r_trial.squaredNorm();
    if (f_trial <= f + 1e-4 * alpha * slope) {
      x = trial;
      r = r_trial;
      f = f_trial;
      return true;
    }
  }
  return false;
}

/// Steepest descent on F with an Armijo line search; the trial step starts at twice the last one.
/// With `fletcher_powell` the direction is -H g with H the DFP inverse-Hessian estimate.
template <class P>
SolverExit descent(const P& p, typename P::State& x, const SolverSettings& s, bool fletcher_powell,
                   SolverCounters& c) noexcept {
  using Vec = typename P::Vec;
  using Mat = typename P::Mat;
  Vec r, g, g_new, d, step, y;
  Mat J, H = Mat::Identity();
  if (!p.jacobian(x, r, J)) return SolverExit::NonFinite;
  c.evaluations += 2;
  double f = r.squaredNorm();
  g.noalias() = 2.0 * J.transpose() * r;
  double alpha = std::min(1.0, p.typical_step().norm() / std::max(g.norm(), 1e-300));
  bool scaled = false;
  for (c.iterations = 0; c.evaluations < s.max_evaluations; ++c.iterations) {
    if (p.error(r) <= s.residual_tolerance) return SolverExit::Converged;
    d.noalias() = fletcher_powell ? Vec(-H * g) : Vec(-g);
    if (!(g.dot(d) < 0.0)) {  // not a descent direction: restart from the gradient
      H.setIdentity();
      scaled = false;
      d = -g;
    }
    const double f_old = f;
    double a = fletcher_powell ? 1.0 : 2.0 * alpha;
    if (fletcher_powell && !scaled) a = std::min(1.0, p.typical_step().norm() / std::max(d.norm(), 1e-300));
    if (!armijo_search(p, x, r, f, g, d, a, s, c)) {
      if (fletcher_powell && !H.isIdentity()) {  // retry once from the gradient
        H.setIdentity();
        scaled = false;
        continue;
      }
      return c.evaluations >= s.max_evaluations ? SolverExit::MaxIterations : stalled_exit(p.error(r), s);
    }
    alpha = a;
    if (!p.jacobian(x, r, J)) return SolverExit::NonFinite;
    c.evaluations += 2;
    g_new.noalias() = 2.0 * J.transpose() * r;
    step = a * d;
    if (fletcher_powell) {
      y = g_new - g;
      const double sy = step.dot(y);
      if (sy > 1e-12 * step.norm() * y.norm()) {
        if (!scaled) {  // Shanno's initial scaling of H before the first update
          H *= sy / y.squaredNorm();
          scaled = true;
        }
        const Vec Hy = H * y;
        H += step * step.transpose() / sy - Hy * Hy.transpose() / y.dot(Hy);
      }
    }
    g = g_new;
    if (step.norm() <= s.step_tolerance || f_old - f <= 0.0) return stalled_exit(p.error(r), s);
  }
  return SolverExit::MaxIterations;
}

/// Hooke-Jeeves pattern search on F: exploratory moves along each unknown with per-unknown steps,
/// pattern moves along the last successful displacement, steps halved when nothing improves.
template <class P>
SolverExit hooke_jeeves(const P& p, typename P::State& x, const SolverSettings& s, SolverCounters& c) noexcept {
  using Vec = typename P::Vec;
  using State = typename P::State;
  Vec h = p.typical_step();
  Vec r_base, r_e, r_trial;
  if (!p.residual(x, r_base)) return SolverExit::NonFinite;
  ++c.evaluations;
  double f_base = r_base.squaredNorm();
  State trial;
  // One exploratory sweep around y (value f_y, residual r_y); adds the moves made to `moved`.
  auto explore = [&](State& y, double& f_y, Vec& r_y, Vec& moved) noexcept {
    for (int k = 0; k < P::N; ++k) {
      for (const double sign : {1.0, -1.0}) {
        if (c.evaluations >= s.max_evaluations) return;
        Vec e = Vec::Zero();
        e[k] = sign * h[k];
        p.plus(y, e, trial);
        ++c.evaluations;
        if (!is_finite_state(trial) || !p.residual(trial, r_trial)) continue;
        const double f_trial = r_trial.squaredNorm();
        if (f_trial < f_y) {
          y = trial;
          f_y = f_trial;
          r_y = r_trial;
          moved[k] += e[k];
          break;
        }
      }
    }
  };
  for (c.iterations = 0; c.evaluations < s.max_evaluations; ++c.iterations) {
    if (p.error(r_base) <= s.residual_tolerance) return SolverExit::Converged;
    State e_point = x;
    double f_e = f_base;
    r_e = r_base;
    Vec pattern = Vec::Zero();
    explore(e_point, f_e, r_e, pattern);
    if (f_e < f_base) {
      for (;;) {  // pattern moves while they keep improving
        x = e_point;
        f_base = f_e;
        r_base = r_e;
        if (p.error(r_base) <= s.residual_tolerance || c.evaluations >= s.max_evaluations) break;
        State pattern_point;
        p.plus(x, pattern, pattern_point);
        Vec r_p;
        ++c.evaluations;
        if (!is_finite_state(pattern_point) || !p.residual(pattern_point, r_p)) break;
        double f_p = r_p.squaredNorm();
        Vec moved = Vec::Zero();
        explore(pattern_point, f_p, r_p, moved);
        if (!(f_p < f_base)) break;
        e_point = pattern_point;
        f_e = f_p;
        r_e = r_p;
        pattern += moved;
      }
    } else {
      h *= 0.5;
      if (h.maxCoeff() <= s.step_tolerance) return stalled_exit(p.error(r_base), s);
    }
  }
  return p.error(r_base) <= s.residual_tolerance ? SolverExit::Converged : SolverExit::MaxIterations;
}

}  // namespace hexapod::detail
