#include "singular_values.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexapod::detail {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
/// Columns x, y count as orthogonal when |x . y| <= kTolerance |x| |y|: the column norms are then
/// the singular values to a relative error of order kTolerance.
constexpr double kTolerance = 4.0 * kEps;
/// A sweep whose rotations all have |sin| below this leaves cosines of order its square (Jacobi
/// converges quadratically), i.e. ~1e-14: no further sweep is needed to confirm it.
constexpr double kLastSweepSine = 1e-7;
constexpr int kMaxSweeps = 40;
/// Above this estimate of the condition number, sigma_min is refined (see singular_values()).
constexpr double kRefineAbove = 1e3;
/// Squared column norms below this (the matrix scaled to a largest entry in [0.5, 1)) are not
/// reduced by Householder: see pivoted_qr().
constexpr double kNegligibleSquaredNorm = 1e-280;

/// Parallel (round-robin) ordering: the three pairs of a round touch disjoint columns, so their
/// rotations are independent and the CPU overlaps their square roots and divisions.
constexpr int kRounds[5][3][2] = {{{0, 5}, {1, 4}, {2, 3}},
                                  {{0, 4}, {3, 5}, {1, 2}},
                                  {{0, 3}, {2, 4}, {1, 5}},
                                  {{0, 2}, {1, 3}, {4, 5}},
                                  {{0, 1}, {2, 5}, {3, 4}}};

/// A P = Q R by Householder reflections with column pivoting. `a` becomes R^T (the rows of R as
/// columns): Jacobi on R^T needs about one sweep fewer than on A (its columns are nearly
/// orthogonal and graded), and R^T = P^T A^T Q has A's singular values. Q = H_0 ... H_5 with
/// H_k = I - beta_k v_k v_k^T, v_k = reflectors.col(k).
void pivoted_qr(Matrix6d& a, Matrix6d& reflectors, Vector6d& beta) noexcept {
  reflectors.setZero();
  beta.setZero();
  for (int k = 0; k < 6; ++k) {
    int pivot = k;
    double best = -1.0;
    for (int j = k; j < 6; ++j) {
      const double n = a.col(j).tail(6 - k).squaredNorm();
      if (n > best) best = n, pivot = j;
    }
    if (pivot != k) a.col(k).swap(a.col(pivot));
    // The rest is left as it is (still an orthogonal transform of A) when its largest column is
    // below 1e-140 of sigma_max: a reflector of such a column would be built from squares in the
    // subnormal range, and |v|^2 could round to 0 (a NaN reflector).
    if (!(best > kNegligibleSquaredNorm)) break;
    const double head = a(k, k), norm = std::sqrt(best);
    const double alpha = head > 0.0 ? -norm : norm;
    auto v = reflectors.col(k);
    v.tail(6 - k) = a.col(k).tail(6 - k);
    v[k] -= alpha;
    beta[k] = 1.0 / (best + std::abs(head) * norm);  // 2 / |v|^2, |v|^2 = 2 (|x|^2 + |x_k| |x|)
    for (int j = k + 1; j < 6; ++j) a.col(j) -= (beta[k] * v.dot(a.col(j))) * v;
    a.col(k).tail(5 - k).setZero();  // rows above k hold R's entries of column k
    a(k, k) = alpha;
  }
  a.transposeInPlace();
}

/// One-sided Jacobi on the columns of a, until they are orthogonal; with Accumulate the same
/// rotations are applied to w.
template <bool Accumulate>
void orthogonalise_columns(Matrix6d& a, Matrix6d& w) noexcept {
  for (int sweep = 0; sweep < kMaxSweeps; ++sweep) {
    bool rotated = false;
    double largest_sine = 0.0;
    for (const auto& round : kRounds) {
      double c[3], s[3];
      for (int p = 0; p < 3; ++p) {
        const auto x = a.col(round[p][0]), y = a.col(round[p][1]);
        const double alpha = x.squaredNorm(), beta = y.squaredNorm(), gamma = x.dot(y);
        // Branch-free, so that the three pairs overlap. Near-zero columns (alpha beta <= 1e-300)
        // are left alone: their singular values are below 1e-75 of the largest.
        const bool on = gamma * gamma > kTolerance * kTolerance * (alpha * beta) && alpha * beta > 1e-300;
        rotated |= on;
        // The rotation that zeroes x . y: tan(theta) = g / (|d| + sqrt(d^2 + g^2)) (the smaller
        // angle), with d = beta - alpha, g = 2 gamma; (c, s) = (|d| + r, g) / its length.
        const double d = beta - alpha, g = on ? 2.0 * gamma : 0.0, h = std::abs(d) + std::sqrt(d * d + g * g);
        const double inverse = on ? 1.0 / std::sqrt(h * h + g * g) : 1.0;
        c[p] = on ? h * inverse : 1.0;
        s[p] = std::copysign(1.0, d) * g * inverse;
        largest_sine = std::max(largest_sine, std::abs(s[p]));
      }
      for (int p = 0; p < 3; ++p) {
        auto x = a.col(round[p][0]), y = a.col(round[p][1]);
        const Vector6d x0 = x;
        x = c[p] * x0 - s[p] * y;
        y = s[p] * x0 + c[p] * y;
        if constexpr (Accumulate) {
          auto wx = w.col(round[p][0]), wy = w.col(round[p][1]);
          const Vector6d w0 = wx;
          wx = c[p] * w0 - s[p] * wy;
          wy = s[p] * w0 + c[p] * wy;
        }
      }
    }
    if (!rotated || largest_sine < kLastSweepSine) break;
  }
}

