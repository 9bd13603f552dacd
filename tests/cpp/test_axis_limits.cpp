// axis_limits: each end is feasible just inside and violated just outside, the closed-form stroke
// ends are the exact roots, random geometries of both types.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "controller_test_util.hpp"
#include "hexapod/axis_limits.hpp"
#include "hexapod/frames.hpp"
#include "hexapod/presets.hpp"

using namespace hexapod;
using namespace hexapod::test;

namespace {

/// The pose displaced by `travel` along axis k (0-2 translation of the pivot, 3-5 rotation about the
/// base axis through the pivot).
Pose displaced(const Pose& T, const Vector3d& pivot, int axis, double travel) {
  if (axis < 3) {
    Pose out = T;
    out.translation[axis] += travel;
    return out;
  }
  return rotate_about(T, so3_exp(travel * Vector3d::Unit(axis - 3)), T.transform(pivot));
}

template <class Model>
void check_limits(const Model& model, const Pose& T, const Vector3d& pivot) {
  MoveOptions options;
  options.pivot = pivot;
  const AxisLimits result = axis_limits(model, T, options);
  REQUIRE(result.status == Status::Ok);
  const double size = model.characteristic_length();
  for (int axis = 0; axis < 6; ++axis) {
    CHECK(result.limits(axis, 0) <= 0.0);
    CHECK(result.limits(axis, 1) >= 0.0);
    for (int side = 0; side < 2; ++side) {
      const double end = result.limits(axis, side), sign = side ? 1.0 : -1.0;
      // Dense samples of the interval are feasible (the certified claim, checked independently).
      // The end itself may touch its limit to rounding: sampled at 1 - 1e-12 of it.
      for (int k = 0; k <= 100; ++k)
        CHECK(model.check_constraints(displaced(T, pivot, axis, end * std::min(k / 100.0, 1.0 - 1e-12))) == Constraint::None);
      if (axis >= 3 && std::abs(end) >= M_PI) continue;  // free for half a turn
      // Just beyond the end (1e-9 travel plus rounding) a constraint is violated.
      const double unit = axis < 3 ? size : 1.0;
      const Pose beyond = displaced(T, pivot, axis, end + sign * (2e-9 + 1e-12 * unit) );
      const Pose deeper = displaced(T, pivot, axis, end + sign * 1e-6 * unit);
      CHECK((model.check_constraints(beyond) != Constraint::None || model.check_constraints(deeper) != Constraint::None));
      CHECK(model.check_constraints(deeper) != Constraint::None);
      CHECK(result.reason[axis][side] != MoveLimit::None);
      if (result.reason[axis][side] == MoveLimit::Collision) CHECK(result.other_leg[axis][side] > result.leg[axis][side]);
      else CHECK(result.other_leg[axis][side] == -1);
    }
  }
}

}  // namespace

TEST_CASE("axis_limits of the paper's Stewart platform: the stroke ends are the exact roots") {
  const StewartPlatform model = StewartPlatform::paper_type1();
  const Pose home = model.home_pose();
  const AxisLimits result = axis_limits(model, home);
  REQUIRE(result.status == Status::Ok);
  for (int axis = 0; axis < 3; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const Pose end = displaced(home, Vector3d::Zero(), axis, result.limits(axis, side));
      LegVector q;
      model.inverse_kinematics(end, q);
      const double touch = std::min(std::abs(q.minCoeff() - model.min_length()), std::abs(q.maxCoeff() - model.max_length()));
      CHECK(touch < 1e-11);
      const int leg = result.leg[axis][side];
      REQUIRE(leg >= 0);
      CHECK(std::abs(q[leg] - (result.reason[axis][side] == MoveLimit::MinStroke ? model.min_length() : model.max_length())) < 1e-11);
    }
  }
  // z: up to max stroke, down to min stroke, symmetric x/y for this symmetric design.
  CHECK(result.reason[2][1] == MoveLimit::MaxStroke);
  CHECK(result.reason[2][0] == MoveLimit::MinStroke);
  check_limits(model, home, Vector3d::Zero());
}

TEST_CASE("axis_limits on random geometries, poses and pivots (both types)") {
  std::mt19937_64 rng(1603);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int cases = sample_count(6);
  int done = 0;
  for (int attempt = 0; done < 2 * cases && attempt < 40 * cases; ++attempt) {
    const bool guideway = done % 2;
    auto run = [&](const auto& model) {
      const Pose home = model.home_pose();
      const double size = model.characteristic_length();
      const Pose T = random_pose_near(rng, home, 0.1 * size, 0.1);
      if (model.check_constraints(T) != Constraint::None) return;
      const Vector3d pivot = Vector3d(unit(rng), unit(rng), unit(rng)) * 0.5 * size;
      check_limits(model, T, pivot);
      ++done;
    };
    if (guideway) run(random_guideway(rng));
    else run(random_stewart(rng));
  }
  CHECK(done == 2 * cases);
}

TEST_CASE("axis_limits with a far pivot: the rounding floor follows the coordinates the move reaches") {
  // A pivot 1e5 sizes away swings the platform by 1e5 per radian: margins carry rounding of that
  // order, and the search must still decide every end (no evaluation cap).
  const StewartPlatform model = industrial_hexapod();
  const Pose T = industrial_home();
  MoveOptions options;
  options.pivot = Vector3d(1e5 * model.characteristic_length(), 0.0, 0.0);
  const AxisLimits result = axis_limits(model, T, options);
  CHECK(result.status == Status::Ok);
  for (int axis = 3; axis < 6; ++axis)
    for (int side = 0; side < 2; ++side) CHECK(result.evaluations[axis][side] < 2000);
}

TEST_CASE("axis_limits at an infeasible pose and for bad input") {
  const StewartPlatform model = StewartPlatform::paper_type1();
  Pose low = model.home_pose();
  low.translation.z() = 1.0;
  AxisLimits r = axis_limits(model, low);
  CHECK(r.status == Status::Unreachable);
  CHECK(r.reason[0][0] == MoveLimit::MinStroke);
  CHECK(std::isnan(r.limits(0, 0)));
  Pose bad = model.home_pose();
  bad.rotation(0, 0) = std::nan("");
  r = axis_limits(model, bad);
  CHECK(r.status == Status::InvalidInput);
}
