#pragma once
// The paper's test movements A and B (eqs. 20-21) and sampled user trajectories.
//
// The paper defines both movements in the frame of its eq. 18 (origin at base joint 1), with
// positions in the geometry's length unit and the three angles in degrees: roll alpha, pitch beta,
// yaw gamma of R = Rz(gamma) Ry(beta) Rx(alpha). The functions below take t in seconds and return
// poses with angles converted to radians, as everywhere else in the API.

#include <vector>

#include "hexapod/pose.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

enum class PaperTrajectory : int {
  A = 0,  ///< eq. 20: x = 2 sin(pi t/2), y = 2.2 cos(pi t/2), z = 7 + 1.5 sin 2t, ...
  B = 1,  ///< eq. 21: as A with z = 8 + 3 sin 2t, alpha = 55 sin 1.8t, beta = 30 sin(t/2) + 5 cos 4t
};

/// (x, y, z, alpha, beta, gamma) at time t [s], angles in DEGREES exactly as the paper writes them.
/// Real-time safe: no allocation, no exceptions.
Vector6d paper_trajectory_xyz_rpy_deg(PaperTrajectory which, double t) noexcept;

/// The same point as a pose (angles converted to radians). Real-time safe: no allocation, no exceptions.
Pose paper_trajectory_pose(PaperTrajectory which, double t) noexcept;

/// Movement A (eq. 20) and B (eq. 21) at time t [s]. Real-time safe: no allocation, no exceptions.
inline Pose trajectory_a(double t) noexcept { return paper_trajectory_pose(PaperTrajectory::A, t); }
inline Pose trajectory_b(double t) noexcept { return paper_trajectory_pose(PaperTrajectory::B, t); }

/// The paper's run: 0 <= t <= 4 s.
inline constexpr double kPaperDuration = 4.0;
/// The paper's sampling period T = 1 ms.
inline constexpr double kPaperPeriod = 1e-3;

/// Largest number of samples of sample_paper_trajectory / sample_trajectory (2.8 hours at 1 kHz).
inline constexpr std::size_t kMaxTrajectorySamples = 10'000'000;

namespace detail {
/// Number of samples k = 0 .. round(duration / period); validates both (throws InvalidGeometry,
/// also beyond kMaxTrajectorySamples).
std::size_t sample_count(double period, double duration);
}  // namespace detail

/// Set-up path: samples of a paper trajectory at t_k = k * period, k = 0 .. round(duration / period)
/// (both ends included: 4001 poses for the paper's run). Throws InvalidGeometry for a non-positive
/// or non-finite period or duration.
std::vector<Pose> sample_paper_trajectory(PaperTrajectory which, double period = kPaperPeriod,
                                          double duration = kPaperDuration);

/// Set-up path: samples of any callable f(t) -> Pose at t_k = k * period (a user trajectory).
template <class Function>
std::vector<Pose> sample_trajectory(Function&& f, double period, double duration);

/// Per-coordinate error of an estimate against the true pose, in the paper's units:
/// (dx, dy, dz, dalpha, dbeta, dgamma), the angles in DEGREES, the angle differences wrapped to
/// (-180, 180]. Near gimbal lock (|beta| -> 90 deg) roll/yaw errors are ill-conditioned; the
/// rotation-vector error so3_log(R_est R_true^T) is reported alongside by the simulation.
/// Real-time safe: no allocation, no exceptions.
Vector6d coordinate_error_deg(const Pose& estimate, const Pose& truth) noexcept;

// ---------------------------------------------------------------------------------------------
template <class Function>
std::vector<Pose> sample_trajectory(Function&& f, double period, double duration) {
  const std::size_t n = detail::sample_count(period, duration);
  std::vector<Pose> out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(f(static_cast<double>(k) * period));
  return out;
}

}  // namespace hexapod
