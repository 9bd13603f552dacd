// The eight-lane layout of the path tracker (all_solutions/lanes.hpp): the homotopy as the kernels
// read it, and the choice of the kernels for this CPU.

#include <cmath>
#include <cstdlib>
#include <cstring>

#include "all_solutions/path_tracker_internal.hpp"
#include "lane_isa.hpp"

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

namespace {

const LaneKernels* kernels_for(hexapod::detail::LaneIsa isa) noexcept {
  using hexapod::detail::LaneIsa;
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

const LaneKernels* lane_kernels_named(const char* name) noexcept {
  return kernels_for(hexapod::detail::lane_isa_named(name));
}

const LaneKernels& lane_kernels() noexcept {
  static const LaneKernels& chosen = *kernels_for(hexapod::detail::chosen_lane_isa());
  return chosen;
}

}  // namespace hexapod::all_solutions::detail
