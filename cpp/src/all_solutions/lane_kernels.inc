// The path tracker's arithmetic on eight paths at once (see all_solutions/lanes.hpp): the Study
// system F, its Jacobian F_x and F_s = dF/ds at each lane's (x, s), with one Gaussian elimination
// with partial pivoting per lane for the Newton step and the tangent (step), the predictor and
// lane-wise copies.
//
// Included once per instruction set by all_solutions/lanes_{baseline,avx2,avx512}.cpp, which name
// the namespace (HEXAPOD_LANE_ISA) and are compiled with that instruction set's flags. A quantity
// is held in one register of the widest width the flags allow, and the eight lanes of a call run in
// groups of that width (AVX-512: one group; AVX2: two of four; SSE2: four of two). Nothing here may come from a header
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
// One register per quantity: a kernel call runs its eight lanes in groups of the register width,
// one group after the other (AVX-512: one group; AVX2: two; SSE2: four). With eight lanes in two or
// four registers per quantity the working set of the elimination did not fit in the 16 registers
// of AVX2 and SSE2.
constexpr int kPacks = 1;
constexpr int kGroupLanes = kPackBytes / static_cast<int>(sizeof(double));
static_assert(kLanes % kGroupLanes == 0, "the lanes split into whole groups");

#define HEXAPOD_LANE_INLINE [[gnu::always_inline]] inline
// Loops of the elimination unrolled into straight code (GCC keeps them rolled; with the swaps out of
// line: -6 % per call).
#if defined(__GNUC__) && !defined(__clang__)
#define HEXAPOD_UNROLL _Pragma("GCC unroll 16")
#else
#define HEXAPOD_UNROLL
#endif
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

/// Lanes o, o + 1, ... of a group.
HEXAPOD_LANE_INLINE W load(const Lanes& a, int o) noexcept {
  W r;
  __builtin_memcpy(&r, a.v + o, sizeof r);
  return r;
}
HEXAPOD_LANE_INLINE void store(const W& a, Lanes& to, int o) noexcept { __builtin_memcpy(to.v + o, &a, sizeof a); }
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
HEXAPOD_LANE_INLINE CW load(const ComplexLanes& a, int o) noexcept { return {load(a.re, o), load(a.im, o)}; }
HEXAPOD_LANE_INLINE void store(const CW& a, ComplexLanes& to, int o) noexcept {
  store(a.re, to.re, o);
  store(a.im, to.im, o);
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
  return {(r0 + t.re * r) - t.im * m, (m0 + t.re * m) + t.im * r};
}
// Products accumulated into a sum, written so that every product folds into an FMA where the
// instruction set has one (two per real part): a sum of n complex products costs 4 n operations
// instead of 6 n - 2 with separate products and additions (GCC does not reassociate).
/// acc + a b.
HEXAPOD_LANE_INLINE CW mul_add(const CW& acc, const CW& a, const CW& b) noexcept {
  return {(acc.re + a.re * b.re) - a.im * b.im, (acc.im + a.re * b.im) + a.im * b.re};
}
/// acc - a b.
HEXAPOD_LANE_INLINE CW mul_sub(const CW& acc, const CW& a, const CW& b) noexcept {
  return {(acc.re - a.re * b.re) + a.im * b.im, (acc.im - a.re * b.im) - a.im * b.re};
}
/// acc + a (r + i m) and acc - a (r + i m), the constant the same on every lane.
HEXAPOD_LANE_INLINE CW times_add(const CW& acc, const CW& a, double r, double m) noexcept {
  return {(acc.re + a.re * r) - a.im * m, (acc.im + a.re * m) + a.im * r};
}
HEXAPOD_LANE_INLINE CW times_sub(const CW& acc, const CW& a, double r, double m) noexcept {
  return {(acc.re - a.re * r) + a.im * m, (acc.im - a.re * m) - a.im * r};
}
HEXAPOD_LANE_INLINE CW select(const M& m, const CW& a, const CW& b) noexcept {
  return {select(m, a.re, b.re), select(m, a.im, b.im)};
}
HEXAPOD_LANE_INLINE W norm_sq(const CW& a) noexcept { return a.re * a.re + a.im * a.im; }
/// The square root lane by lane (correctly rounded: the same bits as the scalar sqrt).
HEXAPOD_LANE_INLINE W sqrt(const W& a) noexcept {
  W r;
#if defined(__AVX512F__) && defined(__clang__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd512(a.p[i], 4));  // 4: the current rounding mode
#elif defined(__AVX512F__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd512_mask(a.p[i], a.p[i], static_cast<unsigned char>(0xff), 4));
#elif defined(__AVX__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd256(a.p[i]));
#elif defined(__SSE2__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd(a.p[i]));
#else
  for (int i = 0; i < kPacks; ++i)
    for (int l = 0; l < kPackBytes / 8; ++l) r.p[i][l] = __builtin_sqrt(a.p[i][l]);
#endif
  return r;
}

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

