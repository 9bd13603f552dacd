#include "hexapod/tracking/predictor.hpp"

namespace hexapod {
namespace {

// Coefficients of the polynomial through the predictor's nodes, evaluated s periods ahead of P0
// (nodes: P0 at 0, P1 at -1, P2 at -2; midpoints T1 at -1/2, T2 at -3/2).
Eigen::Vector3d coefficients_at(Predictor predictor, double s) noexcept {
  switch (predictor) {
    case Predictor::Previous: return {1.0, 0.0, 0.0};
    case Predictor::Linear: return {1.0 + s, -s, 0.0};
    case Predictor::Skip: return {1.0 + 0.5 * s, 0.0, -0.5 * s};
    case Predictor::Midpoint: return {0.5 * (1.5 + s), 0.5, -0.5 * (0.5 + s)};
    case Predictor::Quadratic: return {0.5 * (s + 1.0) * (s + 2.0), -s * (s + 2.0), 0.5 * s * (s + 1.0)};
  }
  return {1.0, 0.0, 0.0};
}

}  // namespace

const char* to_string(Predictor predictor) noexcept {
  switch (predictor) {
    case Predictor::Previous: return "previous";
    case Predictor::Linear: return "linear";
    case Predictor::Skip: return "skip";
    case Predictor::Midpoint: return "midpoint";
    case Predictor::Quadratic: return "quadratic";
  }
  return "unknown";
}

Eigen::Vector3d predictor_coefficients(Predictor predictor) noexcept { return coefficients_at(predictor, 1.0); }

void PoseHistory::push(const Pose& pose) noexcept {
  push(pose, size_ > 0 ? pose_error(pose, poses_[0]) : Vector6d::Zero());
}

void PoseHistory::push(const Pose& pose, const Vector6d& increment) noexcept {
  poses_[2] = poses_[1];
  poses_[1] = poses_[0];
  poses_[0] = pose;
  increments_[1] = increments_[0];
  increments_[0] = increment;
  if (size_ < 3) ++size_;
}

Vector6d predicted_increment(Predictor predictor, const PoseHistory& history, int steps) noexcept {
  const int n = history.size();
  if (n < 2 || predictor == Predictor::Previous) return Vector6d::Zero();
  const Predictor effective = n == 2 ? Predictor::Linear : predictor;
  const Eigen::Vector3d c = coefficients_at(effective, static_cast<double>(steps < 1 ? 1 : steps));
  Vector6d twist = -(c[1] + c[2]) * history.increment(0);
  if (n == 3 && c[2] != 0.0) twist -= c[2] * history.increment(1);
  return twist;
}

Pose predict(Predictor predictor, const PoseHistory& history, int steps) noexcept {
  if (history.size() == 0) return Pose::identity();
  return retract(history[0], predicted_increment(predictor, history, steps));
}

}  // namespace hexapod
