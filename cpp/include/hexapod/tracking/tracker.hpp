#pragma once
// Real-time pose tracking: one forward-kinematics solve per control cycle, seeded by a prediction,
// with a monitor that says when the answer cannot be trusted (PAPER.md 3.4-3.5).
//
//   StewartTracker tracker(platform, T_start);          // set-up: may allocate
//   TrackResult r;
//   tracker.update(measured_lengths, r);                // every cycle: bounded, no allocation
//   if (r.status == TrackStatus::Ok) use(r.T_base_platform);
//
// Each cycle: (1) check the measurement (NaN, stroke, jump, stalled sensor); (2) predict the pose
// from the last three answers (predictor.hpp); (3) solve FK from the prediction: Newton on SO(3)
// with the FK's length formulation and the FK's Newton (Formulation::LengthSO3: the same residuals,
// Jacobian, update and iteration code, cpp/src/fk/newton.hpp), always at least one step, keeping
// the step's LU factors for the monitor; (4) monitor: residual, sigma_min of J (the warning light
// for a division point) and whether the step taken agrees with the predicted motion.
//
// Branch keeping (our design; the paper's "empirical algorithm" is lost), see docs/tracking/README.md:
// a division point is a fold of the length map, where the true branch and its mirror image merge.
// Past it, a solve started at the previous answer tends to come back on the mirror branch: the
// path reverses its component along the singular direction, a kink that a smooth motion never has.
// So the monitor predicts the pose independently of the seed (monitor_predictor) and measures the
// disagreement d = |answer - prediction| (rotations scaled by the characteristic length) against
// the predicted step s = |prediction - previous answer|: a jump is suspected when
// d > agreement_ratio * s + agreement_floor * L. The first three cycles after a reset are not
// judged (no motion history). When guard_branch is on and a jump is suspected or
// sigma_min is below near_singular_sigma, the tracker re-solves from alternative seeds (the
// monitor's prediction; that prediction reflected away from the rejected answer; the prediction
// moved both ways along the singular direction) and keeps the candidate closest to the prediction.
// If two distinct candidates fit, the branch is ambiguous (NearSingular). If none fits, the
// answer is BranchJump, and (latch_branch_jump) every later cycle stays BranchJump until reset():
// after a possible jump the tracker cannot know its branch from lengths alone.

#include <cstdint>
#include <limits>

#include "hexapod/fk/model.hpp"
#include "hexapod/fk/options.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/tracking/predictor.hpp"

namespace hexapod {

/// Per-cycle verdict. Non-negative: an answer was produced; negative: the measurement was rejected
/// and the answer is the last good pose (held), not a new solution.
enum class TrackStatus : int {
  Ok = 0,
  NearSingular = 1,   ///< sigma_min below near_singular_sigma: the branch is ambiguous here
  BranchJump = 2,     ///< the answer disagrees with the predicted motion (or a jump was latched)
  Stalled = 3,        ///< measurement repeated bit for bit while the platform was moving: pose held
  InvalidInput = -1,  ///< NaN/Inf in the measurement
  OutOfStroke = -2,   ///< a length outside [min_length, max_length] (a slider outside [0, 1])
  LengthJump = -3,    ///< the measurement moved more than max_measurement_step allows since the last good one
  Failed = -4,        ///< no candidate converged within the bounds
};

/// A short stable name ("ok", "near_singular", ...). Real-time safe: no allocation, no exceptions.
const char* to_string(TrackStatus status) noexcept;
constexpr bool has_answer(TrackStatus status) noexcept { return static_cast<int>(status) >= 0; }
/// The library-wide Status closest to a TrackStatus. Real-time safe: no allocation, no exceptions.
Status to_status(TrackStatus status) noexcept;

/// Hard caps of the per-cycle loops. validate_tracker_options() refuses options beyond them, and
/// update() clamps to them as well, so the work bound of a cycle holds whatever the options hold.
inline constexpr int kMaxTrackerIterations = 100;     ///< TrackerOptions::max_iterations in [1, 100]
inline constexpr int kMaxTrackerSolves = 8;           ///< TrackerOptions::max_solves in [1, 8]
inline constexpr int kMaxTrackerSigmaIterations = 20; ///< TrackerOptions::sigma_iterations in [0, 20]

struct TrackerOptions {
  Predictor predictor = Predictor::Quadratic;          ///< the seed of the first solve
  Predictor monitor_predictor = Predictor::Quadratic;  ///< the motion the answer is checked against
  bool guard_branch = true;        ///< re-solve from alternative seeds when the monitor warns
  bool latch_branch_jump = true;   ///< stay BranchJump after an unresolved jump, until reset()
  int max_iterations = 6;          ///< Newton iterations per solve
  int max_solves = 4;              ///< solves per cycle (1 + alternatives); bounds the work
  double residual_tolerance = 1e-14;  ///< converged when max |residual| <= this * max(1, longest strut)
  /// A solve that ran out of iterations still counts when its residual is below this (relative):
  /// Newton converges only linearly at a division point.
  double accept_residual = 1e-9;
  /// Normalised sigma_min (rotation columns / characteristic length) below which the cycle is
  /// NearSingular and the guard looks for a second branch.
  double near_singular_sigma = 2e-3;
  double agreement_ratio = 0.25;   ///< allowed disagreement, fraction of the predicted step s
  /// Absolute part of it, times the characteristic length L: must exceed the prediction error of a
  /// smooth motion (quadratic monitor: jerk * T^3; from rest: acceleration * T^2 / 2) and the
  /// sensor noise. 1e-5 L suits both studies here (T = 1 ms).
  double agreement_floor = 1e-5;
  /// Largest accepted change of a measured value per cycle (length units; slider parameter for
  /// guideways); the allowance grows with every rejected cycle. NaN = 5% of the stroke (of [0, 1]).
  double max_measurement_step = std::numeric_limits<double>::quiet_NaN();
  /// Gaps (rejected or stalled cycles) longer than this restart the prediction from the last pose.
  int max_gap = 10;
  /// Inverse-iteration steps for the sigma_min estimate (warm-started across cycles).
  int sigma_iterations = 1;
};

struct TrackResult {
  Pose T_base_platform{};          ///< the answer (or the held pose when status < 0)
  TrackStatus status = TrackStatus::Failed;
  Pose prediction{};               ///< the monitor's predicted pose for this cycle
  int iterations = 0;              ///< Newton iterations, all solves of this cycle
  int solves = 0;                  ///< FK solves this cycle (0 when the measurement was rejected)
  int candidates = 0;              ///< distinct converged candidates that fit the prediction
  double residual_norm = 0.0;      ///< max length residual of the answer
  /// Normalised sigma_min of J_q_x at the last Newton iterate (one step from the answer): an upper-bound
  /// estimate by one warm-started inverse iteration, the exact SVD value below 4 * near_singular_sigma.
  double sigma_min = 0.0;
  double disagreement = 0.0;       ///< d = |answer - prediction|
  double allowed_disagreement = 0.0;  ///< agreement_ratio * s + agreement_floor
};

namespace detail {
/// The tracking state shared by both hexapod types. Fixed size.
struct TrackerState {
  PoseHistory history;
  LegVector last_measurement = LegVector::Constant(std::numeric_limits<double>::quiet_NaN());
  LegVector last_good_measurement = LegVector::Constant(std::numeric_limits<double>::quiet_NaN());
  Vector6d singular_direction = Vector6d::Unit(0);  ///< warm start of the sigma_min estimate
  std::int64_t gap = 0;  ///< cycles since the last accepted measurement (64-bit: no overflow at any rate)
  int accepted = 0;                                 ///< answers accepted since the last reset
  bool latched_jump = false;
  bool stalled = false;                             ///< inside a run of repeated measurements
};
}  // namespace detail

/// Tracker for the standard Stewart platform: measured strut lengths -> pose. The solver is the FK's
/// Newton on SO(3) (fk/options.hpp Formulation::LengthSO3) on the FK's precomputed model of the
/// platform (fk/model.hpp).
class StewartTracker {
 public:
  /// Set-up path: validates the options (InvalidGeometry naming the field) and starts at a known pose.
  StewartTracker(const StewartPlatform& platform, const Pose& initial_pose, const TrackerOptions& options = {});

