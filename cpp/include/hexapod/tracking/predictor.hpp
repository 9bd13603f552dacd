#pragma once
// Initial-guess predictors for tracking (paper section V, eqs. 22-24, plus our own).
//
// Each predictor is an affine combination X0 = c0 P0 + c1 P1 + c2 P2 (c0 + c1 + c2 = 1) of the last
// three solutions, P0 the newest. Translations combine directly. Rotations combine on SO(3), in
// the tangent space at P0: with r_k = so3_log(R_k R0^T), X0's rotation is so3_exp(c1 r1 + c2 r2) R0.
// That is exact for motions with constant angular velocity and never leaves SO(3), unlike an
// extrapolation of raw matrix entries.

#include "hexapod/pose.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

enum class Predictor : int {
  Previous = 0,   ///< X0 = P0: the paper's baseline (previous solution as the start)
  Linear = 1,     ///< eq. 22: X0 = 2 P0 - P1 (line through the last two)
  Skip = 2,       ///< eq. 23: X0 = 1.5 P0 - 0.5 P2 (line through P2 and P0)
  Midpoint = 3,   ///< eq. 24, reconstructed: line through T1 = (P0+P1)/2 and T2 = (P1+P2)/2,
                  ///< X0 = 2.5 T1 - 1.5 T2 = 1.25 P0 + 0.5 P1 - 0.75 P2 (not the paper's text)
  Quadratic = 4,  ///< ours: parabola through the last three, X0 = 3 P0 - 3 P1 + P2 (exact for
                  ///< constant acceleration; error O(jerk T^3))
};
inline constexpr int kNumPredictors = 5;

/// A stable short name ("previous", "linear", "skip", "midpoint", "quadratic").
/// Real-time safe: no allocation, no exceptions.
const char* to_string(Predictor predictor) noexcept;

/// The coefficients (c0, c1, c2) of a predictor.
Eigen::Vector3d predictor_coefficients(Predictor predictor) noexcept;

/// The last three accepted solutions, newest first. Fixed size, no allocation.
class PoseHistory {
 public:
  /// Forgets everything and starts from one known pose.
  void reset(const Pose& pose) noexcept {
    poses_[0] = pose;
    size_ = 1;
  }
  void clear() noexcept { size_ = 0; }
  /// Adds the newest solution.
  void push(const Pose& pose) noexcept;
  /// Number of stored poses, 0..3.
  int size() const noexcept { return size_; }
  /// k = 0 is the newest. Requires k < size().
  const Pose& operator[](int k) const noexcept { return poses_[k]; }

 private:
  Pose poses_[3];
  int size_ = 0;
};

/// The predicted pose for the next cycle. With fewer poses than the predictor needs it falls back
/// to the best one the history supports (3 -> as asked, 2 -> Linear, 1 -> Previous). An empty
/// history gives the identity. `steps` > 1 extrapolates that many periods ahead (used after
/// dropped samples); the coefficients then follow the same polynomial.
/// Real-time safe: no allocation, no exceptions.
Pose predict(Predictor predictor, const PoseHistory& history, int steps = 1) noexcept;

/// The affine combination c0 P0 + c1 P1 + c2 P2 of the history's poses (see the file comment).
/// Real-time safe: no allocation, no exceptions.
Pose combine(const PoseHistory& history, const Eigen::Vector3d& coefficients) noexcept;

}  // namespace hexapod
