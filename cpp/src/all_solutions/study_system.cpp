// The Study-parameter system of the 6-6 forward kinematics (see all_solutions/study_system.hpp).

#include <cmath>
#include <cstring>
#include <utility>

#include "all_solutions/path_tracker_internal.hpp"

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
  detail::evaluate_split(detail::leg_table(P), chart, x, F, S);
  for (int r = 0; r < 8; ++r)
    for (int k = 0; k < 8; ++k) J(r, k) = Complex(S.re[r][k], S.im[r][k]);
}

namespace detail {

LegTable leg_table(const StudyParameters& P) noexcept {
  LegTable T;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Complex d = P.platform[i][k] - P.base[i][k], c = P.platform[i][k] + P.base[i][k];
      T.dr[k][i] = d.real();
      T.di[k][i] = d.imag();
      T.cr[k][i] = c.real();
      T.ci[k][i] = c.imag();
    }
    T.lr[i] = P.length_sq[i].real();
    T.li[i] = P.length_sq[i].imag();
  }
  return T;
}

void evaluate_split(const LegTable& P, const StudyVector& chart, const StudyVector& x, StudyVector& F,
                    SplitMatrix& J, Quat* legs) noexcept {
  const Complex* e = x.data();
  const Complex* g = x.data() + 4;
  const Complex ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
  F[0] = e[0] * g[0] + e[1] * g[1] + e[2] * g[2] + e[3] * g[3];
  for (int k = 0; k < 4; ++k) {
    J.re[0][k] = g[k].real();
    J.im[0][k] = g[k].imag();
    J.re[0][4 + k] = e[k].real();
    J.im[0][4 + k] = e[k].imag();
  }
  double er[4], ei[4], gr[4], gi[4];
  for (int k = 0; k < 4; ++k) {
    er[k] = e[k].real();
    ei[k] = e[k].imag();
    gr[k] = g[k].real();
    gi[k] = g[k].imag();
  }
  // The six legs as lanes: w = g + e p - b e and ge = b w - w p (see leg_terms, leg_gradient_e),
  // written out in real arithmetic. Products: (a + i b)(c + i d) = (ac - bd) + i(ad + bc).
  alignas(16) double wr[4][6], wi[4][6], jr[8][6], ji[8][6], fr[6], fi[6];
  const auto& dr = P.dr;
  const auto& di = P.di;
  const auto& cr = P.cr;
  const auto& ci = P.ci;
  for (int i = 0; i < 6; ++i) {
    // w0 = g0 - (e1 d0 + e2 d1 + e3 d2)
    wr[0][i] = gr[0] - (er[1] * dr[0][i] - ei[1] * di[0][i] + er[2] * dr[1][i] - ei[2] * di[1][i] +
                        er[3] * dr[2][i] - ei[3] * di[2][i]);
    wi[0][i] = gi[0] - (er[1] * di[0][i] + ei[1] * dr[0][i] + er[2] * di[1][i] + ei[2] * dr[1][i] +
                        er[3] * di[2][i] + ei[3] * dr[2][i]);
    // w1 = g1 + e0 d0 + (e2 c2 - e3 c1), and cyclically
    wr[1][i] = gr[1] + er[0] * dr[0][i] - ei[0] * di[0][i] + (er[2] * cr[2][i] - ei[2] * ci[2][i]) -
               (er[3] * cr[1][i] - ei[3] * ci[1][i]);
    wi[1][i] = gi[1] + er[0] * di[0][i] + ei[0] * dr[0][i] + (er[2] * ci[2][i] + ei[2] * cr[2][i]) -
               (er[3] * ci[1][i] + ei[3] * cr[1][i]);
    wr[2][i] = gr[2] + er[0] * dr[1][i] - ei[0] * di[1][i] + (er[3] * cr[0][i] - ei[3] * ci[0][i]) -
               (er[1] * cr[2][i] - ei[1] * ci[2][i]);
    wi[2][i] = gi[2] + er[0] * di[1][i] + ei[0] * dr[1][i] + (er[3] * ci[0][i] + ei[3] * cr[0][i]) -
               (er[1] * ci[2][i] + ei[1] * cr[2][i]);
    wr[3][i] = gr[3] + er[0] * dr[2][i] - ei[0] * di[2][i] + (er[1] * cr[1][i] - ei[1] * ci[1][i]) -
               (er[2] * cr[0][i] - ei[2] * ci[0][i]);
    wi[3][i] = gi[3] + er[0] * di[2][i] + ei[0] * dr[2][i] + (er[1] * ci[1][i] + ei[1] * cr[1][i]) -
               (er[2] * ci[0][i] + ei[2] * cr[0][i]);
  }
  const double eer = ee.real(), eei = ee.imag();
  for (int i = 0; i < 6; ++i) {
    const double w0r = wr[0][i], w0i = wi[0][i], w1r = wr[1][i], w1i = wi[1][i];
    const double w2r = wr[2][i], w2i = wi[2][i], w3r = wr[3][i], w3i = wi[3][i];
    // ge0 = w1 d0 + w2 d1 + w3 d2
    const double g0r = w1r * dr[0][i] - w1i * di[0][i] + w2r * dr[1][i] - w2i * di[1][i] + w3r * dr[2][i] - w3i * di[2][i];
    const double g0i = w1r * di[0][i] + w1i * dr[0][i] + w2r * di[1][i] + w2i * dr[1][i] + w3r * di[2][i] + w3i * dr[2][i];
    // ge1 = -w0 d0 + (c1 w3 - c2 w2), and cyclically
    const double g1r = -(w0r * dr[0][i] - w0i * di[0][i]) + (cr[1][i] * w3r - ci[1][i] * w3i) - (cr[2][i] * w2r - ci[2][i] * w2i);
    const double g1i = -(w0r * di[0][i] + w0i * dr[0][i]) + (cr[1][i] * w3i + ci[1][i] * w3r) - (cr[2][i] * w2i + ci[2][i] * w2r);
    const double g2r = -(w0r * dr[1][i] - w0i * di[1][i]) + (cr[2][i] * w1r - ci[2][i] * w1i) - (cr[0][i] * w3r - ci[0][i] * w3i);
    const double g2i = -(w0r * di[1][i] + w0i * dr[1][i]) + (cr[2][i] * w1i + ci[2][i] * w1r) - (cr[0][i] * w3i + ci[0][i] * w3r);
    const double g3r = -(w0r * dr[2][i] - w0i * di[2][i]) + (cr[0][i] * w2r - ci[0][i] * w2i) - (cr[1][i] * w1r - ci[1][i] * w1i);
    const double g3i = -(w0r * di[2][i] + w0i * dr[2][i]) + (cr[0][i] * w2i + ci[0][i] * w2r) - (cr[1][i] * w1i + ci[1][i] * w1r);
    const double Lr = P.lr[i], Li = P.li[i];
    // F = w.w - L^2 e.e
    fr[i] = w0r * w0r - w0i * w0i + w1r * w1r - w1i * w1i + w2r * w2r - w2i * w2i + w3r * w3r - w3i * w3i -
            (Lr * eer - Li * eei);
    fi[i] = 2.0 * (w0r * w0i + w1r * w1i + w2r * w2i + w3r * w3i) - (Lr * eei + Li * eer);
    // dF/de = 2 (ge - L^2 e), dF/dg = 2 w
    jr[0][i] = 2.0 * (g0r - (Lr * er[0] - Li * ei[0]));
    ji[0][i] = 2.0 * (g0i - (Lr * ei[0] + Li * er[0]));
    jr[1][i] = 2.0 * (g1r - (Lr * er[1] - Li * ei[1]));
    ji[1][i] = 2.0 * (g1i - (Lr * ei[1] + Li * er[1]));
    jr[2][i] = 2.0 * (g2r - (Lr * er[2] - Li * ei[2]));
    ji[2][i] = 2.0 * (g2i - (Lr * ei[2] + Li * er[2]));
    jr[3][i] = 2.0 * (g3r - (Lr * er[3] - Li * ei[3]));
    ji[3][i] = 2.0 * (g3i - (Lr * ei[3] + Li * er[3]));
    for (int k = 0; k < 4; ++k) {
      jr[4 + k][i] = 2.0 * wr[k][i];
      ji[4 + k][i] = 2.0 * wi[k][i];
    }
  }
  for (int i = 0; i < 6; ++i) {
    F[1 + i] = Complex(fr[i], fi[i]);
    for (int k = 0; k < 8; ++k) {
      J.re[1 + i][k] = jr[k][i];
      J.im[1 + i][k] = ji[k][i];
    }
    if (legs)
      for (int k = 0; k < 4; ++k) legs[i][k] = Complex(wr[k][i], wi[k][i]);
  }
  F[7] = chart.cwiseProduct(x).sum() - Complex(1.0);
  for (int k = 0; k < 8; ++k) {
    J.re[7][k] = chart[k].real();
    J.im[7][k] = chart[k].imag();
  }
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
// The same for b = e_j (after the permutation): the forward substitution starts at column j, the
// entries above it stay zero.
template <int... k>
inline void substitute_unit(const LuFactor& lu, int j, double* br, double* bi, std::integer_sequence<int, k...>) noexcept {
  ((k >= j ? forward_column<k>(lu, br, bi) : void()), ...);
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

double LuFactor::inverse_norm_sq() const noexcept {
  // P A = L U, so A^-1 = U^-1 L^-1 P: its columns are those of U^-1 L^-1 in another order, and the
  // column j of U^-1 L^-1 is the solution for e_j without the permutation.
  double sum = 0.0;
  for (int j = 0; j < kN; ++j) {
    alignas(16) double br[kN] = {}, bi[kN] = {};
    br[j] = 1.0;
    substitute_unit(*this, j, br, bi, std::make_integer_sequence<int, kN>{});
    for (int r = 0; r < kN; ++r) sum += br[r] * br[r] + bi[r] * bi[r];
  }
  return sum;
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
