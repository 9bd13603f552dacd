#include "smallest_singular_value.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "singular_values.hpp"

namespace hexapod::detail {

namespace {

constexpr int kMaxLaguerreSteps = 16;
/// An off-diagonal of the tridiagonal below this times its two diagonal entries splits it.
constexpr double kSplit = 16.0 * std::numeric_limits<double>::epsilon();
/// A Laguerre step below this (relative) leaves an error of order its cube near a simple root: the
/// iterate is then tested (see smallest_eigenvalue).
constexpr double kSettledStep = 1e-5;

/// Step K of the Householder tridiagonalisation of the symmetric s (both triangles updated): the
/// reflector H = I - v v^T / c, v = x - alpha e_0, c = |x|^2 - x_0 alpha, that maps the column
/// x = s(K+1 .. 5, K) to alpha e_0. H S H = S - v w^T - w v^T with p = S v / c and
/// w = p - (p.v / 2c) v. S v = S x - alpha S e_0 and p.v come from products taken before the square
/// root (fixed sizes, so that the loops unroll and the square root and division overlap them).
/// Only the lower triangle of the trailing block is read and updated (its upper one is left stale).
template <int K>
void tridiagonal_step(Matrix6d& s, double a[6], double b2[5]) noexcept {
  constexpr int m = 5 - K;
  double x[m], sx[m], xx = 0.0;
  for (int i = 0; i < m; ++i) {
    x[i] = s(K + 1 + i, K);
    xx += x[i] * x[i];
  }
  for (int i = 0; i < m; ++i) {
    double sum = 0.0;
    for (int j = 0; j < m; ++j) sum += (j >= i ? s(K + 1 + j, K + 1 + i) : s(K + 1 + i, K + 1 + j)) * x[j];
    sx[i] = sum;
  }
  double xsx = 0.0;
  for (int i = 0; i < m; ++i) xsx += x[i] * sx[i];
  a[K] = s(K, K);
  b2[K] = xx;  // alpha^2
  const double x0 = x[0], tail = xx - x0 * x0;
  if (!(tail > 0.0)) return;  // already tridiagonal in this column
  const double alpha = x0 > 0.0 ? -std::sqrt(xx) : std::sqrt(xx);
  const double inverse_c = 1.0 / (xx - x0 * alpha);
  const double s00 = s(K + 1, K + 1);
  double v[m], p[m];
  for (int i = 0; i < m; ++i) {
    v[i] = x[i];
    p[i] = (sx[i] - alpha * s(K + 1 + i, K + 1)) * inverse_c;
  }
  v[0] -= alpha;
  // p.v = (x.Sx - 2 alpha (Sx)_0 + alpha^2 s_00) / c
  const double half = 0.5 * inverse_c * inverse_c * (xsx - 2.0 * alpha * sx[0] + alpha * alpha * s00);
  for (int i = 0; i < m; ++i) p[i] -= half * v[i];
  for (int j = 0; j < m; ++j)
    for (int i = j; i < m; ++i) s(K + 1 + i, K + 1 + j) -= v[i] * p[j] + p[i] * v[j];
}

/// The symmetric s (its lower triangle) as a tridiagonal with the same eigenvalues (orthogonal
/// similarity): diagonal a, off-diagonal squares b2 (b2[i] couples i and i + 1).
void tridiagonalise(Matrix6d& s, double a[6], double b2[5]) noexcept {
  tridiagonal_step<0>(s, a, b2);
  tridiagonal_step<1>(s, a, b2);
  tridiagonal_step<2>(s, a, b2);
  tridiagonal_step<3>(s, a, b2);
  a[4] = s(4, 4);
  a[5] = s(5, 5);
  b2[4] = s(5, 4) * s(5, 4);
}

/// Laguerre's step from x for the tridiagonal (a, b2) of size n, when T - x I is positive definite
/// (else false). The leading principal minors p_i of T - x I follow a three-term recurrence, with
/// their first and second derivatives in x (no division: a few multiply-adds of latency per row);
/// T - x I is positive definite iff every p_i > 0 (Sylvester's criterion). With p = p_n, d = p',
/// e = p'': g = sum 1 / (lambda_i - x) = -d / p, h = sum 1 / (lambda_i - x)^2 = g^2 - e / p, and
/// the step n / (g + sqrt((n - 1)(n h - g^2))) = n p / (-d + sqrt((n - 1)((n - 1) d^2 - n e p))):
/// one square root and one division. The minors stay in range: see smallest_eigenvalue_of_gram.
/// (n fixed, so that the rows unroll.)
template <int n>
bool laguerre_step(const double* a, const double* b2, double x, double& step) noexcept {
  double p0 = 1.0, d0 = 0.0, e0 = 0.0;       // p_{i-2} and its derivatives (p_{-1} = 1)
  double p1 = a[0] - x, d1 = -1.0, e1 = 0.0;  // p_{i-1}
  bool positive = p1 > 0.0;
  for (int i = 1; i < n; ++i) {
    const double c = a[i] - x;
    const double p = c * p1 - b2[i - 1] * p0;
    const double d = c * d1 - p1 - b2[i - 1] * d0;
    const double e = c * e1 - 2.0 * d1 - b2[i - 1] * e0;
    positive &= p > 0.0;
    p0 = p1, d0 = d1, e0 = e1;
    p1 = p, d1 = d, e1 = e;
  }
  if (!positive) return false;
  const double m = n - 1.0;
  step = n * p1 / (-d1 + std::sqrt(m * std::max(0.0, m * d1 * d1 - n * e1 * p1)));
  return std::isfinite(step) && step >= 0.0;
}

/// Whether T - x I is positive definite (every leading minor > 0), i.e. no eigenvalue at or below x.
template <int n>
bool positive_definite_above(const double* a, const double* b2, double x) noexcept {
  double p0 = 1.0, p1 = a[0] - x;
  bool positive = p1 > 0.0;
  for (int i = 1; i < n; ++i) {
    const double p = (a[i] - x) * p1 - b2[i - 1] * p0;
    positive &= p > 0.0;
    p0 = p1;
    p1 = p;
  }
  return positive;
}

/// The smallest eigenvalue of the positive definite tridiagonal (a, b2), whose trace is `trace`, by
/// Laguerre's iteration from 0. With y_i = 1 / (lambda_i - x), g = sum y_i, h = sum y_i^2, the
/// largest y_i is at most (g + sqrt((n - 1)(n h - g^2))) / n (Samuelson's inequality), so x plus the
/// Laguerre step n / (g + sqrt((n - 1)(n h - g^2))) stays below lambda_1: the iteration rises
/// monotonically, cubically near a simple root. Once a step is below kSettledStep (relative), the
/// iterate is certified from above: T - lambda (1 + tau) I is not positive definite, tau = 4 eps
/// trace / lambda (the rounding level of the count); else the iteration goes on. False (not positive
/// definite, no certificate within kMaxLaguerreSteps) sends the caller to the full SVD.
template <int n>
bool smallest_eigenvalue(const double* a, const double* b2, double trace, double& lambda) noexcept {
  if (n == 1) {
    lambda = a[0];
    return a[0] > 0.0;
  }
  const auto tolerance = [trace](double y) {
    return std::max(4.0 * std::numeric_limits<double>::epsilon() * trace / y, 1e-15);
  };
  double x = 0.0;
  for (int step = 0; step < kMaxLaguerreSteps; ++step) {
    double step_size = 0.0;
    if (!laguerre_step<n>(a, b2, x, step_size)) {
      // x (a lower bound by the argument above) is within rounding of lambda_1: certify from below.
      lambda = x;
      return step > 0 && positive_definite_above<n>(a, b2, x * (1.0 - tolerance(x)));
    }
    const double next = x + step_size;
    if (!(next > 0.0)) return false;
    if (step_size <= kSettledStep * next && !positive_definite_above<n>(a, b2, next * (1.0 + tolerance(next)))) {
      lambda = next;
      return true;
    }
    x = next;
  }
  return false;
}

/// smallest_eigenvalue<n> of a block of n = 1 .. 6 rows.
bool smallest_eigenvalue(const double* a, const double* b2, int n, double trace, double& lambda) noexcept {
  switch (n) {
    case 1: return smallest_eigenvalue<1>(a, b2, trace, lambda);
    case 2: return smallest_eigenvalue<2>(a, b2, trace, lambda);
    case 3: return smallest_eigenvalue<3>(a, b2, trace, lambda);
    case 4: return smallest_eigenvalue<4>(a, b2, trace, lambda);
    case 5: return smallest_eigenvalue<5>(a, b2, trace, lambda);
    default: return smallest_eigenvalue<6>(a, b2, trace, lambda);
  }
}

/// The lower triangle of A^T A: Eigen's dot products of the columns, which are the bits of its
/// product A.transpose() * A (fk/sigma_lane_kernels.inc repeats them), at 21 of its 36 entries.
void gram(const Matrix6d& A, Matrix6d& s) noexcept {
  for (int j = 0; j < 6; ++j)
    for (int i = j; i < 6; ++i) s(i, j) = A.col(i).dot(A.col(j));
}

/// The fast path on the lower triangle of s = A^T A (scaled so that neither s nor the minors of
/// laguerre_step, ~lambda^6 with lambda >= trace / kFastPathRatio^2, over- or underflow): the
/// smallest eigenvalue, or false for the full SVD.
bool smallest_eigenvalue_of_gram(Matrix6d& s, double& lambda) noexcept {
  const double frobenius_squared = (s(0, 0) + (s(1, 1) + s(2, 2))) + (s(3, 3) + (s(4, 4) + s(5, 5)));  // s.trace()
  double a[6], b2[5];
  tridiagonalise(s, a, b2);
  // Split where an off-diagonal is negligible (it moves no eigenvalue by more than itself, ~eps |T|):
  // exactly equal singular values (symmetric hexapods at symmetric poses) then lie in different
  // blocks, each a simple root there, where Laguerre converges cubically (on a double root it
  // converges only linearly).
  lambda = std::numeric_limits<double>::infinity();
  bool settled = true;
  for (int start = 0, end = 0; end < 6 && settled; start = ++end) {
    while (end < 5 && !(b2[end] <= kSplit * kSplit * (a[end] + a[end + 1]) * (a[end] + a[end + 1]))) ++end;
    double block = 0.0;
    settled = smallest_eigenvalue(a + start, b2 + start, end - start + 1, frobenius_squared, block);
    lambda = std::min(lambda, block);
  }
  return settled && frobenius_squared <= kFastPathRatio * kFastPathRatio * lambda;
}

/// smallest_singular_value() of A, entries not checked for finiteness yet.
double smallest_of(const Matrix6d& A) noexcept {
  // The common case first: columns of A^T A with squared norms (its diagonal) in [2^-40, 2^40]
  // (entries of A below 2^20, one per column above ~2^-21: every Jacobian in practice) and finite
  // (a NaN or infinite entry makes its column's one NaN or infinite).
  Matrix6d s;
  gram(A, s);
  double lambda = 0.0;
  const Vector6d column_norms2 = s.diagonal();
  if ((column_norms2.array() >= 0x1p-40).all() && (column_norms2.array() <= 0x1p40).all())
    return smallest_eigenvalue_of_gram(s, lambda) ? std::sqrt(lambda) : singular_values(A)[5];
  if (!A.allFinite()) return std::numeric_limits<double>::quiet_NaN();
  const double largest = A.cwiseAbs().maxCoeff();
  if (largest == 0.0) return 0.0;
  // Otherwise A is scaled by a power of two (exact) to a largest entry in [0.5, 1), which bounds
  // s and the minors alike, unless 2^-exponent itself overflows or underflows (the SVD then).
  int exponent = 0;
  std::frexp(largest, &exponent);
  if (exponent > -1000 && exponent < 1000) {
    const Matrix6d scaled = A * std::ldexp(1.0, -exponent);
    gram(scaled, s);
    if (smallest_eigenvalue_of_gram(s, lambda)) return std::ldexp(std::sqrt(lambda), exponent);
  }
  return singular_values(A)[5];
}

}  // namespace

double smallest_singular_value(const Matrix6d& A) noexcept { return smallest_of(A); }

double normalised_sigma_min(const Matrix6d& J, double characteristic_length) noexcept {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(characteristic_length > 0.0) || !std::isfinite(characteristic_length)) return nan;
  // J is finite iff the scaled J is, unless the division overflows (a tiny length): NaN for both.
  Matrix6d scaled = J;
  scaled.rightCols<3>() *= 1.0 / characteristic_length;
  return smallest_of(scaled);
}

}  // namespace hexapod::detail
