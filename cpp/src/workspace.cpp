#include "hexapod/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <Eigen/Eigenvalues>

#include "hexapod/errors.hpp"
#include "paired_layout.hpp"
#include "workspace_eval.hpp"

namespace hexapod {

namespace {

constexpr double kMaxGridPoints = 5e7;
constexpr double kGridSlack = 1e-9;  // in steps: a bound that is a multiple of the step is included

void require(bool ok, const std::string& field, double value, const char* rule) {
  if (!ok) throw InvalidOptions(field + " " + rule + " (got " + detail::number(value) + ")");
}

double points_along(double lower, double upper, double step) {
  return std::floor((upper - lower) / step + kGridSlack) + 1.0;
}

}  // namespace

const char* to_string(PointLimit limit) noexcept {
  switch (limit) {
    case PointLimit::Inside: return "inside";
    case PointLimit::Stroke: return "stroke";
    case PointLimit::Slider: return "slider";
    case PointLimit::BaseJoint: return "base_joint";
    case PointLimit::PlatformJoint: return "platform_joint";
    case PointLimit::Collision: return "collision";
    case PointLimit::InvalidPose: return "invalid_pose";
    case PointLimit::Singular: return "singular";
  }
  return "unknown";
}

void validate(const WorkspaceOptions& o) {
  require(std::isfinite(o.step) && o.step > 0.0, "step", o.step, "must be finite and > 0");
  // A bigger step than any coordinate is meaningless, and step^3 (the volume) would overflow
  // (found by fuzz_workspace: step 2e307 gave volume = inf).
  require(o.step <= kMaxCoordinate, "step", o.step, "must be <= 1e100 (the largest accepted coordinate)");
  require(std::isfinite(o.cone_half_angle) && o.cone_half_angle > 0.0 && o.cone_half_angle < M_PI / 2,
          "cone_half_angle", o.cone_half_angle, "must lie in (0, pi/2) rad, i.e. (0, 90) deg");
  require(o.tilt_levels >= 0 && o.tilt_levels <= 1000, "tilt_levels", o.tilt_levels, "must lie in [0, 1000]");
  require(o.azimuths >= 1 && o.azimuths <= 10000, "azimuths", o.azimuths, "must lie in [1, 10000]");
  require(std::isfinite(o.spin_range) && o.spin_range >= 0.0 && o.spin_range <= M_PI, "spin_range", o.spin_range,
          "must lie in [0, pi]");
  if (o.spin_search)
    require(std::isfinite(o.spin_step) && o.spin_step > 0.0, "spin_step", o.spin_step,
            "must be finite and > 0 when spin_search is on");
  require(std::isfinite(o.characteristic_length), "characteristic_length", o.characteristic_length,
          "must be finite (<= 0 = the hexapod's own)");
  require(o.max_condition_number > 1.0, "max_condition_number", o.max_condition_number,
          "must be > 1 (infinity = no limit)");
  require(o.threads >= 0, "threads", o.threads, "must be >= 0 (0 = all cores)");
  if (o.auto_bounds) return;
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    require(std::isfinite(o.lower[k]), std::string("lower.") + axis[k], o.lower[k], "must be finite");
    require(std::isfinite(o.upper[k]), std::string("upper.") + axis[k], o.upper[k], "must be finite");
    if (!(o.upper[k] >= o.lower[k]))
      throw InvalidOptions(std::string("empty grid: upper.") + axis[k] + " = " + detail::number(o.upper[k]) +
                           " is below lower." + axis[k] + " = " + detail::number(o.lower[k]));
  }
  double points = 1.0;
  for (int k = 0; k < 3; ++k) points *= std::floor((o.upper[k] - o.lower[k]) / o.step + kGridSlack) + 1.0;
  require(points <= kMaxGridPoints, "step", o.step, "gives more than 50 million grid points in the given bounds");
}

std::vector<Matrix3d> orientation_samples(const WorkspaceOptions& o) {
  validate(o);
  std::vector<Matrix3d> samples;
  samples.reserve(1 + static_cast<std::size_t>(o.tilt_levels) * o.azimuths);
  samples.push_back(Matrix3d::Identity());
  for (int k = 1; k <= o.tilt_levels; ++k) {
    const double tilt = o.cone_half_angle * k / o.tilt_levels;
    for (int j = 0; j < o.azimuths; ++j) {
      const double azimuth = 2.0 * M_PI * j / o.azimuths;
      // Smallest rotation taking +z to the tool axis: about the horizontal axis z x a.
      const Vector3d hinge(-std::sin(azimuth), std::cos(azimuth), 0.0);
      samples.push_back(Eigen::AngleAxisd(tilt, hinge).toRotationMatrix());
    }
  }
  return samples;
}

