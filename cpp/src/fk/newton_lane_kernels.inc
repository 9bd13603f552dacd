// One Newton iteration of the default forward kinematics (LengthSO3Problem + NewtonRaphson, see
// fk/formulations.hpp and fk/newton.hpp) on eight length sets at once (fk/newton_lanes.hpp).
//
// Included once per instruction set by fk/newton_lanes_{baseline,avx2,avx512}.cpp, which name the
// namespace (HEXAPOD_LANE_ISA) and are compiled with that instruction set's flags and without
// floating-point contraction. Every operation below is the scalar path's, in Eigen 3.4's order:
//   - R p (Matrix3d * Vector3d) and E R (Matrix3d * Matrix3d): rows 0 and 1 as (t0 + t1) + t2 (one
//     SSE2 packet), row 2 as t0 + (t1 + t2) (Eigen's unrolled reduction);
//   - |v|^2 of a Vector3d as (x0^2 + x1^2) + x2^2; of a Vector6d as (q0 + (q2 + q4)) + (q1 + (q3 + q5));
//   - PartialPivLU: the first largest |pivot| of the column, whole-row swaps, the column divided by
//     the pivot, the rank-one update a - l u; its solve: the rows permuted, then the unrolled
//     triangular solves b_j - (sum of l_jk x_k, summed as halves) (then / u_jj);
//   - so3_exp: (I + a K) + (b K) K (Eigen evaluates b (K K) as (b K) K).
// Nothing here may come from a header with inline functions (see all_solutions/lane_kernels.inc):
// vector extensions and builtins only.

#include "fk/newton_lanes.hpp"

#ifndef HEXAPOD_LANE_ISA
#error "define HEXAPOD_LANE_ISA (the namespace of this instruction set's kernels) before including this file"
#endif

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace hexapod::detail::fk_lanes::HEXAPOD_LANE_ISA {
namespace {

#if defined(__AVX512F__)
constexpr int kPackBytes = 64;
#elif defined(__AVX__)
constexpr int kPackBytes = 32;
#else
constexpr int kPackBytes = 16;
#endif
constexpr int kPackLanes = kPackBytes / 8;
using Pack = double __attribute__((vector_size(kPackBytes)));
using PackMask = long long __attribute__((vector_size(kPackBytes)));
constexpr int kPacks = kLanes / kPackLanes;

#define HEXAPOD_LANE_INLINE [[gnu::always_inline]] inline
#define HEXAPOD_PACKWISE(result, expression) \
  for (int i = 0; i < kPacks; ++i) result.p[i] = expression

struct W {
  Pack p[kPacks];
};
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
HEXAPOD_LANE_INLINE W operator*(const W& a, double b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] * b);
  return r;
}
HEXAPOD_LANE_INLINE W operator+(const W& a, double b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] + b);
  return r;
}
HEXAPOD_LANE_INLINE W operator-(const W& a, double b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] - b);
  return r;
}
HEXAPOD_LANE_INLINE W operator/(const W& a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, a.p[i] / b.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE W operator-(const W& a) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, -a.p[i]);
  return r;
}
HEXAPOD_LANE_INLINE M operator>(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_PACKWISE(r, a.p[i] > b.p[i]);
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
  for (int l = 0; l < kPackLanes; ++l) folded |= bits[l];
  return folded != 0;
}
HEXAPOD_LANE_INLINE W select(const M& m, const W& a, const W& b) noexcept {
  W r;
  HEXAPOD_PACKWISE(r, reinterpret_cast<Pack>((reinterpret_cast<PackMask>(a.p[i]) & m.p[i]) |
                                             (reinterpret_cast<PackMask>(b.p[i]) & ~m.p[i])));
  return r;
}
HEXAPOD_LANE_INLINE W abs(const W& a) noexcept {
  W r;
  const PackMask magnitude = PackMask{} + 0x7fffffffffffffffLL;
  HEXAPOD_PACKWISE(r, reinterpret_cast<Pack>(reinterpret_cast<PackMask>(a.p[i]) & magnitude));
  return r;
}
HEXAPOD_LANE_INLINE W sqrt(const W& a) noexcept {
  W r;
#if defined(__AVX512F__) && defined(__clang__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd512(a.p[i], 4));
#elif defined(__AVX512F__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd512_mask(a.p[i], a.p[i], static_cast<unsigned char>(0xff), 4));
#elif defined(__AVX__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd256(a.p[i]));
#elif defined(__SSE2__)
  HEXAPOD_PACKWISE(r, __builtin_ia32_sqrtpd(a.p[i]));
#else
  for (int i = 0; i < kPacks; ++i)
    for (int l = 0; l < kPackLanes; ++l) r.p[i][l] = __builtin_sqrt(a.p[i][l]);
#endif
  return r;
}
/// 0 on a finite lane, NaN otherwise (x - x): summed over many values, NaN marks a non-finite one.
HEXAPOD_LANE_INLINE W finite_probe(const W& a) noexcept { return a - a; }
HEXAPOD_LANE_INLINE void store_flags(const M& m, long long value, long long (&flags)[kLanes]) noexcept {
  long long bits[kLanes];
  __builtin_memcpy(bits, &m, sizeof bits);
  for (int l = 0; l < kLanes; ++l)
    if (bits[l]) flags[l] |= value;
}

