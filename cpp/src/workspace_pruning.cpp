// Proven-outside skipping of the working-area evaluation: see workspace_pruning.hpp for the proof.
#include "workspace_pruning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace hexapod::detail {

namespace {

/// Relative size of the rounding margin s (workspace_pruning.hpp): the evaluation's own tests err
/// by < 1e-7 of the problem's size (type 2's square root of a discriminant that rounds by ~1e-15
/// size^2 errs by ~3e-8 size); every other error here is ~1e-15 size.
constexpr double kSafety = 1e-6;

double max_norm(const Anchors& a) { return a.colwise().norm().maxCoeff(); }

/// Distance from x to the segment [a, b] and to its farther end.
inline void segment_distances(double x, double y, double z, const Vector3d& a, const Vector3d& b, double& nearest,
                              double& farthest) noexcept {
  const double ax = x - a.x(), ay = y - a.y(), az = z - a.z();
  const double bx = x - b.x(), by = y - b.y(), bz = z - b.z();
  const double ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
  const double s = std::clamp((ax * ux + ay * uy + az * uz) / (ux * ux + uy * uy + uz * uz), 0.0, 1.0);
  const double nx = ax - s * ux, ny = ay - s * uy, nz = az - s * uz;
  nearest = std::sqrt(nx * nx + ny * ny + nz * nz);
  farthest = std::sqrt(std::max(ax * ax + ay * ay + az * az, bx * bx + by * by + bz * bz));
}

}  // namespace

OutsideBound::OutsideBound(const StewartPlatform& hexapod, const std::vector<Matrix3d>& first_axis) {
  const Anchors& b = hexapod.base_anchors();
  const Anchors& p = hexapod.platform_anchors();
  for (int i = 0; i < kNumLegs; ++i) {
    // The stroke bounds the readings = geometric length + sensor offset (as may_reach and
    // check_constraints use them).
    lo_[i] = hexapod.min_length() - hexapod.length_offsets()[i];
    hi_[i] = hexapod.max_length() - hexapod.length_offsets()[i];
    reach_lo_[i] = lo_[i] - p.col(i).norm();
    reach_hi_[i] = hi_[i] + p.col(i).norm();
  }
  centre_ = b;
  size_ = max_norm(b) + max_norm(p) + std::max(lo_.cwiseAbs().maxCoeff(), hi_.cwiseAbs().maxCoeff());
  for (const Matrix3d& R : first_axis)
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d w = R * p.col(i) - b.col(i);
      wx_.push_back(w.x()), wy_.push_back(w.y()), wz_.push_back(w.z());
    }
}

OutsideBound::OutsideBound(const GuidewayHexapod& hexapod, const std::vector<Matrix3d>& first_axis) {
  guideway_ = true;
  limit_ = PointLimit::Slider;
  // The slider readings 0 and 1 bound the travel: the joint on the guideway lies on this segment.
  seg_a_ = hexapod.slider_points(LegVector::Zero());
  seg_b_ = hexapod.slider_points(LegVector::Ones());
  strut_ = hexapod.strut_length();
  const Anchors& p = hexapod.platform_anchors();
  for (int i = 0; i < kNumLegs; ++i) {
    reach_lo_[i] = strut_ - p.col(i).norm();
    reach_hi_[i] = strut_ + p.col(i).norm();
  }
  size_ = std::max(max_norm(seg_a_), max_norm(seg_b_)) + max_norm(p) + strut_;
  for (const Matrix3d& R : first_axis)
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d w = R * p.col(i);
      wx_.push_back(w.x()), wy_.push_back(w.y()), wz_.push_back(w.z());
    }
}

double OutsideBound::reach_margin(const Vector3d& t) const noexcept {
  double margin = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLegs; ++i) {
    if (guideway_) {
      // may_reach: some guideway point at a distance in [l - |p_i|, l + |p_i|] from t.
      double nearest, farthest;
      segment_distances(t.x(), t.y(), t.z(), seg_a_.col(i), seg_b_.col(i), nearest, farthest);
      margin = std::max(margin, std::max(nearest - reach_hi_[i], reach_lo_[i] - farthest));
    } else {
      const double d = (t - centre_.col(i)).norm();
      margin = std::max(margin, std::max(d - reach_hi_[i], reach_lo_[i] - d));
    }
  }
  return margin;
}

double OutsideBound::axis_margin(const Vector3d& t, double enough) const noexcept {
  // min over the spins of (max over the legs of the violation); stops once it is <= enough.
  double margin = std::numeric_limits<double>::infinity();
  const std::size_t spins = wx_.size() / kNumLegs;
  for (std::size_t k = 0; k < spins; ++k) {
    double worst = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < kNumLegs; ++i) {
      const std::size_t n = k * kNumLegs + static_cast<std::size_t>(i);
      const double x = t.x() + wx_[n], y = t.y() + wy_[n], z = t.z() + wz_[n];
      if (guideway_) {
        double nearest, farthest;
        segment_distances(x, y, z, seg_a_.col(i), seg_b_.col(i), nearest, farthest);
        worst = std::max(worst, std::max(nearest - strut_, strut_ - farthest));
      } else {
        const double length = std::sqrt(x * x + y * y + z * z);
        worst = std::max(worst, std::max(length - hi_[i], lo_[i] - length));
      }
    }
    margin = std::min(margin, worst);
    if (margin <= enough) return margin;
  }
  return margin;
}

double OutsideBound::proven_outside_radius(const Vector3d& t) const noexcept {
  const double safety = kSafety * (t.norm() + size_);
  const double reach = reach_margin(t);
  const double margin = std::max(reach, axis_margin(t, std::max(reach, safety)));
  return margin - safety;
}

}  // namespace hexapod::detail
