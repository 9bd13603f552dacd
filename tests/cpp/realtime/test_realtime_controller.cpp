// Frames, leg velocity/force maps, validate_move and axis_limits: zero allocations over many calls.
#include <doctest/doctest.h>

#include <hexapod/hexapod.hpp>

#include "alloc_counter.hpp"

using namespace hexapod;

namespace {
const Pose& pose_ref() noexcept;
const MoveOptions& options_ref() noexcept;
}  // namespace
static_assert(noexcept(validate_move(std::declval<const StewartPlatform&>(), pose_ref(), pose_ref(), options_ref())));
static_assert(noexcept(axis_limits(std::declval<const GuidewayHexapod&>(), pose_ref(), options_ref())));
static_assert(noexcept(std::declval<const Frames&>().platform_from_user_tool(pose_ref())));

TEST_CASE("controller entry points do not allocate") {
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const GuidewayHexapod guideway = GuidewayHexapod::paper_type2();
  const Pose home1 = stewart.home_pose(), home2 = guideway.home_pose();
  Frames frames;
  frames.T_base_user.translation = Vector3d(1.0, 2.0, 0.0);
  frames.T_platform_tool.translation = Vector3d(0.0, 0.0, 3.0);
  frames.p_tool_pivot = Vector3d(1.0, 0.0, 0.0);
  MoveOptions options;
  options.pivot = frames.pivot_in_platform();
  options.min_sigma = 1e-3;
  options.workspace_max = Vector3d::Constant(1e3);
  double checksum = 0.0;
  int decided = 0;
  constexpr int kCalls = 300;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCalls; ++k) {
    Vector6d twist;
    twist << 1e-2 * (k % 17), -1e-2 * (k % 13), 1e-2 * (k % 7), 1e-3 * (k % 5), 1e-3 * (k % 3), -1e-3 * (k % 11);
    const Pose T1 = retract(home1, twist), T2 = retract(home2, 0.3 * twist);
    const Pose user_tool = frames.user_tool_from_platform(T1);
    checksum += frames.platform_from_user_tool(user_tool).translation.sum() + frames.base_tool_from_platform(T1).translation.sum();
    checksum += frames.displace(T1, retract(Pose{}, twist), Frame::Tool).translation.sum();
    checksum += frames.platform_twist(T1, twist, Frame::User).sum() + frames.platform_wrench(T1, twist, Frame::Tool).sum();
    LegVector legs;
    Vector6d back;
    leg_rates_from_twist(stewart, T1, twist, legs);
    twist_from_leg_rates(stewart, T1, legs, back);
    leg_forces_from_wrench(guideway, T2, twist, legs);
    wrench_from_leg_forces(guideway, T2, legs, back);
    checksum += back.sum();
    const MoveValidation m1 = validate_move(stewart, home1, retract(home1, 10.0 * twist), options);
    const MoveValidation m2 = validate_move(guideway, home2, retract(home2, 3.0 * twist), options);
    decided += (m1.status == Status::Ok) + (m2.status == Status::Ok);
    if (k % 30 == 0) {
      const AxisLimits a1 = axis_limits(stewart, T1, options), a2 = axis_limits(guideway, T2, options);
      checksum += a1.limits.sum() + a2.limits.sum();
    }
    checksum += constraint_margins(stewart, T1, options).stroke + to_string(m1.reason)[0];
  }
  CHECK(counter.count() == 0);
  CHECK(decided == 2 * kCalls);
  CHECK(std::isfinite(checksum));
}
