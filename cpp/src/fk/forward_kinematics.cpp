#include "fk/build_model.hpp"
#include "hexapod/fk/forward_kinematics.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "fk/canonical.hpp"
#include "fk/formulations.hpp"
#include "fk/newton.hpp"
#include "fk/solve_steps.hpp"
#include "fk/solvers.hpp"
#include "hexapod/errors.hpp"
#include "smallest_singular_value.hpp"

namespace hexapod {

static_assert(kMaxFkIterations == 10000 && kMaxFkEvaluations == 1000000, "the messages below name the caps");

namespace {

/// An option out of range: its field, its value and the rule it breaks (field == nullptr: none).
struct BadOption {
  const char* field = nullptr;
  double value = 0.0;
  const char* rule = "";
};

/// The one list of rules behind check_fk_options (real time) and validate_fk_options (set-up).
BadOption first_bad_option(const FkOptions& o) noexcept {
  const int f = static_cast<int>(o.formulation), a = static_cast<int>(o.algorithm);
  if (f < 0 || f >= kNumFormulations) return {"formulation", double(f), "is not a Formulation"};
  if (a < 0 || a >= kNumAlgorithms) return {"algorithm", double(a), "is not an Algorithm"};
  if (o.max_iterations < 1 || o.max_iterations > kMaxFkIterations)
    return {"max_iterations", double(o.max_iterations), "must be in [1, 10000]"};
  if (o.max_evaluations < 1 || o.max_evaluations > kMaxFkEvaluations)
    return {"max_evaluations", double(o.max_evaluations), "must be in [1, 1000000]"};
  const std::pair<const char*, double> tolerances[] = {{"residual_tolerance", o.residual_tolerance},
                                                       {"step_tolerance", o.step_tolerance},
                                                       {"accept_tolerance", o.accept_tolerance},
                                                       {"near_singular_sigma", o.near_singular_sigma}};
  for (const auto& [field, t] : tolerances)
    if (!(t >= 0.0) || !std::isfinite(t)) return {field, t, "must be finite and >= 0"};
  return {};
}

}  // namespace

Status check_fk_options(const FkOptions& o) noexcept {
  return first_bad_option(o).field ? Status::InvalidInput : Status::Ok;
}

void validate_fk_options(const FkOptions& o) {
  const BadOption bad = first_bad_option(o);
  if (!bad.field) return;
  std::ostringstream message;  // default stream format: 0, 2.5e-07, nan
  message << "FkOptions out of range (" << bad.field << " ";
  if (bad.value == std::floor(bad.value) && std::abs(bad.value) < 1e15)
    message << static_cast<long long>(bad.value);  // the counts, whole: 2147483647, not 2.14748e+09
  else
    message << bad.value;
  message << ": " << bad.rule << ")";
  throw InvalidGeometry(message.str());
}

namespace detail {
namespace {

bool lengths_reachable(const FkModel& m, const LegVector& q) noexcept {
  // Upper joints P_i, P_j lie on spheres (b_i, q_i), (b_j, q_j); their fixed distance |p_i - p_j|
  // must lie between the nearest and farthest distance of two such points.
  // At once for all pairs when q_i + q_j >= 2 min q and |q_i - q_j| <= max q - min q pass the bounds
  // over all pairs (FkModel::pair_*): the three tests below then hold without their slack, whose
  // 1e-9 relative margin covers the rounding of both (unless it underflows: sizes below 1e-290).
  const double shortest = q.minCoeff(), longest = q.maxCoeff();
  if (2.0 * shortest >= m.pair_excess && 2.0 * shortest >= m.pair_deficit && longest - shortest <= m.pair_sum)
    return true;
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = i + 1; j < kNumLegs; ++j) {
      const double db = m.base_distance(i, j), dp = m.platform_distance(i, j);
      const double slack = 1e-9 * (q[i] + q[j] + db + dp);
      if (dp > q[i] + q[j] + db + slack) return false;
      if (dp + slack < std::abs(q[i] - q[j]) - db) return false;
      if (dp + slack < db - q[i] - q[j]) return false;
    }
  return true;
}

Status status_of(SolverExit exit) noexcept {
  switch (exit) {
    case SolverExit::Converged: return Status::Ok;
    case SolverExit::Singular: return Status::SingularJacobian;
    case SolverExit::Stalled:
    case SolverExit::MaxIterations:
    case SolverExit::NonFinite: return Status::MaxIterations;
  }
  return Status::MaxIterations;
}

template <class P>
SolverExit run(const P& problem, typename P::State& x, Algorithm algorithm, const SolverSettings& s,
               SolverCounters& c) noexcept {
  switch (algorithm) {
    case Algorithm::NewtonRaphson: return newton(problem, x, s, false, c);
    case Algorithm::NewtonConstantJacobian: return newton(problem, x, s, true, c);
    case Algorithm::HookeJeeves: return hooke_jeeves(problem, x, s, c);
    case Algorithm::SteepestDescent: return descent(problem, x, s, false, c);
    case Algorithm::FletcherPowell: return descent(problem, x, s, true, c);
    case Algorithm::LevenbergMarquardt: return levenberg_marquardt(problem, x, s, c);
  }
  return SolverExit::MaxIterations;
}

template <class P>
SolverExit run_problem(const P& problem, const Pose& guess, Algorithm algorithm, const SolverSettings& s,
                       SolverCounters& c, Pose& answer) noexcept {
  typename P::State x = problem.state(guess);
  const SolverExit exit = run(problem, x, algorithm, s, c);
  answer = problem.pose(x);
  return exit;
}

}  // namespace

Status prepare_fk(const FkModel& m, const LegVector& q, const Pose& guess, const FkOptions& o, SolverSettings& s,
                  FkResult& out) noexcept {
  out = FkResult{};
  out.T_base_platform = guess;
  out.residual_norm = std::numeric_limits<double>::quiet_NaN();
  out.sigma_min = std::numeric_limits<double>::quiet_NaN();
  if (check_fk_options(o) != Status::Ok || !q.allFinite() || !(q.array() > 0.0).all() || !guess.is_finite() ||
      rotation_defect(guess.rotation) > 1e-6)
    return out.status = Status::InvalidInput;
  if (o.check_stroke && (((q + m.length_offsets).array() < m.min_length).any() ||
                         ((q + m.length_offsets).array() > m.max_length).any()))
    return out.status = Status::Unreachable;
  if (o.formulation == Formulation::Canonical && !m.canonical.supported) return out.status = Status::Unsupported;
  if (!lengths_reachable(m, q)) return out.status = Status::Unreachable;
  s.max_iterations = o.max_iterations;
  s.max_evaluations = o.max_evaluations;
  const double scale = std::max(1.0, q.maxCoeff());
  s.residual_tolerance = o.residual_tolerance * scale;
  s.accept_tolerance = std::max(o.accept_tolerance * scale, s.residual_tolerance);
  s.step_tolerance = o.step_tolerance;
  return out.status = Status::Ok;
}

Status finish_fk(const FkModel& m, const LegVector& q, const Pose& answer, SolverExit exit, const SolverCounters& c,
                 const FkOptions& o, FkResult& out, const Evaluation<LengthSO3Problem>* length_jacobian) noexcept {
  // Else keep the initial guess. (Converged with r and J at the answer: finite, as r is.)
  if ((length_jacobian && length_jacobian->valid) || answer.is_finite()) out.T_base_platform = answer;
  out.iterations = c.iterations;
  out.evaluations = c.evaluations;
  out.status = status_of(exit);
  // Judge the answer the same way for every formulation: length residual and sigma_min of J_q_x.
  // (Read in place from the Newton state when it has them; J only when sigma_min is asked for.)
  const LengthSO3Problem lengths{m, q};
  Vector6d r_here;
  Matrix6d J_here;
  const Vector6d* r = &r_here;
  const Matrix6d* J = &J_here;
  if (length_jacobian && length_jacobian->valid) {
    r = &length_jacobian->r;
    J = &length_jacobian->J;
  } else if (!answer.is_finite() ||
             !(o.compute_sigma_min ? lengths.jacobian(answer, r_here, J_here) : lengths.residual(answer, r_here))) {
    if (has_answer(out.status)) out.status = Status::MaxIterations;
    return out.status;
  }
  out.residual_norm = r->cwiseAbs().maxCoeff();
  // A formulation's own error is in length units only to first order (F2's orthogonality rows):
  // "converged" on it is Ok only if the true length residual meets the tolerance too (found by the
  // long fuzz_fk run: F2 + Fletcher-Powell, residual_tolerance 2e-7, Ok with a residual of 9.6e-7).
  const double bound = std::max(o.residual_tolerance, o.accept_tolerance) * std::max(1.0, q.maxCoeff());
  if (out.status == Status::Ok && !(out.residual_norm <= bound)) out.status = Status::MaxIterations;
  if (o.compute_sigma_min) {
    out.sigma_min = normalised_sigma_min(*J, m.characteristic_length);
    if (out.status == Status::Ok && out.sigma_min < o.near_singular_sigma) out.status = Status::NearSingular;
  }
  return out.status;
}

Status solve_fk(const FkModel& m, const LegVector& q, const Pose& guess, const FkOptions& o, FkResult& out) noexcept {
  SolverSettings s;
  if (prepare_fk(m, q, guess, o, s, out) != Status::Ok) return out.status;
  SolverCounters c;
  Pose answer = guess;
  SolverExit exit = SolverExit::MaxIterations;
  if (o.formulation == Formulation::LengthSO3 && o.algorithm == Algorithm::NewtonRaphson) {  // the fast path
    NewtonState<LengthSO3Problem> newton_state;
    answer = guess;
    exit = newton(LengthSO3Problem{m, q}, answer, s, NewtonRules{}, c, newton_state);
    return finish_fk(m, q, answer, exit, c, o, out, &newton_state.at_answer);
  }
  switch (o.formulation) {
    case Formulation::LengthSO3: exit = run_problem(LengthSO3Problem{m, q}, guess, o.algorithm, s, c, answer); break;
    case Formulation::SquaredRpy: exit = run_problem(SquaredRpyProblem{m, q}, guess, o.algorithm, s, c, answer); break;
    case Formulation::SquaredQuaternion:
      exit = run_problem(SquaredQuaternionProblem{m, q}, guess, o.algorithm, s, c, answer);
      break;
    case Formulation::Canonical: {
      const CanonicalProblem problem(m, q);
      exit = run_problem(problem, guess, o.algorithm, s, c, answer);
      break;
    }
  }
  return finish_fk(m, q, answer, exit, c, o, out);
}

}  // namespace detail

