// Predictor-corrector path tracking for the parameter homotopy (see all_solutions/path_tracker.hpp),
// eight paths at a time: every path owns a lane of the numerical kernels (all_solutions/lanes.hpp),
// and a lane whose path ends takes the next one. The control below runs per lane; all arithmetic on
// the paths' points runs on all lanes at once.
//
// Predictor: Hermite extrapolation through the last three accepted points and their tangents
// dx/ds = -F_x^-1 F_s (degree 5; degree 3 with two points, 1 with one). Corrector: up to three Newton
// steps at the new s, which must contract; the tangent comes from the last factorisation. Step size:
// from the first correction (the predictor error, O(h^(2m)) with m points), halved on a rejected
// step. At s = 1 the end game's Newton refinement runs in the lanes too; the classification of the
// end point is scalar (all_solutions/end_game.cpp). Allocation-free: fixed-size types only.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "all_solutions/path_tracker_internal.hpp"
#include "all_solutions/lanes.hpp"

namespace hexapod::all_solutions {

void detail::HermiteNodes::set(const double* s, int n) noexcept {
  count = n;
  for (int j = 0; j < n; ++j) nodes[j] = s[j];
  // One division per pair of nodes: 1 / (s_m - s_j) = -(1 / (s_j - s_m)) exactly.
  for (int j = 0; j < n; ++j)
    for (int m = j + 1; m < n; ++m) {
      inverse[j][m] = 1.0 / (nodes[j] - nodes[m]);
      inverse[m][j] = -inverse[j][m];
    }
  for (int j = 0; j < n; ++j) {
    double d = 0.0;  // l_j'(s_j)
    for (int m = 0; m < n; ++m)
      if (m != j) d += inverse[j][m];
    dl[j] = d;
  }
}

void detail::HermiteNodes::weights(double t, double* alpha, double* beta) const noexcept {
  // The cardinal basis of Hermite interpolation: with the Lagrange basis polynomial l_j of the nodes,
  // alpha_j = (1 - 2 (t - s_j) l_j'(s_j)) l_j(t)^2 and beta_j = (t - s_j) l_j(t)^2.
  for (int j = 0; j < count; ++j) {
    double l = 1.0;  // l_j(t)
    for (int m = 0; m < count; ++m)
      if (m != j) l *= (t - nodes[m]) * inverse[j][m];
    const double l2 = l * l;
    alpha[j] = (1.0 - 2.0 * (t - nodes[j]) * dl[j]) * l2;
    beta[j] = (t - nodes[j]) * l2;
  }
}

void detail::hermite_weights(const double* nodes, int count, double t, double* alpha, double* beta) noexcept {
  HermiteNodes h;
  h.set(nodes, count);
  h.weights(t, alpha, beta);
}

namespace {

using detail::kHistory;
using detail::kLanes;
using detail::Lanes;
using detail::StudyLanes;

// The scalar state of one lane; its points live in the lane's column of `Lanes` arrays.
struct LaneControl {
  enum class Phase { Idle, Start, Predict, Correct, Refine };
  Phase phase = Phase::Idle;
  std::size_t path = 0;
  double s = 0.0, h = 0.0, s1 = 0.0;  // accepted s, step size, s being corrected towards
  double first = 0.0, last = 0.0;     // first and latest relative correction of this step
  int iteration = 0, steps = 0;
  int count = 0, newest = kHistory - 1;  // history: ring of accepted points
  double history_s[kHistory] = {};
  int slots[kHistory] = {};      // the history slots in use, newest first
  detail::HermiteNodes nodes;    // their s, with what the predictor's weights need of them
};

// The cube root of r in [0.2, 20]: an estimate from the exponent bits (within 6 %) and two Halley
// steps (cubic convergence: below 2e-12). libm's cbrt, with its frexp / ldexp calls, was 5 % of a
// solve.
double cube_root(double r) noexcept {
  std::uint64_t bits;
  std::memcpy(&bits, &r, sizeof bits);
  bits = bits / 3 + (std::uint64_t{682} << 52);  // exponent / 3: 682 = (2/3) x the exponent bias
  double z;
  std::memcpy(&z, &bits, sizeof z);
  for (int k = 0; k < 2; ++k) {
    const double z3 = z * z * z;
    z *= (z3 + 2.0 * r) / (2.0 * z3 + r);
  }
  return z;
}

// The step-size factor clamp(0.8 y^(1/n), 0.5, 2) for the predictor orders n = 2, 4, 6, without
// pow or cbrt (y^(1/6) only where the clamp does not act).
double step_factor(double y, int n) noexcept {
  const double r = std::sqrt(y);
  if (n == 2) return std::clamp(0.8 * r, 0.5, 2.0);
  if (n == 4) return std::clamp(0.8 * std::sqrt(r), 0.5, 2.0);
  constexpr double low = 0.625 * 0.625 * 0.625, high = 2.5 * 2.5 * 2.5;  // (0.5 / 0.8)^3, (2 / 0.8)^3
  if (!(r > low)) return 0.5;
  if (r >= high) return 2.0;
  return std::clamp(0.8 * cube_root(r), 0.5, 2.0);
}

StudyVector lane_point(const StudyLanes& x, int l) noexcept {
  StudyVector y;
  for (int k = 0; k < 8; ++k) y[k] = Complex(x[k].re[l], x[k].im[l]);
  return y;
}
void set_lane(StudyLanes& x, int l, const StudyVector& y) noexcept {
  for (int k = 0; k < 8; ++k) {
    x[k].re[l] = y[k].real();
    x[k].im[l] = y[k].imag();
  }
}

class LaneTracker {
 public:
  LaneTracker(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart, Complex gamma,
              const StudyVector* x0, PathResult* results, std::size_t count, const PathTrackerOptions& options) noexcept
      : H_(detail::lane_homotopy(start, target, chart, gamma)),
        chart_(chart),
        x0_(x0),
        results_(results),
        count_(count),
        options_(options) {
    // The parameters at s = 1 as the end game sees them: tau(1) = 1 exactly.
    for (int i = 0; i < 6; ++i) {
      target_.base[i] = start.base[i] + (target.base[i] - start.base[i]);
      target_.platform[i] = start.platform[i] + (target.platform[i] - start.platform[i]);
      target_.length_sq[i] = start.length_sq[i] + (target.length_sq[i] - start.length_sq[i]);
    }
  }

