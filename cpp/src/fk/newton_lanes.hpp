#pragma once
// Eight forward-kinematics solves side by side: the layout in which ForwardKinematics::solve_batch
// (fk/solve_batch.cpp) runs the default solve (Formulation::LengthSO3 + Algorithm::NewtonRaphson).
// Each double of a `Lanes` belongs to one length set; the kernels do the arithmetic of one Newton
// iteration on all of them as SIMD instructions (AVX-512: one instruction for all eight).
//
// The arithmetic is the scalar solve's, operation for operation and in the same order (Eigen's
// orders for the 3x3 products, norms, the partially pivoted LU and its triangular solves), and the
// kernel files are compiled without floating-point contraction (-ffp-contract=off, cpp/CMakeLists.txt):
// every lane reproduces the scalar iterates bit for bit (tests/cpp/test_fk_lanes.cpp checks it).
//
// The kernels (fk/newton_lane_kernels.inc) are compiled once per instruction set — baseline, AVX2,
// AVX-512 — and fk_lane_kernels() picks the widest the CPU runs. As in all_solutions/lanes.hpp, this
// header has no includes: the kernel files compiled for wider instruction sets must not share inline
// code with the rest of the library.

namespace hexapod::detail::fk_lanes {

inline constexpr int kLanes = 8;
/// fk/newton.hpp's kSingularPivotRatio (checked there by a static_assert in fk/solve_batch.cpp).
inline constexpr double kPivotRatio = 1e-13;
/// fk/formulations.hpp's kShortestStrut (likewise checked in fk/solve_batch.cpp).
inline constexpr double kShortestStrut = 1e-150;

/// One double per lane.
struct alignas(64) Lanes {
  double v[kLanes];
};

/// The joints as the kernels read them (the same on every lane): b_i and p_i, i = leg.
struct Geometry {
  double base[6][3];
  double platform[6][3];
};

/// One iterate per lane: R(row, column) and t.
struct Iterate {
  Lanes R[3][3];
  Lanes t[3];
};

/// What a lane's step reports (bits of LaneStep::flags).
enum : long long {
  kNotFinite = 1,      ///< r not finite or a strut <= kShortestStrut at x (SolverExit::NonFinite)
  kSingular = 2,       ///< the LU has a pivot below kPivotRatio of the largest (SolverExit::Singular)
  kStepNotFinite = 4,  ///< |dx| not finite (SolverExit::Singular)
  kUnusual = 8,        ///< a non-finite LU diagonal: the lane is solved again by the scalar path
};

/// step(): r, J and the Newton step at x on every lane.
struct LaneStep {
  Lanes r[6];
  Lanes J[6][6];     ///< J(leg, unknown), unknowns (v, w)
  Lanes error;       ///< max_i |r_i|
  Lanes dx[6];       ///< -J^-1 r (meaningless when flags says so)
  Lanes dx_norm;     ///< |dx|
  Lanes theta2;      ///< |dx.tail<3>()|^2, for so3_exp's coefficients
  long long flags[kLanes];
};

struct LaneKernels {
  const char* name;  ///< "baseline", "avx2" or "avx512"
  /// r, J at x, the error, the LU of J with partial pivoting and the step; flags per lane.
  void (*step)(const Geometry& geometry, const Iterate& x, const Lanes (&lengths)[6], LaneStep& out) noexcept;
  /// next = retract(x, dx): t + v, exp([w]x) R with exp = I + a [w]x + b [w]x^2 (a, b per lane).
  void (*retract)(const Iterate& x, const LaneStep& step, const Lanes& a, const Lanes& b, Iterate& next) noexcept;
};

/// The kernels for this CPU: the widest instruction set it runs, unless the environment variable
/// HEXAPOD_LANE_KERNELS names another one it runs ("baseline", "avx2", "avx512"; the same variable
/// as the all-modes tracker's). Chosen once.
const LaneKernels& fk_lane_kernels() noexcept;
/// The kernels of that name, or null when they are not built in or the CPU cannot run them.
const LaneKernels* fk_lane_kernels_named(const char* name) noexcept;

namespace baseline {
extern const LaneKernels kernels;
}
namespace avx2 {
extern const LaneKernels kernels;
}
namespace avx512 {
extern const LaneKernels kernels;
}

}  // namespace hexapod::detail::fk_lanes
