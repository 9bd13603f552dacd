// The Study-parameter system of the 6-6 forward kinematics (see all_solutions/homotopy.hpp).

#include <cmath>
#include <cstring>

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
  const Complex* e = x.data();
  const Complex* g = x.data() + 4;
  const Complex ee = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] + e[3] * e[3];
  F[0] = e[0] * g[0] + e[1] * g[1] + e[2] * g[2] + e[3] * g[3];
  for (int k = 0; k < 4; ++k) {
    J(0, k) = g[k];
    J(0, 4 + k) = e[k];
  }
  for (int i = 0; i < 6; ++i) {
    detail::Quat w, ge;
    const ComplexPoint d = P.platform[i] - P.base[i], c = P.platform[i] + P.base[i];
    detail::leg_terms(e, g, d, c, w);
    detail::leg_gradient_e(w, d, c, ge);
    F[1 + i] = w[0] * w[0] + w[1] * w[1] + w[2] * w[2] + w[3] * w[3] - P.length_sq[i] * ee;
    for (int k = 0; k < 4; ++k) {
      J(1 + i, k) = 2.0 * (ge[k] - P.length_sq[i] * e[k]);
      J(1 + i, 4 + k) = 2.0 * w[k];
    }
  }
  F[7] = chart.cwiseProduct(x).sum() - Complex(1.0);
  J.row(7) = chart.transpose();
}

namespace detail {

bool LuFactor::factor(const StudyMatrix& A) noexcept {
  constexpr int n = 8;
  double ar[n][n], ai[n][n];  // local copies: no aliasing, so the compiler keeps rows in registers
  for (int r = 0; r < n; ++r)
    for (int k = 0; k < n; ++k) {
      ar[r][k] = A(r, k).real();
      ai[r][k] = A(r, k).imag();
    }
  bool ok = true;
  for (int c = 0; c < n && ok; ++c) {
    int p = c;
    double best = ar[c][c] * ar[c][c] + ai[c][c] * ai[c][c];
    for (int r = c + 1; r < n; ++r) {
      const double v = ar[r][c] * ar[r][c] + ai[r][c] * ai[r][c];
      if (v > best) {
        best = v;
        p = r;
      }
    }
    pivot[c] = p;
    if (!(best > 0.0) || !std::isfinite(best)) {
      ok = false;
      break;
    }
    if (p != c) {
      for (int k = 0; k < n; ++k) {
        std::swap(ar[c][k], ar[p][k]);
        std::swap(ai[c][k], ai[p][k]);
      }
    }
    const double inv_r = ar[c][c] / best, inv_i = -ai[c][c] / best;
    for (int r = c + 1; r < n; ++r) {
      const double fr = ar[r][c] * inv_r - ai[r][c] * inv_i;
      const double fi = ar[r][c] * inv_i + ai[r][c] * inv_r;
      ar[r][c] = fr;
      ai[r][c] = fi;
      for (int k = c + 1; k < n; ++k) {
        ar[r][k] -= fr * ar[c][k] - fi * ai[c][k];
        ai[r][k] -= fr * ai[c][k] + fi * ar[c][k];
      }
    }
  }
  std::memcpy(re, ar, sizeof ar);
  std::memcpy(im, ai, sizeof ai);
  return ok;
}

void LuFactor::solve(StudyVector& b) const noexcept {
  constexpr int n = 8;
  double br[n], bi[n];
  // P A = L U (whole rows were swapped during the factorisation): permute b first, then substitute.
  for (int c = 0; c < n; ++c)
    if (pivot[c] != c) std::swap(b[c], b[pivot[c]]);
  for (int k = 0; k < n; ++k) {
    br[k] = b[k].real();
    bi[k] = b[k].imag();
  }
  for (int r = 1; r < n; ++r) {
    double sr = br[r], si = bi[r];
    for (int k = 0; k < r; ++k) {
      sr -= re[r][k] * br[k] - im[r][k] * bi[k];
      si -= re[r][k] * bi[k] + im[r][k] * br[k];
    }
    br[r] = sr;
    bi[r] = si;
  }
  for (int r = n - 1; r >= 0; --r) {
    double sr = br[r], si = bi[r];
    for (int k = r + 1; k < n; ++k) {
      sr -= re[r][k] * br[k] - im[r][k] * bi[k];
      si -= re[r][k] * bi[k] + im[r][k] * br[k];
    }
    const double d = re[r][r] * re[r][r] + im[r][r] * im[r][r];
    br[r] = (sr * re[r][r] + si * im[r][r]) / d;
    bi[r] = (si * re[r][r] - sr * im[r][r]) / d;
  }
  for (int k = 0; k < n; ++k) b[k] = Complex(br[k], bi[k]);
}

}  // namespace detail

bool solve_linear(StudyMatrix& A, StudyVector& b) noexcept {
  detail::LuFactor lu;
  if (!lu.factor(A)) return false;
  lu.solve(b);
  return true;
}

}  // namespace hexapod::all_solutions
