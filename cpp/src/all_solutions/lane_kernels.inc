// The path tracker's arithmetic on eight paths at once (see all_solutions/lanes.hpp): the Study
// system F, its Jacobian F_x and F_s = dF/ds at each lane's (x, s), with one Gaussian elimination
// with partial pivoting per lane for the Newton step and the tangent (step), the predictor and
// lane-wise copies.
//
// Included once per instruction set by all_solutions/lanes_{baseline,avx2,avx512}.cpp, which name
// the namespace (HEXAPOD_LANE_ISA) and are compiled with that instruction set's flags. The eight
// lanes are held in packs of the widest vector registers the flags allow (one AVX-512 register,
// two AVX registers or four SSE2 registers per quantity). Nothing here may come from a header
// with inline functions (the standard library, Eigen): a copy compiled for AVX-512 could otherwise
// be the one the linker keeps for the whole program. For the same reason the lanes are read as
// `.v[l]`, never through the inline Lanes::operator[] (an unoptimised build would emit it here).
// The results differ between instruction sets in the last bits (FMA contracts products here and
// not in the baseline): bit-identical lane by lane within one of them, not across machines.

#include "all_solutions/lanes.hpp"

#ifndef HEXAPOD_LANE_ISA
#error "define HEXAPOD_LANE_ISA (the namespace of this instruction set's kernels) before including this file"
#endif

