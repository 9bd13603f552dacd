#pragma once
// The tracker's 6x6 LU with partial pivoting (private header): row-major, written out for the fixed
// size, one reciprocal per pivot (multiplications instead of divisions on the critical path). The
// same factors as Eigen's PartialPivLU to rounding — not bit for bit: the FK keeps Eigen's, which
// the lane kernels of solve_batch repeat exactly (docs/fk_lanes.md). The tracker's own arithmetic.
// Real-time safe: fixed size, no allocation.

#include <cmath>
#include <utility>

#include "hexapod/types.hpp"

namespace hexapod::detail {

class CycleLu {
 public:
  using Factors = Eigen::Matrix<double, 6, 6, Eigen::RowMajor>;

  /// P a = L U (L unit lower, U upper, both in matrixLU()).
  void compute(const Matrix6d& a) noexcept {
    lu_ = a;
    eliminate<0>();
    eliminate<1>();
    eliminate<2>();
    eliminate<3>();
    eliminate<4>();
    swaps_[5] = 5;
    inverse_pivot_[5] = 1.0 / lu_(5, 5);
  }

  /// a^-1 b.
  Vector6d solve(const Vector6d& b) const noexcept {
    Vector6d x = b;
    for (int k = 0; k < 5; ++k) std::swap(x[k], x[swaps_[k]]);
    for (int j = 1; j < 6; ++j)  // L (unit lower)
      for (int k = 0; k < j; ++k) x[j] -= lu_(j, k) * x[k];
    for (int d = 5; d >= 0; --d) {  // U
      for (int k = d + 1; k < 6; ++k) x[d] -= lu_(d, k) * x[k];
      x[d] *= inverse_pivot_[d];
    }
    return x;
  }

  const Factors& matrixLU() const noexcept { return lu_; }
  /// 1 / U(k, k).
  const Vector6d& inverse_pivots() const noexcept { return inverse_pivot_; }

 private:
  template <int k>
  void eliminate() noexcept {
    int pivot = k;
    double biggest = std::abs(lu_(k, k));
    for (int i = k + 1; i < 6; ++i) {
      const double size = std::abs(lu_(i, k));
      if (size > biggest) {
        biggest = size;
        pivot = i;
      }
    }
    swaps_[k] = pivot;
    if (pivot != k) lu_.row(k).swap(lu_.row(pivot));
    const double inverse = 1.0 / lu_(k, k);
    inverse_pivot_[k] = inverse;
    for (int i = k + 1; i < 6; ++i) {
      const double l = lu_(i, k) * inverse;
      lu_(i, k) = l;
      lu_.row(i).template tail<5 - k>() -= l * lu_.row(k).template tail<5 - k>();
    }
  }

  Factors lu_;
  Vector6d inverse_pivot_;
  int swaps_[6] = {0, 1, 2, 3, 4, 5};  ///< row k was swapped with row swaps_[k] (>= k)
};

}  // namespace hexapod::detail
