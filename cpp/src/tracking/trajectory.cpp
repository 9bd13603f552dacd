#include "hexapod/tracking/trajectory.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "hexapod/errors.hpp"

namespace hexapod {
namespace {
constexpr double kDegree = M_PI / 180.0;

double wrap_degrees(double angle) noexcept {
  const double wrapped = std::remainder(angle, 360.0);  // in [-180, 180]
  return wrapped == -180.0 ? 180.0 : wrapped;
}
}  // namespace

Vector6d paper_trajectory_xyz_rpy_deg(PaperTrajectory which, double t) noexcept {
  const bool b = which == PaperTrajectory::B;
  Vector6d x;
  x[0] = 2.0 * std::sin(M_PI * t / 2.0);
  x[1] = 2.2 * std::cos(M_PI * t / 2.0);
  x[2] = b ? 8.0 + 3.0 * std::sin(2.0 * t) : 7.0 + 1.5 * std::sin(2.0 * t);
  x[3] = (b ? 55.0 : 25.0) * std::sin(1.8 * t);
  x[4] = (b ? 30.0 : 20.0) * std::sin(t / 2.0) + 5.0 * std::cos(4.0 * t);
  x[5] = 15.0 * std::atan(2.0 * t - 4.0);
  return x;
}

Pose paper_trajectory_pose(PaperTrajectory which, double t) noexcept {
  Vector6d x = paper_trajectory_xyz_rpy_deg(which, t);
  x.tail<3>() *= kDegree;
  return pose_from_xyz_rpy(x);
}

Vector6d coordinate_error_deg(const Pose& estimate, const Pose& truth) noexcept {
  const Vector6d a = xyz_rpy_from_pose(estimate), b = xyz_rpy_from_pose(truth);
  Vector6d e;
  e.head<3>() = a.head<3>() - b.head<3>();
  for (int i = 3; i < 6; ++i) e[i] = wrap_degrees((a[i] - b[i]) / kDegree);
  return e;
}

namespace detail {
std::size_t sample_count(double period, double duration) {
  if (!(period > 0.0) || !std::isfinite(period))
    throw InvalidGeometry("period must be finite and > 0 (got " + std::to_string(period) + ")");
  if (!(duration >= 0.0) || !std::isfinite(duration))
    throw InvalidGeometry("duration must be finite and >= 0 (got " + std::to_string(duration) + ")");
  const double steps = std::round(duration / period);
  if (!(steps + 1.0 <= static_cast<double>(kMaxTrajectorySamples))) {
    std::ostringstream message;  // 1e8 samples were accepted: 22 GB with the numpy copy
    message << "duration / period gives " << steps + 1.0 << " samples, more than the largest accepted "
            << kMaxTrajectorySamples << " (kMaxTrajectorySamples: about 2.2 GB with a numpy copy)";
    throw InvalidGeometry(message.str());
  }
  return static_cast<std::size_t>(steps) + 1;
}
}  // namespace detail

std::vector<Pose> sample_paper_trajectory(PaperTrajectory which, double period, double duration) {
  return sample_trajectory([which](double t) { return paper_trajectory_pose(which, t); }, period, duration);
}

}  // namespace hexapod
