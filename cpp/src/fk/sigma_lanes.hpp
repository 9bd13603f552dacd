#pragma once
// The FK's default sigma_min (detail::normalised_sigma_min, smallest_singular_value.cpp) of eight
// Jacobians at once, for ForwardKinematics::solve_batch's lanes (fk/solve_batch.cpp): J^T J,
// its Householder tridiagonalisation and the Laguerre iteration with its certificate, operation for
// operation the scalar fast path's (the same bits per lane: tests/cpp/test_sigma_lanes.cpp). A lane
// the scalar code would send elsewhere (a non-finite or far-scaled J, a split tridiagonal, no
// certificate, the SVD fallback) is not answered: the caller asks the scalar function for it.
//
// Compiled with the Newton kernels (fk/sigma_lane_kernels.inc, included by
// fk/newton_lanes_{baseline,avx2,avx512}.cpp: the same instruction sets, no floating-point
// contraction). Like fk/newton_lanes.hpp, no includes with inline code.

#include "fk/newton_lanes.hpp"

namespace hexapod::detail::fk_lanes {

struct SigmaLaneKernel {
  /// sigma.v[l] = normalised_sigma_min(J_l, L) bit for bit, with inverse_length = 1.0 / L, on the
  /// lanes where answered[l] comes back true; the other lanes of sigma are unspecified.
  void (*sigma_min)(const Lanes (&J)[6][6], double inverse_length, Lanes& sigma, bool (&answered)[kLanes]) noexcept;
};

/// The sigma_min kernel of the same instruction set as `newton` (one of fk_lane_kernels_named's).
const SigmaLaneKernel& sigma_lane_kernel(const LaneKernels& newton) noexcept;

namespace baseline {
extern const SigmaLaneKernel sigma_kernel;
}
namespace avx2 {
extern const SigmaLaneKernel sigma_kernel;
}
namespace avx512 {
extern const SigmaLaneKernel sigma_kernel;
}

}  // namespace hexapod::detail::fk_lanes
