// The Study-parameter system of the 6-6 forward kinematics (see all_solutions/homotopy.hpp).

#include <cmath>
#include <cstring>
#include <utility>

#include "all_solutions_internal.hpp"

namespace hexapod::all_solutions {

namespace detail {

}  // namespace detail

StudyVector evaluate(const StudyParameters& P, const StudyVector& chart, const StudyVector& x) noexcept {
  StudyVector F;
  const Complex* e = x.data();
  const Complex* g = x.data() + 4;
  const Complex ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
  F[0] = e[0] * g[0] + e[1] * g[1] + e[2] * g[2] + e[3] * g[3];
  for (int i = 0; i < 6; ++i) {
    detail::Quat w;
    detail::leg_terms(e, g, P.platform[i] - P.base[i], P.platform[i] + P.base[i], w);
    F[1 + i] = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3] - P.length_sq[i] * ee;
  }
  F[7] = chart.cwiseProduct(x).sum() - Complex(1.0);
  return F;
}

void evaluate_with_jacobian(const StudyParameters& P, const StudyVector& chart, const StudyVector& x, StudyVector& F,
                            StudyMatrix& J) noexcept {
  detail::SplitMatrix S;
  detail::evaluate_split(P, chart, x, F, S);
  for (int r = 0; r < 8; ++r)
    for (int k = 0; k < 8; ++k) J(r, k) = Complex(S.re[r][k], S.im[r][k]);
}

namespace detail {

void evaluate_split(const StudyParameters& P, const StudyVector& chart, const StudyVector& x, StudyVector& F,
                    SplitMatrix& J, Quat* legs) noexcept {
  const Complex* e = x.data();
  const Complex* g = x.data() + 4;
  const auto set = [&J](int r, int k, const Complex& v) {
    J.re[r][k] = v.real();
    J.im[r][k] = v.imag();
  };
  const Complex ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
  F[0] = e[0] * g[0] + e[1] * g[1] + e[2] * g[2] + e[3] * g[3];
  for (int k = 0; k < 4; ++k) {
    set(0, k, g[k]);
    set(0, 4 + k, e[k]);
  }
  for (int i = 0; i < 6; ++i) {
    Quat w, ge;
    const ComplexPoint d = P.platform[i] - P.base[i], c = P.platform[i] + P.base[i];
    leg_terms(e, g, d, c, w);
    leg_gradient_e(w, d, c, ge);
    if (legs) legs[i] = w;
    F[1 + i] = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3] - P.length_sq[i] * ee;
    for (int k = 0; k < 4; ++k) {
      set(1 + i, k, 2.0 * (ge[k] - P.length_sq[i] * e[k]));
      set(1 + i, 4 + k, 2.0 * w[k]);
    }
  }
  F[7] = chart.cwiseProduct(x).sum() - Complex(1.0);
  for (int k = 0; k < 8; ++k) set(7, k, chart[k]);
}

