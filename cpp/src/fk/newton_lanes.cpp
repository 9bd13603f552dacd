// The choice of the forward kinematics' lane kernels (fk/newton_lanes.hpp) for this CPU.

#include "fk/newton_lanes.hpp"

#include "lane_isa.hpp"

namespace hexapod::detail::fk_lanes {

namespace {

const LaneKernels* kernels_for(LaneIsa isa) noexcept {
  switch (isa) {
    case LaneIsa::Baseline: return &baseline::kernels;
#if defined(HEXAPOD_LANES_X86)
    case LaneIsa::Avx2: return &avx2::kernels;
    case LaneIsa::Avx512: return &avx512::kernels;
#endif
    default: return nullptr;
  }
}

}  // namespace

const LaneKernels* fk_lane_kernels_named(const char* name) noexcept { return kernels_for(lane_isa_named(name)); }

const LaneKernels& fk_lane_kernels() noexcept {
  static const LaneKernels& chosen = *kernels_for(chosen_lane_isa());
  return chosen;
}

}  // namespace hexapod::detail::fk_lanes
