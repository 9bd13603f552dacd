// normalised_sigma_min (smallest_singular_value.cpp) on eight Jacobians at once (fk/sigma_lanes.hpp).
//
// Included by fk/newton_lanes_{baseline,avx2,avx512}.cpp after fk/newton_lane_kernels.inc, whose
// lane types and helpers (W, M, load, store, splat, select, sqrt) it uses; the same
// instruction set, no floating-point contraction. Every operation is the scalar fast path's, in its
// order (smallest_singular_value.cpp; Eigen 3.4's for J^T J and its trace):
//   - (J^T J)(i, j) = (t0 + (t2 + t4)) + (t1 + (t3 + t5)), t_k = J(k, i) J(k, j) (the lazy 6x6
//     product's two-double packets); the trace (s00 + (s11 + s22)) + (s33 + (s44 + s55));
//   - tridiagonal_step, the split test, laguerre_step, positive_definite_above and smallest_eigenvalue
//     as written there, each lane taking its own branches by masks.
// A lane leaves the vector path (answered = false) wherever the scalar code does something else:
// a diagonal entry of J^T J outside [2^-40, 2^40] or not finite (the scalar code checks and rescales), a
// split tridiagonal, a Laguerre iterate without a positive definite T - x I, no certificate, or
// ||J||_F > kFastPathRatio sigma_min (the SVD).

#include "fk/sigma_lanes.hpp"

