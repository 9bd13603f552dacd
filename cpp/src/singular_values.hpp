#pragma once
// Private: singular values of a 6x6 matrix without U or V, for the metrics, the FK's sigma_min and
// the working-area evaluation. One-sided (Hestenes) Jacobi on R^T of a pivoted QR: the rotations
// act on the matrix itself, never on A^T A, so well-conditioned matrices get the SVD's digits (the
// rotations' cosines applied lazily and the column norms updated by formula, see the .cpp); above
// kappa ~ 1e3 sigma_min is refined in twice the precision (~1e-12 relative at kappa = 1e8, where a
// backward-stable SVD gives ~1e-8). Tests: tests/cpp/test_singular_values.cpp.

#include "hexapod/types.hpp"

namespace hexapod::detail {

/// Singular values of A, descending. Every entry of A must be finite (the caller checks; a
/// non-finite A answers NaN). ~6.5x faster than Eigen::JacobiSVD<Matrix6d> by minima and medians
/// (bench_singular_values, bench/README.md).
/// Real-time safe: no allocation, no exceptions.
Vector6d singular_values(const Matrix6d& A) noexcept;

}  // namespace hexapod::detail
