#pragma once
// The forward-kinematics system of the general 6-6 platform in Study parameters (see
// docs/all_solutions.md), the system the homotopy path tracker (path_tracker.hpp) follows.
//
// Unknowns x = (e, g) in C^8: e is the rotation quaternion (w, x, y, z), g = t * e the dual part
// (quaternion products, t a pure quaternion). With R p = e p e^-1 the leg equation
// |t + R p - b|^2 = L^2 becomes, after multiplying by e.e,
//     w.w - L^2 e.e = 0,   w = g + e p - b e          (one quadric per leg)
// next to the Study quadric e.g = 0 and a random affine chart a.x = 1 (x lives in P^7).
// For generic parameters (b_i, p_i, L_i^2) this system has 40 finite solutions.
// Everything here is complex-analytic: dot products are bilinear (no conjugation).

#include <array>
#include <complex>

#include <Eigen/Core>

namespace hexapod::all_solutions {

using Complex = std::complex<double>;
using StudyVector = Eigen::Matrix<Complex, 8, 1>;   ///< (e0..e3, g0..g3)
using StudyMatrix = Eigen::Matrix<Complex, 8, 8>;
using ComplexPoint = Eigen::Matrix<Complex, 3, 1>;

/// Number of finite solutions of the generic 6-6 forward kinematics.
inline constexpr int kGenericSolutionCount = 40;

/// Parameters of one instance: complex anchors and squared lengths, plus the affine chart.
struct StudyParameters {
  std::array<ComplexPoint, 6> base;      ///< b_i
  std::array<ComplexPoint, 6> platform;  ///< p_i (platform frame)
  std::array<Complex, 6> length_sq;      ///< L_i^2
};

/// F(x; P) (8 values: Study quadric, six legs, chart).
StudyVector evaluate(const StudyParameters& P, const StudyVector& chart, const StudyVector& x) noexcept;
/// F and its Jacobian dF/dx.
void evaluate_with_jacobian(const StudyParameters& P, const StudyVector& chart, const StudyVector& x,
                            StudyVector& F, StudyMatrix& J_F_x) noexcept;

/// Solves A y = b by Gaussian elimination with partial pivoting. Returns false when a pivot
/// vanishes. A and b are overwritten.
bool solve_linear(StudyMatrix& A, StudyVector& b) noexcept;

}  // namespace hexapod::all_solutions
