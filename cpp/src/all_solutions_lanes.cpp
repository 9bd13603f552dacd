// The path tracker's arithmetic on eight paths at once (see all_solutions_lanes.hpp): the Study
// system F, its Jacobian F_x and F_s = dF/ds at each lane's (x, s) with one Gaussian elimination
// with partial pivoting per lane for the Newton step and the tangent (lane_step), the predictor
// (lane_predict) and lane-wise copies.
//
// Each is compiled three times (x86-64-v4 = AVX-512, v3 = AVX2 + FMA, and the baseline) and the
// loader picks the best one the CPU runs (GCC / Clang target_clones, an ELF ifunc). The sanitizer
// and fuzzing builds, and compilers or platforms without ifuncs, get the baseline only.

#include <cmath>
#include <limits>

#include "all_solutions_lanes.hpp"

#if defined(__x86_64__) && defined(__linux__) && !defined(__AVX512F__) && !defined(__SANITIZE_ADDRESS__)
#if defined(__has_feature)
#if !__has_feature(address_sanitizer)
#define HEXAPOD_LANE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#else
#define HEXAPOD_LANE_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#endif
#endif
#ifndef HEXAPOD_LANE_CLONES
#define HEXAPOD_LANE_CLONES
#endif

// Vector arguments of the always-inlined helpers below never cross a call: no ABI question.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace hexapod::all_solutions::detail {

LaneHomotopy lane_homotopy(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                           Complex gamma) noexcept {
  LaneHomotopy H;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Complex d0 = start.platform[i][k] - start.base[i][k], c0 = start.platform[i][k] + start.base[i][k];
      const Complex d1 = target.platform[i][k] - target.base[i][k], c1 = target.platform[i][k] + target.base[i][k];
      H.d0r[i][k] = d0.real();
      H.d0i[i][k] = d0.imag();
      H.ddr[i][k] = (d1 - d0).real();
      H.ddi[i][k] = (d1 - d0).imag();
      H.c0r[i][k] = c0.real();
      H.c0i[i][k] = c0.imag();
      H.dcr[i][k] = (c1 - c0).real();
      H.dci[i][k] = (c1 - c0).imag();
    }
    H.l0r[i] = start.length_sq[i].real();
    H.l0i[i] = start.length_sq[i].imag();
    H.dlr[i] = (target.length_sq[i] - start.length_sq[i]).real();
    H.dli[i] = (target.length_sq[i] - start.length_sq[i]).imag();
  }
  for (int k = 0; k < 8; ++k) {
    H.ar[k] = chart[k].real();
    H.ai[k] = chart[k].imag();
  }
  H.gamma_r = gamma.real();
  H.gamma_i = gamma.imag();
  return H;
}

