#include "hexapod/velocity_statics.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>
#include <type_traits>

#include "hexapod/errors.hpp"

namespace hexapod {

namespace {

template <class Model>
Status forward(const Model& model, const Pose& T, const Vector6d& x, bool transpose, LegVector& out) noexcept {
  if (!x.allFinite()) return Status::InvalidInput;
  Matrix6d J;
  const Status status = model.jacobian(T, J);
  if (status != Status::Ok) return status;
  out = transpose ? LegVector(J.transpose() * x) : LegVector(J * x);
  return Status::Ok;
}

/// Solves J y = b (or J^T y = b).
template <class Model>
Status inverse(const Model& model, const Pose& T, const LegVector& b, bool transpose, Vector6d& out) noexcept {
  if (!b.allFinite()) return Status::InvalidInput;
  Matrix6d J;
  const Status status = model.jacobian(T, J);
  if (status != Status::Ok) return status;
  const Matrix6d A = transpose ? Matrix6d(J.transpose()) : J;
  const Eigen::PartialPivLU<Matrix6d> lu(A);
  const double rcond = lu.rcond();
  if (!(rcond >= kSingularRcond)) return Status::SingularJacobian;
  const Vector6d y = lu.solve(b);
  if (!y.allFinite()) return Status::SingularJacobian;
  out = y;
  return rcond < 1e-8 ? Status::NearSingular : Status::Ok;
}

template <class Model>
Status leg_positions(const Model& model, const Pose& T, LegVector& q) noexcept {
  const Status status = model.inverse_kinematics(T, q);
  if constexpr (std::is_same_v<Model, GuidewayHexapod>) q = q.cwiseProduct(model.guide_lengths());
  return status;
}

template <class Model>
TrajectoryPeaks peaks(const Model& model, const std::vector<Pose>& poses, const std::vector<double>& times, const Vector6d& wrench) {
  if (poses.size() != times.size())
    throw InvalidOptions("trajectory: " + std::to_string(poses.size()) + " poses but " + std::to_string(times.size()) + " times");
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k])) throw InvalidOptions("trajectory: times[" + std::to_string(k) + "] is not finite");
    if (k > 0 && !(times[k] > times[k - 1]))
      throw InvalidOptions("trajectory: times must increase strictly (times[" + std::to_string(k) + "] = " +
                           std::to_string(times[k]) + " after " + std::to_string(times[k - 1]) + ")");
    if (!poses[k].is_finite() || rotation_defect(poses[k].rotation) > 1e-6)
      throw InvalidOptions("trajectory: poses[" + std::to_string(k) + "] is not a finite rigid pose");
  }
  if (!wrench.allFinite()) throw InvalidOptions("trajectory: wrench is not finite");
  TrajectoryPeaks out;
  const int n = static_cast<int>(poses.size());
  std::vector<LegVector> q(n);
  for (int k = 0; k < n; ++k) {
    const Status status = leg_positions(model, poses[k], q[k]);
    if (status != Status::Ok && out.status == Status::Ok) out.status = status, out.bad_sample = k;
    LegVector f;
    const Status fs = leg_forces_from_wrench(model, poses[k], wrench, f);
    if (fs == Status::Ok || fs == Status::NearSingular) {
      int leg;
      const double peak = f.cwiseAbs().maxCoeff(&leg);
      if (out.force_leg < 0 || peak > out.peak_force) out.peak_force = peak, out.force_leg = leg, out.force_time = times[k];
    } else if (out.status == Status::Ok) {
      out.status = fs, out.bad_sample = k;
    }
  }
  std::vector<LegVector> v(n > 1 ? n - 1 : 0);
  for (int k = 0; k + 1 < n; ++k) {
    v[k] = (q[k + 1] - q[k]) / (times[k + 1] - times[k]);
    if (!v[k].allFinite()) continue;
    int leg;
    const double peak = v[k].cwiseAbs().maxCoeff(&leg);
    if (out.speed_leg < 0 || peak > out.peak_speed)
      out.peak_speed = peak, out.speed_leg = leg, out.speed_time = 0.5 * (times[k] + times[k + 1]);
  }
  for (int k = 1; k + 1 < n; ++k) {
    const LegVector a = (v[k] - v[k - 1]) / (0.5 * (times[k + 1] - times[k - 1]));
    if (!a.allFinite()) continue;
    int leg;
    const double peak = a.cwiseAbs().maxCoeff(&leg);
    if (out.acceleration_leg < 0 || peak > out.peak_acceleration)
      out.peak_acceleration = peak, out.acceleration_leg = leg, out.acceleration_time = times[k];
  }
  return out;
}

}  // namespace

#define HEXAPOD_VELOCITY_STATICS(Model)                                                                               \
  Status leg_rates_from_twist(const Model& m, const Pose& T, const Vector6d& x, LegVector& out) noexcept {           \
    return forward(m, T, x, false, out);                                                                              \
  }                                                                                                                   \
  Status wrench_from_leg_forces(const Model& m, const Pose& T, const LegVector& f, Vector6d& out) noexcept {          \
    return forward(m, T, f, true, out);                                                                               \
  }                                                                                                                   \
  Status twist_from_leg_rates(const Model& m, const Pose& T, const LegVector& r, Vector6d& out) noexcept {           \
    return inverse(m, T, r, false, out);                                                                              \
  }                                                                                                                   \
  Status leg_forces_from_wrench(const Model& m, const Pose& T, const Vector6d& w, LegVector& out) noexcept {         \
    return inverse(m, T, w, true, out);                                                                               \
  }                                                                                                                   \
  TrajectoryPeaks trajectory_peaks(const Model& m, const std::vector<Pose>& poses, const std::vector<double>& times, \
                                   const Vector6d& wrench) {                                                         \
    return peaks(m, poses, times, wrench);                                                                            \
  }

HEXAPOD_VELOCITY_STATICS(StewartPlatform)
HEXAPOD_VELOCITY_STATICS(GuidewayHexapod)
#undef HEXAPOD_VELOCITY_STATICS

}  // namespace hexapod
