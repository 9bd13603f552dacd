#pragma once
// The homotopy path tracker: predictor-corrector tracking of the Study system's solutions
// (study_system.hpp) along a parameter homotopy, eight paths at a time (see docs/all_solutions.md).
// Not to be confused with the real-time pose tracker (tracking/tracker.hpp, StewartTracker).
//
// Not for a control cycle: track_path and track_paths are noexcept and allocation-free
// (tests/cpp/realtime), bounded by max_steps, but a path takes ~0.1 ms and a homotopy of 40 paths
// ~1.5 ms. Set-up or background use only (solve_all, nearby_assembly_modes).

#include <cstddef>

#include "hexapod/all_solutions/study_system.hpp"

namespace hexapod::all_solutions {

/// How a path ended.
enum class PathEnd {
  Finite,      ///< reached the target, nonsingular, finite pose
  AtInfinity,  ///< reached the target with e.e ~ 0: translation at infinity
  Singular,    ///< ended at a singular (multiple or positive-dimensional) point
  Failed       ///< the tracker gave up (step size collapsed or too many steps)
};

struct PathResult {
  StudyVector x = StudyVector::Zero();  ///< end point (in the chart)
  PathEnd end = PathEnd::Failed;
  int steps = 0;
  double condition = 0.0;  ///< 2-norm condition number of dF/dx at the end (Finite only)
};

struct PathTrackerOptions {
  double initial_step = 0.05;
  double max_step = 0.2;
  double min_step = 1e-13;
  int max_steps = 2000;
  double predictor_target = 1e-2;      ///< relative predictor error the step size aims at
  double max_first_correction = 5e-2;  ///< larger first Newton corrections reject the step
  /// Relative error accepted during tracking: the size of the next Newton correction, estimated
  /// from the quadratic convergence of the last two.
  double corrector_tolerance = 1e-7;
  /// A first Newton step this small is enough (what is left is of its square's order).
  double single_newton_tolerance = 1e-10;
  double end_tolerance = 1e-13;        ///< relative Newton step at the target
  /// An end point is nonsingular only if the refinement at the target gets a step below this
  /// within its four Newton iterations (from the tracking accuracy: quadratic convergence).
  double end_converged = 1e-10;
  double singular_condition = 1e10;    ///< condition number above which an end point is singular
  double infinity_ratio = 1e-7;        ///< |e.e| / |x|^2 below which a point is at infinity
  double stall_infinity_ratio = 1e-5;  ///< the same, for a path on which the tracker stalled
};

/// Tracks `count` start solutions x0[0..count) of one homotopy (see track_path) into results[0..count),
/// eight paths at a time as the lanes of SIMD kernels (AVX-512 or AVX2 where the CPU has them, see
/// path_tracker_kernels). Each result is what track_path gives for that start solution; no
/// allocation, no exceptions, but not for a control cycle (see the top of this header).
void track_paths(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart, Complex gamma,
                 const StudyVector* x0, PathResult* results, std::size_t count,
                 const PathTrackerOptions& options = {}) noexcept;

/// The instruction set of the path tracker's eight-lane kernels on this CPU: "avx512", "avx2", "sse2"
/// (or "neon", "generic" elsewhere): the widest one the CPU runs, unless the environment variable
/// HEXAPOD_LANE_KERNELS (baseline | avx2 | avx512) chose another; chosen once.
const char* path_tracker_kernels() noexcept;

/// Tracks solutions of F(x; P(s)) = 0 from s = 0 (start) to s = 1 (target) along
/// P(s) = P0 + tau(s) (P1 - P0), tau(s) = s / (s + gamma (1 - s)) (the gamma trick: the path in
/// parameter space is a complex arc that misses the discriminant with probability one).
/// No allocation, no exceptions (tests/cpp/realtime), at most max_steps steps; but a path takes
/// ~0.1 ms: not for a control cycle. Paths of one homotopy are cheaper by track_paths.
PathResult track_path(const StudyParameters& start, const StudyParameters& target, const StudyVector& chart,
                      Complex gamma, const StudyVector& x0, const PathTrackerOptions& options = {}) noexcept;

}  // namespace hexapod::all_solutions