/// Eigen's unrolled sum of n terms: the first half plus the second half.
HEXAPOD_LANE_INLINE W halves_sum(const W* t, int n) noexcept {
  switch (n) {
    case 1: return t[0];
    case 2: return t[0] + t[1];
    case 3: return t[0] + (t[1] + t[2]);
    case 4: return (t[0] + t[1]) + (t[2] + t[3]);
    default: return (t[0] + t[1]) + (t[2] + (t[3] + t[4]));  // n = 5
  }
}

/// Row k of a 3x3 product A x (Matrix3d * Vector3d or a column of Matrix3d * Matrix3d).
HEXAPOD_LANE_INLINE W product_row(int k, const W& t0, const W& t1, const W& t2) noexcept {
  return k < 2 ? (t0 + t1) + t2 : t0 + (t1 + t2);
}

void step(const Geometry& g, const Iterate& x, const Lanes (&lengths)[6], LaneStep& out) noexcept {
  W R[3][3], t[3];
  for (int i = 0; i < 3; ++i) {
    t[i] = load(x.t[i]);
    for (int j = 0; j < 3; ++j) R[i][j] = load(x.R[i][j]);
  }
  W A[6][6], b[6];
  W probe = splat(0.0);
  M short_strut{};  // a length not above kShortestStrut: J is then not tested entry by entry
  // LengthSO3Problem::jacobian.
  for (int i = 0; i < 6; ++i) {
    const double* p = g.platform[i];
    W rotated[3], strut[3];
    for (int k = 0; k < 3; ++k) {
      rotated[k] = product_row(k, R[k][0] * p[0], R[k][1] * p[1], R[k][2] * p[2]);
      strut[k] = (rotated[k] + t[k]) - g.base[i][k];
    }
    const W length = sqrt((strut[0] * strut[0] + strut[1] * strut[1]) + strut[2] * strut[2]);
    const W r = length - load(lengths[i]);
    W w[3];
    for (int k = 0; k < 3; ++k) w[k] = strut[k] / length;
    A[i][0] = w[0];
    A[i][1] = w[1];
    A[i][2] = w[2];
    A[i][3] = rotated[1] * w[2] - rotated[2] * w[1];
    A[i][4] = rotated[2] * w[0] - rotated[0] * w[2];
    A[i][5] = rotated[0] * w[1] - rotated[1] * w[0];
    store(r, out.r[i]);
    b[i] = -r;
    probe = probe + finite_probe(r);
    short_strut = short_strut | ~(length > splat(kShortestStrut));
    for (int j = 0; j < 6; ++j) store(A[i][j], out.J[i][j]);
  }
  W error = abs(load(out.r[0]));
  for (int i = 1; i < 6; ++i) {
    const W e = abs(load(out.r[i]));
    error = select(e > error, e, error);
  }
  store(error, out.error);
  for (int l = 0; l < kLanes; ++l) out.flags[l] = 0;
  store_flags(~(probe == probe) | short_strut, kNotFinite, out.flags);

  // PartialPivLU, each lane choosing its own pivot rows; the right-hand side -r follows the swaps.
  M zero_pivot{};
  for (int k = 0; k < 5; ++k) {
    W best = abs(A[k][k]), pivot = splat(k);
    for (int r = k + 1; r < 6; ++r) {
      const W size = abs(A[r][k]);
      const M larger = size > best;
      best = select(larger, size, best);
      pivot = select(larger, splat(r), pivot);
    }
    const M zero = best == splat(0.0);
    zero_pivot = zero_pivot | zero;
    if (any(~(pivot == splat(k)))) {
      for (int r = k + 1; r < 6; ++r) {
        const M swap = pivot == splat(r);
        if (kPacks > 1 && !any(swap)) continue;  // pays with two or four packs, not with one AVX-512 register
        for (int j = 0; j < 6; ++j) {
          const W upper = A[k][j];
          A[k][j] = select(swap, A[r][j], upper);
          A[r][j] = select(swap, upper, A[r][j]);
        }
        const W upper = b[k];
        b[k] = select(swap, b[r], upper);
        b[r] = select(swap, upper, b[r]);
      }
    }
    const W divisor = select(zero, splat(1.0), A[k][k]);  // a zero pivot's lane is singular anyway
    for (int r = k + 1; r < 6; ++r) A[r][k] = A[r][k] / divisor;
    for (int r = k + 1; r < 6; ++r)
      for (int j = k + 1; j < 6; ++j) A[r][j] = A[r][j] - A[r][k] * A[k][j];
  }
  // lu_is_singular (fk/newton.hpp); a non-finite diagonal goes back to the scalar path.
  W largest = abs(A[0][0]), smallest = largest, diagonal_probe = finite_probe(A[0][0]);
  for (int k = 1; k < 6; ++k) {
    const W d = abs(A[k][k]);
    largest = select(d > largest, d, largest);
    smallest = select(smallest > d, d, smallest);
    diagonal_probe = diagonal_probe + finite_probe(A[k][k]);
  }
  const M singular = zero_pivot | ~(largest > splat(0.0)) | ~(smallest > largest * kPivotRatio);
  store_flags(singular, kSingular, out.flags);
  store_flags(~(diagonal_probe == diagonal_probe), kUnusual, out.flags);

  // Unit lower, then upper triangular solve (Eigen's unrolled triangular_solver_unroller).
  W terms[5];
  for (int j = 1; j < 6; ++j) {
    for (int k = 0; k < j; ++k) terms[k] = A[j][k] * b[k];
    b[j] = b[j] - halves_sum(terms, j);
  }
  for (int n = 0; n < 6; ++n) {
    const int d = 5 - n;
    if (n > 0) {
      for (int k = 0; k < n; ++k) terms[k] = A[d][d + 1 + k] * b[d + 1 + k];
      b[d] = b[d] - halves_sum(terms, n);
    }
    b[d] = b[d] / A[d][d];
  }
  for (int k = 0; k < 6; ++k) store(b[k], out.dx[k]);
  W q[6];
  for (int k = 0; k < 6; ++k) q[k] = b[k] * b[k];
  const W dx_norm = sqrt((q[0] + (q[2] + q[4])) + (q[1] + (q[3] + q[5])));
  store(dx_norm, out.dx_norm);
  const W step_probe = finite_probe(dx_norm);  // |dx| finite stands for dx finite, as in fk/newton.hpp
  store_flags(~(step_probe == step_probe), kStepNotFinite, out.flags);
  store((q[3] + q[4]) + q[5], out.theta2);
}

