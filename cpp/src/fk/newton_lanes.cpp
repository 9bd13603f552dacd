// The choice of the forward kinematics' lane kernels (fk/newton_lanes.hpp) for this CPU.

#include "fk/newton_lanes.hpp"

#include <cstdlib>
#include <cstring>
#include <initializer_list>

namespace hexapod::detail::fk_lanes {

const LaneKernels* fk_lane_kernels_named(const char* name) noexcept {
  if (name == nullptr) return nullptr;
  if (std::strcmp(name, "baseline") == 0) return &baseline::kernels;
#if defined(HEXAPOD_LANES_X86)
  // The flags of fk/newton_lanes_avx2.cpp / newton_lanes_avx512.cpp (cpp/CMakeLists.txt), checked here.
  __builtin_cpu_init();
  const bool has_avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (std::strcmp(name, "avx2") == 0 && has_avx2) return &avx2::kernels;
  if (std::strcmp(name, "avx512") == 0 && has_avx2 && __builtin_cpu_supports("avx512f") &&
      __builtin_cpu_supports("avx512dq"))
    return &avx512::kernels;
#endif
  return nullptr;
}

const LaneKernels& fk_lane_kernels() noexcept {
  static const LaneKernels& chosen = []() -> const LaneKernels& {
    if (const LaneKernels* forced = fk_lane_kernels_named(std::getenv("HEXAPOD_LANE_KERNELS"))) return *forced;
    for (const char* name : {"avx512", "avx2"})
      if (const LaneKernels* k = fk_lane_kernels_named(name)) return *k;
    return baseline::kernels;
  }();
  return chosen;
}

}  // namespace hexapod::detail::fk_lanes