ForwardKinematics::ForwardKinematics(const StewartPlatform& platform, const FkOptions& options) : options_(options) {
  validate_fk_options(options);
  detail::build_fk_model(platform.base_anchors(), platform.platform_anchors(), platform.min_length(),
                         platform.max_length(), platform.characteristic_length(), true, model_);
  model_.length_offsets = platform.length_offsets();
}

bool ForwardKinematics::supports(Formulation formulation) const noexcept {
  return formulation != Formulation::Canonical || model_.canonical.supported;
}

Status ForwardKinematics::solve(const LegVector& lengths, const Pose& initial_guess, FkResult& out) const noexcept {
  return detail::solve_fk(model_, LegVector(lengths - model_.length_offsets), initial_guess, options_, out);
}

Status ForwardKinematics::solve(const LegVector& lengths, const Pose& initial_guess, const FkOptions& options,
                                FkResult& out) const noexcept {
  return detail::solve_fk(model_, LegVector(lengths - model_.length_offsets), initial_guess, options, out);
}

FkResult solve_forward_kinematics(const StewartPlatform& platform, const LegVector& lengths, const Pose& initial_guess,
                                  const FkOptions& options) {
  FkResult result;
  ForwardKinematics(platform, options).solve(lengths, initial_guess, result);
  return result;
}

}  // namespace hexapod
