// ForwardKinematics::solve_batch: the default solve of independent rows on eight SIMD lanes
// (fk/newton_lanes.hpp), everything else as the scalar loop.
//
// The lanes run fk/newton.hpp's TestThenStep loop for LengthSO3Problem: the kernels do the
// arithmetic (r, J, the LU and the step; the retraction), this file keeps each lane's counters and
// exits exactly as the scalar loop does, and judges every answer with the scalar finish_fk (the
// same residual_norm, sigma_min and NearSingular test). A lane that finishes takes the next row.
// With compute_sigma_min, the converged rows' sigma_min is computed eight at a time by the lane
// kernel of fk/sigma_lanes.hpp (the scalar normalised_sigma_min's bits; the lanes it does not
// answer, and the rows that end otherwise, by the scalar function), then the NearSingular test.
// The rare lanes the kernels do not reproduce (a non-finite LU diagonal, so3_exp's huge-angle
// branch) are solved again from their guess by the scalar solve.

#include "fk/solve_batch.hpp"

#include <cmath>

#include "fk/formulations.hpp"
#include "fk/newton.hpp"
#include "fk/sigma_lanes.hpp"
#include "fk/so3_retract.hpp"
#include "fk/solve_steps.hpp"
#include "smallest_singular_value.hpp"

namespace hexapod {
namespace detail {

static_assert(fk_lanes::kPivotRatio == kSingularPivotRatio, "the lane kernels test singularity like fk/newton.hpp");
static_assert(fk_lanes::kShortestStrut == kShortestStrut, "the lane kernels test the struts like fk/formulations.hpp");

namespace {

using fk_lanes::kLanes;

Pose lane_pose(const fk_lanes::Iterate& x, int l) noexcept {
  Pose p;
  for (int i = 0; i < 3; ++i) {
    p.translation[i] = x.t[i].v[l];
    for (int j = 0; j < 3; ++j) p.rotation(i, j) = x.R[i][j].v[l];
  }
  return p;
}

void set_lane(const Pose& p, int l, fk_lanes::Iterate& x) noexcept {
  for (int i = 0; i < 3; ++i) {
    x.t[i].v[l] = p.translation[i];
    for (int j = 0; j < 3; ++j) x.R[i][j].v[l] = p.rotation(i, j);
  }
}

void copy_lane(const fk_lanes::Iterate& from, int l, fk_lanes::Iterate& to) noexcept {
  for (int i = 0; i < 3; ++i) {
    to.t[i].v[l] = from.t[i].v[l];
    for (int j = 0; j < 3; ++j) to.R[i][j].v[l] = from.R[i][j].v[l];
  }
}

/// The row a lane is solving, with the scalar loop's settings and counters.
struct Slot {
  bool active = false;
  std::size_t row = 0;
  LegVector q = LegVector::Ones();  ///< geometric lengths
  SolverSettings settings;
  SolverCounters counters;
};

class LaneBatch {
 public:
  LaneBatch(const FkModel& m, const LegVector* lengths, std::size_t count, const Pose* guesses, bool per_row,
            const FkOptions& o, FkResult* results, const fk_lanes::LaneKernels& kernels) noexcept
      : m_(m), lengths_(lengths), count_(count), guesses_(guesses), per_row_(per_row), o_(o), results_(results),
        kernels_(kernels), sigma_kernel_(fk_lanes::sigma_lane_kernel(kernels)) {
    const double length = m.characteristic_length;
    sigma_lanes_ = o.compute_sigma_min && length > 0.0 && std::isfinite(length);
    if (sigma_lanes_) {
      inverse_length_ = 1.0 / length;  // as normalised_sigma_min scales J
      judge_options_ = o;
      judge_options_.compute_sigma_min = false;  // finish_fk leaves sigma_min to flush_sigma()
    }
    for (int i = 0; i < kNumLegs; ++i)
      for (int k = 0; k < 3; ++k) {
        geometry_.base[i][k] = m.base(k, i);
        geometry_.platform[i][k] = m.platform(k, i);
      }
    for (int l = 0; l < kLanes; ++l) {  // idle lanes compute on a harmless copy of row 0's guess
      set_lane(guesses[0], l, x_);
      for (int i = 0; i < kNumLegs; ++i) q_[i].v[l] = 1.0;
    }
  }