namespace {

constexpr int kN = 8;
using Table = double[kN][kN];

// Every loop below has bounds known at compile time (the step index is a template parameter), and
// the row updates run over whole pairs of columns: the compiler turns them into vector operations.
// Entries left of the diagonal of the working rows are eliminated (zero up to rounding); updating
// them too costs nothing extra in vector form and they are never read.

// Elimination step c on the working rows (a = A with rows swapped), L stored by columns.
template <int c>
inline bool eliminate(Table& ar, Table& ai, LuFactor& lu) noexcept {
  int p = c;
  double best = ar[c][c] * ar[c][c] + ai[c][c] * ai[c][c];
  for (int r = c + 1; r < kN; ++r) {
    const double v = ar[r][c] * ar[r][c] + ai[r][c] * ai[r][c];
    if (v > best) {
      best = v;
      p = r;
    }
  }
  lu.pivot[c] = p;
  if (!(best > 0.0) || !std::isfinite(best)) return false;
  if (p != c) {
    for (int k = 0; k < kN; ++k) {
      std::swap(ar[c][k], ar[p][k]);
      std::swap(ai[c][k], ai[p][k]);
    }
    for (int k = 0; k < c; ++k) {  // the multipliers found so far belong to the rows they were found for
      std::swap(lu.lr[k][c], lu.lr[k][p]);
      std::swap(lu.li[k][c], lu.li[k][p]);
    }
  }
  const double inv_r = ar[c][c] / best, inv_i = -ai[c][c] / best;
  lu.dr[c] = inv_r;
  lu.di[c] = inv_i;
  constexpr int k0 = c & ~1;  // first column of the pair holding column c
  double pr[kN], pi[kN];      // the pivot row, apart: no aliasing with the rows it updates
  for (int k = k0; k < kN; ++k) {
    pr[k] = ar[c][k];
    pi[k] = ai[c][k];
  }
  for (int r = c + 1; r < kN; ++r) {
    const double fr = ar[r][c] * inv_r - ai[r][c] * inv_i;
    const double fi = ar[r][c] * inv_i + ai[r][c] * inv_r;
    lu.lr[c][r] = fr;
    lu.li[c][r] = fi;
    for (int k = k0; k < kN; ++k) {
      ar[r][k] -= fr * pr[k] - fi * pi[k];
      ai[r][k] -= fr * pi[k] + fi * pr[k];
    }
  }
  return true;
}

template <int... c>
inline bool eliminate_all(Table& ar, Table& ai, LuFactor& lu, std::integer_sequence<int, c...>) noexcept {
  return (eliminate<c>(ar, ai, lu) && ...);  // stops at the first vanishing pivot
}

// Substitution with column k: b[r] -= M(r, k) b[k] over the rows r of the pair range [r0, r1).
template <int r0, int r1>
inline void axpy(const double* mr, const double* mi, double xr, double xi, double* br, double* bi) noexcept {
  for (int r = r0; r < r1; ++r) {
    br[r] -= mr[r] * xr - mi[r] * xi;
    bi[r] -= mr[r] * xi + mi[r] * xr;
  }
}
template <int k>
inline void forward_column(const LuFactor& lu, double* br, double* bi) noexcept {
  axpy<(k + 1) & ~1, kN>(lu.lr[k], lu.li[k], br[k], bi[k], br, bi);  // L(r, k) = 0 for r <= k
}
template <int k>
inline void backward_column(const LuFactor& lu, double* br, double* bi) noexcept {
  const double xr = br[k] * lu.dr[k] - bi[k] * lu.di[k];
  const double xi = br[k] * lu.di[k] + bi[k] * lu.dr[k];
  br[k] = xr;
  bi[k] = xi;
  axpy<0, (k + 1) & ~1>(lu.ur[k], lu.ui[k], xr, xi, br, bi);  // U(r, k) stored as 0 for r >= k
}
template <int... k>
inline void substitute(const LuFactor& lu, double* br, double* bi, std::integer_sequence<int, k...>) noexcept {
  (forward_column<k>(lu, br, bi), ...);
  (backward_column<kN - 1 - k>(lu, br, bi), ...);
}

}  // namespace

bool LuFactor::factor(const StudyMatrix& A) noexcept {
  SplitMatrix S;
  for (int r = 0; r < kN; ++r)
    for (int k = 0; k < kN; ++k) {
      S.re[r][k] = A(r, k).real();
      S.im[r][k] = A(r, k).imag();
    }
  return factor(S);
}

bool LuFactor::factor(SplitMatrix& A) noexcept {
  // The substitutions run over pairs of rows: the one entry of a pair on the diagonal must be 0.
  for (int k = 0; k < kN; k += 2) lr[k][k] = li[k][k] = 0.0;
  for (int k = 1; k < kN; k += 2) ur[k][k] = ui[k][k] = 0.0;
  const bool ok = eliminate_all(A.re, A.im, *this, std::make_integer_sequence<int, kN>{});
  for (int k = 1; k < kN; ++k)  // U by columns
    for (int r = 0; r < k; ++r) {
      ur[k][r] = A.re[r][k];
      ui[k][r] = A.im[r][k];
    }
  return ok;
}

void LuFactor::solve(StudyVector& b) const noexcept {
  alignas(16) double br[kN], bi[kN];
  // P A = L U (whole rows were swapped during the factorisation): permute b first, then substitute.
  for (int c = 0; c < kN; ++c)
    if (pivot[c] != c) std::swap(b[c], b[pivot[c]]);
  for (int k = 0; k < kN; ++k) {
    br[k] = b[k].real();
    bi[k] = b[k].imag();
  }
  substitute(*this, br, bi, std::make_integer_sequence<int, kN>{});
  for (int k = 0; k < kN; ++k) b[k] = Complex(br[k], bi[k]);
}

}  // namespace detail

bool solve_linear(StudyMatrix& A, StudyVector& b) noexcept {
  detail::LuFactor lu;
  if (!lu.factor(A)) return false;
  lu.solve(b);
  return true;
}

}  // namespace hexapod::all_solutions
