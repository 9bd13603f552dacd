#pragma once
// ForwardKinematics::solve_batch on a prepared model, with the lane kernels named by the caller
// (tests and benchmarks compare the instruction sets and the scalar loop). Private header.

#include <cstddef>

#include "fk/newton_lanes.hpp"
#include "hexapod/fk/forward_kinematics.hpp"

namespace hexapod::detail {

/// True when `options` take the lane path: Formulation::LengthSO3 with Algorithm::NewtonRaphson
/// (every other pair runs the scalar loop), on a build whose lanes reproduce the scalar solve.
bool lanes_support(const FkOptions& options) noexcept;

/// results[k] = what ForwardKinematics::solve writes for row k. `kernels` null: one scalar solve
/// after another; otherwise rows that lanes_support() runs eight at a time with those kernels
/// (BatchGuesses::WarmStart always runs the scalar loop). `lengths` are readings (offsets included).
/// Real-time safe: no allocation, no exceptions.
void solve_batch(const FkModel& model, const LegVector* lengths, std::size_t count, const Pose* initial_guesses,
                 BatchGuesses guesses, const FkOptions& options, FkResult* results,
                 const fk_lanes::LaneKernels* kernels) noexcept;

}  // namespace hexapod::detail