  void run() noexcept {
    for (;;) {
      for (int l = 0; l < kLanes; ++l) fill(l);
      if (active_ == 0) return flush_sigma();
      kernels_.step(geometry_, x_, q_, step_);
      bool stepping[kLanes] = {};
      for (int l = 0; l < kLanes; ++l) {
        a_.v[l] = b_.v[l] = 0.0;
        if (slot_[l].active) stepping[l] = test(l);
      }
      kernels_.retract(x_, step_, a_, b_, next_);
      for (int l = 0; l < kLanes; ++l)
        if (stepping[l]) advance(l);
    }
  }

 private:
  const Pose& guess(std::size_t row) const noexcept { return guesses_[per_row_ ? row : 0]; }

  /// Gives a free lane the next row that passes prepare_fk; finishes a lane whose loop bound is
  /// reached (the scalar loop's `for` condition).
  void fill(int l) noexcept {
    for (;;) {
      Slot& s = slot_[l];
      if (!s.active) {
        if (next_row_ >= count_) return;
        const std::size_t row = next_row_++;
        const LegVector q = lengths_[row] - m_.length_offsets;
        if (prepare_fk(m_, q, guess(row), o_, s.settings, results_[row]) != Status::Ok) continue;
        s.active = true;
        s.row = row;
        s.q = q;
        s.counters = SolverCounters{};
        set_lane(guess(row), l, x_);
        for (int i = 0; i < kNumLegs; ++i) q_[i].v[l] = q[i];
        ++active_;
      }
      if (s.counters.iterations < s.settings.max_iterations && s.counters.evaluations < s.settings.max_evaluations)
        return;
      finish(l, SolverExit::MaxIterations, nullptr);
    }
  }

  /// The scalar loop after its Jacobian: true when lane l takes its Newton step.
  bool test(int l) noexcept {
    Slot& s = slot_[l];
    const long long flags = step_.flags[l];
    if (flags & fk_lanes::kNotFinite) return finish(l, SolverExit::NonFinite, nullptr), false;
    s.counters.evaluations += 2;
    if (step_.error.v[l] <= s.settings.residual_tolerance) {
      Evaluation<LengthSO3Problem> at;
      at.valid = true;
      for (int i = 0; i < kNumLegs; ++i) {
        at.r[i] = step_.r[i].v[l];
        for (int j = 0; j < 6; ++j) at.J(i, j) = step_.J[i][j].v[l];
      }
      return finish(l, SolverExit::Converged, &at), false;
    }
    if (flags & fk_lanes::kUnusual) return solve_again(l), false;
    if (flags & (fk_lanes::kSingular | fk_lanes::kStepNotFinite)) return finish(l, SolverExit::Singular, nullptr), false;
    // so3_retract's coefficients; false for so3_exp's huge-angle branch, which the kernels do not have.
    if (!so3_exp_coefficients(step_.theta2.v[l], a_.v[l], b_.v[l])) return solve_again(l), false;
    return true;
  }

  /// The scalar loop after its step: accept the next iterate, or stop.
  void advance(int l) noexcept {
    Slot& s = slot_[l];
    copy_lane(next_, l, x_);  // finite, as the scalar loop knows (is_finite_step in fk/newton.hpp)
    ++s.counters.iterations;
    if (step_.dx_norm.v[l] <= s.settings.step_tolerance) {  // stalled: the residual at the new iterate
      const LengthSO3Problem problem{m_, s.q};
      Vector6d r;
      if (!problem.residual(lane_pose(x_, l), r)) return finish(l, SolverExit::NonFinite, nullptr);
      ++s.counters.evaluations;
      finish(l, stalled_exit(problem.error(r), s.settings), nullptr);
    }
  }

  void finish(int l, SolverExit exit, const Evaluation<LengthSO3Problem>* at_answer) noexcept {
    Slot& s = slot_[l];
    if (sigma_lanes_ && at_answer != nullptr) {  // converged: J is on lane l of step_
      finish_fk(m_, s.q, lane_pose(x_, l), exit, s.counters, judge_options_, results_[s.row], at_answer);
      queue_sigma(l, s.row);
    } else {
      finish_fk(m_, s.q, lane_pose(x_, l), exit, s.counters, o_, results_[s.row], at_answer);
    }
    s.active = false;
    --active_;
  }

  /// Keeps lane l's Jacobian for the sigma_min of row `row`; eight kept: flush_sigma().
  void queue_sigma(int l, std::size_t row) noexcept {
    for (int i = 0; i < kNumLegs; ++i)
      for (int j = 0; j < 6; ++j) sigma_J_[i][j].v[queued_] = step_.J[i][j].v[l];
    sigma_row_[queued_++] = row;
    if (queued_ == kLanes) flush_sigma();
  }

