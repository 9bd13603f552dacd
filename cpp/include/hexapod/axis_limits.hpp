#pragma once
// How far can the platform go along each axis from the current pose?
//
// For each of x, y, z (translation of the pivot along the base axes) and the rotations about the
// base x, y, z axes through the pivot, the interval of travel (displacement from the current pose,
// 0 inside) over which every constraint of validate_move() holds with the other five coordinates
// held. Translations of the Stewart type: each strut length is the square root of a quadratic in
// the travel, so the stroke bound is solved in closed form; the other constraints (and the
// guideway's slider range) by the certified search of validate_move() on the ray from the pose.
// Rotations are searched over at most half a turn each way (+-pi): an interval reaching pi means
// "free up to half a turn". Each end is certified inner: [min, max] is proved feasible and the
// constraint is violated within options.tolerance (travel units: length or radians) beyond it.

#include <array>

#include "hexapod/guideway.hpp"
#include "hexapod/move_validation.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod {

struct AxisLimits {
  /// Rows x, y, z, rx, ry, rz; columns [min, max] displacement (length units; radians for rotations).
  /// NaN when the status is not Ok or MaxIterations.
  Eigen::Matrix<double, 6, 2> limits = Eigen::Matrix<double, 6, 2>::Zero();
  /// Ok; MaxIterations when some end hit the evaluation cap (that end is then the proved part only);
  /// Unreachable when the pose itself violates a constraint (reason[0][0] says which); InvalidInput.
  Status status = Status::InvalidInput;
  std::array<std::array<MoveLimit, 2>, 6> reason{};  ///< what stops each end (None: the search range)
  std::array<std::array<int, 2>, 6> leg{};           ///< the leg of each end's constraint (-1: none)
  std::array<std::array<int, 2>, 6> other_leg{};     ///< the second strut of a Collision end (else -1)
  std::array<std::array<int, 2>, 6> evaluations{};   ///< poses evaluated by each end's search
};

/// options.pivot is the centre of the rotations (platform frame); options.tolerance is in travel
/// units here. Real-time safe: no allocation, no exceptions; bounded work (12 searches, each capped
/// at options.max_evaluations).
AxisLimits axis_limits(const StewartPlatform& model, const Pose& T, const MoveOptions& options = {}) noexcept;
AxisLimits axis_limits(const GuidewayHexapod& model, const Pose& T, const MoveOptions& options = {}) noexcept;

}  // namespace hexapod
