#pragma once
// All assembly modes: every real forward-kinematics solution of a general 6-6 Stewart platform.
// Method (docs/all_solutions.md): a parameter homotopy in Study parameters from a stored generic
// complex instance with its 40 solutions to the target, then Newton polish of each real end point
// on the leg-length residuals. Set-up path: allocates, not real-time.

#include <atomic>
#include <limits>
#include <string>
#include <vector>

#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

/// One real solution (assembly mode).
struct AssemblyMode {
  Pose T_base_tool;            ///< the pose, in the platform's tool frame (as inverse_kinematics takes it)
  double residual_norm = 0.0;  ///< max_i |q_i(T) - L_i| after the polish
  double sigma_min = 0.0;      ///< smallest singular value of J_q_x (characteristic length): 0 = singular
  bool feasible = false;       ///< check_constraints(T) == None: stroke, joint cones, strut collision
};

/// How complete the answer is.
struct AllSolutionsReport {
  int num_paths = 0;        ///< paths tracked per attempt (40, the generic count)
  int num_finite = 0;       ///< distinct finite, nonsingular complex solutions found
  int num_real = 0;         ///< distinct real solutions (= solutions.size())
  int num_at_infinity = 0;  ///< paths whose last attempt ended at infinity (e.e = 0)
  int num_singular = 0;     ///< paths whose last attempt ended at a singular point
  int num_failed = 0;       ///< paths the tracker gave up on in their last attempt
  int attempts = 0;         ///< tracking rounds; a retry re-tracks only the paths that did not reach
                            ///< a finite solution or that collided: with shorter steps along the same
                            ///< homotopy (attempt 2), then along new ones (new gammas)
  /// True when 40 distinct nonsingular finite solutions were found: the generic count is an upper
  /// bound on the isolated nonsingular solutions, so none is missing.
  bool complete = false;
  long long path_steps = 0;     ///< path-tracker steps taken, all paths and attempts (the work done)
  /// The work budget (AllSolutionsOptions::max_path_steps) stopped the tracking before the attempts
  /// were done: status is MaxIterations and solutions may be missing.
  bool budget_exhausted = false;
  /// Why the answer is not complete, in words ("" when complete): the work budget, lengths far
  /// beyond the anchors' size, paths at infinity or singular (e.g. a non-generic 3-3 layout).
  std::string reason;
};

struct AllSolutionsResult {
  /// Ok; InvalidInput (non-finite or non-positive lengths); MaxIterations (the work budget ran out).
  Status status = Status::Ok;
  std::vector<AssemblyMode> solutions;  ///< real solutions, sorted by descending z of the tool
  AllSolutionsReport report;
};

/// Default AllSolutionsOptions::max_path_steps.
inline constexpr long long kDefaultMaxPathSteps = 80000;

struct AllSolutionsOptions {
  int max_attempts = 3;              ///< tracking rounds (1..4) while fewer than 40 finite (see attempts)
  double max_residual = 1e-9;        ///< accept a polished real pose when max |q_i - L_i| <= this
                                     ///< times max(1, geometry scale)
  double imaginary_tolerance = 1e-5; ///< relative imaginary part below which an end point is a real candidate
  int num_threads = 1;               ///< threads that share the 40 paths of one solve (the result does
                                     ///< not depend on it); solve_all_batch uses 1 per solve
  /// Work budget of one solve: path-tracker steps over all paths and attempts (a typical solve
  /// takes 1,500-6,000; without it, up to 4 * 40 * 2000 = 320,000). Each attempt gives every path
  /// at most its share of what is left (the default lets a whole first attempt run); when that ends
  /// the tracking, status is MaxIterations and report.budget_exhausted is set.
  long long max_path_steps = kDefaultMaxPathSteps;
};

/// Every real solution for `lengths`. Lengths with no real solution give an empty list and
/// status Ok; non-finite or non-positive lengths give status InvalidInput. Throws InvalidOptions
/// when options.max_residual or options.imaginary_tolerance is not finite and > 0.
AllSolutionsResult solve_all(const StewartPlatform& platform, const LegVector& lengths,
                             const AllSolutionsOptions& options = {});

/// Largest num_threads of solve_all_batch.
inline constexpr int kMaxBatchThreads = 64;

/// solve_all for many length sets, spread over `num_threads` threads (0 = hardware concurrency;
/// InvalidOptions outside [0, kMaxBatchThreads]). Threads that cannot be started (thread limit,
/// address space) are not an error: the ones that did start, at least the caller, do the work; the
/// result does not depend on it. Every thread is joined on every path (an exception is rethrown
/// after the join). When `cancel` becomes true the workers stop after their current row and the
/// call returns an empty vector: no partial answer.
std::vector<AllSolutionsResult> solve_all_batch(const StewartPlatform& platform, const std::vector<LegVector>& lengths,
                                                int num_threads = 0, const AllSolutionsOptions& options = {},
                                                const std::atomic<bool>* cancel = nullptr);

/// An assembly mode seen from a current pose.
struct NearbyAssemblyMode {
  AssemblyMode mode;
  Vector6d error = Vector6d::Zero();  ///< pose_error(mode, current): (dt, so3_log(R_mode R_current^T))
  /// sqrt(|dt|^2 + (characteristic_length * |dtheta|)^2): a rotation counts as the motion of a
  /// platform joint at the characteristic radius.
  double distance = 0.0;
};

/// The assembly modes for `lengths` sorted by distance from `current` (the first one is normally
/// the branch the current pose is on). For a tracker that flags an ambiguous branch.
/// InvalidOptions when max_distance is NaN or negative.
std::vector<NearbyAssemblyMode> nearby_assembly_modes(const StewartPlatform& platform, const LegVector& lengths,
                                                      const Pose& current,
                                                      double max_distance = std::numeric_limits<double>::infinity(),
                                                      const AllSolutionsOptions& options = {});

}  // namespace hexapod