void retract(const Iterate& x, const LaneStep& s, const Lanes& a_in, const Lanes& b_in, Iterate& next) noexcept {
  const W a = load(a_in), b = load(b_in);
  for (int k = 0; k < 3; ++k) store(load(x.t[k]) + load(s.dx[k]), next.t[k]);
  const W w0 = load(s.dx[3]), w1 = load(s.dx[4]), w2 = load(s.dx[5]);
  const W zero = splat(0.0);
  // skew(w), as pose.cpp writes it (its zeros are +0).
  const W K[3][3] = {{zero, -w2, w1}, {w2, zero, -w0}, {-w1, w0, zero}};
  W bK[3][3], E[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) bK[i][j] = b * K[i][j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const W KK = product_row(i, bK[i][0] * K[0][j], bK[i][1] * K[1][j], bK[i][2] * K[2][j]);
      E[i][j] = ((a * K[i][j]) + (i == j ? 1.0 : 0.0)) + KK;
    }
  W R[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R[i][j] = load(x.R[i][j]);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      store(product_row(i, E[i][0] * R[0][j], E[i][1] * R[1][j], E[i][2] * R[2][j]), next.R[i][j]);
}

#undef HEXAPOD_PACKWISE
#undef HEXAPOD_LANE_INLINE

}  // namespace

extern const LaneKernels kernels;
const LaneKernels kernels = {HEXAPOD_LANE_ISA_NAME, &step, &retract};

}  // namespace hexapod::detail::fk_lanes::HEXAPOD_LANE_ISA