  /// One control cycle. Writes `out` completely and returns out.status.
  /// Real-time safe: no allocation, no exceptions. Work bound: max_solves * max_iterations Newton
  /// iterations (default 4 * 6 = 24; never more than 4 * kMaxTrackerIterations, whatever the
  /// options), at most two 6x6 SVDs (only when sigma_min is near the
  /// threshold), plus a constant. Measured: 2 on the industrial benchmark, 19 on movement B.
  TrackStatus update(const LegVector& lengths, TrackResult& out) noexcept;
  /// Restarts from a known pose (clears the history, the gap and a latched jump). Returns false and
  /// keeps the current state when the pose is not rigid (non-finite, or not a rotation within 1e-6).
  /// Real-time safe: no allocation, no exceptions.
  bool reset(const Pose& pose) noexcept;

  const TrackerOptions& options() const noexcept { return options_; }
  /// Set-up path: validates (InvalidGeometry naming the field; the tracker is unchanged then) and
  /// replaces the options; the tracking state is kept.
  void set_options(const TrackerOptions& options);
  const StewartPlatform& platform() const noexcept { return platform_; }
  /// The last accepted answer.
  const Pose& pose() const noexcept { return state_.history[0]; }

 private:
  StewartPlatform platform_;
  detail::FkModel model_;  ///< the FK's precomputed geometry (what the Newton solves read)
  TrackerOptions options_;
  double max_step_;
  detail::TrackerState state_;
};

/// Tracker for the guideway hexapod: measured slider parameters s in [0, 1] -> pose.
/// The FK is the equivalent 6-6 of those slider positions, every strut of length l.
class GuidewayTracker {
 public:
  GuidewayTracker(const GuidewayHexapod& hexapod, const Pose& initial_pose, const TrackerOptions& options = {});
  /// One control cycle, as StewartTracker::update. Real-time safe: no allocation, no exceptions.
  TrackStatus update(const LegVector& sliders, TrackResult& out) noexcept;
  /// As StewartTracker::reset. Real-time safe: no allocation, no exceptions.
  bool reset(const Pose& pose) noexcept;

  const TrackerOptions& options() const noexcept { return options_; }
  /// As StewartTracker::set_options.
  void set_options(const TrackerOptions& options);
  const GuidewayHexapod& hexapod() const noexcept { return hexapod_; }
  const Pose& pose() const noexcept { return state_.history[0]; }

 private:
  GuidewayHexapod hexapod_;
  TrackerOptions options_;
  detail::FkModel equivalent_model_;  ///< the equivalent 6-6 of the current sliders, rebuilt each cycle
  double max_step_;
  detail::TrackerState state_;
};

/// Set-up path: validates tracker options; throws InvalidGeometry naming the field and value.
void validate_tracker_options(const TrackerOptions& options);

}  // namespace hexapod
