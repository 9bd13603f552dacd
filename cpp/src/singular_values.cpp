#include "singular_values.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace hexapod::detail {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// Columns x, y count as orthogonal when |x . y| <= kTolerance |x| |y|: the column norms are then
/// the singular values to a relative error of order kTolerance.
constexpr double kTolerance = 4.0 * kEps;
/// A sweep whose rotations all have |tan| below this leaves cosines of order its square (Jacobi
/// converges quadratically), i.e. ~1e-14: no further sweep is needed to confirm it.
constexpr double kLastSweepTangent = 1e-7;
constexpr int kMaxSweeps = 40;
/// Above this estimate of the condition number, sigma_min is refined (see singular_values()).
constexpr double kRefineAbove = 1e3;
/// Squared column norms below this (the matrix scaled to a largest entry in [0.5, 1)) are not
/// reduced by Householder: see pivoted_qr().
constexpr double kNegligibleSquaredNorm = 1e-280;
/// A squared norm updated by subtraction to below this fraction of its old value has lost digits
/// (the column shrank by cancellation): it is recomputed from the column instead.
constexpr double kRecomputeBelow = 1.0 / 1024.0;

/// Parallel (round-robin) ordering: the three pairs of a round touch disjoint columns, so their
/// rotations are independent and the CPU overlaps their square roots and divisions. Of the 120
/// orders of the five rounds and the 720 labellings of the columns, this one (neighbours in R's
/// grading first) needs the fewest rounds with a rotation: 13.3 per paper type 1 Jacobian against
/// 14.7 in the plain round-robin order, 15.7 against 16.3 on Gaussian matrices.
constexpr int kRounds[5][3][2] = {{{0, 1}, {2, 3}, {4, 5}},
                                  {{0, 4}, {1, 2}, {3, 5}},
                                  {{0, 5}, {1, 3}, {2, 4}},
                                  {{0, 3}, {1, 4}, {2, 5}},
                                  {{0, 2}, {1, 5}, {3, 4}}};

/// Six columns of six, each 16-byte aligned (three SSE2 pairs): col[j][i] is entry (i, j).
struct Columns {
  alignas(16) double col[6][6];
};

#if defined(__SSE2__)
/// x . y as SSE2 computes it: the even and the odd entries summed in two lanes, then added.
inline double dot(const double* x, const double* y) noexcept {
  __m128d acc = _mm_mul_pd(_mm_load_pd(x), _mm_load_pd(y));
  acc = _mm_add_pd(acc, _mm_mul_pd(_mm_load_pd(x + 2), _mm_load_pd(y + 2)));
  acc = _mm_add_pd(acc, _mm_mul_pd(_mm_load_pd(x + 4), _mm_load_pd(y + 4)));
  return _mm_cvtsd_f64(_mm_add_sd(acc, _mm_unpackhi_pd(acc, acc)));
}

/// (x, y) <- (cx x - t (cy y), cy y + t (cx x)).
inline void rotate(double* x, double* y, double cx, double cy, double t) noexcept {
  const __m128d a = _mm_set1_pd(cx), b = _mm_set1_pd(cy), tt = _mm_set1_pd(t);
  for (int i = 0; i < 6; i += 2) {
    const __m128d x0 = _mm_mul_pd(a, _mm_load_pd(x + i)), y0 = _mm_mul_pd(b, _mm_load_pd(y + i));
    _mm_store_pd(x + i, _mm_sub_pd(x0, _mm_mul_pd(tt, y0)));
    _mm_store_pd(y + i, _mm_add_pd(y0, _mm_mul_pd(tt, x0)));
  }
}

/// y -= f v.
inline void subtract_multiple(double* y, double f, const double* v) noexcept {
  const __m128d ff = _mm_set1_pd(f);
  for (int i = 0; i < 6; i += 2)
    _mm_store_pd(y + i, _mm_sub_pd(_mm_load_pd(y + i), _mm_mul_pd(ff, _mm_load_pd(v + i))));
}

inline void swap_columns(double* x, double* y) noexcept {
  for (int i = 0; i < 6; i += 2) {
    const __m128d x0 = _mm_load_pd(x + i), y0 = _mm_load_pd(y + i);
    _mm_store_pd(x + i, y0);
    _mm_store_pd(y + i, x0);
  }
}
#else
/// The same operations in the same order without SSE2.
inline double dot(const double* x, const double* y) noexcept {
  const double even = x[0] * y[0] + x[2] * y[2] + x[4] * y[4];
  const double odd = x[1] * y[1] + x[3] * y[3] + x[5] * y[5];
  return even + odd;
}