std::array<Vector3d, 2> default_bounds(const StewartPlatform& hexapod) {
  const Anchors& b = hexapod.base_anchors();
  Vector3d lo = Vector3d::Constant(-std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = 0; i < kNumLegs; ++i) {
    // The stroke bounds the readings; the geometric length is the reading minus the sensor offset.
    const double reach = hexapod.max_length() - hexapod.length_offsets()[i] + hexapod.platform_anchors().col(i).norm();
    lo = lo.cwiseMax(b.col(i) - Vector3d::Constant(reach));
    hi = hi.cwiseMin(b.col(i) + Vector3d::Constant(reach));
  }
  lo.z() = std::max(lo.z(), b.row(2).minCoeff());
  return {{lo, hi}};
}

std::array<Vector3d, 2> default_bounds(const GuidewayHexapod& hexapod) {
  // The slider readings 0 and 1 (with the sensor offsets these need not be guide_start / guide_end).
  const Anchors start = hexapod.slider_points(LegVector::Zero()), end = hexapod.slider_points(LegVector::Ones());
  Vector3d lo = Vector3d::Constant(-std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = 0; i < kNumLegs; ++i) {
    const double reach = hexapod.strut_length() + hexapod.platform_anchors().col(i).norm();
    lo = lo.cwiseMax(start.col(i).cwiseMin(end.col(i)) - Vector3d::Constant(reach));
    hi = hi.cwiseMin(start.col(i).cwiseMax(end.col(i)) + Vector3d::Constant(reach));
  }
  lo.z() = std::max(lo.z(), std::min(start.row(2).minCoeff(), end.row(2).minCoeff()));
  return {{lo, hi}};
}

WorkspaceResult evaluate_workspace(const StewartPlatform& hexapod, const WorkspaceOptions& options,
                                   WorkspaceProgress* progress) {
  return detail::evaluate_workspace_impl(hexapod, options, progress);
}

WorkspaceResult evaluate_workspace(const GuidewayHexapod& hexapod, const WorkspaceOptions& options,
                                   WorkspaceProgress* progress) {
  return detail::evaluate_workspace_impl(hexapod, options, progress);
}

namespace detail {

GridLayout grid_layout(const Vector3d& lower, const Vector3d& upper, double step) {
  GridLayout layout;
  layout.origin = lower;
  // Counts in double first, cast to int only once the total is known to be small (a huge count
  // was cast to int before the check: undefined). An empty box (auto bounds of legs whose reaches
  // never meet) has no grid point; it was a negative shape. Both found by fuzz_workspace.
  std::array<double, 3> count;
  double points = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double along = points_along(lower[k], upper[k], step);
    count[k] = along >= 1.0 ? along : 0.0;
  }
  if (count[0] == 0.0 || count[1] == 0.0 || count[2] == 0.0) count = {0.0, 0.0, 0.0};
  for (double c : count) points *= c;
  if (!(points <= kMaxGridPoints))
    throw InvalidOptions("step " + number(step) + " gives more than 50 million grid points in the bounds");
  for (int k = 0; k < 3; ++k) layout.shape[k] = static_cast<int>(count[k]);
  return layout;
}

std::array<Vector3d, 2> snap_bounds(const std::array<Vector3d, 2>& bounds, double step) {
  std::array<Vector3d, 2> snapped;
  for (int k = 0; k < 3; ++k) {
    snapped[0][k] = step * std::floor(bounds[0][k] / step + kGridSlack);
    snapped[1][k] = step * std::ceil(bounds[1][k] / step - kGridSlack);
  }
  return snapped;
}

std::vector<double> spin_sequence(const WorkspaceOptions& o) {
  std::vector<double> spins{0.0};
  if (!o.spin_search) return spins;
  for (int k = 1; k * o.spin_step <= o.spin_range * (1.0 + 1e-12); ++k) {
    spins.push_back(k * o.spin_step);
    spins.push_back(-k * o.spin_step);
  }
  return spins;
}

bool may_reach(const StewartPlatform& hexapod, const Vector3d& t, PointLimit& limit) noexcept {
  // |t + R p_i - b_i| in [l_min, l_max] for some R needs |t - b_i| in [l_min - |p_i|, l_max + |p_i|].
  for (int i = 0; i < kNumLegs; ++i) {
    const double d = (t - hexapod.base_anchors().col(i)).norm(), p = hexapod.platform_anchors().col(i).norm();
    const double offset = hexapod.length_offsets()[i];  // the stroke bounds readings = length + offset
    if (d > hexapod.max_length() - offset + p || d < hexapod.min_length() - offset - p) {
      limit = PointLimit::Stroke;
      return false;
    }
  }
  return true;
}

