#pragma once
// Internal: the calibration parameter vector of each hexapod type, the readings a model predicts and
// their analytic derivatives with respect to every parameter. Set-up path (allocates, may throw).

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod::detail {

/// d(readings)/d(parameters): one row per leg, one column per parameter of the full vector.
using ReadingJacobian = Eigen::Matrix<double, kNumLegs, Eigen::Dynamic>;

/// 42 parameters, leg i at 7 i: base_anchors[i].x/y/z, platform_anchors[i].x/y/z (plate frame),
/// length_offsets[i]. The tool offset is not a parameter: it defines the measured tool frame.
struct StewartParametrisation {
  using Model = StewartPlatform;
  static constexpr int kPerLeg = 7;
  static constexpr int kCount = 42;
  static std::vector<std::string> names();
  /// What calibrate() frees when the caller names nothing.
  static std::vector<std::string> default_free() { return {"all"}; }
  static Eigen::VectorXd values(const StewartPlatform& model);
  /// The nominal model with the parameters replaced (joint limits, stroke and tool offset kept).
  static StewartPlatform build(const StewartPlatform& nominal, const Eigen::VectorXd& values);
  /// Readings at a pose and their derivatives (J is resized to 6 x kCount). False when the pose
  /// gives no readings (non-finite, a zero-length strut).
  static bool readings(const StewartPlatform& model, const Pose& T, LegVector& q, ReadingJacobian& J);
  /// d(readings)/dx, x the base-frame twist of the tool frame.
  static bool pose_jacobian(const StewartPlatform& model, const Pose& T, Matrix6d& J_q_x);
  /// A length scale of the geometry: scales the parameters inside the solver.
  static double scale(const StewartPlatform& model);
};

/// 61 parameters, leg i at 10 i: guide_start[i].x/y/z, guide_end[i].x/y/z, platform_anchors[i].x/y/z
/// (plate frame), length_offsets[i]; then strut_length (index 60).
struct GuidewayParametrisation {
  using Model = GuidewayHexapod;
  static constexpr int kPerLeg = 10;
  static constexpr int kCount = 61;
  static std::vector<std::string> names();
  /// A sensor offset and a shift of its guideway along itself change the readings identically,
  /// so the default frees the guideways and leaves the offsets at their nominal values.
  static std::vector<std::string> default_free() {
    return {"guide_start", "guide_end", "platform_anchors", "strut_length"};
  }
  static Eigen::VectorXd values(const GuidewayHexapod& model);
  static GuidewayHexapod build(const GuidewayHexapod& nominal, const Eigen::VectorXd& values);
  static bool readings(const GuidewayHexapod& model, const Pose& T, LegVector& s, ReadingJacobian& J);
  static bool pose_jacobian(const GuidewayHexapod& model, const Pose& T, Matrix6d& J_s_x);
  static double scale(const GuidewayHexapod& model);
};

template <class Model> struct ParametrisationOf;
template <> struct ParametrisationOf<StewartPlatform> { using Type = StewartParametrisation; };
template <> struct ParametrisationOf<GuidewayHexapod> { using Type = GuidewayParametrisation; };

/// Which parameters are free: each token is a full name ("base_anchors[0].x"), a leg's point
/// ("base_anchors[0]"), a group ("length_offsets") or "all"; a leading '-' removes. Throws
/// InvalidOptions for a token that matches nothing.
std::vector<int> select_parameters(const std::vector<std::string>& names, const std::vector<std::string>& tokens);

/// select_parameters on the type's names: no tokens, or only removals ("-length_offsets"), start
/// from the type's default set.
template <class P>
std::vector<int> free_parameters_of(const std::vector<std::string>& tokens) {
  const bool only_removals = std::all_of(tokens.begin(), tokens.end(), [](const std::string& t) { return !t.empty() && t[0] == '-'; });
  if (!only_removals) return select_parameters(P::names(), tokens);
  std::vector<std::string> all = P::default_free();
  all.insert(all.end(), tokens.begin(), tokens.end());
  return select_parameters(P::names(), all);
}

}  // namespace hexapod::detail
