// The sigma_min lane kernel that goes with a Newton lane kernel (fk/sigma_lanes.hpp).

#include "fk/sigma_lanes.hpp"

namespace hexapod::detail::fk_lanes {

const SigmaLaneKernel& sigma_lane_kernel(const LaneKernels& newton) noexcept {
#if defined(HEXAPOD_LANES_X86)
  if (&newton == &avx512::kernels) return avx512::sigma_kernel;
  if (&newton == &avx2::kernels) return avx2::sigma_kernel;
#else
  (void)newton;
#endif
  return baseline::sigma_kernel;
}

}  // namespace hexapod::detail::fk_lanes
