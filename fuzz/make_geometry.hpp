#pragma once
// A Stewart platform from fuzz bytes: the paper's parametrisation, a general 6-6 geometry, or one
// with near-coincident anchors, at a size from 1e-3 to 1e3 (or a hostile one); and a guideway
// hexapod (the paper's parametrisation or a general geometry, also with an out-of-range branch).
#include <optional>

#include "fuzz_input.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"

namespace hexapod::fuzz {

/// The platform, or nullopt when the set-up path refused it with InvalidGeometry (the only
/// exception it may throw: any other escapes and libFuzzer reports it).
inline std::optional<StewartPlatform> make_platform(FuzzInput& in, double& scale) {
  const uint8_t mode = in.byte() % 3;
  scale = in.log_number(1e-3, 1e3);
  try {
    if (mode == 0) {  // the paper's parametrisation
      StewartParameters p;
      p.base_radius = scale * in.number(0.1, 3.0);
      p.platform_radius = scale * in.number(0.1, 3.0);
      p.alpha = in.number(0.0, 2.2);
      p.beta = in.number(0.0, 2.2);
      p.min_length = scale * in.number(0.0, 3.0);
      p.max_length = p.min_length + scale * in.number(0.0, 3.0);
      p.joint_half_angle = in.number(0.0, 4.0);
      p.tool_length = scale * in.number(-1.0, 1.0);
      p.strut_diameter = scale * in.number(0.0, 0.2);
      return StewartPlatform::from_parameters(p);
    }
    StewartGeometry g;
    for (int i = 0; i < kNumLegs; ++i)
      for (int r = 0; r < 3; ++r) {
        g.base_anchors(r, i) = scale * in.number(-2.0, 2.0);
        g.platform_anchors(r, i) = scale * in.number(-2.0, 2.0);
      }
    if (mode == 2) {  // near-coincident anchors: pull some onto their neighbour
      const double eps = in.log_number(1e-16, 1e-2);
      for (int i = 1; i < kNumLegs; ++i)
        if (in.byte() & 1) g.base_anchors.col(i) = g.base_anchors.col(i - 1) + Vector3d::Constant(eps * scale);
    }
    g.min_length = scale * in.number(0.0, 3.0);
    g.max_length = g.min_length + scale * in.number(0.0, 5.0);
    g.tool_offset = scale * Vector3d(in.number(-1, 1), in.number(-1, 1), in.number(-1, 1));
    g.joint_limits.base_half_angle = in.number(0.0, 4.0);
    g.joint_limits.platform_half_angle = in.number(0.0, 4.0);
    g.joint_limits.strut_diameter = scale * in.number(0.0, 0.2);
    return StewartPlatform(g);
  } catch (const InvalidGeometry&) {
    return std::nullopt;  // the only exception the set-up path may throw
  }
}

/// The guideway hexapod, or nullopt when the set-up path refused it with InvalidGeometry.
inline std::optional<GuidewayHexapod> make_guideway(FuzzInput& in, double& scale) {
  const uint8_t mode = in.byte() % 2;
  scale = in.log_number(1e-3, 1e3);
  try {
    if (mode == 0) {
      GuidewayParameters p;
      p.strut_length = scale * in.number(0.1, 3.0);
      p.outer_radius = scale * in.number(0.1, 3.0);
      p.inner_radius = scale * in.number(0.01, 3.0);
      p.height = scale * in.number(-1.0, 1.0);
      p.rail_distance = scale * in.number(0.0, 0.5);
      p.platform_radius = scale * in.number(0.1, 2.0);
      p.beta = in.number(0.0, 2.2);
      p.tool_length = scale * in.number(-1.0, 1.0);
      p.joint_half_angle = in.number(0.0, 4.0);
      p.strut_diameter = scale * in.number(0.0, 0.1);
      return GuidewayHexapod::from_parameters(p);
    }
    GuidewayGeometry g;
    for (int i = 0; i < kNumLegs; ++i)
      for (int r = 0; r < 3; ++r) {
        g.guide_start(r, i) = scale * in.number(-2.0, 2.0);
        g.guide_end(r, i) = scale * in.number(-2.0, 2.0);
        g.platform_anchors(r, i) = scale * in.number(-1.0, 1.0);
      }
    g.strut_length = scale * in.number(0.0, 3.0);
    g.tool_offset = scale * Vector3d(in.number(-1, 1), in.number(-1, 1), in.number(-1, 1));
    g.branch = static_cast<SliderBranch>(in.byte() % 3);  // 2 is out of range: must be rejected
    g.joint_limits.base_half_angle = in.number(0.0, 4.0);
    g.joint_limits.platform_half_angle = in.number(0.0, 4.0);
    return GuidewayHexapod(g);
  } catch (const InvalidGeometry&) {
    return std::nullopt;
  }
}

/// The pose a target starts from: the platform's home pose; for a guideway hexapod one near the
/// middle of the guideways (its home_pose() scans 4000 heights: too slow per input).
inline Pose start_pose(const StewartPlatform& hexa) { return hexa.home_pose(); }
inline Pose start_pose(const GuidewayHexapod& hexa) {
  Pose home;
  const Anchors mid = 0.5 * (hexa.geometry().guide_start + hexa.geometry().guide_end);
  home.translation = mid.rowwise().mean() + Vector3d(0.0, 0.0, 0.7 * hexa.strut_length());
  return home;
}

/// One input byte picks the type; run(hexapod, scale) with the geometry the input builds, nothing
/// when it builds none.
template <class Run>
void with_fuzzed_hexapod(FuzzInput& in, Run&& run) {
  double scale = 1.0;
  if (in.byte() & 1) {
    if (const std::optional<StewartPlatform> hexa = make_platform(in, scale)) run(*hexa, scale);
  } else if (const std::optional<GuidewayHexapod> hexa = make_guideway(in, scale)) {
    run(*hexa, scale);
  }
}

}  // namespace hexapod::fuzz
