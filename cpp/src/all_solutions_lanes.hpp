#pragma once
// Eight paths side by side: the layout in which the path tracker (all_solutions_tracker.cpp) runs
// its numerical kernel (all_solutions_lane_step.cpp). Each double of a `Lanes` vector belongs to one
// path; the kernel does the same arithmetic on all of them, so that it runs as SIMD instructions
// (AVX-512: one instruction for all eight paths) and the latency-bound chains of one path's 8x8
// complex elimination overlap with those of the seven others.
//
// GCC / Clang vector extensions: the types are plain data here; only the functions below do
// arithmetic on them, each compiled for several instruction sets and chosen at run time
// (all_solutions_lanes.cpp). Lane-wise writes of single doubles are for the rare events (a path
// starts or ends): a vector load right after them stalls.

#include "hexapod/all_solutions/homotopy.hpp"

namespace hexapod::all_solutions::detail {

inline constexpr int kLanes = 8;
inline constexpr int kHistory = 3;  ///< accepted points the tracker's predictor interpolates
using Lanes = double __attribute__((vector_size(8 * kLanes)));

/// A complex number per lane.
struct ComplexLanes {
  Lanes re, im;
};
/// A Study vector per lane.
using StudyLanes = ComplexLanes[8];

/// The homotopy P(s) = P0 + tau(s) (P1 - P0), tau(s) = s / (s + gamma (1 - s)), as the kernel reads
/// it: leg parameters d = p - b, c = p + b and L^2 of the start and their change, split into real and
/// imaginary parts.
struct LaneHomotopy {
  double d0r[6][3], d0i[6][3], ddr[6][3], ddi[6][3];  // d at the start, and target - start
  double c0r[6][3], c0i[6][3], dcr[6][3], dci[6][3];
  double l0r[6], l0i[6], dlr[6], dli[6];
  double ar[8], ai[8];  // the chart a.x = 1
  double gamma_r, gamma_i;
};
LaneHomotopy lane_homotopy(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                           Complex gamma) noexcept;

/// One Newton step with tangent for every lane at (x, s): x_next = x + dx with dx = -F_x^-1 F, the
/// relative step |dx| / (1 + |x_next|), and the tangent v = dx/ds = -F_x^-1 F_s at x, by Gaussian
/// elimination with partial pivoting (per lane). A lane whose F_x has a vanishing or non-finite pivot
/// gets relative = +inf (its other outputs are meaningless).
struct LaneStep {
  StudyLanes x_next, v;
  Lanes relative;
};
void lane_step(const LaneHomotopy& H, const StudyLanes& x, const Lanes& s, LaneStep& out) noexcept;

/// The predictor on every lane with take[l] != 0: x = sum_m alpha_m history_x[m] + beta_m history_v[m]
/// (the Hermite weights of each lane, over the slots of its history). Other lanes keep x.
void lane_predict(const StudyLanes (&history_x)[kHistory], const StudyLanes (&history_v)[kHistory],
                  const Lanes (&alpha)[kHistory], const Lanes (&beta)[kHistory], const Lanes& take, StudyLanes& x) noexcept;

/// to = from on every lane with take[l] != 0.
void lane_copy(const Lanes& take, const StudyLanes& from, StudyLanes& to) noexcept;

}  // namespace hexapod::all_solutions::detail