  /// sigma_min and the NearSingular test of the queued rows (finish_fk's last step).
  void flush_sigma() noexcept {
    if (queued_ == 0) return;
    for (int k = queued_; k < kLanes; ++k)  // unused lanes: a copy of the first
      for (int i = 0; i < kNumLegs; ++i)
        for (int j = 0; j < 6; ++j) sigma_J_[i][j].v[k] = sigma_J_[i][j].v[0];
    fk_lanes::Lanes sigma;
    bool answered[kLanes];
    sigma_kernel_.sigma_min(sigma_J_, inverse_length_, sigma, answered);
    for (int k = 0; k < queued_; ++k) {
      FkResult& out = results_[sigma_row_[k]];
      if (answered[k]) {
        out.sigma_min = sigma.v[k];
      } else {
        Matrix6d J;
        for (int i = 0; i < kNumLegs; ++i)
          for (int j = 0; j < 6; ++j) J(i, j) = sigma_J_[i][j].v[k];
        out.sigma_min = normalised_sigma_min(J, m_.characteristic_length);
      }
      if (out.status == Status::Ok && out.sigma_min < o_.near_singular_sigma) out.status = Status::NearSingular;
    }
    queued_ = 0;
  }

  void solve_again(int l) noexcept {
    Slot& s = slot_[l];
    solve_fk(m_, s.q, guess(s.row), o_, results_[s.row]);
    s.active = false;
    --active_;
  }

  const FkModel& m_;
  const LegVector* lengths_;
  std::size_t count_;
  const Pose* guesses_;
  bool per_row_;
  const FkOptions& o_;
  FkResult* results_;
  const fk_lanes::LaneKernels& kernels_;
  const fk_lanes::SigmaLaneKernel& sigma_kernel_;
  bool sigma_lanes_ = false;  ///< converged rows get their sigma_min from sigma_kernel_
  double inverse_length_ = 1.0;
  FkOptions judge_options_;  ///< o_ without sigma_min (sigma_lanes_)
  fk_lanes::Lanes sigma_J_[kNumLegs][6];
  std::size_t sigma_row_[kLanes] = {};
  int queued_ = 0;
  fk_lanes::Geometry geometry_;
  fk_lanes::Iterate x_, next_;
  fk_lanes::Lanes q_[kNumLegs], a_, b_;
  fk_lanes::LaneStep step_;
  Slot slot_[kLanes];
  std::size_t next_row_ = 0;
  int active_ = 0;
};

}  // namespace

bool lanes_support(const FkOptions& o) noexcept {
#if defined(HEXAPOD_FK_LANES)
  return o.formulation == Formulation::LengthSO3 && o.algorithm == Algorithm::NewtonRaphson;
#else
  (void)o;
  return false;
#endif
}

void solve_batch(const FkModel& m, const LegVector* lengths, std::size_t count, const Pose* initial_guesses,
                 BatchGuesses guesses, const FkOptions& o, FkResult* results,
                 const fk_lanes::LaneKernels* kernels) noexcept {
  if (count == 0) return;
  if (kernels != nullptr && guesses != BatchGuesses::WarmStart && lanes_support(o)) {
    LaneBatch(m, lengths, count, initial_guesses, guesses == BatchGuesses::PerRow, o, results, *kernels).run();
    return;
  }
  Pose previous = initial_guesses[0];
  for (std::size_t k = 0; k < count; ++k) {
    const Pose guess = guesses == BatchGuesses::PerRow ? initial_guesses[k] : previous;
    solve_fk(m, LegVector(lengths[k] - m.length_offsets), guess, o, results[k]);
    if (guesses == BatchGuesses::WarmStart) previous = has_answer(results[k].status) ? results[k].T_base_platform : guess;
  }
}

}  // namespace detail

void ForwardKinematics::solve_batch(const LegVector* lengths, std::size_t count, const Pose* initial_guesses,
                                    BatchGuesses guesses, FkResult* results) const noexcept {
  solve_batch(lengths, count, initial_guesses, guesses, options_, results);
}

void ForwardKinematics::solve_batch(const LegVector* lengths, std::size_t count, const Pose* initial_guesses,
                                    BatchGuesses guesses, const FkOptions& options,
                                    FkResult* results) const noexcept {
  detail::solve_batch(model_, lengths, count, initial_guesses, guesses, options, results,
                      &detail::fk_lanes::fk_lane_kernels());
}

}  // namespace hexapod