/// x * y exactly as hi + lo (Dekker's product: no FMA needed; |x|, |y| <= 8 here, no overflow).
inline void exact_product(double x, double y, double& hi, double& lo) noexcept {
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  const double xs = kSplit * x, ys = kSplit * y;
  const double xh = xs - (xs - x), xl = x - xh, yh = ys - (ys - y), yl = y - yh;
  hi = x * y;
  lo = ((xh * yh - hi) + xh * yl + xl * yh) + xl * yl;
}

/// |A^T u| / |u| with A^T u summed in twice the working precision (Ogita-Rump-Oishi Dot2).
double accurate_ratio(const Matrix6d& A, const Vector6d& u) noexcept {
  Vector6d z;
  for (int j = 0; j < 6; ++j) {
    double sum = 0.0, error = 0.0;
    for (int k = 0; k < 6; ++k) {
      double p, q;
      exact_product(A(k, j), u[k], p, q);
      const double t = sum + p, b = t - sum;
      error += ((sum - (t - b)) + (p - b)) + q;
      sum = t;
    }
    z[j] = sum + error;
  }
  return z.norm() / u.norm();
}

/// x * 2^e in two exact steps: 2^e alone over- or underflows for |e| > 1022 (subnormal or
/// near-overflow matrices), the two halves do not.
template <class Matrix>
Matrix times_power_of_two(const Matrix& x, int e) noexcept {
  const int half = e / 2;
  return (x * std::ldexp(1.0, half)) * std::ldexp(1.0, e - half);
}

}  // namespace

Vector6d singular_values(const Matrix6d& A) noexcept {
  if (!A.allFinite()) return Vector6d::Constant(std::numeric_limits<double>::quiet_NaN());
  const double largest = A.cwiseAbs().maxCoeff();
  if (largest == 0.0) return Vector6d::Zero();
  // Scale by a power of two (exact) to a largest entry in [0.5, 1): no square overflows, and a
  // column norm squared underflows only below 1e-150 of the largest singular value.
  int exponent = 0;
  std::frexp(largest, &exponent);
  const Matrix6d scaled = times_power_of_two(A, -exponent);
  Matrix6d a = scaled, reflectors, w;
  Vector6d beta;
  pivoted_qr(a, reflectors, beta);
  // |R_00 / R_55| estimates kappa within a small factor (column pivoting).
  const bool refine = !(std::abs(a(0, 0)) <= kRefineAbove * std::abs(a(5, 5)));
  if (refine) {
    w.setIdentity();
    orthogonalise_columns<true>(a, w);
  } else {
    orthogonalise_columns<false>(a, w);
  }
  Vector6d sigma;
  for (int j = 0; j < 6; ++j) {
    const double squared = a.col(j).squaredNorm();
    sigma[j] = squared > 1e-280 ? std::sqrt(squared) : a.col(j).stableNorm();
  }
  if (refine) {
    // A column of R^T computed by rotations carries absolute errors ~ eps sigma_max, i.e. a
    // relative error ~ eps kappa in sigma_min. The accumulated rotations are accurate to eps as an
    // orthogonal matrix: u = Q W e_min is A's left singular vector to the accuracy perturbation
    // theory allows, and |A^T u| in twice the precision gives sigma_min to ~1e-15 relative
    // (the error is quadratic in u's: |A^T u|^2 = sum_i sigma_i^2 (u_i . u)^2).
    int smallest = 0;
    sigma.minCoeff(&smallest);
    if (sigma[smallest] > 0.0) {
      Vector6d u = w.col(smallest);
      for (int k = 5; k >= 0; --k) u -= (beta[k] * reflectors.col(k).dot(u)) * reflectors.col(k);
      const double refined = accurate_ratio(scaled, u);
      if (std::isfinite(refined)) sigma[smallest] = refined;
    }
  }
  std::sort(sigma.data(), sigma.data() + 6, [](double x, double y) { return x > y; });
  return times_power_of_two(sigma, exponent);
}

}  // namespace hexapod::detail
