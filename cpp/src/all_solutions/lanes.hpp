#pragma once
// Eight paths side by side: the layout in which the path tracker (all_solutions/path_tracker.cpp) runs
// its arithmetic. Each double of a `Lanes` belongs to one path; the kernels below do the same
// arithmetic on all of them, so that it runs as SIMD instructions (AVX-512: one instruction for all
// eight paths) and the latency-bound chains of one path's 8x8 complex elimination overlap with those
// of the seven others.
//
// The kernels (all_solutions/lane_kernels.inc) are compiled once per instruction set — baseline,
// AVX2 + FMA, AVX-512 — and lane_kernels() picks the best one the CPU runs. This header has no
// includes (no Eigen, no standard library): the kernel files compiled for wider instruction sets
// must not share inline code with the rest of the library (they read Lanes as .v[l]).

namespace hexapod::all_solutions::detail {

inline constexpr int kLanes = 8;
inline constexpr int kHistory = 3;  ///< accepted points the tracker's predictor interpolates

/// One double per lane.
struct alignas(64) Lanes {
  double v[kLanes];
  double& operator[](int l) noexcept { return v[l]; }
  double operator[](int l) const noexcept { return v[l]; }
};
/// A complex number per lane.
struct ComplexLanes {
  Lanes re, im;
};
/// A Study vector (e0..e3, g0..g3) per lane.
using StudyLanes = ComplexLanes[8];

/// The homotopy P(s) = P0 + tau(s) (P1 - P0), tau(s) = s / (s + gamma (1 - s)), as the kernels read
/// it: leg parameters d = p - b, c = p + b and L^2 of the start and their change, split into real and
/// imaginary parts (lane_homotopy in all_solutions/lanes.cpp builds it).
struct LaneHomotopy {
  double d0r[6][3], d0i[6][3], ddr[6][3], ddi[6][3];  // d at the start, and target - start
  double c0r[6][3], c0i[6][3], dcr[6][3], dci[6][3];
  double l0r[6], l0i[6], dlr[6], dli[6];
  double ar[8], ai[8];  // the chart a.x = 1
  int chart_pivot;      // q: the largest |a_q|
  double chart_ratio_r[8], chart_ratio_i[8], chart_inverse_r, chart_inverse_i;  // a_k / a_q, 1 / a_q
  double gamma_r, gamma_i;
};

/// What lane_step returns for every lane.
struct LaneStep {
  StudyLanes x_next, v;  ///< x + dx with dx = -F_x^-1 F; the tangent -F_x^-1 F_s at x
  Lanes relative;        ///< |dx| / (1 + |x_next|); +inf for a vanishing or non-finite pivot
};

struct LaneKernels {
  const char* name;          ///< "baseline", "avx2" or "avx512": which file (lane_kernels_named)
  const char* instructions;  ///< what it was compiled for: "sse2", "avx2", "avx512" (or "neon", ...)
  /// One Newton step with tangent for every lane at (x, s), by Gaussian elimination with partial
  /// pivoting per lane. A lane whose F_x has a vanishing or non-finite pivot gets relative = +inf
  /// (its other outputs are meaningless).
  void (*step)(const LaneHomotopy& H, const StudyLanes& x, const Lanes& s, LaneStep& out) noexcept;
  /// The predictor on every lane with take[l] != 0: x = sum_m alpha_m history_x[m] + beta_m
  /// history_v[m] (the Hermite weights of each lane, over its history slots). Other lanes keep x.
  void (*predict)(const StudyLanes (&history_x)[kHistory], const StudyLanes (&history_v)[kHistory],
                  const Lanes (&alpha)[kHistory], const Lanes (&beta)[kHistory], const Lanes& take,
                  StudyLanes& x) noexcept;
  /// to = from on every lane with take[l] != 0.
  void (*copy)(const Lanes& take, const StudyLanes& from, StudyLanes& to) noexcept;
};

/// The kernels for this CPU: the widest instruction set it runs, unless the environment variable
/// HEXAPOD_LANE_KERNELS names another one the CPU runs ("baseline", "avx2", "avx512"). Chosen once.
const LaneKernels& lane_kernels() noexcept;
/// The kernels of that name, or null when they are not built in or the CPU cannot run them.
const LaneKernels* lane_kernels_named(const char* name) noexcept;

namespace baseline {
extern const LaneKernels kernels;
}
namespace avx2 {
extern const LaneKernels kernels;
}
namespace avx512 {
extern const LaneKernels kernels;
}

}  // namespace hexapod::all_solutions::detail