// Rows c and pivot[l] of every lane l swapped, by selection. Out of line: swaps are rare (28 of
// the 788 calls on the Dietmaier paths before the last two columns), and the elimination loops
// unroll into straight code only without them (-6 % per call, with HEXAPOD_UNROLL).
[[gnu::noinline, gnu::cold]] void swap_rows(CW (&A)[kRows][kBuilt], int c, const W& pivot) noexcept {
  for (int r = c + 1; r < kRows; ++r) {
    const M swap = pivot == splat(r);
    for (int j = c; j < kColumns; ++j) {
      const CW upper = A[c][j];
      A[c][j] = select(swap, A[r][j], upper);
      A[r][j] = select(swap, upper, A[r][j]);
    }
  }
}

// The step of the lanes o, o + 1, ... of one group.
void step_group(const LaneHomotopy& H, const StudyLanes& x_in, const Lanes& s_in, LaneStep& out, int o) noexcept {
  const W s = load(s_in, o);
  CW x[8];
  for (int k = 0; k < 8; ++k) x[k] = load(x_in[k], o);
  // tau = s / d and dtau/ds = gamma / d^2, d = s + gamma (1 - s).
  const W one_minus_s = splat(1.0) - s;
  const CW d{s + one_minus_s * H.gamma_r, one_minus_s * H.gamma_i};
  const W d2_inverse = splat(1.0) / norm_sq(d);
  const CW inverse_d{d.re * d2_inverse, -(d.im * d2_inverse)};
  const CW tau{s * inverse_d.re, s * inverse_d.im};
  const CW dtau = times(inverse_d * inverse_d, H.gamma_r, H.gamma_i);

  const CW* e = x;
  const CW* g = x + 4;
  const CW ee = mul_add(mul_add(mul_add(e[0] * e[0], e[1], e[1]), e[2], e[2]), e[3], e[3]);
  CW A[kRows][kBuilt];

  // The Study quadric e.g = 0 (independent of s).
  A[kStudyRow][8] = mul_sub(mul_sub(mul_sub(mul_sub(zero(), e[0], g[0]), e[1], g[1]), e[2], g[2]), e[3], g[3]);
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
    const CW w0 = mul_sub(mul_sub(mul_sub(g[0], e[1], D[0]), e[2], D[1]), e[3], D[2]);
    const CW w1 = mul_sub(mul_add(mul_add(g[1], e[0], D[0]), e[2], C[2]), e[3], C[1]);
    const CW w2 = mul_sub(mul_add(mul_add(g[2], e[0], D[1]), e[3], C[0]), e[1], C[2]);
    const CW w3 = mul_sub(mul_add(mul_add(g[3], e[0], D[2]), e[1], C[1]), e[2], C[0]);
    // 2 w and 2 L^2: the factor 2 of the gradient is taken once.
    const CW u0 = twice(w0), u1 = twice(w1), u2 = twice(w2), u3 = twice(w3), L2 = twice(L);
    CW* row = A[kLegRow + i];
    row[8] = mul_sub(mul_sub(mul_sub(mul_sub(L * ee, w0, w0), w1, w1), w2, w2), w3, w3);
    row[kE + 0] = mul_add(mul_add(mul_add(mul_sub(zero(), L2, e[0]), u1, D[0]), u2, D[1]), u3, D[2]);
    row[kE + 1] = mul_sub(mul_sub(mul_add(mul_sub(zero(), L2, e[1]), C[1], u3), C[2], u2), u0, D[0]);
    row[kE + 2] = mul_sub(mul_sub(mul_add(mul_sub(zero(), L2, e[2]), C[2], u1), C[0], u3), u0, D[1]);
    row[kE + 3] = mul_sub(mul_sub(mul_add(mul_sub(zero(), L2, e[3]), C[0], u2), C[1], u1), u0, D[2]);
    row[kG + 0] = u0;
    row[kG + 1] = u1;
    row[kG + 2] = u2;
    row[kG + 3] = u3;
    const double* dr = H.ddr[i];
    const double* di = H.ddi[i];
    const double* cr = H.dcr[i];
    const double* ci = H.dci[i];
    const CW dw0 = times_sub(times_sub(times_sub(zero(), e[1], dr[0], di[0]), e[2], dr[1], di[1]), e[3], dr[2], di[2]);
    const CW dw1 = times_sub(times_add(times(e[0], dr[0], di[0]), e[2], cr[2], ci[2]), e[3], cr[1], ci[1]);
    const CW dw2 = times_sub(times_add(times(e[0], dr[1], di[1]), e[3], cr[0], ci[0]), e[1], cr[2], ci[2]);
    const CW dw3 = times_sub(times_add(times(e[0], dr[2], di[2]), e[1], cr[1], ci[1]), e[2], cr[0], ci[0]);
    row[9] = dtau * mul_sub(mul_sub(mul_sub(mul_sub(times(ee, H.dlr[i], H.dli[i]), u0, dw0), u1, dw1), u2, dw2), u3, dw3);
  }
  // The chart a.x = 1 gives the constant row a.dx = -(a.x - 1). It is eliminated first, with its
  // largest entry a_q as the pivot: the multipliers a_k / a_q have modulus <= 1 (growth at most 2,
  // as with partial pivoting), need no search and no swap, and the system left is 7 x 7.
  CW chart{splat(-1.0), splat(0.0)};
  for (int k = 0; k < 8; ++k) chart = times_add(chart, x[k], H.ar[k], H.ai[k]);
  const int q = H.chart_pivot, p = column(q);
  const CW chart_rhs = times(-chart, H.chart_inverse_r, H.chart_inverse_i);  // -F_chart / a_q
  for (int r = 0; r < kRows; ++r) {
    const CW f = A[r][p];
    for (int k = 0; k < 8; ++k)
      if (k != q) A[r][column(k)] = times_sub(A[r][column(k)], f, H.chart_ratio_r[k], H.chart_ratio_i[k]);
    A[r][8] = mul_sub(A[r][8], f, chart_rhs);
    A[r][p] = A[r][7];  // the freed column takes the last unknown's; the right-hand sides move left
    A[r][7] = A[r][8];
    A[r][8] = A[r][9];
  }

  // Elimination with threshold partial pivoting, each lane choosing its own pivot rows.
  M bad{};
  CW inverse_pivot[kRows];
  HEXAPOD_UNROLL
  for (int c = 0; c < kRows; ++c) {
    const W diagonal = norm_sq(A[c][c]);
    // The diagonal stays the pivot on most calls: its inverse is started before the search, which
    // then only decides whether to redo it (the chain from one column to the next is the kernel's
    // longest; a lane with a vanishing pivot is flagged and its values do not matter).
    W best_inverse = splat(1.0) / diagonal;
    W best = diagonal, pivot = splat(c);
    HEXAPOD_UNROLL
    for (int r = c + 1; r < kRows; ++r) {
      const W size = norm_sq(A[r][c]);
      const M larger = size > best;
      best = select(larger, size, best);
      pivot = select(larger, splat(r), pivot);
    }
    const M keep = diagonal >= best * (kThreshold * kThreshold);
    best = select(keep, diagonal, best);
    pivot = select(keep, splat(c), pivot);
    bad = bad | ~(best > splat(0.0)) | ~(splat(__builtin_inf()) > best);
    if (any(~(pivot == splat(c)))) {
      swap_rows(A, c, pivot);
      best_inverse = splat(1.0) / best;
    }
    const CW& pivot_entry = A[c][c];
    inverse_pivot[c] = {pivot_entry.re * best_inverse, -(pivot_entry.im * best_inverse)};
    HEXAPOD_UNROLL
    for (int r = c + 1; r < kRows; ++r) {
      // The multiplier A[r][c] / A[c][c] as A[r][c] conj(A[c][c]) / |A[c][c]|^2: the product does
      // not wait for the division.
      const CW& a = A[r][c];
      const CW f{(a.re * pivot_entry.re + a.im * pivot_entry.im) * best_inverse,
                 (a.im * pivot_entry.re - a.re * pivot_entry.im) * best_inverse};
      HEXAPOD_UNROLL
      for (int j = c + 1; j < kColumns; ++j) A[r][j] = mul_sub(A[r][j], f, A[c][j]);
    }
  }
  // Back substitution for both right-hand sides, then the chart's pivot unknown from the chart row.
  // The sums run from the last unknown up, so that the one just solved for enters last.
  HEXAPOD_UNROLL
  for (int c = kRows - 1; c >= 0; --c) {
    HEXAPOD_UNROLL
    for (int j = kRhs; j < kColumns; ++j) {
      CW y = A[c][j];
      HEXAPOD_UNROLL
      for (int k = kRows - 1; k > c; --k) y = mul_sub(y, A[c][k], A[k][j]);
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
    dx[q] = times_sub(dx[q], dx[k], H.chart_ratio_r[k], H.chart_ratio_i[k]);
    v[q] = times_sub(v[q], v[k], H.chart_ratio_r[k], H.chart_ratio_i[k]);
  }
  W step_sq = splat(0.0), next_sq = splat(0.0);
  for (int k = 0; k < 8; ++k) {
    const CW next = x[k] + dx[k];
    store(next, out.x_next[k], o);
    store(v[k], out.v[k], o);
    step_sq += norm_sq(dx[k]);
    next_sq += norm_sq(next);
  }
  store(select(bad, splat(__builtin_inf()), sqrt(step_sq) / (1.0 + sqrt(next_sq))), out.relative, o);
}

