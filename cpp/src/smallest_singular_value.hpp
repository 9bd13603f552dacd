#pragma once
// Private: the smallest singular value of a 6x6 matrix alone, for the FK's default sigma_min
// (FkResult::sigma_min). Well-conditioned matrices (the common case) take a fast path: Householder
// tridiagonalisation of A^T A and Laguerre's iteration on det(T - x I) from x = 0, which converges
// monotonically (cubically) to the smallest eigenvalue from below and brackets it at every step; the
// rest (||A||_F / sigma_min above kFastPathRatio, rank deficient, non-converged) goes to the full
// singular_values() and gets its digits. Tests: tests/cpp/test_smallest_singular_value.cpp.
// fk/sigma_lane_kernels.inc repeats the fast path operation for operation on eight SIMD lanes
// (ForwardKinematics::solve_batch, the same bits: tests/cpp/test_sigma_lanes.cpp, test_fk_lanes.cpp):
// a change of the arithmetic here must be made there too.

#include "hexapod/types.hpp"

namespace hexapod::detail {

/// ||A||_F / sigma_min up to which the fast path answers: its error is ~eps (||A||_F / sigma_min)^2
/// relative (A^T A is formed), <= ~1e-12 here (measured: tests/cpp/test_smallest_singular_value.cpp).
inline constexpr double kFastPathRatio = 64.0;

/// The smallest singular value of A: NaN when an entry is not finite, 0 for A = 0. Relative error
/// vs. an exact SVD <= ~1e-12 when ||A||_F <= kFastPathRatio sigma_min, otherwise that of
/// singular_values() (<= ~1e-12 down to kappa = 1e8). Real-time safe: no allocation, no exceptions.
double smallest_singular_value(const Matrix6d& A) noexcept;

/// The same for the normalised Jacobian (rotation columns 3..5 divided by characteristic_length),
/// with kinematic_metrics' rules: NaN when J, the length or the scaled J is not finite.
/// Equal to kinematic_metrics(J, characteristic_length).sigma_min to the accuracy above.
/// Real-time safe: no allocation, no exceptions.
double normalised_sigma_min(const Matrix6d& J, double characteristic_length) noexcept;

}  // namespace hexapod::detail
