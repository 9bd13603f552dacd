#pragma once
// What the forward-kinematics solvers precompute from a geometry. Internal (hexapod::detail):
// held by value in ForwardKinematics so that solve() needs no set-up; fixed-size, no heap.

#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"
#include "hexapod/types.hpp"

namespace hexapod::detail {

/// The canonical frames and constants of formulation F2 (PAPER.md 3.2).
struct CanonicalModel {
  bool supported = false;  ///< false: a platform is not planar or no leg order is regular
  /// order[k] = original leg playing canonical leg k (k = 0 is the paper's leg 1).
  int order[kNumLegs] = {0, 1, 2, 3, 4, 5};
  Pose T_base_canonical{};      ///< base canonical frame: origin b_1, x towards b_2, z = base normal
  Pose T_tool_canonical{};      ///< platform canonical frame: origin p_1, x towards p_2
  Eigen::Matrix<double, 2, kNumLegs> b;  ///< (x, y) of the base joints in canonical order and frame
  Eigen::Matrix<double, 2, kNumLegs> p;  ///< (x, y) of the platform joints, likewise
  double A1 = 0, A2 = 0, B1 = 0, B2 = 0, B3 = 0, B4 = 0, B5 = 0, B6 = 0;
  /// Legs 4-6: M (t_x, t_y, n_y) + N (n_x, o_x, o_y) = rhs(K); M_inverse = M^-1.
  Matrix3d M = Matrix3d::Zero(), N = Matrix3d::Zero(), M_inverse = Matrix3d::Zero();
};

struct FkModel {
  Anchors base = Anchors::Zero();      ///< b_i, base frame
  Anchors platform = Anchors::Zero();  ///< p_i, tool (pose) frame
  double min_length = 0.0, max_length = 0.0;
  double characteristic_length = 1.0;
  /// Sensor offsets (StewartPlatform::length_offsets): the solvers work on geometric lengths,
  /// reading - offset; the stroke [min_length, max_length] bounds the readings.
  LegVector length_offsets = LegVector::Zero();
  /// Pairwise joint distances |b_i - b_j| and |p_i - p_j|, for the no-real-solution test.
  Matrix6d base_distance = Matrix6d::Zero(), platform_distance = Matrix6d::Zero();
  /// b_i and p_i as rows (base and platform transposed: column k = coordinate k of the six legs), for
  /// the length residuals and Jacobian of all six legs at once (fk/formulations.hpp). Set with the
  /// anchors by set_anchors (fk/build_model.hpp).
  Eigen::Matrix<double, kNumLegs, 3> base_rows = Eigen::Matrix<double, kNumLegs, 3>::Zero();
  Eigen::Matrix<double, kNumLegs, 3> platform_rows = Eigen::Matrix<double, kNumLegs, 3>::Zero();
  /// Over all pairs: max(|p_i - p_j| - |b_i - b_j|), min(|p_i - p_j| + |b_i - b_j|) and
  /// max(|b_i - b_j| - |p_i - p_j|): lengths with 2 min q >= the first and the third and
  /// max q - min q <= the second pass the pairwise no-real-solution test at once.
  double pair_excess = 0.0, pair_sum = 0.0, pair_deficit = 0.0;
  CanonicalModel canonical{};
};

}  // namespace hexapod::detail
