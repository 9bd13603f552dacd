#pragma once
// Forward kinematics of the 6-6 Stewart platform: strut lengths -> pose, by one of several
// formulations x algorithms (fk/options.hpp). One entry point for all of them.
//
//   ForwardKinematics fk(platform);                 // set-up: validates, precomputes
//   FkResult result;
//   fk.solve(lengths, initial_guess, result);        // every control cycle
//   if (result.status == Status::Ok) use(result.T_base_platform);
//
// The answer is the assembly mode Newton reaches from the initial guess: the 6-6 has up to 40.

#include <cstddef>

#include "hexapod/fk/model.hpp"
#include "hexapod/fk/options.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod {

/// Where solve_batch takes row k's initial guess from.
enum class BatchGuesses : int {
  One = 0,        ///< initial_guesses[0] for every row
  PerRow = 1,     ///< initial_guesses[k]
  /// A trajectory: row 0 from initial_guesses[0], row k from row k-1's answer when it has one
  /// (has_answer), else from row k-1's guess. Sequential by nature: always the scalar loop.
  WarmStart = 2,
};

class ForwardKinematics {
 public:
  /// Set-up path: precomputes the geometry data (including the canonical frames of F2).
  /// Throws InvalidGeometry when an option is out of range (field and value in the message).
  explicit ForwardKinematics(const StewartPlatform& platform, const FkOptions& options = {});

  const FkOptions& options() const noexcept { return options_; }
  /// False for Formulation::Canonical on a geometry it cannot handle (non-planar platforms).
  bool supports(Formulation formulation) const noexcept;

  /// Solves with the options given at construction. Writes `out` completely; returns out.status:
  /// Ok / NearSingular (answer found), MaxIterations (no convergence within the bounds; out holds
  /// the last iterate), SingularJacobian (singular Newton system, e.g. a singular initial guess),
  /// Unreachable (lengths outside the stroke, or no real solution by the pairwise distance test),
  /// InvalidInput (NaN/Inf or non-positive lengths, non-finite or non-rigid guess, bad options),
  /// Unsupported (formulation cannot handle this geometry).
  /// Real-time safe: no allocation, no exceptions.
  Status solve(const LegVector& lengths, const Pose& initial_guess, FkResult& out) const noexcept;
  /// Same, with per-call options. Real-time safe: no allocation, no exceptions.
  Status solve(const LegVector& lengths, const Pose& initial_guess, const FkOptions& options,
               FkResult& out) const noexcept;

  /// Solves `count` length sets: results[k] is what solve(lengths[k], guess of row k, results[k])
  /// writes, bit for bit (pose, status, iterations, evaluations, residual_norm, sigma_min). With the
  /// default formulation and algorithm (LengthSO3 + NewtonRaphson) independent rows (BatchGuesses
  /// One / PerRow) run eight at a time as SIMD lanes, with the widest kernels the CPU runs (AVX-512,
  /// AVX2, SSE2; HEXAPOD_LANE_KERNELS=avx2 forces one); every other case is the scalar loop.
  /// `initial_guesses` holds one pose (One, WarmStart) or `count` poses (PerRow).
  /// Real-time safe: no allocation, no exceptions.
  void solve_batch(const LegVector* lengths, std::size_t count, const Pose* initial_guesses, BatchGuesses guesses,
                   FkResult* results) const noexcept;
  /// Same, with per-call options. Real-time safe: no allocation, no exceptions.
  void solve_batch(const LegVector* lengths, std::size_t count, const Pose* initial_guesses, BatchGuesses guesses,
                   const FkOptions& options, FkResult* results) const noexcept;

  const detail::FkModel& model() const noexcept { return model_; }

 private:
  detail::FkModel model_;
  FkOptions options_;
};

/// Set-up path convenience (builds a ForwardKinematics each call; not for control loops).
FkResult solve_forward_kinematics(const StewartPlatform& platform, const LegVector& lengths,
                                  const Pose& initial_guess, const FkOptions& options = {});

/// Validity of options for solve(): Ok or InvalidInput. Real-time safe: no allocation, no exceptions.
Status check_fk_options(const FkOptions& options) noexcept;
/// Set-up path: the same rules as check_fk_options; throws InvalidGeometry naming the first field
/// out of range and its value ("FkOptions out of range (max_iterations 0: must be >= 1)").
void validate_fk_options(const FkOptions& options);

}  // namespace hexapod
