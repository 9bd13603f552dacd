#pragma once
// The standard Stewart platform: six extensible struts between spherical joints (paper Fig. 1).

#include "hexapod/constraints.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

/// General 6-6 geometry. Leg i joins base_anchors.col(i) to platform_anchors.col(i).
struct StewartGeometry {
  Anchors base_anchors = Anchors::Zero();      ///< b_i in the base frame
  Anchors platform_anchors = Anchors::Zero();  ///< joint centres in the platform-plate frame
  double min_length = 0.0;                     ///< strut stroke [min_length, max_length]
  double max_length = 0.0;
  /// Tool tip in the plate frame. Poses describe the tool frame: origin at the tool tip, axes
  /// parallel to the plate frame (the paper puts the mobile frame origin at the tool tip).
  Vector3d tool_offset = Vector3d::Zero();
  JointLimits joint_limits{};
  /// Per-leg sensor offsets (calibration, docs/calibration.md): the reading of leg i is its
  /// geometric joint-to-joint length plus length_offsets[i]. IK returns readings, FK and the tracker
  /// take readings, and [min_length, max_length] bounds the readings (the end stops sit at fixed
  /// sensor values, so calibrating an offset does not move them).
  LegVector length_offsets = LegVector::Zero();
};

/// The paper's parametrisation (TABLE I, type 1). Angles in radians.
/// Joints come in three pairs 120 deg apart; base pair k is centred at 120k deg, platform pair k at
/// 120k + 60 deg. `alpha` (`beta`) is the angle between the two joints of a base (platform) pair.
/// Leg 2k joins base joint at 120k - alpha/2 to platform joint at 120k - 60 + beta/2; leg 2k+1 joins
/// 120k + alpha/2 to 120k + 60 - beta/2. alpha = beta = 0 gives the 3-3 (octahedral) platform.
struct StewartParameters {
  double base_radius = 50.0;      ///< r1
  double platform_radius = 25.0;  ///< r2
  double alpha = 0.0;
  double beta = 0.0;
  double min_length = 45.0;
  double max_length = 85.0;
  double joint_half_angle = kNoJointLimit;  ///< gamma, for every joint; pi = no limit
  double tool_length = 0.0;                 ///< tool tip at (0, 0, tool_length) in the plate frame
  double strut_diameter = 0.0;
};

class StewartPlatform {
 public:
  /// Validates the geometry; throws InvalidGeometry with the field name and value.
  explicit StewartPlatform(const StewartGeometry& geometry);
  static StewartPlatform from_parameters(const StewartParameters& parameters);
  /// TABLE I, type 1: r1 = 50, r2 = 25, alpha = beta = 0, l in [45, 85], L_tool = 0.
  static StewartPlatform paper_type1();

  const StewartGeometry& geometry() const noexcept { return geometry_; }
  const Anchors& base_anchors() const noexcept { return geometry_.base_anchors; }
  /// Platform joints in the tool (pose) frame: plate anchors minus the tool offset.
  const Anchors& platform_anchors() const noexcept { return platform_anchors_; }
  double min_length() const noexcept { return geometry_.min_length; }
  double max_length() const noexcept { return geometry_.max_length; }
  /// Mean distance of the platform joints from their centroid: the default length that
  /// normalises the rotational columns of the Jacobian (see metrics.hpp).
  double characteristic_length() const noexcept { return characteristic_length_; }
  /// Sensor offsets: reading = geometric length + offset (StewartGeometry::length_offsets).
  const LegVector& length_offsets() const noexcept { return geometry_.length_offsets; }
  /// Set-up path: the same platform with other sensor offsets. Throws InvalidGeometry.
  StewartPlatform with_length_offsets(const LegVector& offsets) const;

  /// Strut lengths as the sensors read them, q_i = |t + R p_i - b_i| (eq. 15) + length_offsets[i].
  /// Lengths are always written for a finite pose.
  /// Returns Ok, Unreachable (some reading outside the stroke) or InvalidInput (non-finite pose).
  /// Real-time safe: no allocation, no exceptions.
  Status inverse_kinematics(const Pose& T_base_tool, LegVector& lengths) const noexcept;
  /// As above, and the strut unit vectors w_i (base -> platform) as columns.
  Status inverse_kinematics(const Pose& T_base_tool, LegVector& lengths, Anchors& directions) const noexcept;

  /// J_q_x = dq/dx, row i = [w_i^T, ((R p_i) x w_i)^T] (eq. 4), x = base-frame twist (v, w) of the
  /// tool frame. Returns Ok (whatever the stroke: limits are check_constraints()' job); InvalidInput
  /// for a non-finite pose or one so far away that a strut overflows; SingularJacobian when a strut
  /// is shorter than 1e-9 times the geometry's size (largest anchor coordinate): its direction is
  /// then rounding noise.
  /// Real-time safe: no allocation, no exceptions.
  Status jacobian(const Pose& T_base_tool, Matrix6d& J_q_x) const noexcept;

  /// First violated constraint: stroke, joint cones, strut collision (None when feasible).
  /// Real-time safe: no allocation, no exceptions.
  Constraint check_constraints(const Pose& T_base_tool) const noexcept;

  /// Set-up path: the pose with identity rotation, centred over the base centroid, whose mean strut
  /// length is mid-stroke.
  Pose home_pose() const;

 private:
  StewartGeometry geometry_;
  Anchors platform_anchors_;
  double characteristic_length_ = 1.0;
  double degenerate_length_ = 0.0;  ///< struts shorter than this make the Jacobian singular
};

}  // namespace hexapod
