#include "lane_isa.hpp"

#include <cstdlib>
#include <cstring>
#include <initializer_list>

namespace hexapod::detail {

LaneIsa lane_isa_named(const char* name) noexcept {
  if (name == nullptr) return LaneIsa::None;
  if (std::strcmp(name, "baseline") == 0) return LaneIsa::Baseline;
#if defined(HEXAPOD_LANES_X86)
  // The flags the *_avx2.cpp / *_avx512.cpp kernel files are compiled with (cpp/CMakeLists.txt).
  __builtin_cpu_init();
  const bool has_avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (std::strcmp(name, "avx2") == 0 && has_avx2) return LaneIsa::Avx2;
  if (std::strcmp(name, "avx512") == 0 && has_avx2 && __builtin_cpu_supports("avx512f") &&
      __builtin_cpu_supports("avx512dq"))
    return LaneIsa::Avx512;
#endif
  return LaneIsa::None;
}

LaneIsa chosen_lane_isa() noexcept {
  static const LaneIsa chosen = [] {
    const LaneIsa forced = lane_isa_named(std::getenv("HEXAPOD_LANE_KERNELS"));
    if (forced != LaneIsa::None) return forced;
    for (const char* name : {"avx512", "avx2"})
      if (const LaneIsa isa = lane_isa_named(name); isa != LaneIsa::None) return isa;
    return LaneIsa::Baseline;
  }();
  return chosen;
}

}  // namespace hexapod::detail