bool may_reach(const GuidewayHexapod& hexapod, const Vector3d& t, PointLimit& limit) noexcept {
  // |t + R p_i - B_i(s)| = l for some R and s in [0, 1] needs a point of the guideway segment at a
  // distance in [l - |p_i|, l + |p_i|] from t: nearest <= l + |p_i| and farthest (an end) >= l - |p_i|.
  const Anchors start = hexapod.slider_points(LegVector::Zero()), end = hexapod.slider_points(LegVector::Ones());
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d a = start.col(i), b = end.col(i), ab = b - a;
    const double s = std::clamp((t - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double nearest = (t - (a + s * ab)).norm(), farthest = std::max((t - a).norm(), (t - b).norm());
    const double l = hexapod.strut_length(), p = hexapod.platform_anchors().col(i).norm();
    if (nearest > l + p || farthest < l - p) {
      limit = PointLimit::Slider;
      return false;
    }
  }
  return true;
}

namespace {

/// Distances from point x to the circle (centre c, unit normal n, radius rho): [nearest, farthest].
std::array<double, 2> circle_distances(const Vector3d& x, const Vector3d& c, const Vector3d& n, double rho) noexcept {
  const Vector3d d = x - c;
  const double h = d.dot(n), r = (d - h * n).norm();
  return {{std::hypot(h, r - rho), std::hypot(h, r + rho)}};
}

}  // namespace

bool axis_may_work(const StewartPlatform& hexapod, const Vector3d& t, const Matrix3d& R_axis) noexcept {
  // With R = R_axis Rz(spin), joint i runs on the circle centre t + R_axis (0, 0, p_iz), normal
  // R_axis z, radius |p_i,xy|: some strut length on it must lie in the stroke.
  const Vector3d n = R_axis.col(2);
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d p = hexapod.platform_anchors().col(i);
    const auto d = circle_distances(hexapod.base_anchors().col(i), t + p.z() * n, n, p.head<2>().norm());
    const double offset = hexapod.length_offsets()[i];
    if (d[1] < hexapod.min_length() - offset || d[0] > hexapod.max_length() - offset) return false;
  }
  return true;
}

bool axis_may_work(const GuidewayHexapod& hexapod, const Vector3d& t, const Matrix3d& R_axis) noexcept {
  // Some joint position on the circle (as above) and some slider position on the guideway segment
  // must be exactly l apart: l must lie between a lower bound of their nearest distance and their
  // farthest distance (reached at a guideway end).
  const Anchors start = hexapod.slider_points(LegVector::Zero()), end = hexapod.slider_points(LegVector::Ones());
  const Vector3d n = R_axis.col(2);
  const double l = hexapod.strut_length();
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d p = hexapod.platform_anchors().col(i);
    const Vector3d c = t + p.z() * n;
    const double rho = p.head<2>().norm();
    const Vector3d a = start.col(i), b = end.col(i), ab = b - a;
    const double farthest = std::max(circle_distances(a, c, n, rho)[1], circle_distances(b, c, n, rho)[1]);
    const double s = std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double ha = (a - c).dot(n), hb = (b - c).dot(n);
    const double off_plane = ha * hb <= 0.0 ? 0.0 : std::min(std::abs(ha), std::abs(hb));
    const double nearest_bound = std::max((c - (a + s * ab)).norm() - rho, off_plane);
    if (l > farthest || l < nearest_bound) return false;
  }
  return true;
}

KinematicMetrics pose_measures(const Matrix6d& J, double length) noexcept {
  Matrix6d scaled = J;
  scaled.rightCols<3>() /= length;
  const Matrix6d gram = scaled.transpose() * scaled;
  const Eigen::SelfAdjointEigenSolver<Matrix6d> solver(gram, Eigen::EigenvaluesOnly);
  const Vector6d lambda = solver.eigenvalues();  // ascending
  if (solver.info() != Eigen::Success || !(lambda[0] > 0.0) || !(lambda[5] <= 1e8 * lambda[0]))
    return kinematic_metrics(J, length);
  KinematicMetrics m;
  for (int i = 0; i < kNumLegs; ++i) m.singular_values[i] = std::sqrt(lambda[kNumLegs - 1 - i]);
  m.sigma_max = m.singular_values[0];
  m.sigma_min = m.singular_values[kNumLegs - 1];
  m.condition_number = m.sigma_max / m.sigma_min;
  m.manipulability = m.singular_values.prod();
  return m;
}

void summarise(WorkspaceResult& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto summary = [&](const std::vector<double>& values) {
    MetricSummary s{0.0, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (r.limit[i] != 0) continue;
      s.mean += values[i];
      s.min = std::min(s.min, values[i]);
      s.max = std::max(s.max, values[i]);
    }
    if (r.inside_count == 0) return MetricSummary{nan, nan, nan};
    s.mean /= static_cast<double>(r.inside_count);
    return s;
  };
  r.inside_count = 0;
  for (std::uint8_t limit : r.limit) r.inside_count += limit == 0;
  r.volume = static_cast<double>(r.inside_count) * r.step * r.step * r.step;
  r.condition_number_summary = summary(r.condition_number);
  r.sigma_min_summary = summary(r.sigma_min);
  r.manipulability_summary = summary(r.manipulability);
}

}  // namespace detail
}  // namespace hexapod
