#pragma once
// Private helpers shared by the path tracker's sources in this folder.

#include <array>

#include "hexapod/all_solutions/path_tracker.hpp"
#include "all_solutions/lanes.hpp"

namespace hexapod::all_solutions::detail {

using Quat = std::array<Complex, 4>;

// With d = p - b and c = p + b: e p - b e = (-ev.d, e0 d + ev x c), and its adjoint applied to w,
// b w - w p = (wv.d, -w0 d + c x wv). Half the multiplications of two quaternion products.
// Inline: they are the inner loop of the tracker.

/// w = g + e p - b e (quaternion products, p and b pure), given d = p - b, c = p + b.
inline void leg_terms(const Complex* e, const Complex* g, const ComplexPoint& d, const ComplexPoint& c,
                      Quat& w) noexcept {
  w[0] = g[0] - (e[1] * d[0] + e[2] * d[1] + e[3] * d[2]);
  w[1] = g[1] + e[0] * d[0] + (e[2] * c[2] - e[3] * c[1]);
  w[2] = g[2] + e[0] * d[1] + (e[3] * c[0] - e[1] * c[2]);
  w[3] = g[3] + e[0] * d[2] + (e[1] * c[1] - e[2] * c[0]);
}
/// e p - b e (leg_terms with g = 0).
inline void leg_map(const Complex* e, const ComplexPoint& d, const ComplexPoint& c, Quat& w) noexcept {
  w[0] = -(e[1] * d[0] + e[2] * d[1] + e[3] * d[2]);
  w[1] = e[0] * d[0] + (e[2] * c[2] - e[3] * c[1]);
  w[2] = e[0] * d[1] + (e[3] * c[0] - e[1] * c[2]);
  w[3] = e[0] * d[2] + (e[1] * c[1] - e[2] * c[0]);
}
/// b w - w p: half the gradient of w.w with respect to e.
inline void leg_gradient_e(const Quat& w, const ComplexPoint& d, const ComplexPoint& c, Quat& out) noexcept {
  out[0] = w[1] * d[0] + w[2] * d[1] + w[3] * d[2];
  out[1] = -w[0] * d[0] + (c[1] * w[3] - c[2] * w[2]);
  out[2] = -w[0] * d[1] + (c[2] * w[1] - c[0] * w[3]);
  out[3] = -w[0] * d[2] + (c[0] * w[2] - c[1] * w[1]);
}

/// LU with partial pivoting of an 8x8 complex matrix, for several right-hand sides. Real and
/// imaginary parts are stored apart (plain double arithmetic, no complex-number library calls), and
/// L and U are stored by columns, so that the substitutions are vector operations over rows.
/// An 8x8 complex matrix by rows, real and imaginary parts apart: the working array of LuFactor.
struct SplitMatrix {
  alignas(16) double re[8][8], im[8][8];
};

/// The leg parameters d_i = p_i - b_i, c_i = p_i + b_i and L_i^2 by coordinate, the six legs side
/// by side, real and imaginary parts apart: the layout in which evaluate_split runs the six legs as
/// vector lanes.
struct LegTable {
  alignas(16) double dr[3][6], di[3][6], cr[3][6], ci[3][6], lr[6], li[6];
};
LegTable leg_table(const StudyParameters& P) noexcept;

/// evaluate_with_jacobian, with the Jacobian written as a SplitMatrix (the tracker's inner loop);
/// also writes w_i = g + e p_i - b_i e to legs[i] when legs is not null (the tangent needs them).
void evaluate_split(const LegTable& P, const StudyVector& chart, const StudyVector& x, StudyVector& F,
                    SplitMatrix& J_F_x, Quat* legs = nullptr) noexcept;

struct LuFactor {
  /// lr[c][r] + i li[c][r] = L(r, c) for r > c; 0 for r = c even; other entries unused.
  alignas(16) double lr[8][8], li[8][8];
  /// ur[c][r] + i ui[c][r] = U(r, c) for r < c; 0 for r = c odd; other entries unused.
  alignas(16) double ur[8][8], ui[8][8];
  double dr[8], di[8];                    ///< 1 / U(c, c)
  std::array<int, 8> pivot{};
  bool factor(const StudyMatrix& A) noexcept;
  bool factor(SplitMatrix& A) noexcept;  ///< A is overwritten
  void solve(StudyVector& b) const noexcept;  ///< b := A^-1 b
  double inverse_norm_sq() const noexcept;   ///< ||A^-1||_F^2 (the eight solves for the unit vectors)
};

/// The 40 paths of the stored start system (all_solutions/start_system.cpp), those with the most
/// predictor-corrector steps on average first: solve_all tracks them in this order, so that the
/// long paths do not start last and leave the other lanes idle at the end (mean steps 94 for path
/// 2 down to 44 for path 12, over 300 random generic instances drawn as in bench_all_solutions, seed
/// 4242, gamma = polar(1, 2); cross-validated over two halves of them the lane schedule's length
/// shrinks by 1.7 %, on Dietmaier's instance by 5 %). Only the time depends on it, not a result.
/// A regenerated start system needs a new order (or none: solve_all falls back to 0, 1, 2, ... when
/// the size differs).
inline constexpr int kLongPathsFirst[] = {2,  35, 17, 24, 23, 26, 27, 39, 37, 33, 1,  6,  16, 9,
                                          30, 15, 36, 34, 7,  8,  14, 0,  22, 19, 3,  38, 4,  29,
                                          32, 11, 20, 31, 28, 5,  10, 13, 25, 18, 21, 12};

/// The homotopy from start to target with this gamma, in the layout of the lane kernels.
LaneHomotopy lane_homotopy(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                           Complex gamma) noexcept;

/// The nodes of the Hermite predictor and what its weights need of them (hermite_weights in two
/// parts: the tracker sets the nodes once per accepted point and takes the weights per prediction).
struct HermiteNodes {
  int count = 0;
  double nodes[kHistory] = {}, inverse[kHistory][kHistory] = {}, dl[kHistory] = {};  // 1 / (s_j - s_m), l_j'(s_j)
  void set(const double* s, int n) noexcept;                               ///< n <= kHistory distinct nodes
  void weights(double t, double* alpha, double* beta) const noexcept;      ///< as hermite_weights
};

/// Weights of the Hermite predictor through `count` (<= kHistory) distinct nodes with values and derivatives:
/// p(t) = sum_j alpha[j] x_j + beta[j] v_j is the polynomial of degree 2 count - 1 with p(s_j) = x_j,
/// p'(s_j) = v_j (all_solutions/path_tracker.cpp).
void hermite_weights(const double* nodes, int count, double t, double* alpha, double* beta) noexcept;

/// |e.e| / |x|^2: about 1 / (1 + |t|^2) for a pose with translation t (normalised units).
double infinity_measure(const StudyVector& x) noexcept;

/// The refinement of an end point at the target: Newton, at most this many steps, until a relative
/// step below options.end_tolerance; the first step must be below kRefineFirstStep. A nonsingular end
/// point converges quadratically from the tracking accuracy; one whose last step is still above
/// options.end_converged is singular (or on its way to infinity) whatever its condition number says.
/// The tracker runs it in its lanes (all_solutions/path_tracker.cpp), end_path in scalar code.
inline constexpr int kRefineIterations = 4;
inline constexpr double kRefineFirstStep = 1e-2;

/// The end of a path (all_solutions/end_game.cpp): Newton refinement at the target and the
/// classification of the end point. `s` is where the tracker stopped (1: it reached the target).
PathResult end_path(const StudyParameters& target, const StudyVector& chart, const PathTrackerOptions& options,
                    const StudyVector& x, double s, int steps) noexcept;
/// The classification of an end point at the target after its refinement: `x` is the refined point
/// when `refined`, else the unrefined one (which cannot be Finite).
PathResult end_refined(const StudyParameters& target, const StudyVector& chart, const PathTrackerOptions& options,
                       const StudyVector& x, bool refined, int steps) noexcept;

}  // namespace hexapod::all_solutions::detail
