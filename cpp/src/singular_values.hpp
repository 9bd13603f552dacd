#pragma once
// Private: singular values of a 6x6 matrix without U or V, for the metrics, the FK's sigma_min and
// the working-area evaluation. One-sided (Hestenes) Jacobi on the columns: the rotations act on
// the matrix itself, never on A^T A, so a small singular value keeps the accuracy of a backward-
// stable SVD (relative error ~ eps * kappa, measured below 1e-8 at kappa = 1e8; tests in
// tests/cpp/test_singular_values.cpp) and well-conditioned matrices get the SVD's digits.

#include "hexapod/types.hpp"

namespace hexapod::detail {

/// Singular values of A, descending. Every entry of A must be finite (the caller checks; a
/// non-finite A answers NaN). About 6x faster than Eigen::JacobiSVD<Matrix6d> (bench_singular_values).
/// Real-time safe: no allocation, no exceptions.
Vector6d singular_values(const Matrix6d& A) noexcept;

}  // namespace hexapod::detail