// Vector arguments of the always-inlined helpers below never cross a call: no ABI question.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace hexapod::all_solutions::detail::HEXAPOD_LANE_ISA {
namespace {

#if defined(__AVX512F__)
constexpr int kPackBytes = 64;
#elif defined(__AVX__)
constexpr int kPackBytes = 32;
#else
constexpr int kPackBytes = 16;
#endif
using Pack = double __attribute__((vector_size(kPackBytes)));
using PackMask = long long __attribute__((vector_size(kPackBytes)));
constexpr int kPacks = kLanes * static_cast<int>(sizeof(double)) / kPackBytes;

#define HEXAPOD_LANE_INLINE [[gnu::always_inline]] inline
#define HEXAPOD_PACKWISE(result, expression) \
  for (int i = 0; i < kPacks; ++i) result.p[i] = expression

/// A double per lane, in registers. Every operation runs pack by pack: GCC lowers vectors wider
/// than the registers element by element, with a branch per lane for comparisons and selections.
struct W {
  Pack p[kPacks];
};
/// A lane-wise condition: all bits set or clear.
struct M {
  PackMask p[kPacks];
};

HEXAPOD_LANE_INLINE W load(const Lanes& a) noexcept {
  W r;
  __builtin_memcpy(&r, a.v, sizeof r);
  return r;
}
HEXAPOD_LANE_INLINE void store(const W& a, Lanes& to) noexcept { __builtin_memcpy(to.v, &a, sizeof a); }
HEXAPOD_LANE_INLINE W splat(double v) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, Pack{} + v);
  return r;
}
HEXAPOD_LANE_INLINE W operator+(const W& a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] + b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE W operator-(const W& a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] - b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE W operator*(const W& a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] * b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE W operator/(const W& a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] / b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE W operator*(const W& a, double b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] * b);
  return r;
}
HEXAPOD_LANE_INLINE W operator+(double a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a + b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE W operator-(const W& a) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, -a.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE W& operator+=(W& a, const W& b) noexcept { return a = a + b; }
HEXAPOD_LANE_INLINE M operator>(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_PACKWISE(r, a.p[i] > b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE M operator>=(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_PACKWISE(r, a.p[i] >= b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE M operator==(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_PACKWISE(r, a.p[i] == b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE M operator|(const M& a, const M& b) noexcept {
  M r;
  HEXAPOD_PACKWISE(r, a.p[i] | b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE M operator~(const M& a) noexcept {
  M r;
  HEXAPOD_PACKWISE(r, ~a.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE bool any(const M& m) noexcept {
  PackMask bits = m.p[0];
  for (int i = 1; i < kPacks; ++i) bits |= m.p[i];
  long long folded = 0;
  for (int l = 0; l < kPackBytes / 8; ++l) folded |= bits[l];
  return folded != 0;
}
/// m ? a : b lane by lane, in bit operations (a vector ?: is one more thing GCC may lower by lane).
HEXAPOD_LANE_INLINE W select(const M& m, const W& a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, reinterpret_cast<Pack>((reinterpret_cast<PackMask>(a.p[i]) & m.p[i]) |
                                             (reinterpret_cast<PackMask>(b.p[i]) & ~m.p[i])));
  return r;
}

/// A complex number per lane, in registers.
struct CW {
  W re, im;
};
HEXAPOD_LANE_INLINE CW load(const ComplexLanes& a) noexcept { return {load(a.re), load(a.im)}; }
HEXAPOD_LANE_INLINE void store(const CW& a, ComplexLanes& to) noexcept {
  store(a.re, to.re);
  store(a.im, to.im);
}
HEXAPOD_LANE_INLINE CW zero() noexcept { return {splat(0.0), splat(0.0)}; }
HEXAPOD_LANE_INLINE CW operator+(const CW& a, const CW& b) noexcept { return {a.re + b.re, a.im + b.im}; }
HEXAPOD_LANE_INLINE CW operator-(const CW& a, const CW& b) noexcept { return {a.re - b.re, a.im - b.im}; }
HEXAPOD_LANE_INLINE CW operator-(const CW& a) noexcept { return {-a.re, -a.im}; }
HEXAPOD_LANE_INLINE CW operator*(const CW& a, const CW& b) noexcept {
  return {a.re * b.re - a.im * b.im, a.re * b.im + a.im * b.re};
}
HEXAPOD_LANE_INLINE CW twice(const CW& a) noexcept { return {a.re + a.re, a.im + a.im}; }
/// a times the complex constant (r + i m), the same on every lane.
HEXAPOD_LANE_INLINE CW times(const CW& a, double r, double m) noexcept {
  return {a.re * r - a.im * m, a.re * m + a.im * r};
}
/// (r0 + i m0) + t (r + i m): a leg parameter at tau = t.
HEXAPOD_LANE_INLINE CW along(double r0, double m0, const CW& t, double r, double m) noexcept {
  return {r0 + (t.re * r - t.im * m), m0 + (t.re * m + t.im * r)};
}
HEXAPOD_LANE_INLINE CW select(const M& m, const CW& a, const CW& b) noexcept {
  return {select(m, a.re, b.re), select(m, a.im, b.im)};
}
HEXAPOD_LANE_INLINE W norm_sq(const CW& a) noexcept { return a.re * a.re + a.im * a.im; }

// Threshold pivoting: the diagonal stays the pivot unless it is below 0.01 x the largest candidate
// (growth at most 101 per step; the end game refines with full partial pivoting). Rows are swapped
// only when a lane needs it, and then on all lanes. 0.01 instead of 0.1: 9 % less time per solve,
// the same 2647 steps on the Dietmaier paths and 1000 / 1000 random instances complete.
constexpr double kThreshold = 0.01;
// The system as it is built: the six legs and the Study quadric (the chart row a.dx = -F_chart is
// eliminated as it is built), columns: the eight unknowns, -F, -F_s. Legs before the Study quadric
// and g before e: that order has the largest diagonal entries most often (half the swaps of the
// natural order on the Dietmaier paths).
constexpr int kRows = 7, kBuilt = 10;
constexpr int kLegRow = 0, kStudyRow = 6;
constexpr int kG = 0, kE = 4;                                          // first columns of g and e
constexpr int column(int k) { return k < 4 ? kE + k : kG + k - 4; }    // column of unknown x_k
constexpr int unknown(int j) { return j < 4 ? 4 + j : j - 4; }         // unknown of column j
// After the chart's elimination: seven unknowns (the chart's pivot unknown left out), -F, -F_s.
constexpr int kColumns = 9, kRhs = 7;

void step(const LaneHomotopy& H, const StudyLanes& x_in, const Lanes& s_in, LaneStep& out) noexcept {
  const W s = load(s_in);
  CW x[8];
  for (int k = 0; k < 8; ++k) x[k] = load(x_in[k]);
  // tau = s / d and dtau/ds = gamma / d^2, d = s + gamma (1 - s).
  const W one_minus_s = splat(1.0) - s;
  const CW d{s + one_minus_s * H.gamma_r, one_minus_s * H.gamma_i};
  const W d2 = norm_sq(d);
  const CW tau{s * d.re / d2, -(s * d.im / d2)};
  const CW inverse_d{d.re / d2, -(d.im / d2)};
  const CW dtau = times(inverse_d * inverse_d, H.gamma_r, H.gamma_i);

  const CW* e = x;
  const CW* g = x + 4;
  const CW ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
  CW A[kRows][kBuilt];

  // The Study quadric e.g = 0 (independent of s).
  A[kStudyRow][8] = -(e[0] * g[0] + e[1] * g[1] + e[2] * g[2] + e[3] * g[3]);
  A[kStudyRow][9] = zero();
  for (int k = 0; k < 4; ++k) {
    A[kStudyRow][kE + k] = g[k];
    A[kStudyRow][kG + k] = e[k];
  }
  // The legs, w.w - L^2 e.e with w = g + e p - b e (see leg_terms in path_tracker_internal.hpp),
  // dF/de = 2 (b w - w p - L^2 e), dF/dg = 2 w, and dF/ds = tau' (2 w.(e dp - db e) - dL^2 e.e).
  for (int i = 0; i < 6; ++i) {
    CW D[3], C[3];
    for (int k = 0; k < 3; ++k) {
      D[k] = along(H.d0r[i][k], H.d0i[i][k], tau, H.ddr[i][k], H.ddi[i][k]);
      C[k] = along(H.c0r[i][k], H.c0i[i][k], tau, H.dcr[i][k], H.dci[i][k]);
    }
    const CW L = along(H.l0r[i], H.l0i[i], tau, H.dlr[i], H.dli[i]);
    const CW w0 = g[0] - (e[1] * D[0] + e[2] * D[1] + e[3] * D[2]);
    const CW w1 = g[1] + e[0] * D[0] + (e[2] * C[2] - e[3] * C[1]);
    const CW w2 = g[2] + e[0] * D[1] + (e[3] * C[0] - e[1] * C[2]);
    const CW w3 = g[3] + e[0] * D[2] + (e[1] * C[1] - e[2] * C[0]);
    CW* row = A[kLegRow + i];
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
    const CW dw0 = -(times(e[1], dr[0], di[0]) + times(e[2], dr[1], di[1]) + times(e[3], dr[2], di[2]));
    const CW dw1 = times(e[0], dr[0], di[0]) + (times(e[2], cr[2], ci[2]) - times(e[3], cr[1], ci[1]));
    const CW dw2 = times(e[0], dr[1], di[1]) + (times(e[3], cr[0], ci[0]) - times(e[1], cr[2], ci[2]));
    const CW dw3 = times(e[0], dr[2], di[2]) + (times(e[1], cr[1], ci[1]) - times(e[2], cr[0], ci[0]));
    row[9] = dtau * (times(ee, H.dlr[i], H.dli[i]) - twice(w0 * dw0 + w1 * dw1 + w2 * dw2 + w3 * dw3));
  }
  // The chart a.x = 1 gives the constant row a.dx = -(a.x - 1). It is eliminated first, with its
  // largest entry a_q as the pivot: the multipliers a_k / a_q have modulus <= 1 (growth at most 2,
  // as with partial pivoting), need no search and no swap, and the system left is 7 x 7.
  CW chart{splat(-1.0), splat(0.0)};
  for (int k = 0; k < 8; ++k) chart = chart + times(x[k], H.ar[k], H.ai[k]);
  const int q = H.chart_pivot, p = column(q);
  const CW chart_rhs = times(-chart, H.chart_inverse_r, H.chart_inverse_i);  // -F_chart / a_q
  for (int r = 0; r < kRows; ++r) {
    const CW f = A[r][p];
    for (int k = 0; k < 8; ++k)
      if (k != q) A[r][column(k)] = A[r][column(k)] - times(f, H.chart_ratio_r[k], H.chart_ratio_i[k]);
    A[r][8] = A[r][8] - f * chart_rhs;
    A[r][p] = A[r][7];  // the freed column takes the last unknown's; the right-hand sides move left
    A[r][7] = A[r][8];
    A[r][8] = A[r][9];
  }

  // Elimination with threshold partial pivoting, each lane choosing its own pivot rows.
  M bad{};
  CW inverse_pivot[kRows];
  for (int c = 0; c < kRows; ++c) {
    const W diagonal = norm_sq(A[c][c]);
    W best = diagonal, pivot = splat(c);
    for (int r = c + 1; r < kRows; ++r) {
      const W size = norm_sq(A[r][c]);
      const M larger = size > best;
      best = select(larger, size, best);
      pivot = select(larger, splat(r), pivot);
    }
    const M keep = diagonal >= best * (kThreshold * kThreshold);
    best = select(keep, diagonal, best);
    pivot = select(keep, splat(c), pivot);
    const M vanishing = ~(best > splat(0.0)) | ~(splat(__builtin_inf()) > best);
    bad = bad | vanishing;
    best = select(vanishing, splat(1.0), best);  // such a lane's result is discarded: no 0 / 0
    if (any(~(pivot == splat(c)))) {
      for (int r = c + 1; r < kRows; ++r) {  // swap rows c and pivot, by selection on every lane
        const M swap = pivot == splat(r);
        for (int j = c; j < kColumns; ++j) {
          const CW upper = A[c][j];
          A[c][j] = select(swap, A[r][j], upper);
          A[r][j] = select(swap, upper, A[r][j]);
        }
      }
    }
    const CW inverse{A[c][c].re / best, -(A[c][c].im / best)};
    inverse_pivot[c] = inverse;
    for (int r = c + 1; r < kRows; ++r) {
      const CW f = A[r][c] * inverse;
      for (int j = c + 1; j < kColumns; ++j) A[r][j] = A[r][j] - f * A[c][j];
    }
  }
  // Back substitution for both right-hand sides, then the chart's pivot unknown from the chart row.
  for (int c = kRows - 1; c >= 0; --c) {
    for (int j = kRhs; j < kColumns; ++j) {
      CW y = A[c][j];
      for (int k = c + 1; k < kRows; ++k) y = y - A[c][k] * A[k][j];
      A[c][j] = y * inverse_pivot[c];
    }
  }
  CW dx[8], v[8];
  for (int j = 0; j < kRows; ++j) {
    const int k = unknown(j == p ? 7 : j);
    dx[k] = A[j][kRhs];
    v[k] = A[j][kRhs + 1];
  }
  dx[q] = chart_rhs;
  v[q] = zero();
  for (int k = 0; k < 8; ++k) {
    if (k == q) continue;
    dx[q] = dx[q] - times(dx[k], H.chart_ratio_r[k], H.chart_ratio_i[k]);
    v[q] = v[q] - times(v[k], H.chart_ratio_r[k], H.chart_ratio_i[k]);
  }
  W step_sq = splat(0.0), next_sq = splat(0.0);
  for (int k = 0; k < 8; ++k) {
    const CW next = x[k] + dx[k];
    store(next, out.x_next[k]);
    store(v[k], out.v[k]);
    step_sq += norm_sq(dx[k]);
    next_sq += norm_sq(next);
  }
  Lanes step_lanes, next_lanes;
  store(step_sq, step_lanes);
  store(next_sq, next_lanes);
  M bad_copy = bad;
  long long bad_lanes[kLanes];
  __builtin_memcpy(bad_lanes, &bad_copy, sizeof bad_lanes);
  for (int l = 0; l < kLanes; ++l) {
    out.relative.v[l] = bad_lanes[l] ? __builtin_inf()
                                      : __builtin_sqrt(step_lanes.v[l]) / (1.0 + __builtin_sqrt(next_lanes.v[l]));
  }
}

void predict(const StudyLanes (&history_x)[kHistory], const StudyLanes (&history_v)[kHistory],
             const Lanes (&alpha)[kHistory], const Lanes (&beta)[kHistory], const Lanes& take,
             StudyLanes& x) noexcept {
  const M m = ~(load(take) == splat(0.0));
  W a[kHistory], b[kHistory];
  for (int j = 0; j < kHistory; ++j) {
    a[j] = load(alpha[j]);
    b[j] = load(beta[j]);
  }
  for (int k = 0; k < 8; ++k) {
    CW y = zero();
    for (int j = 0; j < kHistory; ++j) {
      const CW hx = load(history_x[j][k]), hv = load(history_v[j][k]);
      y.re += a[j] * hx.re + b[j] * hv.re;
      y.im += a[j] * hx.im + b[j] * hv.im;
    }
    store(select(m, y, load(x[k])), x[k]);
  }
}

void copy(const Lanes& take, const StudyLanes& from, StudyLanes& to) noexcept {
  const M m = ~(load(take) == splat(0.0));
  for (int k = 0; k < 8; ++k) store(select(m, load(from[k]), load(to[k])), to[k]);
}

#undef HEXAPOD_PACKWISE
#undef HEXAPOD_LANE_INLINE

}  // namespace

extern const LaneKernels kernels;
#if defined(__AVX512F__)
#define HEXAPOD_LANE_INSTRUCTIONS "avx512"
#elif defined(__AVX2__)
#define HEXAPOD_LANE_INSTRUCTIONS "avx2"
#elif defined(__SSE2__)
#define HEXAPOD_LANE_INSTRUCTIONS "sse2"
#elif defined(__ARM_NEON)
#define HEXAPOD_LANE_INSTRUCTIONS "neon"
#else
#define HEXAPOD_LANE_INSTRUCTIONS "generic"
#endif
const LaneKernels kernels = {HEXAPOD_LANE_ISA_NAME, HEXAPOD_LANE_INSTRUCTIONS, &step, &predict, &copy};
#undef HEXAPOD_LANE_INSTRUCTIONS

}  // namespace hexapod::all_solutions::detail::HEXAPOD_LANE_ISA
