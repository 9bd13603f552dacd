// The eight-lane layout of the path tracker (all_solutions/lanes.hpp): the homotopy as the kernels
// read it, and the choice of the kernels for this CPU.

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "all_solutions/path_tracker_internal.hpp"

namespace hexapod::all_solutions::detail {

LaneHomotopy lane_homotopy(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                           Complex gamma) noexcept {
  LaneHomotopy H;
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 3; ++k) {
      const Complex d0 = start.platform[i][k] - start.base[i][k], c0 = start.platform[i][k] + start.base[i][k];
      const Complex d1 = target.platform[i][k] - target.base[i][k], c1 = target.platform[i][k] + target.base[i][k];
      H.d0r[i][k] = d0.real();
      H.d0i[i][k] = d0.imag();
      H.ddr[i][k] = (d1 - d0).real();
      H.ddi[i][k] = (d1 - d0).imag();
      H.c0r[i][k] = c0.real();
      H.c0i[i][k] = c0.imag();
      H.dcr[i][k] = (c1 - c0).real();
      H.dci[i][k] = (c1 - c0).imag();
    }
    H.l0r[i] = start.length_sq[i].real();
    H.l0i[i] = start.length_sq[i].imag();
    H.dlr[i] = (target.length_sq[i] - start.length_sq[i]).real();
    H.dli[i] = (target.length_sq[i] - start.length_sq[i]).imag();
  }
  for (int k = 0; k < 8; ++k) {
    H.ar[k] = chart[k].real();
    H.ai[k] = chart[k].imag();
  }
  int q = 0;
  for (int k = 1; k < 8; ++k)
    if (std::abs(chart[k]) > std::abs(chart[q])) q = k;
  H.chart_pivot = q;
  for (int k = 0; k < 8; ++k) {
    const Complex ratio = chart[k] / chart[q];
    H.chart_ratio_r[k] = ratio.real();
    H.chart_ratio_i[k] = ratio.imag();
  }
  const Complex inverse = 1.0 / chart[q];
  H.chart_inverse_r = inverse.real();
  H.chart_inverse_i = inverse.imag();
  H.gamma_r = gamma.real();
  H.gamma_i = gamma.imag();
  return H;
}

const LaneKernels* lane_kernels_named(const char* name) noexcept {
  if (name == nullptr) return nullptr;
  if (std::strcmp(name, "baseline") == 0) return &baseline::kernels;
#if defined(HEXAPOD_LANES_X86)
  // The flags of all_solutions/lanes_avx2.cpp / lanes_avx512.cpp (cpp/CMakeLists.txt), checked here.
  __builtin_cpu_init();
  const bool has_avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (std::strcmp(name, "avx2") == 0 && has_avx2) return &avx2::kernels;
  if (std::strcmp(name, "avx512") == 0 && has_avx2 && __builtin_cpu_supports("avx512f") &&
      __builtin_cpu_supports("avx512dq"))
    return &avx512::kernels;
#endif
  return nullptr;
}

const LaneKernels& lane_kernels() noexcept {
  static const LaneKernels& chosen = []() -> const LaneKernels& {
    if (const LaneKernels* forced = lane_kernels_named(std::getenv("HEXAPOD_LANE_KERNELS"))) return *forced;
    for (const char* name : {"avx512", "avx2"})
      if (const LaneKernels* k = lane_kernels_named(name)) return *k;
    return baseline::kernels;
  }();
  return chosen;
}

}  // namespace hexapod::all_solutions::detail
