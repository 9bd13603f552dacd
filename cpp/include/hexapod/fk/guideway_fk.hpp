#pragma once
// Forward kinematics of the guideway hexapod (slider positions -> pose) through its equivalent
// 6-6 platform: base joints at the slider points B_i(s_i), every strut of length l.

#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/guideway.hpp"

namespace hexapod {

class GuidewayForwardKinematics {
 public:
  /// Set-up path. Throws InvalidGeometry when an option is out of range.
  explicit GuidewayForwardKinematics(const GuidewayHexapod& hexapod, const FkOptions& options = {});

  const FkOptions& options() const noexcept { return options_; }

  /// Slider parameters s (each in [0, 1]) -> pose. Statuses as ForwardKinematics::solve, with
  /// InvalidInput for non-finite s and Unreachable for s outside [0, 1] (when check_stroke).
  /// Formulation::Canonical needs the slider points to be coplanar (e.g. all s equal on the paper's
  /// type 2); otherwise Unsupported. The answer is the assembly mode reached from the guess.
  /// Real-time safe: no allocation, no exceptions.
  Status solve(const LegVector& sliders, const Pose& initial_guess, FkResult& out) const noexcept;
  Status solve(const LegVector& sliders, const Pose& initial_guess, const FkOptions& options,
               FkResult& out) const noexcept;

 private:
  GuidewayHexapod hexapod_;
  FkOptions options_;
};

}  // namespace hexapod