void step(const LaneHomotopy& H, const StudyLanes& x, const Lanes& s, LaneStep& out) noexcept {
  for (int o = 0; o < kLanes; o += kGroupLanes) step_group(H, x, s, out, o);
}

void predict(const StudyLanes (&history_x)[kHistory], const StudyLanes (&history_v)[kHistory],
             const Lanes (&alpha)[kHistory], const Lanes (&beta)[kHistory], const Lanes& take,
             StudyLanes& x) noexcept {
  for (int o = 0; o < kLanes; o += kGroupLanes) {
    const M m = ~(load(take, o) == splat(0.0));
    W a[kHistory], b[kHistory];
    for (int j = 0; j < kHistory; ++j) {
      a[j] = load(alpha[j], o);
      b[j] = load(beta[j], o);
    }
    for (int k = 0; k < 8; ++k) {
      CW y = zero();
      for (int j = 0; j < kHistory; ++j) {
        const CW hx = load(history_x[j][k], o), hv = load(history_v[j][k], o);
        y.re += a[j] * hx.re + b[j] * hv.re;
        y.im += a[j] * hx.im + b[j] * hv.im;
      }
      store(select(m, y, load(x[k], o)), x[k], o);
    }
  }
}

void copy(const Lanes& take, const StudyLanes& from, StudyLanes& to) noexcept {
  for (int o = 0; o < kLanes; o += kGroupLanes) {
    const M m = ~(load(take, o) == splat(0.0));
    for (int k = 0; k < 8; ++k) store(select(m, load(from[k], o), load(to[k], o)), to[k], o);
  }
}

#undef HEXAPOD_PACKWISE
#undef HEXAPOD_LANE_INLINE
#undef HEXAPOD_UNROLL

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
