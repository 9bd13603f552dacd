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
  poses_[2] = poses_[1];
  poses_[1] = poses_[0];
  poses_[0] = pose;
  if (size_ < 3) ++size_;
}

Pose combine(const PoseHistory& history, const Eigen::Vector3d& c) noexcept {
  const int n = history.size();
  if (n == 0) return Pose::identity();
  const Pose& p0 = history[0];
  Pose out;
  out.translation = c[0] * p0.translation;
  Vector3d rotation_vector = Vector3d::Zero();
  for (int k = 1; k < 3; ++k) {
    if (c[k] == 0.0) continue;
    const Pose& pk = history[k < n ? k : n - 1];
    out.translation += c[k] * pk.translation;
    rotation_vector += c[k] * so3_log(pk.rotation * p0.rotation.transpose());
  }
  out.rotation = so3_exp(rotation_vector) * p0.rotation;
  return out;
}

Pose predict(Predictor predictor, const PoseHistory& history, int steps) noexcept {
  const int n = history.size();
  if (n == 0) return Pose::identity();
  Predictor effective = predictor;
  if (n == 1) effective = Predictor::Previous;
  else if (n == 2 && predictor != Predictor::Previous) effective = Predictor::Linear;
  return combine(history, coefficients_at(effective, static_cast<double>(steps < 1 ? 1 : steps)));
}

}  // namespace hexapod
