#include "fk/build_model.hpp"
#include "hexapod/tracking/tracker.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "fk/formulations.hpp"
#include "fk/guideway_equivalent.hpp"
#include "fk/newton.hpp"
#include "pose_distance.hpp"
#include "tracking/cycle_lu.hpp"
#include "tracking/small_motion.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/metrics.hpp"

namespace hexapod {
namespace {

struct Candidate {
  Pose pose{};
  Vector6d increment = Vector6d::Zero();  ///< pose_error(pose, previous answer)
  double residual = 0.0;
  double disagreement = 0.0;
  int iterations = 0;
  bool converged = false;
};

using detail::pose_distance;
using detail::twist_norm;

/// The equivalent 6-6 of one measurement: base anchors, platform anchors, strut lengths. For the
/// Stewart platform the model is the FK's own; for the guideway it is rebuilt from the sliders.
struct Equivalent {
  const detail::FkModel* model = nullptr;
  LegVector lengths;
};

/// The FK's length formulation with the cycle's small-angle retraction (tracking/small_motion.hpp)
/// and LU (tracking/cycle_lu.hpp).
struct CycleProblem : detail::LengthSO3Problem {
  using Factorisation = detail::CycleLu;
  void plus(const State& x, const Vec& dx, State& out) const noexcept { out = detail::small_retract(x, dx); }
};

using Newton = detail::NewtonState<CycleProblem>;

/// Newton on SO(3) with the FK's length formulation (detail::LengthSO3Problem) and the FK's Newton
/// (fk/newton.hpp) in its tracker loop: at least one step, the step solved in normalised coordinates
/// (rotation times L), and the last factorisation kept in `newton` for the monitor instead of a
/// Jacobian at the answer. A solve that ran out of iterations counts when below accept_residual.
void solve(const Equivalent& e, const Pose& seed, const TrackerOptions& o, double L, Candidate& c,
           Newton& newton) noexcept {
  const CycleProblem problem{{*e.model, e.lengths}};
  const double scale = std::max(1.0, e.lengths.maxCoeff());
  detail::SolverSettings settings;
  // Capped independently of the options: the work bound holds even for options never validated.
  settings.max_iterations = std::clamp(o.max_iterations, 1, kMaxTrackerIterations);
  settings.max_evaluations = std::numeric_limits<int>::max();  // bounded by max_iterations
  settings.residual_tolerance = o.residual_tolerance * scale;
  settings.accept_tolerance = o.accept_residual * scale;
  settings.step_tolerance = 0.0;
  detail::NewtonRules rules;
  rules.loop = detail::NewtonLoop::StepThenTest;
  rules.rotation_scale = L;
  detail::SolverCounters counters;
  c.pose = seed;
  const detail::SolverExit exit = detail::newton(problem, c.pose, settings, rules, counters, newton);
  c.iterations = counters.iterations;
  c.residual = newton.error;
  c.converged = exit == detail::SolverExit::Converged ||
                (exit == detail::SolverExit::MaxIterations && newton.error <= settings.accept_tolerance);
}

/// Normalised sigma_min of J from its factorisation by warm-started inverse iteration on J^T J:
/// an upper bound, tight near a singularity where it matters; below `exact_below` the exact SVD.
/// `direction` (normalised coordinates) is the warm start and the output.
double sigma_min_estimate(const Newton& newton, int iterations, double exact_below, Vector6d& direction) noexcept {
  const detail::CycleLu& lu = newton.lu;
  const Matrix6d& J = newton.J;
  if (!newton.factorised) return 0.0;  // the core refuses singular factors (kSingularPivotRatio)
  // (J^T J)^-1 = J^-1 J^-T = U^-1 L^-1 P P^T L^-T U^-T = U^-1 L^-1 L^-T U^-T with P J = L U: the
  // permutation cancels. Four 6x6 triangular solves on the factors, reciprocal pivots computed once.
  const detail::CycleLu::Factors& f = lu.matrixLU();
  const Vector6d& inverse_pivot = lu.inverse_pivots();
  iterations = std::clamp(iterations, 0, kMaxTrackerSigmaIterations);
  for (int k = 0; k < iterations; ++k) {
    Vector6d y = direction;
    for (int i = 0; i < 6; ++i) {  // U^T (lower) y = v
      for (int j = 0; j < i; ++j) y[i] -= f(j, i) * y[j];
      y[i] *= inverse_pivot[i];
    }
    for (int i = 5; i >= 0; --i)  // L^T (unit upper)
      for (int j = i + 1; j < 6; ++j) y[i] -= f(j, i) * y[j];
    for (int i = 0; i < 6; ++i)  // L (unit lower)
      for (int j = 0; j < i; ++j) y[i] -= f(i, j) * y[j];
    for (int i = 5; i >= 0; --i) {  // U (upper)
      for (int j = i + 1; j < 6; ++j) y[i] -= f(i, j) * y[j];
      y[i] *= inverse_pivot[i];
    }
    const double n = y.norm();
    if (!(n > 0.0) || !std::isfinite(n)) break;
    direction = y / n;
  }
  const double sigma = (J * direction).norm();
  return sigma < exact_below ? kinematic_metrics(J).sigma_min : sigma;
}

/// The kinematics one tracker needs: check a measurement and give its equivalent 6-6.
struct StewartModel {
  const StewartPlatform& platform;
  const detail::FkModel& model;