  void run() noexcept {
    for (int l = 0; l < kLanes; ++l) load(l);
    while (std::any_of(lanes_, lanes_ + kLanes, [](const LaneControl& c) { return c.phase != Phase::Idle; })) {
      predict();
      Lanes correcting{};
      for (int l = 0; l < kLanes; ++l)
        correcting[l] = lanes_[l].phase == Phase::Correct || lanes_[l].phase == Phase::Refine;
      kernels_.step(H_, x_, s_, step_);
      kernels_.copy(correcting, step_.x_next, x_);
      for (int l = 0; l < kLanes; ++l) control(l);
    }
  }

 private:
  using Phase = LaneControl::Phase;

  // Lane l takes the next path (phase Start: the tangent at x0), or idles on a harmless point.
  void load(int l) noexcept {
    LaneControl& c = lanes_[l];
    c = LaneControl{};
    for (int m = 0; m < kHistory; ++m) {  // stale points would meet zero weights: keep them finite
      for (int k = 0; k < 8; ++k) {
        history_x_[m][k].re[l] = history_x_[m][k].im[l] = 0.0;
        history_v_[m][k].re[l] = history_v_[m][k].im[l] = 0.0;
      }
    }
    s_[l] = 0.0;
    if (next_ >= count_) {
      if (count_ > 0) set_lane(x_, l, x0_[0]);
      return;
    }
    c.path = next_++;
    c.phase = Phase::Start;
    c.h = options_.initial_step;
    set_lane(x_, l, x0_[c.path]);
  }

  void finish(int l, PathResult result) noexcept {
    results_[lanes_[l].path] = result;
    load(l);
  }

  // Lanes that accepted or rejected a step get their next predicted point in x_.
  void predict() noexcept {
    Lanes alpha[kHistory] = {}, beta[kHistory] = {}, flag = {};
    bool any = false;
    for (int l = 0; l < kLanes; ++l) {
      LaneControl& c = lanes_[l];
      if (c.phase != Phase::Predict) continue;
      if (c.steps >= options_.max_steps || c.h < options_.min_step) {  // stalled at the last accepted point
        finish(l, detail::end_path(target_, chart_, options_, lane_point(history_x_[c.newest], l), c.s, c.steps));
        continue;  // the lane is now idle or at the start of its next path
      }
      ++c.steps;
      c.h = std::min(c.h, 1.0 - c.s);
      c.s1 = (c.s + c.h >= 1.0) ? 1.0 : c.s + c.h;
      c.iteration = 0;
      c.phase = Phase::Correct;
      s_[l] = c.s1;
      // The predictor's weights for the history slots in use (newest first), zero for the others.
      double a[kHistory], b[kHistory];
      c.nodes.weights(c.s1, a, b);
      for (int j = 0; j < c.count; ++j) {
        alpha[c.slots[j]][l] = a[j];
        beta[c.slots[j]][l] = b[j];
      }
      flag[l] = 1.0;
      any = true;
    }
    if (any) kernels_.predict(history_x_, history_v_, alpha, beta, flag, x_);
  }

  // x_ and the tangent of lane l go to its history (lane by lane: about three lanes of eight accept
  // per kernel call, fewer moves than masked copies of all lanes).
  void push_history(int l, double s) noexcept {
    LaneControl& c = lanes_[l];
    c.newest = (c.newest + 1) % kHistory;
    c.count = std::min(c.count + 1, kHistory);
    c.history_s[c.newest] = s;
    // The nodes change only here: what the weights need of them is computed once for all the
    // predictions from them (and off the path from the control to the next kernel call).
    double nodes[kHistory];
    for (int j = 0; j < c.count; ++j) {
      c.slots[j] = (c.newest + kHistory - j) % kHistory;
      nodes[j] = c.history_s[c.slots[j]];
    }
    c.nodes.set(nodes, c.count);
    StudyLanes& hx = history_x_[c.newest];
    StudyLanes& hv = history_v_[c.newest];
    for (int k = 0; k < 8; ++k) {
      hx[k].re[l] = x_[k].re[l];
      hx[k].im[l] = x_[k].im[l];
      hv[k].re[l] = step_.v[k].re[l];
      hv[k].im[l] = step_.v[k].im[l];
    }
  }

