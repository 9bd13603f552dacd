#pragma once
// Proven-outside skipping for the working-area evaluation (workspace.cpp, WorkspaceOptions::prune_outside).
//
// Most grid points are far outside the working area (type 1: 12,481 of 2,187,810 inside). A point
// is certainly outside, with the limit Stroke (type 1) or Slider (type 2), when
//   (a) a leg's reach misses its base joint / guideway (what may_reach() tests), or
//   (b) at EVERY spin of the FIRST tool axis the evaluation tries, some leg misses its stroke /
//       guideway: the evaluation then stops at that axis, and its reason is spin 0's,
//       check_constraints() = Stroke / Slider.
// Both are statements about distances from the tool point t: a leg's length |t + R p_i - b_i| and
// the distance from the joint t + R p_i to a guideway segment are 1-Lipschitz in t. So with
// V(t) = the margin by which (a) or (b) holds (a length: the smallest violation over the spins of
// the largest over the legs), every point within V(t) - s of t fails the same test in exact
// arithmetic by at least s, far above the rounding of the evaluation's own tests (s = 1e-6 of the
// size of the problem; the evaluation's tests err by < 1e-7 of it, type 2's square root included).
// Any lower bound of the margin will do: (b)'s is taken spin by spin, or more cheaply from the
// circle each platform joint sweeps over all spins (a leg that misses from every point of it).
// Those points get the limit the full scan gives them, without being visited; the answers are
// bit-identical (tests/cpp/test_workspace_pruning.cpp compares both scans).

#include <vector>

#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"
#include "hexapod/workspace.hpp"

namespace hexapod::detail {

class OutsideBound {
 public:
  /// `first_axis` = the rotations of the first tool axis the evaluation tries, one per spin, in
  /// the evaluation's own spin order (the same matrices it checks).
  OutsideBound(const StewartPlatform& hexapod, const std::vector<Matrix3d>& first_axis);
  OutsideBound(const GuidewayHexapod& hexapod, const std::vector<Matrix3d>& first_axis);

  /// A radius r such that every grid point within r of t (t included) is outside with limit();
  /// r < 0 when nothing is proven at t. The cheap bounds (reach, the circles the joints sweep)
  /// come first; the spin-by-spin bound only when they prove less than `wanted`.
  double proven_outside_radius(const Vector3d& t, double wanted) const noexcept;

  PointLimit limit() const noexcept { return limit_; }

 private:
  double reach_margin(const Vector3d& t) const noexcept;
  void set_circles(const Anchors& platform_anchors, const Matrix3d& R_axis);
  double circle_margin(const Vector3d& t) const noexcept;
  double axis_margin(const Vector3d& t, double enough) const noexcept;

  bool guideway_ = false;
  PointLimit limit_ = PointLimit::Stroke;
  double size_ = 0.0;  ///< geometry part of the size of the problem (the rounding margin scales with it)
  // Reach (a): type 1, |t - centre_i| in [reach_lo_i, reach_hi_i]; type 2, the segment
  // [seg_a_i, seg_b_i] must come within reach_hi_i of t and reach beyond reach_lo_i.
  Anchors centre_, seg_a_, seg_b_, seg_u_;  // seg_u_ = seg_b_ - seg_a_
  LegVector seg_inverse_ = LegVector::Zero();  // 1 / |seg_u_|^2
  double ux_[kNumLegs] = {}, uy_[kNumLegs] = {}, uz_[kNumLegs] = {};  // seg_u_ by coordinate
  LegVector reach_lo_, reach_hi_;
  // Per spin k and leg i (index 6 k + i), structure of arrays: type 1, the strut is t + w
  // (w = R_k p_i - b_i) with length in [lo_i, hi_i]; type 2, the joint is t + R_k p_i at
  // distance exactly strut_length from the segment of leg i; stored relative to its start seg_a_.
  std::vector<double> wx_, wy_, wz_;
  LegVector lo_, hi_;
  double strut_ = 0.0;
  // The circle joint i sweeps over all spins: centre t + pz_i n, normal n, radius rho_i.
  Vector3d normal_ = Vector3d::UnitZ();
  LegVector pz_, rho_;
};

}  // namespace hexapod::detail
