#pragma once
// Private helpers shared by the all_solutions_*.cpp files.

#include <array>

#include "hexapod/all_solutions/homotopy.hpp"

namespace hexapod::all_solutions::detail {

using Quat = std::array<Complex, 4>;

/// w = g + e p - b e (quaternion products, p and b pure).
void leg_terms(const Complex* e, const Complex* g, const ComplexPoint& b, const ComplexPoint& p, Quat& w) noexcept;
/// b w - w p: half the gradient of w.w with respect to e.
void leg_gradient_e(const Quat& w, const ComplexPoint& b, const ComplexPoint& p, Quat& out) noexcept;

/// LU with partial pivoting of an 8x8 complex matrix, for several right-hand sides. Real and
/// imaginary parts are stored apart (plain double arithmetic, no complex-number library calls).
struct LuFactor {
  double re[8][8], im[8][8];  // L (unit diagonal, below) and U (on and above the diagonal)
  std::array<int, 8> pivot{};
  bool factor(const StudyMatrix& A) noexcept;
  void solve(StudyVector& b) const noexcept;  ///< b := A^-1 b
};

}  // namespace hexapod::all_solutions::detail
