#pragma once
// The hexapod with fixed-length struts whose base joints slide on guideways (paper Figs. 2-3).

#include "hexapod/constraints.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

/// Which of the two intersections of the strut sphere with the guideway line is the slider.
/// The choice is kept for every pose: a pose whose chosen root lies outside [0, 1] is unreachable
/// even when the other root would fit (switching would need the slider to pass through the other root).
enum class SliderBranch : int {
  NearStart = 0,  ///< the smaller root s (closer to guide_start); the default
  NearEnd = 1,    ///< the larger root s
};

/// General geometry. Guideway i is the segment guide_start.col(i) -> guide_end.col(i) (B_p,i -> B_k,i);
/// the slider parameter s_i in [0, 1] places base joint i at B_p,i + s_i (B_k,i - B_p,i).
struct GuidewayGeometry {
  Anchors guide_start = Anchors::Zero();
  Anchors guide_end = Anchors::Zero();
  Anchors platform_anchors = Anchors::Zero();  ///< joint centres in the platform-plate frame
  double strut_length = 0.0;                   ///< l, the same for every strut
  Vector3d tool_offset = Vector3d::Zero();     ///< tool tip in the plate frame (as StewartGeometry)
  SliderBranch branch = SliderBranch::NearStart;
  JointLimits joint_limits{};
  /// Per-leg slider sensor offsets in length units along the guideway (calibration,
  /// docs/calibration.md): the reading of leg i is s_i = (travel_i + length_offsets[i]) /
  /// guide_length_i, travel_i the geometric distance of the joint from guide_start. IK returns
  /// readings, FK and the tracker take readings, and the range [0, 1] bounds the readings.
  LegVector length_offsets = LegVector::Zero();
};

/// The paper's parametrisation (TABLE I, type 2). Three pairs of parallel guideways, pair k radial
/// at 120k deg, its two guideways d/2 either side of the radial line. Each guideway starts (s = 0) on
/// the outer circle of radius r11 at z = 0 and ends (s = 1) on the inner circle r12 at z = h.
/// Leg 2k (guideway at -d/2) goes to the platform joint at 120k - 60 + beta/2, leg 2k+1 (at +d/2) to
/// 120k + 60 - beta/2, on the platform circle r_b2 — the same pairing as StewartParameters.
struct GuidewayParameters {
  double strut_length = 70.0;         ///< l
  double outer_radius = 75.0;         ///< r11
  double inner_radius = 10.0;         ///< r12
  double height = 20.0;               ///< h, height of the inner ends above the outer ends
  double rail_distance = 3.5;         ///< d, distance between the two parallel guideways of a pair
  double platform_radius = 30.0;      ///< r_b2
  double beta = 0.0;
  double tool_length = 0.0;
  double joint_half_angle = kNoJointLimit;
  double strut_diameter = 0.0;
};

class GuidewayHexapod {
 public:
  /// Validates the geometry; throws InvalidGeometry with the field name and value.
  explicit GuidewayHexapod(const GuidewayGeometry& geometry);
  static GuidewayHexapod from_parameters(const GuidewayParameters& parameters);
  /// TABLE I, type 2: l = 70, r11 = 75, r12 = 10, h = 20, d = 3.5, r_b2 = 30, beta = 0, L_tool = 0.
  static GuidewayHexapod paper_type2();

  const GuidewayGeometry& geometry() const noexcept { return geometry_; }
  /// Platform joints in the tool (pose) frame.
  const Anchors& platform_anchors() const noexcept { return platform_anchors_; }
  double strut_length() const noexcept { return geometry_.strut_length; }
  /// Guideway lengths |B_k,i - B_p,i|.
  const LegVector& guide_lengths() const noexcept { return guide_lengths_; }
  double characteristic_length() const noexcept { return characteristic_length_; }
  /// Sensor offsets in length units (GuidewayGeometry::length_offsets).
  const LegVector& length_offsets() const noexcept { return geometry_.length_offsets; }
  /// Set-up path: the same hexapod with other sensor offsets. Throws InvalidGeometry.
  GuidewayHexapod with_length_offsets(const LegVector& offsets) const;

  /// Base joint positions B_i for slider readings s (the sensor offsets taken off). Real-time safe.
  Anchors slider_points(const LegVector& s) const noexcept;

  /// Slider readings s_i from |t + R p_i - B_i(s_i)| = l (eq. 5) on the configured branch (plus
  /// the sensor offsets, length_offsets[i] / guide_length_i).
  /// Returns Ok; Unreachable when a sphere misses its guideway line or the branch root lies outside
  /// [0, 1] (s then holds the unclamped root, or NaN when there is none); InvalidInput for a
  /// non-finite pose. Real-time safe: no allocation, no exceptions.
  Status inverse_kinematics(const Pose& T_base_tool, LegVector& s) const noexcept;

  /// J_u_x = du/dx for the slider travel u_i = s_i * guide_length_i (length units), J = L^-1 K (eq. 8):
  /// row i = [w_i^T, ((R p_i) x w_i)^T] / (w_i . l_i). Divide row i by guide_length_i for ds/dx.
  /// Returns Ok (also for sliders beyond the guideway ends: limits are check_constraints()' job);
  /// SingularJacobian when |w_i . l_i| < 1e-9, i.e. a strut perpendicular to its guideway;
  /// Unreachable when a strut sphere misses its guideway line; InvalidInput for a non-finite pose.
  /// Real-time safe: no allocation, no exceptions.
  Status jacobian(const Pose& T_base_tool, Matrix6d& J_u_x) const noexcept;

  /// First violated constraint: slider range, joint cones, strut collision.
  Constraint check_constraints(const Pose& T_base_tool) const noexcept;

  /// Set-up path: the equivalent 6-6 Stewart platform for these slider readings (base anchors
  /// B_i(s_i), every strut of length l with a stroke of +-1e-9 l around it). Throws InvalidGeometry.
  StewartPlatform equivalent_stewart(const LegVector& s) const;

  /// Set-up path: identity rotation, centred, height where the mean slider parameter is 0.5.
  Pose home_pose() const;

 private:
  GuidewayGeometry geometry_;
  Anchors platform_anchors_;
  Anchors directions_;  ///< unit guideway directions l_i
  LegVector guide_lengths_;
  double characteristic_length_ = 1.0;
};

}  // namespace hexapod
