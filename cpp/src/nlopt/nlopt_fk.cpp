#include "hexapod/nlopt/nlopt_fk.hpp"

#include <limits>
#include <nlopt.hpp>
#include <type_traits>
#include <vector>

#include "fk/canonical.hpp"
#include "fk/solve_steps.hpp"
#include "fk/formulations.hpp"

namespace hexapod::nlopt {

const char* to_string(NloptAlgorithm algorithm) noexcept {
  switch (algorithm) {
    case NloptAlgorithm::Praxis: return "nlopt_praxis";
    case NloptAlgorithm::Bobyqa: return "nlopt_bobyqa";
    case NloptAlgorithm::NelderMead: return "nlopt_neldermead";
    case NloptAlgorithm::Lbfgs: return "nlopt_lbfgs";
  }
  return "unknown";
}

namespace {

using detail::SolverCounters;
using detail::SolverExit;
using detail::SolverSettings;

/// Left Jacobian of SO(3): d exp(w) R / dw in base-frame angular velocity = J_l(w).
Matrix3d so3_left_jacobian(const Vector3d& w) {
  const double theta = w.norm();
  const Matrix3d W = skew(w);
  if (theta < 1e-6) return Matrix3d::Identity() + 0.5 * W + W * W / 6.0;
  return Matrix3d::Identity() + (1.0 - std::cos(theta)) / (theta * theta) * W +
         (theta - std::sin(theta)) / (theta * theta * theta) * W * W;
}

template <class P>
struct Objective {
  const P& problem;
  typename P::State origin;  ///< x = 0 maps here
  const SolverSettings& settings;
  SolverCounters counters;
  bool converged = false;
  std::vector<double> best;
  double best_f = std::numeric_limits<double>::infinity();

  typename P::State state_of(const double* x) const {
    typename P::Vec dx;
    for (int k = 0; k < P::N; ++k) dx[k] = x[k];
    typename P::State out;
    problem.plus(origin, dx, out);
    return out;
  }
  double operator()(const std::vector<double>& x, std::vector<double>& grad) {
    const typename P::State s = state_of(x.data());
    typename P::Vec r;
    typename P::Mat J;
    ++counters.evaluations;
    bool ok;
    if (!grad.empty()) {
      ok = problem.jacobian(s, r, J);
      ++counters.evaluations;
      if (ok) {
        if constexpr (std::is_same_v<typename P::State, Pose>) {  // chain rule through retract
          typename P::Vec xv;
          for (int k = 0; k < P::N; ++k) xv[k] = x[k];
          J.template rightCols<3>() = J.template rightCols<3>() * so3_left_jacobian(xv.template tail<3>());
        }
        const typename P::Vec g = 2.0 * J.transpose() * r;
        for (int k = 0; k < P::N; ++k) grad[k] = g[k];
      }
    } else {
      ok = problem.residual(s, r);
    }
    if (!ok) return 1e300;
    const double f = r.squaredNorm();
    if (f < best_f) {
      best_f = f;
      best = x;
    }
    if (problem.error(r) <= settings.residual_tolerance) {
      converged = true;
      throw ::nlopt::forced_stop();
    }
    return f;
  }
};

::nlopt::algorithm nlopt_algorithm(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::Praxis: return ::nlopt::LN_PRAXIS;
    case NloptAlgorithm::Bobyqa: return ::nlopt::LN_BOBYQA;
    case NloptAlgorithm::NelderMead: return ::nlopt::LN_NELDERMEAD;
    case NloptAlgorithm::Lbfgs: return ::nlopt::LD_LBFGS;
  }
  return ::nlopt::LN_BOBYQA;
}

template <class P>
SolverExit run(const P& problem, const Pose& guess, const SolverSettings& s, const NloptFkOptions& o,
               SolverCounters& counters, Pose& answer) {
  Objective<P> objective{problem, problem.state(guess), s, {}, false, {}, std::numeric_limits<double>::infinity()};
  std::vector<double> x(P::N, 0.0);  // unknowns are offsets from the initial state
  ::nlopt::srand(o.seed);
  ::nlopt::opt opt(nlopt_algorithm(o.algorithm), P::N);
  opt.set_min_objective(
      [](const std::vector<double>& xs, std::vector<double>& grad, void* data) -> double {
        return (*static_cast<Objective<P>*>(data))(xs, grad);
      },
      &objective);
  const typename P::Vec h = problem.typical_step();
  if (o.algorithm != NloptAlgorithm::Lbfgs) opt.set_initial_step(std::vector<double>(h.data(), h.data() + P::N));
  opt.set_maxeval(s.max_evaluations);
  opt.set_xtol_abs(s.step_tolerance);
  opt.set_ftol_abs(0.0);
  double f = 0.0;
  SolverExit exit = SolverExit::MaxIterations;
  try {
    opt.optimize(x, f);
    exit = SolverExit::Stalled;
  } catch (const ::nlopt::forced_stop&) {
    exit = objective.converged ? SolverExit::Converged : SolverExit::MaxIterations;
  } catch (const ::nlopt::roundoff_limited&) {
    exit = SolverExit::Stalled;
  } catch (const std::exception&) {
    exit = SolverExit::MaxIterations;
  }
  if (!objective.best.empty()) x = objective.best;
  const typename P::State state = objective.state_of(x.data());
  answer = problem.pose(state);
  counters = objective.counters;
  counters.iterations = static_cast<int>(opt.get_numevals());
  if (exit == SolverExit::Stalled) {
    typename P::Vec r;
    problem.residual(state, r);
    exit = detail::stalled_exit(problem.error(r), s);
  }
  return exit;
}

}  // namespace

FkResult solve_forward_kinematics(const ForwardKinematics& fk, const LegVector& readings, const Pose& guess,
                                  const NloptFkOptions& o) {
  FkResult out;
  SolverSettings s;
  const detail::FkModel& m = fk.model();
  const LegVector q = readings - m.length_offsets;  // the solvers work on geometric lengths
  if (detail::prepare_fk(m, q, guess, o.fk, s, out) != Status::Ok) return out;
  const int a = static_cast<int>(o.algorithm);
  if (a < 0 || a >= kNumNloptAlgorithms) {
    out.status = Status::InvalidInput;
    return out;
  }
  SolverCounters c;
  Pose answer = guess;
  SolverExit exit = SolverExit::MaxIterations;
  switch (o.fk.formulation) {
    case Formulation::LengthSO3: exit = run(detail::LengthSO3Problem{m, q}, guess, s, o, c, answer); break;
    case Formulation::SquaredRpy: exit = run(detail::SquaredRpyProblem{m, q}, guess, s, o, c, answer); break;
    case Formulation::SquaredQuaternion:
      exit = run(detail::SquaredQuaternionProblem{m, q}, guess, s, o, c, answer);
      break;
    case Formulation::Canonical: exit = run(detail::CanonicalProblem(m, q), guess, s, o, c, answer); break;
  }
  detail::finish_fk(m, q, answer, exit, c, o.fk, out);
  return out;
}

}  // namespace hexapod::nlopt