namespace {

using CL = ComplexLanes;
using Mask = decltype(Lanes{} < Lanes{});

#define HEXAPOD_LANE_INLINE [[gnu::always_inline]] inline

HEXAPOD_LANE_INLINE Lanes splat(double v) noexcept { return Lanes{} + v; }
HEXAPOD_LANE_INLINE CL operator+(const CL& a, const CL& b) noexcept { return {a.re + b.re, a.im + b.im}; }
HEXAPOD_LANE_INLINE CL operator-(const CL& a, const CL& b) noexcept { return {a.re - b.re, a.im - b.im}; }
HEXAPOD_LANE_INLINE CL operator-(const CL& a) noexcept { return {-a.re, -a.im}; }
HEXAPOD_LANE_INLINE CL operator*(const CL& a, const CL& b) noexcept {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
HEXAPOD_LANE_INLINE CL twice(const CL& a) noexcept { return {a.re + a.re, a.im + a.im}; }
/// a times the complex constant (r + i m), the same on every lane.
HEXAPOD_LANE_INLINE CL times(const CL& a, double r, double m) noexcept {
  return {a.re * r - a.im * m, a.re * m + a.im * r};
}
/// (r0 + i m0) + t (r + i m): a leg parameter at tau = t.
HEXAPOD_LANE_INLINE CL along(double r0, double m0, const CL& t, double r, double m) noexcept {
  return {r0 + t.re * r - t.im * m, m0 + t.re * m + t.im * r};
}
HEXAPOD_LANE_INLINE CL select(const Mask& m, const CL& a, const CL& b) noexcept {
  return {m ? a.re : b.re, m ? a.im : b.im};
}

constexpr int kRows = 8, kColumns = 10;  // F_x | -F | -F_s
constexpr double kThreshold = 0.1;
// The order of rows and unknowns in the elimination: legs, chart, Study quadric; g before e. Any
// order gives the same solution; this one has the largest diagonal entries most often (a swap on
// any lane costs the swap on all of them): half the swaps of the natural order on the Dietmaier paths.
constexpr int kLegRow = 0, kChartRow = 6, kStudyRow = 7;
constexpr int kG = 0, kE = 4;  // first columns of g and e
constexpr int column(int k) { return k < 4 ? kE + k : kG + k - 4; }  // column of unknown x_k

HEXAPOD_LANE_INLINE bool any(const Mask& m) noexcept {
  long long bits = 0;
  for (int l = 0; l < kLanes; ++l) bits |= m[l];
  return bits != 0;
}

}  // namespace

HEXAPOD_LANE_CLONES
void lane_step(const LaneHomotopy& H, const StudyLanes& x, const Lanes& s, LaneStep& out) noexcept {
  // tau = s / d and dtau/ds = gamma / d^2, d = s + gamma (1 - s).
  const Lanes one_minus_s = 1.0 - s;
  const CL d{s + H.gamma_r * one_minus_s, H.gamma_i * one_minus_s};
  const Lanes d2 = d.re * d.re + d.im * d.im;
  const CL tau{s * d.re / d2, -s * d.im / d2};
  const CL conj_d{d.re / d2, -d.im / d2};  // 1 / d
  const CL dtau = times(conj_d * conj_d, H.gamma_r, H.gamma_i);

  const CL* e = x;
  const CL* g = x + 4;
  const CL ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
  CL A[kRows][kColumns];

  // Row 0: the Study quadric e.g = 0 (independent of s).
  A[kStudyRow][8] = -(e[0] * g[0] + e[1] * g[1] + e[2] * g[2] + e[3] * g[3]);
  A[kStudyRow][9] = CL{};
  for (int k = 0; k < 4; ++k) {
    A[kStudyRow][kE + k] = g[k];
    A[kStudyRow][kG + k] = e[k];
  }
  // Rows 1..6: the legs, w.w - L^2 e.e with w = g + e p - b e (see leg_terms in
  // all_solutions_internal.hpp), dF/de = 2 (b w - w p - L^2 e), dF/dg = 2 w, and
  // dF/ds = tau' (2 w.(e dp - db e) - dL^2 e.e).
  for (int i = 0; i < 6; ++i) {
    CL D[3], C[3];
    for (int k = 0; k < 3; ++k) {
      D[k] = along(H.d0r[i][k], H.d0i[i][k], tau, H.ddr[i][k], H.ddi[i][k]);
      C[k] = along(H.c0r[i][k], H.c0i[i][k], tau, H.dcr[i][k], H.dci[i][k]);
    }
    const CL L = along(H.l0r[i], H.l0i[i], tau, H.dlr[i], H.dli[i]);
    const CL w0 = g[0] - (e[1] * D[0] + e[2] * D[1] + e[3] * D[2]);
    const CL w1 = g[1] + e[0] * D[0] + (e[2] * C[2] - e[3] * C[1]);
    const CL w2 = g[2] + e[0] * D[1] + (e[3] * C[0] - e[1] * C[2]);
    const CL w3 = g[3] + e[0] * D[2] + (e[1] * C[1] - e[2] * C[0]);
    CL* row = A[kLegRow + i];
    row[8] = L * ee - (w0 * w0 + w1 * w1 + w2 * w2 + w3 * w3);
    row[kE + 0] = twice(w1 * D[0] + w2 * D[1] + w3 * D[2] - L * e[0]);
    row[kE + 1] = twice((C[1] * w3 - C[2] * w2) - w0 * D[0] - L * e[1]);
    row[kE + 2] = twice((C[2] * w1 - C[0] * w3) - w0 * D[1] - L * e[2]);
    row[kE + 3] = twice((C[0] * w2 - C[1] * w1) - w0 * D[2] - L * e[3]);
    row[kG + 0] = twice(w0);
    row[kG + 1] = twice(w1);
    row[kG + 2] = twice(w2);
    row[kG + 3] = twice(w3);
    const double* dr = H.ddr[i];
    const double* di = H.ddi[i];
    const double* cr = H.dcr[i];
    const double* ci = H.dci[i];
    const CL dw0 = -(times(e[1], dr[0], di[0]) + times(e[2], dr[1], di[1]) + times(e[3], dr[2], di[2]));
    const CL dw1 = times(e[0], dr[0], di[0]) + (times(e[2], cr[2], ci[2]) - times(e[3], cr[1], ci[1]));
    const CL dw2 = times(e[0], dr[1], di[1]) + (times(e[3], cr[0], ci[0]) - times(e[1], cr[2], ci[2]));
    const CL dw3 = times(e[0], dr[2], di[2]) + (times(e[1], cr[1], ci[1]) - times(e[2], cr[0], ci[0]));
    row[9] = dtau * (times(ee, H.dlr[i], H.dli[i]) - twice(w0 * dw0 + w1 * dw1 + w2 * dw2 + w3 * dw3));
  }
  // Row 7: the chart a.x = 1.
  CL chart{splat(-1.0), Lanes{}};
  for (int k = 0; k < 8; ++k) {
    A[kChartRow][column(k)] = CL{splat(H.ar[k]), splat(H.ai[k])};
    chart = chart + times(x[k], H.ar[k], H.ai[k]);
  }
  A[kChartRow][8] = -chart;
  A[kChartRow][9] = CL{};

  // Elimination with partial pivoting, each lane choosing its own pivot rows.
  Mask bad{};
  CL inverse_pivot[kRows];
  for (int c = 0; c < kRows; ++c) {
    const Lanes diagonal = A[c][c].re * A[c][c].re + A[c][c].im * A[c][c].im;
    Lanes best = diagonal;
    Lanes pivot = splat(c);
    for (int r = c + 1; r < kRows; ++r) {
      const Lanes size = A[r][c].re * A[r][c].re + A[r][c].im * A[r][c].im;
      const Mask larger = size > best;
      best = larger ? size : best;
      pivot = larger ? splat(r) : pivot;
    }
    const Mask keep = diagonal >= kThreshold * kThreshold * best;
    best = keep ? diagonal : best;
    pivot = keep ? splat(c) : pivot;
    bad |= ~(best > 0.0) | ~(best < std::numeric_limits<double>::infinity());
    if (any(pivot != splat(c))) {
      for (int r = c + 1; r < kRows; ++r) {  // swap rows c and pivot, by selection on every lane
        const Mask swap = pivot == splat(r);
        for (int j = c; j < kColumns; ++j) {
          const CL upper = A[c][j];
          A[c][j] = select(swap, A[r][j], upper);
          A[r][j] = select(swap, upper, A[r][j]);
        }
      }
    }
    const CL inverse{A[c][c].re / best, -A[c][c].im / best};
    inverse_pivot[c] = inverse;
    for (int r = c + 1; r < kRows; ++r) {
      const CL f = A[r][c] * inverse;
      for (int j = c + 1; j < kColumns; ++j) A[r][j] = A[r][j] - f * A[c][j];
    }
  }
  // Back substitution for both right-hand sides.
  for (int c = kRows - 1; c >= 0; --c) {
    for (int j = 8; j < kColumns; ++j) {
      CL y = A[c][j];
      for (int k = c + 1; k < kRows; ++k) y = y - A[c][k] * A[k][j];
      A[c][j] = y * inverse_pivot[c];
    }
  }
  Lanes step_sq{}, next_sq{};
  for (int k = 0; k < 8; ++k) {
    const CL& dx = A[column(k)][8];
    out.x_next[k] = x[k] + dx;
    out.v[k] = A[column(k)][9];
    step_sq += dx.re * dx.re + dx.im * dx.im;
    next_sq += out.x_next[k].re * out.x_next[k].re + out.x_next[k].im * out.x_next[k].im;
  }
  for (int l = 0; l < kLanes; ++l) {
    out.relative[l] = bad[l] ? std::numeric_limits<double>::infinity()
                             : std::sqrt(step_sq[l]) / (1.0 + std::sqrt(next_sq[l]));
  }
}

HEXAPOD_LANE_CLONES
void lane_predict(const StudyLanes (&history_x)[kHistory], const StudyLanes (&history_v)[kHistory],
                  const Lanes (&alpha)[kHistory], const Lanes (&beta)[kHistory], const Lanes& take, StudyLanes& x) noexcept {
  const Mask m = take != 0.0;
  for (int k = 0; k < 8; ++k) {
    CL y{};
    for (int j = 0; j < kHistory; ++j) {
      y.re += alpha[j] * history_x[j][k].re + beta[j] * history_v[j][k].re;
      y.im += alpha[j] * history_x[j][k].im + beta[j] * history_v[j][k].im;
    }
    x[k] = select(m, y, x[k]);
  }
}

HEXAPOD_LANE_CLONES
void lane_copy(const Lanes& take, const StudyLanes& from, StudyLanes& to) noexcept {
  const Mask m = take != 0.0;
  for (int k = 0; k < 8; ++k) to[k] = select(m, from[k], to[k]);
}

}  // namespace hexapod::all_solutions::detail
