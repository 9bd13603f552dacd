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

/// Squared distance from x to the segment [a, b] (u = b - a, inverse = 1 / |u|^2) and to its
/// farther end.
inline void segment_squared_distances(double x, double y, double z, const Vector3d& a, const Vector3d& b,
                                      const Vector3d& u, double inverse, double& nearest2, double& farthest2) noexcept {
  const double ax = x - a.x(), ay = y - a.y(), az = z - a.z();
  const double bx = x - b.x(), by = y - b.y(), bz = z - b.z();
  const double ux = u.x(), uy = u.y(), uz = u.z();
  const double s = std::clamp((ax * ux + ay * uy + az * uz) * inverse, 0.0, 1.0);
  const double nx = ax - s * ux, ny = ay - s * uy, nz = az - s * uz;
  nearest2 = nx * nx + ny * ny + nz * nz;
  farthest2 = std::max(ax * ax + ay * ay + az * az, bx * bx + by * by + bz * bz);
}

/// Distances from point x to the circle (centre c, unit normal n, radius rho): [nearest, farthest].
inline void circle_distances(const Vector3d& x, const Vector3d& c, const Vector3d& n, double rho, double& nearest,
                             double& farthest) noexcept {
  const Vector3d d = x - c;
  const double h = d.dot(n), r = (d - h * n).norm();
  nearest = std::sqrt(h * h + (r - rho) * (r - rho));
  farthest = std::sqrt(h * h + (r + rho) * (r + rho));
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
  set_circles(p, first_axis.front());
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
  seg_u_ = seg_b_ - seg_a_;
  for (int i = 0; i < kNumLegs; ++i) seg_inverse_[i] = 1.0 / seg_u_.col(i).squaredNorm();
  strut_ = hexapod.strut_length();
  const Anchors& p = hexapod.platform_anchors();
  for (int i = 0; i < kNumLegs; ++i) {
    reach_lo_[i] = strut_ - p.col(i).norm();
    reach_hi_[i] = strut_ + p.col(i).norm();
  }
  size_ = std::max(max_norm(seg_a_), max_norm(seg_b_)) + max_norm(p) + strut_;
  set_circles(p, first_axis.front());
  for (int i = 0; i < kNumLegs; ++i) ux_[i] = seg_u_(0, i), uy_[i] = seg_u_(1, i), uz_[i] = seg_u_(2, i);
  for (const Matrix3d& R : first_axis)
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d w = R * p.col(i) - seg_a_.col(i);  // the joint relative to the segment start
      wx_.push_back(w.x()), wy_.push_back(w.y()), wz_.push_back(w.z());
    }
}

void OutsideBound::set_circles(const Anchors& p, const Matrix3d& R_axis) {
  normal_ = R_axis.col(2);
  for (int i = 0; i < kNumLegs; ++i) {
    pz_[i] = p(2, i);
    rho_[i] = p.col(i).head<2>().norm();
  }
}

double OutsideBound::circle_margin(const Vector3d& t) const noexcept {
  // Over ALL spins joint i lies on its circle, so a leg that misses its stroke / guideway from
  // every point of the circle misses it at every spin (the bound of axis_may_work in workspace.cpp).
  double margin = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d c = t + pz_[i] * normal_;
    double nearest, farthest;
    if (guideway_) {
      const Vector3d a = seg_a_.col(i), b = seg_b_.col(i), ab = b - a;
      double near_a, far_a, near_b, far_b;
      circle_distances(a, c, normal_, rho_[i], near_a, far_a);
      circle_distances(b, c, normal_, rho_[i], near_b, far_b);
      farthest = std::max(far_a, far_b);  // the farthest pair has a segment end
      // A lower bound of the nearest pair: the centre's distance to the segment minus the radius,
      // or the height of the segment above or below the circle's plane when it lies on one side.
      const double s = std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      const double ha = (a - c).dot(normal_), hb = (b - c).dot(normal_);
      const double off_plane = ha * hb <= 0.0 ? 0.0 : std::min(std::abs(ha), std::abs(hb));
      nearest = std::max((c - (a + s * ab)).norm() - rho_[i], off_plane);
      margin = std::max(margin, std::max(nearest - strut_, strut_ - farthest));
    } else {
      circle_distances(centre_.col(i), c, normal_, rho_[i], nearest, farthest);
      margin = std::max(margin, std::max(nearest - hi_[i], lo_[i] - farthest));
    }
  }
  return margin;
}