  TrackStatus check(const LegVector& q) const noexcept {
    if (!q.allFinite()) return TrackStatus::InvalidInput;
    if ((q.array() < platform.min_length()).any() || (q.array() > platform.max_length()).any())
      return TrackStatus::OutOfStroke;
    return TrackStatus::Ok;
  }
  /// Readings minus the sensor offsets: the FK model's geometric lengths.
  Equivalent equivalent(const LegVector& q) const noexcept { return {&model, q - platform.length_offsets()}; }
  double characteristic_length() const noexcept { return platform.characteristic_length(); }
};

struct GuidewayModel {
  const GuidewayHexapod& hexapod;
  detail::FkModel& equivalent_model;  ///< the tracker's, overwritten every cycle

  TrackStatus check(const LegVector& s) const noexcept {
    if (!s.allFinite()) return TrackStatus::InvalidInput;
    if ((s.array() < 0.0).any() || (s.array() > 1.0).any()) return TrackStatus::OutOfStroke;
    return TrackStatus::Ok;
  }
  /// The equivalent 6-6 of the sliders (fk/guideway_equivalent.hpp): sigma_min is then that of its
  /// J_q_x, zero exactly at the FK singularities.
  Equivalent equivalent(const LegVector& s) const noexcept {
    detail::guideway_equivalent(hexapod, s, detail::EquivalentParts::Anchors, equivalent_model);
    return {&equivalent_model, LegVector::Constant(hexapod.strut_length())};
  }
  double characteristic_length() const noexcept { return hexapod.characteristic_length(); }
};

/// Solves from `seed` and scores the candidate against the predicted increment (to first order
/// |answer - prediction|, with one so3_log that also gives the increment for the history).
void try_seed(const Equivalent& e, const Pose& seed, const Pose& previous, const Vector6d& predicted,
              const TrackerOptions& o, double L, TrackResult& out, Candidate& trial, Newton& newton) noexcept {
  solve(e, seed, o, L, trial, newton);
  ++out.solves;
  out.iterations += trial.iterations;
  trial.disagreement = std::numeric_limits<double>::infinity();
  if (!trial.converged) return;
  trial.increment = detail::small_pose_error(trial.pose, previous);
  trial.disagreement = twist_norm(trial.increment - predicted, L);
}

/// One control cycle, shared by both hexapod types. See tracker.hpp for the strategy.
template <class Model>
TrackStatus track_cycle(const Model& m, const TrackerOptions& o, double max_step, detail::TrackerState& st,
                        const LegVector& q, TrackResult& out) noexcept {
  const double L = m.characteristic_length();
  const Pose& previous = st.history[0];
  out.T_base_platform = previous;
  out.prediction = previous;
  out.iterations = out.solves = out.candidates = 0;
  out.residual_norm = out.sigma_min = out.disagreement = out.allowed_disagreement = 0.0;

  // 1. The measurement.
  TrackStatus verdict = m.check(q);
  if (verdict == TrackStatus::Ok && st.last_good_measurement.allFinite() &&
      (q - st.last_good_measurement).cwiseAbs().maxCoeff() > max_step * (static_cast<double>(st.gap) + 1.0))
    verdict = TrackStatus::LengthJump;
  if (verdict != TrackStatus::Ok) {
    ++st.gap;
    st.stalled = false;
    if (verdict != TrackStatus::InvalidInput) st.last_measurement = q;
    return out.status = verdict;
  }
  const int steps = st.gap >= o.max_gap ? 1 : static_cast<int>(st.gap) + 1;
  if (st.gap >= o.max_gap) st.history.reset(previous);  // too old to extrapolate across
  const Vector6d predicted = predicted_increment(o.monitor_predictor, st.history, steps);
  const Pose reference = detail::small_retract(previous, predicted);
  const double step = twist_norm(predicted, L);
  out.prediction = reference;
  const double floor = o.agreement_floor * L;
  out.allowed_disagreement = o.agreement_ratio * step + floor;
  // The motion is known only once three answers after a reset have been accepted.
  const bool judge_motion = st.accepted >= 3;
  if (q == st.last_measurement && (st.stalled || (judge_motion && step > floor))) {
    // The platform was moving and the sensor repeats itself bit for bit: hold, do not learn.
    st.stalled = true;
    ++st.gap;
    return out.status = TrackStatus::Stalled;
  }
  st.stalled = false;
  st.last_measurement = q;

  // 2.-3. Predict and solve.
  const Equivalent e = m.equivalent(q);
  Candidate best, trial;
  Newton newton, trial_newton;
  const Pose seed = o.predictor == o.monitor_predictor ? reference : predict(o.predictor, st.history, steps);
  try_seed(e, seed, previous, predicted, o, L, out, best, newton);

  Vector6d direction = st.singular_direction;
  double sigma = 0.0;
  const double exact_below = 4.0 * o.near_singular_sigma;
  if (best.converged) sigma = sigma_min_estimate(newton, o.sigma_iterations, exact_below, direction);

  // 4. Guard: alternative seeds when the answer disagrees with the motion or sits near a fold.
  const bool suspicious = !best.converged || (judge_motion && best.disagreement > out.allowed_disagreement) ||
                          sigma < o.near_singular_sigma;
  if (o.guard_branch && judge_motion && suspicious) {
    Pose first = best.pose;
    bool first_ok = best.converged;
    const double h = std::max({2.0 * step, best.converged ? best.disagreement : 0.0, 10.0 * floor});
    Vector6d twist;
    twist << direction.head<3>(), direction.tail<3>() / L;
    int fits = best.converged && best.disagreement <= out.allowed_disagreement;
    Pose fitting = best.pose;
    for (int k = 0; k < 4 && out.solves < std::min(o.max_solves, kMaxTrackerSolves); ++k) {
      Pose alternative;
      if (k == 0) {
        if (o.predictor == o.monitor_predictor) continue;
        alternative = reference;
      } else if (k == 1) {
        if (!first_ok || best.disagreement <= floor) continue;
        alternative = detail::small_retract(reference, detail::small_pose_error(reference, first));  // reflected away from it
      } else {
        alternative = detail::small_retract(reference, (k == 2 ? h : -h) * twist);
      }
      try_seed(e, alternative, previous, predicted, o, L, out, trial, trial_newton);
      if (!trial.converged) continue;
      if (trial.disagreement <= out.allowed_disagreement &&
          (fits == 0 || pose_distance(trial.pose, fitting, L) > floor)) {
        fitting = trial.pose;
        ++fits;
      }
      // The same root reached twice (Newton converges only linearly at a fold): keep the more
      // accurate one; different roots: keep the one closer to the predicted motion.
      const bool same_root = best.converged && pose_distance(trial.pose, best.pose, L) <= floor;
      if (same_root ? trial.residual < best.residual : trial.disagreement < best.disagreement) {
        best = trial;
        newton = trial_newton;
      }
    }
    out.candidates = fits;
    if (best.converged && !(best.pose.translation == first.translation && best.pose.rotation == first.rotation))
      sigma = sigma_min_estimate(newton, o.sigma_iterations, exact_below, direction);
  } else {
    out.candidates = best.converged && best.disagreement <= out.allowed_disagreement;
  }

  if (!best.converged) {
    ++st.gap;
    return out.status = TrackStatus::Failed;
  }

  // 5. Verdict; accept the answer. Chained exponential-map updates let R drift from orthonormality
  // by rounding (about 1e-16 per cycle, linearly): one first-order projection R (3I - R^T R) / 2
  // per cycle keeps it at rounding level.
  best.pose.rotation = 0.5 * best.pose.rotation * (3.0 * Matrix3d::Identity() - best.pose.rotation.transpose() * best.pose.rotation);
  st.singular_direction = direction;
  out.T_base_platform = best.pose;
  out.residual_norm = best.residual;
  out.sigma_min = sigma;
  out.disagreement = best.disagreement;
  // After a gap the increment spans `steps` periods; the history keeps per-period increments.
  st.history.push(best.pose, best.increment / steps);
  ++st.accepted;
  st.last_good_measurement = q;
  st.gap = 0;
  if (judge_motion && best.disagreement > out.allowed_disagreement) {
    st.latched_jump = o.latch_branch_jump;
    return out.status = TrackStatus::BranchJump;
  }
  if (st.latched_jump) return out.status = TrackStatus::BranchJump;
  if (sigma < o.near_singular_sigma || out.candidates > 1) return out.status = TrackStatus::NearSingular;
  return out.status = TrackStatus::Ok;
}

void reset_state(detail::TrackerState& st, const Pose& pose) noexcept {
  st = detail::TrackerState{};
  st.history.reset(pose);
}

template <class Value>
[[noreturn]] void bad_option(const char* field, Value value, const char* rule) {
  std::ostringstream message;  // default stream format: 0, 2.5e-07, nan (not to_string's 0.000000)
  message << "TrackerOptions." << field << " " << rule << " (got " << value << ")";  // ints exact
  throw InvalidGeometry(message.str());
}

}  // namespace

const char* to_string(TrackStatus status) noexcept {
  switch (status) {
    case TrackStatus::Ok: return "ok";
    case TrackStatus::NearSingular: return "near_singular";
    case TrackStatus::BranchJump: return "branch_jump";
    case TrackStatus::Stalled: return "stalled";
    case TrackStatus::InvalidInput: return "invalid_input";
    case TrackStatus::OutOfStroke: return "out_of_stroke";
    case TrackStatus::LengthJump: return "length_jump";
    case TrackStatus::Failed: return "failed";
  }
  return "unknown";
}

Status to_status(TrackStatus status) noexcept {
  switch (status) {
    case TrackStatus::Ok: return Status::Ok;
    case TrackStatus::NearSingular: return Status::NearSingular;
    case TrackStatus::BranchJump: return Status::BranchJump;
    case TrackStatus::Stalled: return Status::Ok;
    case TrackStatus::InvalidInput: return Status::InvalidInput;
    case TrackStatus::OutOfStroke: return Status::Unreachable;
    case TrackStatus::LengthJump: return Status::InvalidInput;
    case TrackStatus::Failed: return Status::MaxIterations;
  }
  return Status::InvalidInput;
}

void validate_tracker_options(const TrackerOptions& o) {
  const int p = static_cast<int>(o.predictor), mp = static_cast<int>(o.monitor_predictor);
  if (p < 0 || p >= kNumPredictors) bad_option("predictor", p, "is not a Predictor");
  if (mp < 1 || mp >= kNumPredictors) bad_option("monitor_predictor", mp, "must extrapolate (not previous)");
  if (o.max_iterations < 1 || o.max_iterations > kMaxTrackerIterations)
    bad_option("max_iterations", o.max_iterations, "must be in [1, 100]");
  if (o.max_solves < 1 || o.max_solves > kMaxTrackerSolves) bad_option("max_solves", o.max_solves, "must be in [1, 8]");
  if (!(o.residual_tolerance > 0.0) || !std::isfinite(o.residual_tolerance))
    bad_option("residual_tolerance", o.residual_tolerance, "must be finite and > 0");
  if (!(o.accept_residual >= o.residual_tolerance) || !std::isfinite(o.accept_residual))
    bad_option("accept_residual", o.accept_residual, "must be finite and >= residual_tolerance");
  if (!(o.near_singular_sigma >= 0.0) || !std::isfinite(o.near_singular_sigma))
    bad_option("near_singular_sigma", o.near_singular_sigma, "must be finite and >= 0");
  if (!(o.agreement_ratio >= 0.0) || !std::isfinite(o.agreement_ratio))
    bad_option("agreement_ratio", o.agreement_ratio, "must be finite and >= 0");
  if (!(o.agreement_floor > 0.0) || !std::isfinite(o.agreement_floor))
    bad_option("agreement_floor", o.agreement_floor, "must be finite and > 0");
  if (!std::isnan(o.max_measurement_step) && !(o.max_measurement_step > 0.0))
    bad_option("max_measurement_step", o.max_measurement_step, "must be > 0 (or NaN for the default)");
  if (o.max_gap < 1) bad_option("max_gap", o.max_gap, "must be >= 1");
  if (o.sigma_iterations < 0 || o.sigma_iterations > kMaxTrackerSigmaIterations)
    bad_option("sigma_iterations", o.sigma_iterations, "must be in [0, 20]");
}

// --- StewartTracker ---
StewartTracker::StewartTracker(const StewartPlatform& platform, const Pose& initial_pose, const TrackerOptions& options)
    : platform_(platform), options_(options) {
  validate_tracker_options(options);
  detail::build_fk_model(platform.base_anchors(), platform.platform_anchors(), platform.min_length(),
                         platform.max_length(), platform.characteristic_length(), false, model_);
  if (!is_rigid_matrix(initial_pose.matrix()))
    throw InvalidGeometry("initial_pose is not a rigid pose (non-finite, or its rotation is not orthonormal with det +1)");
  max_step_ = std::isnan(options.max_measurement_step) ? 0.05 * (platform.max_length() - platform.min_length())
                                                       : options.max_measurement_step;
  reset_state(state_, initial_pose);
}

TrackStatus StewartTracker::update(const LegVector& lengths, TrackResult& out) noexcept {
  const StewartModel model{platform_, model_};
  return track_cycle(model, options_, max_step_, state_, lengths, out);
}

void StewartTracker::set_options(const TrackerOptions& options) {
  validate_tracker_options(options);
  options_ = options;
  max_step_ = std::isnan(options.max_measurement_step) ? 0.05 * (platform_.max_length() - platform_.min_length())
                                                       : options.max_measurement_step;
}

bool StewartTracker::reset(const Pose& pose) noexcept {
  if (!is_rigid_matrix(pose.matrix())) return false;
  reset_state(state_, pose);
  return true;
}

// --- GuidewayTracker ---
GuidewayTracker::GuidewayTracker(const GuidewayHexapod& hexapod, const Pose& initial_pose, const TrackerOptions& options)
    : hexapod_(hexapod), options_(options) {
  validate_tracker_options(options);
  if (!is_rigid_matrix(initial_pose.matrix()))
    throw InvalidGeometry("initial_pose is not a rigid pose (non-finite, or its rotation is not orthonormal with det +1)");
  max_step_ = std::isnan(options.max_measurement_step) ? 0.05 : options.max_measurement_step;
  reset_state(state_, initial_pose);
}

TrackStatus GuidewayTracker::update(const LegVector& sliders, TrackResult& out) noexcept {
  const GuidewayModel model{hexapod_, equivalent_model_};
  return track_cycle(model, options_, max_step_, state_, sliders, out);
}

void GuidewayTracker::set_options(const TrackerOptions& options) {
  validate_tracker_options(options);
  options_ = options;
  max_step_ = std::isnan(options.max_measurement_step) ? 0.05 : options.max_measurement_step;
}

bool GuidewayTracker::reset(const Pose& pose) noexcept {
  if (!is_rigid_matrix(pose.matrix())) return false;
  reset_state(state_, pose);
  return true;
}

}  // namespace hexapod