inline void rotate(double* x, double* y, double cx, double cy, double t) noexcept {
  for (int i = 0; i < 6; ++i) {
    const double x0 = cx * x[i], y0 = cy * y[i];
    x[i] = x0 - t * y0;
    y[i] = y0 + t * x0;
  }
}

inline void subtract_multiple(double* y, double f, const double* v) noexcept {
  for (int i = 0; i < 6; ++i) y[i] -= f * v[i];
}

inline void swap_columns(double* x, double* y) noexcept {
  for (int i = 0; i < 6; ++i) {
    const double x0 = x[i];
    x[i] = y[i];
    y[i] = x0;
  }
}
#endif

/// A P = Q R by Householder reflections with column pivoting. `a` (A's columns) becomes R^T's
/// columns (the rows of R): Jacobi on R^T needs about one sweep fewer than on A (its columns are
/// nearly orthogonal and graded), and R^T = P^T A^T Q has A's singular values. Q = H_0 ... H_4
/// with H_k = I - beta_k v_k v_k^T, v_k = v.col[k] (zero above k); beta_5 = 0.
void pivoted_qr(Columns& a, Columns& v, double beta[6]) noexcept {
  std::memset(v.col, 0, sizeof v.col);
  for (int k = 0; k < 6; ++k) beta[k] = 0.0;
  // Five reflections: the sixth would only flip the sign of R_55 (H_5 = I is kept, beta_5 = 0).
  for (int k = 0; k < 5; ++k) {
    int pivot = k;
    double best = -1.0;
    for (int j = k; j < 6; ++j) {
      double n = 0.0;
      for (int i = k; i < 6; ++i) n += a.col[j][i] * a.col[j][i];
      const bool larger = n > best;  // selects, not branches: the pivots are unpredictable
      best = larger ? n : best;
      pivot = larger ? j : pivot;
    }
    swap_columns(a.col[k], a.col[pivot]);  // also when pivot == k
    // The rest is left as it is (still an orthogonal transform of A) when its largest column is
    // below 1e-140 of sigma_max: a reflector of such a column would be built from squares in the
    // subnormal range, and |v|^2 could round to 0 (a NaN reflector).
    if (!(best > kNegligibleSquaredNorm)) break;
    double* x = a.col[k];
    const double head = x[k], norm = std::sqrt(best);
    const double alpha = head > 0.0 ? -norm : norm;
    double* vk = v.col[k];
    for (int i = k; i < 6; ++i) vk[i] = x[i];
    vk[k] -= alpha;
    beta[k] = 1.0 / (best + std::abs(head) * norm);  // 2 / |v|^2, |v|^2 = 2 (|x|^2 + |x_k| |x|)
    for (int j = k + 1; j < 6; ++j) {
      double* y = a.col[j];
      const double f = beta[k] * dot(vk, y);  // vk is zero above k: rows above k are untouched
      subtract_multiple(y, f, vk);
    }
    for (int i = k + 1; i < 6; ++i) x[i] = 0.0;
    x[k] = alpha;
  }
  Columns t;
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) t.col[i][j] = a.col[j][i];
  a = t;
}

