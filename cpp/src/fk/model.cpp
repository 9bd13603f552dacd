// Precomputation for the forward-kinematics solvers, including the canonical frames of F2.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>

#include "hexapod/fk/model.hpp"
#include "fk/build_model.hpp"

namespace hexapod::detail {
namespace {

/// Unit normal of the best-fit plane (z side up) and whether every point lies on it.
bool fit_plane(const Anchors& points, double scale, Vector3d& normal) noexcept {
  const Vector3d centroid = points.rowwise().mean();
  const Anchors centred = points.colwise() - centroid;
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(centred * centred.transpose());
  normal = eig.eigenvectors().col(0);  // smallest eigenvalue first
  if (normal.z() < 0.0) normal = -normal;
  return (normal.transpose() * centred).cwiseAbs().maxCoeff() <= 1e-9 * scale;
}

/// The frame with origin `origin`, z = normal, x towards `towards` projected into the plane.
bool plane_frame(const Vector3d& origin, const Vector3d& towards, const Vector3d& normal, double scale,
                 Pose& frame) noexcept {
  Vector3d x = towards - origin;
  x -= x.dot(normal) * normal;
  if (!(x.norm() > 1e-9 * scale)) return false;
  x.normalize();
  frame.translation = origin;
  frame.rotation << x, normal.cross(x), normal;
  return true;
}

/// Fills the constants for the leg order in c; returns a score (0 = unusable, larger = better
/// conditioned): min(|p2x|, |p3y|)/L and the reciprocal condition of the 3x3 linear block.
double canonical_constants(const FkModel& m, CanonicalModel& c) noexcept {
  const double L = m.characteristic_length;
  const double p2x = c.p(0, 1), p3x = c.p(0, 2), p3y = c.p(1, 2);
  const double b2x = c.b(0, 1), b3x = c.b(0, 2), b3y = c.b(1, 2);
  if (!(std::abs(p2x) > 1e-6 * L) || !(std::abs(p3y) > 1e-6 * L)) return 0.0;
  c.A1 = b2x / p2x;
  c.A2 = b2x;
  c.B1 = (b3x - p3x * c.A1) / p3y;
  c.B2 = p3x * (b3x - b2x) / p3y;
  c.B3 = b3x;
  c.B4 = b3y / p3y;
  c.B5 = p3x * b3y / p3y;
  c.B6 = b3y;
  for (int k = 3; k < kNumLegs; ++k) {
    const double px = c.p(0, k), py = c.p(1, k), bx = c.b(0, k), by = c.b(1, k);
    const int row = k - 3;
    c.M(row, 0) = -bx + px * c.A1 + py * c.B1;  // t_x
    c.M(row, 1) = -by + py * c.B4;             // t_y
    c.M(row, 2) = -px * by + py * c.B5;        // n_y
    c.N(row, 0) = px * (c.A2 - bx) + py * c.B2;  // n_x
    c.N(row, 1) = py * (c.B3 - bx);              // o_x
    c.N(row, 2) = py * (c.B6 - by);              // o_y
  }
  Matrix3d scaled = c.M;
  scaled.col(2) /= L;  // n_y multiplies a length; t_x, t_y are lengths
  const Eigen::JacobiSVD<Matrix3d> svd(scaled);
  const Vector3d sv = svd.singularValues();
  if (!(sv[0] > 0.0)) return 0.0;
  c.M_inverse = c.M.inverse();
  return std::min({std::abs(p2x) / L, std::abs(p3y) / L, sv[2] / sv[0]});
}

void build_canonical(FkModel& m) noexcept {
  CanonicalModel best{};
  const double scale = std::max({1.0, m.base.cwiseAbs().maxCoeff(), m.platform.cwiseAbs().maxCoeff()});
  Vector3d base_normal, platform_normal;
  if (!fit_plane(m.base, scale, base_normal) || !fit_plane(m.platform, scale, platform_normal)) {
    m.canonical = best;
    return;
  }
  double best_score = 1e-6;
  for (int i1 = 0; i1 < kNumLegs; ++i1)
    for (int i2 = 0; i2 < kNumLegs; ++i2)
      for (int i3 = 0; i3 < kNumLegs; ++i3) {
        if (i1 == i2 || i1 == i3 || i2 == i3) continue;
        CanonicalModel c{};
        if (!plane_frame(m.base.col(i1), m.base.col(i2), base_normal, scale, c.T_base_canonical)) continue;
        if (!plane_frame(m.platform.col(i1), m.platform.col(i2), platform_normal, scale, c.T_tool_canonical)) continue;
        int k = 0;
        for (int leg : {i1, i2, i3}) c.order[k++] = leg;
        for (int leg = 0; leg < kNumLegs; ++leg)
          if (leg != i1 && leg != i2 && leg != i3) c.order[k++] = leg;
        const Pose to_base = c.T_base_canonical.inverse(), to_tool = c.T_tool_canonical.inverse();
        for (int j = 0; j < kNumLegs; ++j) {
          c.b.col(j) = to_base.transform(m.base.col(c.order[j])).head<2>();
          c.p.col(j) = to_tool.transform(m.platform.col(c.order[j])).head<2>();
        }
        c.b(1, 1) = 0.0;  // exact zeros of eq. 18 (rounding only)
        c.p(1, 1) = 0.0;
        c.b.col(0).setZero();
        c.p.col(0).setZero();
        const double score = canonical_constants(m, c);
        if (score > best_score) {
          best_score = score;
          best = c;
          best.supported = true;
        }
      }
  m.canonical = best;
}

}  // namespace

Status build_fk_model(const Anchors& base, const Anchors& platform, double min_length, double max_length,
                      double characteristic_length, bool with_canonical, FkModel& m) noexcept {
  if (!base.allFinite() || !platform.allFinite()) return Status::InvalidInput;
  set_anchors(base, platform, m);
  m.min_length = min_length;
  m.max_length = max_length;
  m.characteristic_length = characteristic_length > 0.0 ? characteristic_length : 1.0;
  m.length_offsets.setZero();  // set by the caller that has them (ForwardKinematics)
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = 0; j < kNumLegs; ++j) {
      m.base_distance(i, j) = (base.col(i) - base.col(j)).norm();
      m.platform_distance(i, j) = (platform.col(i) - platform.col(j)).norm();
    }
  m.pair_excess = m.pair_deficit = -std::numeric_limits<double>::infinity();
  m.pair_sum = std::numeric_limits<double>::infinity();
  for (int i = 0; i < kNumLegs; ++i)
    for (int j = i + 1; j < kNumLegs; ++j) {
      const double db = m.base_distance(i, j), dp = m.platform_distance(i, j);
      m.pair_excess = std::max(m.pair_excess, dp - db);
      m.pair_sum = std::min(m.pair_sum, dp + db);
      m.pair_deficit = std::max(m.pair_deficit, db - dp);
    }
  m.canonical = CanonicalModel{};
  if (with_canonical) build_canonical(m);
  return Status::Ok;
}

}  // namespace hexapod::detail
