#pragma once
// Forward kinematics (strut lengths -> pose): the choices of a solve and what it reports.
//
// A formulation says which unknowns and residuals the solver sees; an algorithm says how it drives
// the residuals to zero. Every formulation x algorithm pair goes through the same solve() call
// (forward_kinematics.hpp) and reports an FkResult. Non-convergence is a status, never an exception.

#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"

namespace hexapod {

enum class Formulation : int {
  /// Newton on SO(3): unknowns a base-frame twist applied with the exponential map
  /// (t + v, exp([w]x) R); residuals the strut lengths |t + R p_i - b_i| - q_i. Its Jacobian is
  /// StewartPlatform::jacobian. Any 6-6 geometry. The fastest; the default.
  LengthSO3 = 0,
  /// The paper's F1 (eq. 16): unknowns (t, roll, pitch, yaw); residuals |t + R p_i - b_i|^2 - q_i^2.
  /// Any 6-6 geometry; singular at pitch = +-90 deg (gimbal lock).
  SquaredRpy = 1,
  /// The paper's F2, the canonical formulation (eqs. 17-19): unknowns (n_x n_z o_x o_y o_z t_z) in
  /// the canonical frames of eq. 18; t_x, t_y, n_y from the three linear legs. Planar base and
  /// platform only (otherwise Status::Unsupported). The mirror solution is removed (t_z >= 0).
  Canonical = 2,
  /// Unit quaternion + translation: unknowns (t, w, x, y, z); residuals the six squared-length
  /// residuals of F1 and |quaternion|^2 - 1. Any 6-6 geometry, no gimbal lock.
  SquaredQuaternion = 3,
};

enum class Algorithm : int {
  NewtonRaphson = 0,           ///< full Newton step on the square system J dx = -r
  NewtonConstantJacobian = 1,  ///< Newton with the Jacobian of the initial guess kept throughout
  HookeJeeves = 2,             ///< derivative-free pattern search on F = sum r_i^2
  SteepestDescent = 3,         ///< gradient of F with a backtracking (Armijo) line search
  FletcherPowell = 4,          ///< DFP quasi-Newton on F with a line search
  LevenbergMarquardt = 5,      ///< damped Gauss-Newton on r
};

inline constexpr int kNumFormulations = 4;
inline constexpr int kNumAlgorithms = 6;

/// Short stable names ("length_so3", "newton_raphson", ...). Real-time safe.
const char* to_string(Formulation formulation) noexcept;
const char* to_string(Algorithm algorithm) noexcept;

/// Largest FkOptions::max_iterations and max_evaluations: one solve's work stays bounded whatever
/// the options (at the caps a solve takes milliseconds to a few tenths of a second).
inline constexpr int kMaxFkIterations = 10000;
inline constexpr int kMaxFkEvaluations = 1000000;

struct FkOptions {
  Formulation formulation = Formulation::LengthSO3;
  Algorithm algorithm = Algorithm::NewtonRaphson;
  /// Bound on the iterations of the Newton-type methods (NR, NR with a constant Jacobian, LM).
  /// The minimisers (Hooke-Jeeves, steepest descent, Fletcher-Powell) count their moves in
  /// FkResult::iterations but are bounded by max_evaluations only. In [1, kMaxFkIterations].
  int max_iterations = 50;
  /// Bound on residual evaluations, for every algorithm; what stops the minimisers. In
  /// [1, kMaxFkEvaluations].
  int max_evaluations = 20000;
  /// Converged when every residual, converted to length units, is below
  /// residual_tolerance * max(1, longest strut length).
  double residual_tolerance = 1e-14;
  /// Stalled when a step is shorter than this (unknowns' units). A stalled solve is still Ok when
  /// the residual meets accept_tolerance (same scaling as residual_tolerance).
  double step_tolerance = 1e-15;
  double accept_tolerance = 1e-9;
  /// Reject lengths outside [min_length, max_length] with Status::Unreachable before solving.
  bool check_stroke = true;
  /// Compute sigma_min of the Jacobian at the answer (FkResult::sigma_min; ~0.3 us, a quarter of a
  /// cold Newton solve: docs/fk.md). When off, FkResult::sigma_min is NaN and NearSingular is never
  /// reported.
  bool compute_sigma_min = true;
  /// Ok answers whose sigma_min (rotation columns divided by the characteristic length, as
  /// kinematic_metrics) is below this are reported as NearSingular.
  double near_singular_sigma = 1e-6;
};

struct FkResult {
  Pose T_base_platform{};     ///< the answer (tool frame in the base frame); the last iterate unless Ok
  Status status = Status::InvalidInput;
  int iterations = 0;
  int evaluations = 0;        ///< residual evaluations (a Jacobian counts as one more)
  double residual_norm = 0.0; ///< max_i | |t + R p_i - b_i| - q_i | at the answer, length units
  /// Smallest singular value of J_q_x at the answer (the returned pose, any formulation), rotation
  /// columns divided by the characteristic length: kinematic_metrics(J, L).sigma_min to <= 4e-12
  /// relative where ||J||_F <= 64 sigma_min, to the full SVD's digits beyond (docs/fk.md).
  double sigma_min = 0.0;
};

}  // namespace hexapod