double OutsideBound::reach_margin(const Vector3d& t) const noexcept {
  double margin = -std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLegs; ++i) {
    if (guideway_) {
      // may_reach: some guideway point at a distance in [l - |p_i|, l + |p_i|] from t.
      double nearest2, farthest2;
      segment_squared_distances(t.x(), t.y(), t.z(), seg_a_.col(i), seg_b_.col(i), seg_u_.col(i), seg_inverse_[i],
                                nearest2, farthest2);
      margin = std::max(margin, std::max(std::sqrt(nearest2) - reach_hi_[i], reach_lo_[i] - std::sqrt(farthest2)));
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
    if (guideway_) {
      // One strut length for every leg: max_i (nearest_i - l) and max_i (l - farthest_i) need
      // only the largest nearest and the smallest farthest squared distance (two square roots).
      // Legs in plain arrays (the loop vectorises): the joint relative to the segment's start a
      // is t + (R_k p_i - a_i), its end b = a + u.
      const double* qx = &wx_[k * kNumLegs];
      const double* qy = &wy_[k * kNumLegs];
      const double* qz = &wz_[k * kNumLegs];
      double near2[kNumLegs], far2[kNumLegs];
      for (int i = 0; i < kNumLegs; ++i) {
        const double ax = t.x() + qx[i], ay = t.y() + qy[i], az = t.z() + qz[i];
        const double along = (ax * ux_[i] + ay * uy_[i] + az * uz_[i]) * seg_inverse_[i];
        const double s = std::min(std::max(along, 0.0), 1.0);
        const double nx = ax - s * ux_[i], ny = ay - s * uy_[i], nz = az - s * uz_[i];
        const double bx = ax - ux_[i], by = ay - uy_[i], bz = az - uz_[i];
        near2[i] = nx * nx + ny * ny + nz * nz;
        far2[i] = std::max(ax * ax + ay * ay + az * az, bx * bx + by * by + bz * bz);
      }
      // A NaN leg (only from degenerate scales) drops out of both: the bound only gets weaker.
      double nearest2 = 0.0, farthest2 = std::numeric_limits<double>::infinity();
      for (int i = 0; i < kNumLegs; ++i) nearest2 = std::max(nearest2, near2[i]), farthest2 = std::min(farthest2, far2[i]);
      worst = std::max(std::sqrt(nearest2) - strut_, strut_ - std::sqrt(farthest2));
    } else {
      const double* wx = &wx_[k * kNumLegs];
      const double* wy = &wy_[k * kNumLegs];
      const double* wz = &wz_[k * kNumLegs];
      double violation[kNumLegs];
      for (int i = 0; i < kNumLegs; ++i) {
        const double x = t.x() + wx[i], y = t.y() + wy[i], z = t.z() + wz[i];
        const double length = std::sqrt(x * x + y * y + z * z);
        violation[i] = std::max(length - hi_[i], lo_[i] - length);
      }
      for (int i = 0; i < kNumLegs; ++i) worst = std::max(worst, violation[i]);
    }
    if (!(worst >= margin)) margin = worst;  // a NaN spin makes the whole bound NaN: nothing proven
    if (!(margin > enough)) return margin;
  }
  return margin;
}

double OutsideBound::proven_outside_radius(const Vector3d& t, double wanted) const noexcept {
  // Each margin is a lower bound of the same Lipschitz violation (or of may_reach's): the largest
  // one counts.
  const double safety = kSafety * (t.norm() + size_);
  // NaN (overflowing coordinates) proves nothing: every comparison with it is false.
  const double cheap = std::max(reach_margin(t), circle_margin(t));
  if (cheap - safety >= wanted) return cheap - safety;
  const double spins = axis_margin(t, std::max(cheap, safety));
  if (std::isnan(spins) || std::isnan(cheap)) return -1.0;
  return std::max(cheap, spins) - safety;
}

}  // namespace hexapod::detail