/// One-sided Jacobi on the columns of a until they are orthogonal; on return column j of the
/// orthogonalised matrix is pending[j] * a.col[j]. Each rotation's cosine is applied lazily: with
/// the true columns x = c_i a_i, y = c_j a_j, the rotation by t = tan(theta) stores
/// (c x - s y) / c = c_i a_i - (t c_j) a_j and (s x + c y) / c = c_j a_j + (t c_i) a_i and leaves
/// c = 1 / sqrt(1 + t^2) pending; the angle comes from the stored columns' dot product with d
/// scaled by the same 1 / (c_i c_j). The cosine (a square root and a division) is then off the
/// critical path from one round to the next (dot, square root, division, rotate). The squared
/// norms are updated by the rotation formulas, not recomputed. With Accumulate the same column
/// operations are applied to w.
template <bool Accumulate>
void orthogonalise_columns(Columns& a, Columns& w, double pending[6]) noexcept {
  double n[6];       // squared norms of the true columns, updated by the rotation formulas
  double secant[6];  // 1 / pending
  for (int j = 0; j < 6; ++j) n[j] = dot(a.col[j], a.col[j]), pending[j] = secant[j] = 1.0;
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    bool rotated = false;
    double largest_tangent = 0.0;
#pragma GCC unroll 5
    for (int r = 0; r < 5; ++r) {
      const auto& round = kRounds[r];
      // The angle from the stored columns' dot product x.y / (c_i c_j): half of d scaled alike.
      double gamma[3], e[3];
      bool on[3];
#pragma GCC unroll 3
      for (int p = 0; p < 3; ++p) {
        const int i = round[p][0], j = round[p][1];
        const double ab = n[i] * n[j], q = secant[i] * secant[j];
        e[p] = 0.5 * (n[j] - n[i]) * q;
        gamma[p] = dot(a.col[i], a.col[j]);
        on[p] = gamma[p] * gamma[p] > (kTolerance * kTolerance) * (ab * (q * q)) && ab > 1e-300;
        // Without a refinement to follow, a rotation that would move both squared norms by less
        // than rounding (t x.y <= x.y^2 / |d| <= eps/4 min(|x|^2, |y|^2)) is skipped: the norms
        // are then the pair's singular values to eps/4 relative.
        if constexpr (!Accumulate)
          on[p] = on[p] && gamma[p] * gamma[p] > (0.5 * kEps) * (std::abs(e[p]) * q * std::min(n[i], n[j]));
      }
      if (!(on[0] | on[1] | on[2])) continue;
      rotated = true;
#pragma GCC unroll 3
      for (int p = 0; p < 3; ++p) {
        const int i = round[p][0], j = round[p][1];
        // The rotation that zeroes x . y, the smaller angle: with e = (|y|^2 - |x|^2) / 2,
        // t = x.y / (e + sign(e) sqrt(e^2 + x.y^2)); |x'|^2 = |x|^2 - t x.y, |y'|^2 = |y|^2 + t x.y.
        const double h = e[p] + std::copysign(std::sqrt(e[p] * e[p] + gamma[p] * gamma[p]), e[p]);
        const double t = on[p] ? gamma[p] / h : 0.0;
        const double sec = std::sqrt(1.0 + t * t), cosine = 1.0 / sec;
        largest_tangent = std::max(largest_tangent, std::abs(t));
        const double ci = pending[i], cj = pending[j];
        rotate(a.col[i], a.col[j], ci, cj, t);
        if constexpr (Accumulate) rotate(w.col[i], w.col[j], ci, cj, t);
        const double shift = t * gamma[p] * (ci * cj), ni = n[i] - shift, nj = n[j] + shift;
        pending[i] = pending[j] = cosine;
        secant[i] = secant[j] = sec;
        // The shrinking column's norm by subtraction loses digits when it shrinks much.
        n[i] = ni >= kRecomputeBelow * n[i] ? ni : dot(a.col[i], a.col[i]) * (cosine * cosine);
        n[j] = nj >= kRecomputeBelow * n[j] ? nj : dot(a.col[j], a.col[j]) * (cosine * cosine);
      }
    }
    if (!rotated || largest_tangent < kLastSweepTangent) break;
  }
}

/// x * y exactly as hi + lo (Dekker's product: no FMA needed; |x|, |y| <= 8 here, no overflow).
inline void exact_product(double x, double y, double& hi, double& lo) noexcept {
  constexpr double kSplit = 134217729.0;
  const double xs = kSplit * x, ys = kSplit * y;
  const double xh = xs - (xs - x), xl = x - xh, yh = ys - (ys - y), yl = y - yh;
  hi = x * y;
  lo = ((xh * yh - hi) + xh * yl + xl * yh) + xl * yl;
}

/// |A^T u| / |u|, A given by columns, A^T u in twice the precision (Dot2).
double accurate_ratio(const Columns& A, const double u[6]) noexcept {
  Vector6d z;
  for (int j = 0; j < 6; ++j) {
    double sum = 0.0, error = 0.0;
    for (int k = 0; k < 6; ++k) {
      double p, q;
      exact_product(A.col[j][k], u[k], p, q);
      const double t = sum + p, b = t - sum;
      error += ((sum - (t - b)) + (p - b)) + q;
      sum = t;
    }
    z[j] = sum + error;
  }
  return z.norm() / Eigen::Map<const Vector6d>(u).norm();
}

/// 2^e for |e| <= 1022, exactly (no libm call).
inline double power_of_two(int e) noexcept {
  const std::uint64_t bits = static_cast<std::uint64_t>(e + 1023) << 52;
  double x;
  std::memcpy(&x, &bits, sizeof x);
  return x;
}

}  // namespace