  void control(int l) noexcept {
    LaneControl& c = lanes_[l];
    if (c.phase == Phase::Idle) return;
    const double r = step_.relative[l];
    if (c.phase == Phase::Refine) {
      refine(l, r);
      return;
    }
    if (c.phase == Phase::Start) {
      if (!std::isfinite(r)) {  // F_x singular at the start point
        PathResult result;
        result.x = x0_[c.path];
        finish(l, result);
        return;
      }
      push_history(l, 0.0);
      c.phase = Phase::Predict;
      return;
    }
    // Corrector: the kernel ran Newton at s1 (x_ holds the corrected point); the first correction
    // measures the predictor error.
    bool ok = std::isfinite(r), converged = false;
    if (c.iteration == 0) {
      c.first = r;
      ok = ok && r <= options_.max_first_correction;
      converged = r <= options_.single_newton_tolerance;
    } else if (r > 0.25 * c.last && r > 1e-13) {
      ok = false;  // not contracting: we are not in the basin of this path
    } else {
      // Quadratic convergence: the next correction, i.e. the error left after this one, would be
      // about r (r / last)^2.
      const double q = r / c.last;
      converged = r * q * q <= options_.corrector_tolerance;
    }
    c.last = r;
    ++c.iteration;
    if (ok && !converged && c.iteration < 3) return;  // another Newton step at s1
    if (!ok || !converged) {
      c.h *= 0.5;
      c.phase = Phase::Predict;
      return;
    }
    // Accepted; the tangent at the new point is that of the last factorisation.
    const int order = 2 * c.count;
    const double dh = c.s1 - c.s;
    c.s = c.s1;
    push_history(l, c.s);
    // e.e -> 0 close to the target: the pose runs to infinity. (Earlier on, a complex path may pass
    // close to the null cone e.e = 0 and come back.)
    if (c.s > 0.999 && detail::infinity_measure(lane_point(x_, l)) < 1e-5 * options_.infinity_ratio) {
      PathResult result;
      result.x = lane_point(x_, l);
      result.end = PathEnd::AtInfinity;
      result.steps = c.steps;
      finish(l, result);
      return;
    }
    if (c.s >= 1.0) {  // the end game's refinement runs in the lanes too (x_ = the accepted point)
      c.iteration = 0;
      c.phase = Phase::Refine;
      return;
    }
    const double factor = c.first > 0.0 ? step_factor(options_.predictor_target / c.first, order) : 2.0;
    c.h = std::min(dh * factor, options_.max_step);
    c.phase = Phase::Predict;
  }

  // Newton at s = 1 (the kernel ran it; x_ holds the new point): detail::end_path's refinement, in the
  // lanes instead of the scalar LU (a twentieth of a solve). The accepted point is the newest in the
  // history.
  void refine(int l, double r) noexcept {
    LaneControl& c = lanes_[l];
    const int k = c.iteration++;
    const bool failed = !std::isfinite(r) || (k == 0 && r > detail::kRefineFirstStep);
    if (!failed && r > options_.end_tolerance && c.iteration < detail::kRefineIterations) return;
    const bool refined = !failed && r <= options_.end_converged;
    const StudyVector x = refined ? lane_point(x_, l) : lane_point(history_x_[c.newest], l);
    finish(l, detail::end_refined(target_, chart_, options_, x, refined, c.steps));
  }

  const detail::LaneKernels& kernels_ = detail::lane_kernels();
  detail::LaneHomotopy H_;
  StudyParameters target_;
  const StudyVector& chart_;
  const StudyVector* x0_;
  PathResult* results_;
  std::size_t count_, next_ = 0;
  const PathTrackerOptions& options_;
  LaneControl lanes_[kLanes];
  StudyLanes x_ = {};  // the point each lane's kernel call evaluates at
  Lanes s_ = {};
  StudyLanes history_x_[kHistory] = {}, history_v_[kHistory] = {};
  detail::LaneStep step_ = {};
};

}  // namespace

void track_paths(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart, Complex gamma,
                 const StudyVector* x0, PathResult* results, std::size_t count,
                 const PathTrackerOptions& options) noexcept {
  LaneTracker(start, target, chart, gamma, x0, results, count, options).run();
}

const char* path_tracker_kernels() noexcept { return detail::lane_kernels().instructions; }

PathResult track_path(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                      Complex gamma, const StudyVector& x0, const PathTrackerOptions& options) noexcept {
  PathResult result;
  track_paths(start, target, chart, gamma, &x0, &result, 1, options);
  return result;
}

}  // namespace hexapod::all_solutions
