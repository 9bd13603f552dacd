#pragma once
// NLopt comparators for forward kinematics (target hexapod::nlopt). NOT real-time: NLopt allocates
// on every solve and its C++ API throws (caught here; failures come back as a status).
//
// The same formulations as the hand-written solvers (fk/options.hpp), minimising the same scalar
// objective F = sum r_i^2; for Formulation::LengthSO3 the unknowns are a twist x applied to the
// initial guess, T(x) = retract(guess, x). Results are judged exactly like ForwardKinematics::solve.

#include "hexapod/fk/forward_kinematics.hpp"

namespace hexapod::nlopt {

enum class NloptAlgorithm : int {
  Praxis = 0,      ///< LN_PRAXIS, Brent's version of Powell's principal-axis method (uses random numbers)
  Bobyqa = 1,      ///< LN_BOBYQA, Powell's bound-optimisation by quadratic approximation
  NelderMead = 2,  ///< LN_NELDERMEAD
  Lbfgs = 3,       ///< LD_LBFGS with the analytic gradient 2 J^T r
};
inline constexpr int kNumNloptAlgorithms = 4;

const char* to_string(NloptAlgorithm algorithm) noexcept;

struct NloptFkOptions {
  NloptAlgorithm algorithm = NloptAlgorithm::Bobyqa;
  /// formulation, max_evaluations, residual_tolerance, accept_tolerance, check_stroke,
  /// compute_sigma_min and near_singular_sigma are used as by ForwardKinematics.
  FkOptions fk{};
  /// NLopt's random seed, set before every solve so that runs repeat.
  unsigned long seed = 20260101;
};

/// Solves with NLopt. Set-up path (allocates); never throws for a failed solve: NLopt errors and
/// non-convergence become FkResult::status (MaxIterations; InvalidInput for bad input).
FkResult solve_forward_kinematics(const ForwardKinematics& fk, const LegVector& lengths, const Pose& initial_guess,
                                  const NloptFkOptions& options);

}  // namespace hexapod::nlopt
