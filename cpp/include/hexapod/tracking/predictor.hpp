#pragma once
// Initial-guess predictors for tracking (paper section V, eqs. 22-24, plus our own).
//
// Each predictor is an affine combination X0 = c0 P0 + c1 P1 + c2 P2 (c0 + c1 + c2 = 1) of the last
// three solutions, P0 the newest. Written with the increments D0 = P0 - P1 and D1 = P1 - P2 it is
// X0 = P0 - (c1 + c2) D0 - c2 D1. Increments are twists: the translation difference and, for the
// rotation, the relative rotation vector so3_log(R0 R1^T) (on SO(3), not on raw matrix entries);
// X0 = retract(P0, -(c1 + c2) D0 - c2 D1). Exact for a constant twist (Linear, Skip, Midpoint:
// constant velocity; Quadratic: constant acceleration about a fixed axis), never leaves SO(3), and
// costs one so3_log per accepted pose (in push) and one so3_exp per prediction.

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
  /// Adds the newest solution (computes its increment, one so3_log).
  void push(const Pose& pose) noexcept;
  /// Adds the newest solution with its increment pose_error(pose, (*this)[0]) already known.
  void push(const Pose& pose, const Vector6d& increment) noexcept;
  /// Number of stored poses, 0..3.
  int size() const noexcept { return size_; }
  /// k = 0 is the newest. Requires k < size().
  const Pose& operator[](int k) const noexcept { return poses_[k]; }
  /// Increment k: pose_error(P_k, P_{k+1}), k = 0, 1. Requires k + 1 < size().
  const Vector6d& increment(int k) const noexcept { return increments_[k]; }

 private:
  Pose poses_[3];
  Vector6d increments_[2];
  int size_ = 0;
};

/// The twist from P0 to the prediction (X0 = retract(P0, twist)). With fewer poses than the
/// predictor needs it falls back to the best one the history supports (3 -> as asked, 2 -> Linear,
/// 1 or 0 -> Previous, a zero twist). `steps` > 1 extrapolates that many periods ahead (used after
/// dropped samples), along the same polynomial. Real-time safe: no allocation, no exceptions.
Vector6d predicted_increment(Predictor predictor, const PoseHistory& history, int steps = 1) noexcept;

/// The predicted pose for the next cycle (identity for an empty history).
/// Real-time safe: no allocation, no exceptions.
Pose predict(Predictor predictor, const PoseHistory& history, int steps = 1) noexcept;

}  // namespace hexapod
