#pragma once
// The spin screen of the working-area evaluation (workspace.cpp): once spin 0 of a tool axis has
// failed at a grid point, the other spins' strut lengths (type 1) or slider travels (type 2) come
// from a closed form in cos/sin of the spin, and only spins it cannot rule out get a constraint
// check. Prepared once per (point, axis) and asked spin by spin, in the evaluation's order: a point
// of the working area usually finds a feasible spin among the first few.
//
// Type 1: with R = R_axis Rz(spin), strut i is c_i + cos(spin) e1_i + sin(spin) e2_i
// (c_i = t - b_i + p_iz n, e1_i = p_ix u + p_iy v, e2_i = -p_iy u + p_ix v; u, v, n the columns of
// R_axis, e1 _|_ e2), so its squared length is |c_i|^2 + rho_i^2 + 2 cos c_i.e1_i + 2 sin c_i.e2_i:
// two multiply-adds per leg and spin instead of a constraint check. A spin is ruled out only
// beyond a margin of 1e-9 of the squared size of the problem, far above the rounding of this
// formula and of check_constraints(): a spin ruled out is one check_constraints() rejects with
// Constraint::Stroke, any other it decides, so the evaluation's answers do not change.
//
// Type 2: with u = R p_i + t - guide_start_i = c_i + cos e1_i + sin e2_i (as above), the slider
// travel of GuidewayHexapod::inverse_kinematics() is b -/+ sqrt(l^2 - |u|^2 + b^2) with b = u.d_i
// (d_i the unit guideway direction); b and |u|^2 are linear in (cos, sin). A spin is ruled out when
// the discriminant is below -1e-9 of the squared size (no root), or the branch's travel lies more
// than 1e-4 of the size outside [0, |guideway|] (the square root turns a rounding error of
// 1e-9 size^2 into at most 3.2e-5 size).

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"

namespace hexapod::detail {

/// cos and sin of every spin of the sequence.
struct SpinTable {
  std::vector<double> cos, sin;
};

template <class Hexapod>
class SpinScreen;

template <>
class SpinScreen<StewartPlatform> {
 public:
  explicit SpinScreen(const StewartPlatform& hexapod) noexcept : hexapod_(hexapod) {}

  void prepare(const Vector3d& t, const Matrix3d& R_axis) noexcept {
    const Vector3d u = R_axis.col(0), v = R_axis.col(1), n = R_axis.col(2);
    all_ = false;
    for (int i = 0; i < kNumLegs; ++i) {
      // The stroke bounds the readings = geometric length + sensor offset.
      const double lo = std::max(hexapod_.min_length() - hexapod_.length_offsets()[i], 0.0);
      const double hi = hexapod_.max_length() - hexapod_.length_offsets()[i];
      if (hi < 0.0) {
        all_ = true;
        return;
      }
      const double lo2 = lo * lo, hi2 = hi * hi;
      const Vector3d p = hexapod_.platform_anchors().col(i), b = hexapod_.base_anchors().col(i);
      const Vector3d c = t - b + p.z() * n;
      const Vector3d e1 = p.x() * u + p.y() * v, e2 = p.x() * v - p.y() * u;
      base_[i] = c.squaredNorm() + e1.squaredNorm(), a1_[i] = 2.0 * c.dot(e1), a2_[i] = 2.0 * c.dot(e2);
      const double scale = t.norm() + b.norm() + p.norm(), margin = 1e-9 * scale * scale;
      above_[i] = hi2 + margin;
      below_[i] = lo2 - margin;
    }
  }

  /// True when the spin (cos, sin) certainly violates the stroke.
  bool rules_out(double cs, double sn) const noexcept {
    if (all_) return true;
    for (int i = 0; i < kNumLegs; ++i) {
      const double squared = base_[i] + cs * a1_[i] + sn * a2_[i];
      if (squared > above_[i] || squared < below_[i]) return true;
    }
    return false;
  }

 private:
  const StewartPlatform& hexapod_;
  bool all_ = false;
  std::array<double, kNumLegs> base_{}, a1_{}, a2_{}, above_{}, below_{};
};

template <>
class SpinScreen<GuidewayHexapod> {
 public:
  explicit SpinScreen(const GuidewayHexapod& hexapod) noexcept : hexapod_(hexapod) {
    const GuidewayGeometry& g = hexapod.geometry();
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d along = g.guide_end.col(i) - g.guide_start.col(i);
      length_[i] = along.norm();
      direction_.col(i) = along / length_[i];
    }
    sign_ = g.branch == SliderBranch::NearStart ? -1.0 : 1.0;
  }

  void prepare(const Vector3d& t, const Matrix3d& R_axis) noexcept {
    const GuidewayGeometry& g = hexapod_.geometry();
    const Vector3d u_axis = R_axis.col(0), v_axis = R_axis.col(1), n = R_axis.col(2);
    const double l = hexapod_.strut_length();
    l2_ = l * l;
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d p = hexapod_.platform_anchors().col(i), start = g.guide_start.col(i);
      const double length = length_[i];
      const Vector3d d = direction_.col(i);
      const Vector3d c = t - start + p.z() * n;
      const Vector3d e1 = p.x() * u_axis + p.y() * v_axis, e2 = p.x() * v_axis - p.y() * u_axis;
      u0_[i] = c.squaredNorm() + e1.squaredNorm(), u1_[i] = 2.0 * c.dot(e1), u2_[i] = 2.0 * c.dot(e2);
      b0_[i] = c.dot(d), b1_[i] = e1.dot(d), b2_[i] = e2.dot(d);
      const double size = t.norm() + start.norm() + p.norm() + l + length;
      const double disc_margin = 1e-9 * size * size, travel_margin = 1e-4 * size;
      // The readings 0 and 1 bound the slider; reading = (travel + sensor offset) / guideway length.
      const double first = -hexapod_.length_offsets()[i], last = length - hexapod_.length_offsets()[i];
      no_root_[i] = -disc_margin;
      first_[i] = first - travel_margin;
      last_[i] = last + travel_margin;
    }
  }

  /// True when the spin (cos, sin) certainly puts a slider off its guideway.
  bool rules_out(double cs, double sn) const noexcept {
    for (int i = 0; i < kNumLegs; ++i) {
      const double b = b0_[i] + cs * b1_[i] + sn * b2_[i], disc = l2_ - (u0_[i] + cs * u1_[i] + sn * u2_[i]) + b * b;
      if (disc < no_root_[i]) return true;
      const double travel = b + sign_ * std::sqrt(std::max(disc, 0.0));
      if (travel < first_[i] || travel > last_[i]) return true;
    }
    return false;
  }

 private:
  const GuidewayHexapod& hexapod_;
  LegVector length_;
  Anchors direction_;
  double sign_ = -1.0, l2_ = 0.0;
  std::array<double, kNumLegs> u0_{}, u1_{}, u2_{}, b0_{}, b1_{}, b2_{}, no_root_{}, first_{}, last_{};
};

}  // namespace hexapod::detail
