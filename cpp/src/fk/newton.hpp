#pragma once
// Newton-Raphson on a square residual system (fk/formulations.hpp), the one implementation for the
// forward kinematics (fk/solvers.hpp's Algorithm::NewtonRaphson and NewtonConstantJacobian), the
// real-time tracker (tracking/tracker.cpp) and the polish of all assembly modes
// (all_solutions/solve_all.cpp). Private header. Fixed-size Eigen only: no allocation, no throw.

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <type_traits>

#include "hexapod/pose.hpp"

namespace hexapod::detail {

enum class SolverExit { Converged, Stalled, MaxIterations, Singular, NonFinite };

struct SolverSettings {
  int max_iterations = 50;
  int max_evaluations = 20000;
  double residual_tolerance = 1e-13;  ///< on P::error(r), length units (already scaled)
  double accept_tolerance = 1e-9;     ///< a stalled solve below this still counts as converged
  double step_tolerance = 1e-15;
};

struct SolverCounters {
  int iterations = 0;
  int evaluations = 0;
};

/// Whether an iterate x + dx is finite, given that x had finite residuals and |dx| is finite. On SO(3)
/// it always is: t + v cannot overflow (|t| < 1e154, or |s_i|^2 would have), so3_exp of a finite w is
/// a bounded matrix and R stays a rotation; so the FK's Newton does not test it (nor do the lane
/// kernels). Vector states (the squared formulations, F2) are tested.
inline bool is_finite_step(const Pose&) noexcept { return true; }
template <class Derived>
bool is_finite_step(const Eigen::MatrixBase<Derived>& x) noexcept {
  return x.allFinite();
}
inline bool is_finite_state(const Pose& x) noexcept { return x.is_finite(); }
template <class Derived>
bool is_finite_state(const Eigen::MatrixBase<Derived>& x) noexcept {
  return x.allFinite();
}

/// The one singularity threshold of a factorised Newton system: a pivot below this fraction of
/// the largest (the Newton step is then meaningless, and sigma_min is taken as 0).
inline constexpr double kSingularPivotRatio = 1e-13;

template <class Lu>
bool lu_is_singular(const Lu& lu) noexcept {
  const auto d = lu.matrixLU().diagonal().cwiseAbs();
  const double largest = d.maxCoeff();
  return !(largest > 0.0) || !(d.minCoeff() > kSingularPivotRatio * largest);
}

inline SolverExit stalled_exit(double error, const SolverSettings& s) noexcept {
  return error <= s.accept_tolerance ? SolverExit::Converged : SolverExit::Stalled;
}

/// The residuals r and the Jacobian J at one point (valid when they were evaluated there).
template <class P>
struct Evaluation {
  bool valid = false;
  typename P::Vec r;
  typename P::Mat J;
};

/// How a Newton solve is driven.
enum class NewtonLoop {
  /// The FK's: the Jacobian at every iterate, tested before its step, so that the answer's r and J
  /// come with the test (NewtonState::at_answer); the iterate after the last allowed step is not
  /// tested (MaxIterations).
  TestThenStep,
  /// The tracker's: at least one step; each step is followed by a test on the residual alone, and the
  /// Jacobian is evaluated only when another step is needed. The last factorisation is kept (one step
  /// from the answer, which a converged Newton step does not change to first order) for sigma_min and
  /// the branch guard; no Jacobian is spent on the answer.
  StepThenTest,
};

struct NewtonRules {
  NewtonLoop loop = NewtonLoop::TestThenStep;
  /// The Jacobian of the initial guess is factorised once and kept (linear convergence, one residual
  /// per iteration). TestThenStep only.
  bool constant_jacobian = false;
  /// When > 0, J is factorised with its last three (rotation) columns divided by this length, the
  /// normalised coordinates in which the tracker reads sigma_min (LengthSO3Problem: x = twist).
  double rotation_scale = 0.0;
};

/// The factorisation of a problem's Newton steps: P::Factorisation where the problem names one (the
/// tracker's, tracking/cycle_lu.hpp), else Eigen's PartialPivLU (the FK's: its lane kernels repeat it).
template <class P, class = void>
struct FactorisationOf {
  using type = Eigen::PartialPivLU<typename P::Mat>;
};
template <class P>
struct FactorisationOf<P, std::void_t<typename P::Factorisation>> {
  using type = typename P::Factorisation;
};

/// What the last iterations leave behind, for a caller that judges the answer.
template <class P>
struct NewtonState {
  typename P::Vec r;  ///< residuals at the returned x (when error is finite)
  double error = std::numeric_limits<double>::infinity();  ///< P::error(r)
  typename P::Mat J;  ///< the Jacobian last factorised (rotation columns divided by rotation_scale)
  typename FactorisationOf<P>::type lu;  ///< its factorisation
  bool factorised = false;
  /// TestThenStep, converged on a fresh Jacobian: r and J (unscaled) at the returned x.
  Evaluation<P> at_answer;
};

namespace newton_detail {

/// Scales (if asked) and factorises st.J; false when singular.
template <class P>
bool factorise(const NewtonRules& rules, NewtonState<P>& st) noexcept {
  if (rules.rotation_scale > 0.0) st.J.template rightCols<3>() /= rules.rotation_scale;
  st.lu.compute(st.J);
  st.factorised = true;
  return !lu_is_singular(st.lu);
}

/// The Newton step for the current factorisation, in the unknowns' own units.
template <class P>
void solve_step(const NewtonRules& rules, const NewtonState<P>& st, typename P::Vec& dx) noexcept {
  dx.noalias() = st.lu.solve(-st.r);
  if (rules.rotation_scale > 0.0) dx.template tail<3>() /= rules.rotation_scale;
}

template <class P>
SolverExit test_then_step(const P& p, typename P::State& x, const SolverSettings& s, const NewtonRules& rules,
                          SolverCounters& c, NewtonState<P>& st) noexcept {
  typename P::Vec dx;
  typename P::State next;
  for (c.iterations = 0; c.iterations < s.max_iterations && c.evaluations < s.max_evaluations; ++c.iterations) {
    const bool fresh = !rules.constant_jacobian || c.iterations == 0;
    if (!(fresh ? p.jacobian(x, st.r, st.J) : p.residual(x, st.r))) return SolverExit::NonFinite;
    c.evaluations += fresh ? 2 : 1;
    st.error = p.error(st.r);
    if (st.error <= s.residual_tolerance) {
      if (fresh) {
        st.at_answer.valid = true;
        st.at_answer.r = st.r;
        st.at_answer.J = st.J;
      }
      return SolverExit::Converged;
    }
    if (fresh && !factorise(rules, st)) return SolverExit::Singular;
    solve_step(rules, st, dx);
    // |dx| finite stands for dx finite (it differs only for |dx| > 1e154, a meaningless step anyway).
    const double step = dx.norm();
    if (!std::isfinite(step)) return SolverExit::Singular;
    if constexpr (std::is_same_v<typename P::State, Pose>) {
      p.plus(x, dx, x);  // finite: see is_finite_step
    } else {
      p.plus(x, dx, next);
      if (!is_finite_step(next)) return SolverExit::NonFinite;
      x = next;
    }
    if (step <= s.step_tolerance) {
      ++c.iterations;
      if (!p.residual(x, st.r)) return SolverExit::NonFinite;
      ++c.evaluations;
      st.error = p.error(st.r);
      return stalled_exit(st.error, s);
    }
  }
  return SolverExit::MaxIterations;
}

template <class P>
SolverExit step_then_test(const P& p, typename P::State& x, const SolverSettings& s, const NewtonRules& rules,
                          SolverCounters& c, NewtonState<P>& st) noexcept {
  typename P::Vec dx;
  typename P::State next;
  c.iterations = 0;
  if (!p.jacobian(x, st.r, st.J)) return SolverExit::NonFinite;
  c.evaluations += 2;
  st.error = p.error(st.r);
  while (c.iterations < s.max_iterations && c.evaluations < s.max_evaluations) {
    if (!factorise(rules, st)) return SolverExit::Singular;
    solve_step(rules, st, dx);
    const double step = dx.norm();  // finite for a finite dx (as in test_then_step)
    if (!std::isfinite(step)) return SolverExit::Singular;
    p.plus(x, dx, next);
    x = next;  // a non-finite iterate has non-finite residuals: the residual test below catches it
    ++c.iterations;
    if (!p.residual(x, st.r)) return SolverExit::NonFinite;
    ++c.evaluations;
    st.error = p.error(st.r);
    if (st.error <= s.residual_tolerance) return SolverExit::Converged;
    if (step <= s.step_tolerance) return stalled_exit(st.error, s);
    if (c.iterations >= s.max_iterations || c.evaluations >= s.max_evaluations) break;
    if (!p.jacobian(x, st.r, st.J)) return SolverExit::NonFinite;
    c.evaluations += 2;
  }
  return SolverExit::MaxIterations;
}

}  // namespace newton_detail

/// Newton-Raphson on the square system J dx = -r from x (updated in place), bounded by
/// s.max_iterations steps and s.max_evaluations residual evaluations (a Jacobian counts two).
/// `state` receives the last residual, error, factorisation and, where available, J at the answer.
template <class P>
SolverExit newton(const P& p, typename P::State& x, const SolverSettings& s, const NewtonRules& rules,
                  SolverCounters& c, NewtonState<P>& state) noexcept {
  state.error = std::numeric_limits<double>::infinity();
  state.factorised = false;
  state.at_answer.valid = false;
  return rules.loop == NewtonLoop::TestThenStep ? newton_detail::test_then_step(p, x, s, rules, c, state)
                                                : newton_detail::step_then_test(p, x, s, rules, c, state);
}

/// The FK's Newton (TestThenStep), with or without a constant Jacobian.
template <class P>
SolverExit newton(const P& p, typename P::State& x, const SolverSettings& s, bool constant_jacobian,
                  SolverCounters& c) noexcept {
  NewtonRules rules;
  rules.constant_jacobian = constant_jacobian;
  NewtonState<P> state;
  return newton(p, x, s, rules, c, state);
}

}  // namespace hexapod::detail