namespace hexapod::detail::fk_lanes::HEXAPOD_LANE_ISA {
namespace {
namespace sigma {

#define HEXAPOD_SIGMA_INLINE [[gnu::always_inline]] inline
#define HEXAPOD_SIGMA_PACKWISE(result, expression) \
  for (int i = 0; i < kPacks; ++i) result.p[i] = expression

HEXAPOD_SIGMA_INLINE M both(const M& a, const M& b) noexcept {
  M r;
  HEXAPOD_SIGMA_PACKWISE(r, a.p[i] & b.p[i]);
  return r;
}
HEXAPOD_SIGMA_INLINE M greater(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_SIGMA_PACKWISE(r, a.p[i] > b.p[i]);
  return r;
}
HEXAPOD_SIGMA_INLINE M less(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_SIGMA_PACKWISE(r, a.p[i] < b.p[i]);
  return r;
}
HEXAPOD_SIGMA_INLINE M less_equal(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_SIGMA_PACKWISE(r, a.p[i] <= b.p[i]);
  return r;
}
HEXAPOD_SIGMA_INLINE M greater_equal(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_SIGMA_PACKWISE(r, a.p[i] >= b.p[i]);
  return r;
}
HEXAPOD_SIGMA_INLINE M equal(const W& a, const W& b) noexcept {
  M r;
  HEXAPOD_SIGMA_PACKWISE(r, a.p[i] == b.p[i]);
  return r;
}
HEXAPOD_SIGMA_INLINE M none() noexcept {
  M r;
  HEXAPOD_SIGMA_PACKWISE(r, PackMask{} + 0);
  return r;
}
HEXAPOD_SIGMA_INLINE bool any_lane(const M& m) noexcept {
  PackMask bits = m.p[0];
  for (int i = 1; i < kPacks; ++i) bits |= m.p[i];
  long long folded = 0;
  for (int l = 0; l < kPackLanes; ++l) folded |= bits[l];
  return folded != 0;
}
/// std::max(a, b) = a < b ? b : a.
HEXAPOD_SIGMA_INLINE W maximum(const W& a, const W& b) noexcept { return select(less(a, b), b, a); }
/// std::isfinite: x - x is 0 exactly when x is finite.
HEXAPOD_SIGMA_INLINE M finite(const W& a) noexcept { return equal(a - a, splat(0.0)); }

constexpr double kEpsilon = 2.220446049250313e-16;  // std::numeric_limits<double>::epsilon()
constexpr double kSplit = 16.0 * kEpsilon;
constexpr double kSettledStep = 1e-5;
constexpr int kMaxLaguerreSteps = 16;
constexpr double kFastPathRatio = 64.0;

/// tridiagonal_step<K>: s is symmetric (both triangles), a[K] and b2[K] are written.
template <int K>
HEXAPOD_SIGMA_INLINE void tridiagonal_step(W (&s)[6][6], W (&a)[6], W (&b2)[5]) noexcept {
  constexpr int m = 5 - K;
  W x[m], sx[m], xx = splat(0.0);
  for (int i = 0; i < m; ++i) {
    x[i] = s[K + 1 + i][K];
    xx = xx + x[i] * x[i];
  }
  for (int i = 0; i < m; ++i) {
    W sum = splat(0.0);
    for (int j = 0; j < m; ++j) sum = sum + s[K + 1 + j][K + 1 + i] * x[j];
    sx[i] = sum;
  }
  W xsx = splat(0.0);
  for (int i = 0; i < m; ++i) xsx = xsx + x[i] * sx[i];
  a[K] = s[K][K];
  b2[K] = xx;
  const W x0 = x[0], tail = xx - x0 * x0;
  const M reflect = greater(tail, splat(0.0));  // else this column is already tridiagonal
  if (!any_lane(reflect)) return;
  const W root = sqrt(xx);
  const W alpha = select(greater(x0, splat(0.0)), -root, root);
  const W inverse_c = splat(1.0) / (xx - x0 * alpha);
  const W s00 = s[K + 1][K + 1];
  W v[m], p[m];
  for (int i = 0; i < m; ++i) {
    v[i] = x[i];
    p[i] = (sx[i] - alpha * s[K + 1 + i][K + 1]) * inverse_c;
  }
  v[0] = v[0] - alpha;
  const W half = ((splat(0.5) * inverse_c) * inverse_c) * ((xsx - (splat(2.0) * alpha) * sx[0]) + (alpha * alpha) * s00);
  for (int i = 0; i < m; ++i) p[i] = p[i] - half * v[i];
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) {
      W& e = s[K + 1 + i][K + 1 + j];
      e = select(reflect, e - (v[i] * p[j] + p[i] * v[j]), e);
    }
}

/// laguerre_step<6>: the step from x (ok: T - x I positive definite and the step finite and >= 0).
HEXAPOD_SIGMA_INLINE W laguerre_step(const W (&a)[6], const W (&b2)[5], const W& x, M& ok) noexcept {
  W p0 = splat(1.0), d0 = splat(0.0), e0 = splat(0.0);
  W p1 = a[0] - x, d1 = splat(-1.0), e1 = splat(0.0);
  M positive = greater(p1, splat(0.0));
  for (int i = 1; i < 6; ++i) {
    const W c = a[i] - x;
    const W p = c * p1 - b2[i - 1] * p0;
    const W d = (c * d1 - p1) - b2[i - 1] * d0;
    const W e = (c * e1 - splat(2.0) * d1) - b2[i - 1] * e0;
    positive = both(positive, greater(p, splat(0.0)));
    p0 = p1, d0 = d1, e0 = e1;
    p1 = p, d1 = d, e1 = e;
  }
  const W radicand = (splat(5.0) * d1) * d1 - (splat(6.0) * e1) * p1;
  const W step = (splat(6.0) * p1) / (-d1 + sqrt(splat(5.0) * maximum(splat(0.0), radicand)));
  ok = both(positive, both(finite(step), greater_equal(step, splat(0.0))));
  return step;
}

/// positive_definite_above<6>.
HEXAPOD_SIGMA_INLINE M positive_definite_above(const W (&a)[6], const W (&b2)[5], const W& x) noexcept {
  W p0 = splat(1.0), p1 = a[0] - x;
  M positive = greater(p1, splat(0.0));
  for (int i = 1; i < 6; ++i) {
    const W p = (a[i] - x) * p1 - b2[i - 1] * p0;
    positive = both(positive, greater(p, splat(0.0)));
    p0 = p1;
    p1 = p;
  }
  return positive;
}

/// smallest_eigenvalue<6> on the lanes of `active`; `settled` gets the lanes it answered (lambda).
HEXAPOD_SIGMA_INLINE void smallest_eigenvalue(const W (&a)[6], const W (&b2)[5], const W& trace, M active,
                                              M& settled, W& lambda) noexcept {
  const W scaled_trace = splat(4.0 * kEpsilon) * trace;
  settled = none();
  lambda = splat(0.0);
  W x = splat(0.0);
  for (int step = 0; step < kMaxLaguerreSteps && any_lane(active); ++step) {
    M ok;
    const W step_size = laguerre_step(a, b2, x, ok);
    // A lane whose T - x I is not positive definite is certified from below by the scalar code.
    active = both(active, ok);
    const W next = x + step_size;
    active = both(active, greater(next, splat(0.0)));  // else the scalar code gives up (the SVD)
    const M small = both(active, less_equal(step_size, splat(kSettledStep) * next));
    if (any_lane(small)) {
      const W tolerance = maximum(scaled_trace / next, splat(1e-15));
      const M certified = both(small, ~positive_definite_above(a, b2, next * (splat(1.0) + tolerance)));
      lambda = select(certified, next, lambda);
      settled = settled | certified;
      active = both(active, ~certified);
    }
    x = next;
  }
}

void sigma_min(const Lanes (&J)[6][6], double inverse_length, Lanes& out, bool (&answered)[kLanes]) noexcept {
  // normalised_sigma_min: the rotation columns times 1 / L.
  W A[6][6];
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A[i][j] = j < 3 ? load(J[i][j]) : load(J[i][j]) * inverse_length;
  W s[6][6];
  for (int j = 0; j < 6; ++j)
    for (int i = j; i < 6; ++i) {
      W t[6];
      for (int k = 0; k < 6; ++k) t[k] = A[k][i] * A[k][j];
      s[i][j] = s[j][i] = (t[0] + (t[2] + t[4])) + (t[1] + (t[3] + t[5]));
    }
  // smallest_of: the fast path when every diagonal entry of J^T J is in [2^-40, 2^40] (so finite).
  M fast = none();
  fast = ~fast;
  for (int k = 0; k < 6; ++k)
    fast = both(fast, both(greater_equal(s[k][k], splat(0x1p-40)), less_equal(s[k][k], splat(0x1p40))));
  const W trace = (s[0][0] + (s[1][1] + s[2][2])) + (s[3][3] + (s[4][4] + s[5][5]));
  W a[6], b2[5];
  tridiagonal_step<0>(s, a, b2);
  tridiagonal_step<1>(s, a, b2);
  tridiagonal_step<2>(s, a, b2);
  tridiagonal_step<3>(s, a, b2);
  a[4] = s[4][4];
  a[5] = s[5][5];
  b2[4] = s[5][4] * s[5][4];
  for (int k = 0; k < 5; ++k) {  // a negligible off-diagonal splits the scalar code's tridiagonal
    const W sum = a[k] + a[k + 1];
    fast = both(fast, ~less_equal(b2[k], (splat(kSplit * kSplit) * sum) * sum));
  }
  M settled;
  W lambda;
  smallest_eigenvalue(a, b2, trace, fast, settled, lambda);
  settled = both(settled, less_equal(trace, splat(kFastPathRatio * kFastPathRatio) * lambda));
  store(sqrt(lambda), out);
  long long bits[kLanes];
  __builtin_memcpy(bits, &settled, sizeof bits);
  for (int l = 0; l < kLanes; ++l) answered[l] = bits[l] != 0;
}

#undef HEXAPOD_SIGMA_PACKWISE
#undef HEXAPOD_SIGMA_INLINE

}  // namespace sigma
}  // namespace

extern const SigmaLaneKernel sigma_kernel;
const SigmaLaneKernel sigma_kernel = {&sigma::sigma_min};

}  // namespace hexapod::detail::fk_lanes::HEXAPOD_LANE_ISA