Vector6d singular_values(const Matrix6d& A) noexcept {
  const double* in = A.data();
  // Six independent accumulators (the order does not change a maximum, nor a sum of zeros): the
  // 36 entries need no chain of 36 dependent operations.
  double top[6] = {0, 0, 0, 0, 0, 0}, zeros[6] = {0, 0, 0, 0, 0, 0};
  for (int k = 0; k < 36; k += 6)
    for (int i = 0; i < 6; ++i) {
      zeros[i] += in[k + i] * 0.0;  // NaN if an entry is NaN or infinite
      top[i] = std::max(top[i], std::abs(in[k + i]));
    }
  const double largest =
      std::max(std::max(std::max(top[0], top[1]), std::max(top[2], top[3])), std::max(top[4], top[5]));
  const double poison = ((zeros[0] + zeros[1]) + (zeros[2] + zeros[3])) + (zeros[4] + zeros[5]);
  if (!(poison == 0.0)) return Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (largest == 0.0) return Vector6d::Zero();
  // Scale by a power of two (exact) to a largest entry in [0.5, 1): no square overflows, and a
  // column norm squared underflows only below 1e-150 of the largest singular value.
  std::uint64_t bits;
  std::memcpy(&bits, &largest, sizeof bits);
  const int biased = static_cast<int>(bits >> 52);  // largest > 0: no sign bit
  int exponent = biased - 1022;                      // largest = m 2^exponent, m in [0.5, 1)
  if (biased == 0) std::frexp(largest, &exponent);   // subnormal
  // Two exact steps: 2^-exponent alone over- or underflows for |exponent| > 1022.
  const int half = -exponent / 2;
  const double down1 = power_of_two(half), down2 = power_of_two(-exponent - half);
  Columns scaled, a, reflectors, w;
  for (int k = 0; k < 36; ++k) (&scaled.col[0][0])[k] = (in[k] * down1) * down2;
  a = scaled;
  double beta[6];
  pivoted_qr(a, reflectors, beta);
  double pending[6];
  // |R_00 / R_55| estimates kappa within a small factor (column pivoting).
  const bool refine = !(std::abs(a.col[0][0]) <= kRefineAbove * std::abs(a.col[5][5]));
  if (refine) {
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) w.col[j][i] = i == j ? 1.0 : 0.0;
    orthogonalise_columns<true>(a, w, pending);
  } else {
    orthogonalise_columns<false>(a, w, pending);
  }
  double sigma[6];
  for (int j = 0; j < 6; ++j) {
    const double squared = dot(a.col[j], a.col[j]);
    sigma[j] = pending[j] * (squared > 1e-280 ? std::sqrt(squared) : Eigen::Map<const Vector6d>(a.col[j]).stableNorm());
  }
  if (refine) {
    // A column of R^T computed by rotations carries absolute errors ~ eps sigma_max, i.e. a
    // relative error ~ eps kappa in sigma_min. The accumulated rotations are accurate to eps as an
    // orthogonal matrix (up to the pending column scales, which |A^T u| / |u| ignores): u = Q W e_min
    // is A's left singular vector to the accuracy perturbation theory allows, and |A^T u| in twice
    // the precision gives sigma_min to ~1e-15 relative (the error is quadratic in u's).
    int smallest = 0;
    for (int j = 1; j < 6; ++j)
      if (sigma[j] < sigma[smallest]) smallest = j;
    if (sigma[smallest] > 0.0) {
      double u[6];
      for (int i = 0; i < 6; ++i) u[i] = w.col[smallest][i];
      for (int k = 5; k >= 0; --k) {
        const double f = beta[k] * dot(reflectors.col[k], u);
        for (int i = 0; i < 6; ++i) u[i] -= f * reflectors.col[k][i];
      }
      const double refined = accurate_ratio(scaled, u);
      if (std::isfinite(refined)) sigma[smallest] = refined;
    }
  }
  for (int i = 1; i < 6; ++i)  // insertion sort, descending
    for (int j = i; j > 0 && sigma[j - 1] < sigma[j]; --j) std::swap(sigma[j - 1], sigma[j]);
  const int up = exponent / 2;
  const double up1 = power_of_two(up), up2 = power_of_two(exponent - up);
  Vector6d out;
  for (int i = 0; i < 6; ++i) out[i] = (sigma[i] * up1) * up2;
  return out;
}

}  // namespace hexapod::detail
