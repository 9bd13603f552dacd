#pragma once
// The steps of one forward-kinematics solve on a prepared model (private header): the input checks
// before it (prepare_fk), the whole hand-written solve (solve_fk) and the judging of its answer
// (finish_fk). Shared by both FK classes and the NLopt comparators, so that every solver reports alike.

#include "fk/formulations.hpp"
#include "fk/newton.hpp"
#include "hexapod/fk/model.hpp"
#include "hexapod/fk/options.hpp"

namespace hexapod::detail {

/// `lengths` are geometric (readings minus model.length_offsets); the stroke check adds the offsets back.
/// Checks lengths, guess and options; fills the solver settings. Returns Ok to go on, otherwise the
/// status (already written into out, with out.T_base_platform = guess). Real-time safe.
Status prepare_fk(const FkModel& model, const LegVector& lengths, const Pose& guess, const FkOptions& options,
                  SolverSettings& settings, FkResult& out) noexcept;

/// The solve itself, on a prepared model (ForwardKinematics and GuidewayForwardKinematics).
/// Real-time safe: no allocation, no exceptions.
Status solve_fk(const FkModel& model, const LegVector& lengths, const Pose& initial_guess, const FkOptions& options,
                FkResult& out) noexcept;

/// Writes answer, counters and status into out; residual_norm and sigma_min at the answer.
/// Real-time safe.
/// `length_jacobian`, when valid, holds the length residuals and J_q_x already evaluated at answer.
Status finish_fk(const FkModel& model, const LegVector& lengths, const Pose& answer, SolverExit exit,
                 const SolverCounters& counters, const FkOptions& options, FkResult& out,
                 const Evaluation<LengthSO3Problem>* length_jacobian = nullptr) noexcept;

}  // namespace hexapod::detail
