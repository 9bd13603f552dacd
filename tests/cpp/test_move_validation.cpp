// validate_move against a brute-force reference (dense sampling of check_constraints with root
// refinement) on random geometries and moves of both types; narrow violation windows; clearances.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <string>
#include <random>

#include "controller_test_util.hpp"
#include "hexapod/axis_limits.hpp"
#include "hexapod/frames.hpp"
#include "hexapod/metrics.hpp"
#include "constraint_checks.hpp"
#include "hexapod/move_validation.hpp"

using namespace hexapod;
using namespace hexapod::test;

namespace {

constexpr int kReferenceSamples = 2000;

/// One random move: the certified answer must agree with the reference, and where it finds a
/// violation that sampling missed, the pose there must really violate a constraint.
template <class Model>
void compare_with_reference(const Model& model, const Pose& T_from, const Pose& T_to, const Vector3d& pivot,
                            int& found_violations, std::array<int, 16>& reasons) {
  MoveOptions options;
  options.pivot = pivot;
  const MoveValidation result = validate_move(model, T_from, T_to, options);
  reasons[0] = std::max(reasons[0], result.evaluations);  // slot 0 (None) holds the most evaluations
  REQUIRE(result.status == Status::Ok);
  const StraightMove move = StraightMove::between(T_from, T_to, pivot);
  const double reference = sampled_first_violation(model, move, kReferenceSamples);
  if (result.feasible) {
    CHECK(std::isnan(reference));
    CHECK(result.leg == -1);
    CHECK(std::isnan(result.first_violation));
    return;
  }
  ++found_violations;
  ++reasons[static_cast<int>(result.reason)];
  const double s = result.first_violation;
  CHECK(result.margin < 0.0);
  CHECK(result.clean_until <= s);
  CHECK(s - result.clean_until <= 1e-9);
  // The reported pose violates the reported constraint (up to rounding of the two checks).
  const Constraint there = model.check_constraints(move.at(s));
  if (there == Constraint::None) {
    CHECK(std::abs(result.margin) < 1e-9);
  } else if (std::abs(s - reference) < 1e-8) {
    CHECK(there == constraint_of(result.reason));
  }
  if (!std::isnan(reference)) {
    // Never later than the reference; earlier only where sampling missed a window (checked above).
    CHECK(s <= reference + 1e-9);
    if (s < reference - 1e-8) MESSAGE("certified search found a window before the sampled one at s = " << s);
  }
  // Everything before the violation is feasible on a dense grid.
  for (int k = 0; k < 200; ++k) {
    const double t = result.clean_until * k / 200.0;
    CHECK(model.check_constraints(move.at(t)) == Constraint::None);
  }
}

template <class Model, class Make>
void random_moves(Make make, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int moves = sample_count(24);
  int violations = 0, done = 0;
  std::array<int, 16> reasons{};
  for (int attempt = 0; done < moves && attempt < 20 * moves; ++attempt) {
    const Model model = make(rng);
    const Pose home = model.home_pose();
    if (model.check_constraints(home) != Constraint::None) continue;
    const double size = model.characteristic_length();
    const Pose T_from = random_pose_near(rng, home, 0.1 * size, 0.1);
    if (model.check_constraints(T_from) != Constraint::None) continue;
    const double reach = 0.15 + 0.35 * (0.5 + 0.5 * unit(rng));
    const Pose T_to = random_pose_near(rng, home, reach * size, reach);
    const Vector3d pivot = done % 2 ? Vector3d(Vector3d(unit(rng), unit(rng), unit(rng)) * 0.5 * size) : Vector3d(Vector3d::Zero());
    compare_with_reference(model, T_from, T_to, pivot, violations, reasons);
    ++done;
  }
  CHECK(done == moves);
  std::string tally;
  for (int r = 1; r < 16; ++r)
    if (reasons[r]) tally += std::string(" ") + to_string(static_cast<MoveLimit>(r)) + "=" + std::to_string(reasons[r]);
  MESSAGE(done << " moves, " << violations << " infeasible:" << tally << "; at most " << reasons[0] << " evaluations");
  CHECK(violations > 0);           // the random moves exercise violations ...
  CHECK(violations < done);        // ... and feasible moves
}

/// Stewart with one leg k clearly the shortest, a line through the pose perpendicular to strut k:
/// along it q_k(d)^2 = q_k^2 + d^2 is smallest at d = 0, and the other legs stay longer.
struct ShortLegLine {
  StewartParameters params;
  Pose centre;
  Vector3d direction;
  double q0 = 0.0, half_travel = 0.0;
  int leg = 0;
};

ShortLegLine short_leg_line() {
  ShortLegLine line;
  line.params.min_length = 30.0;
  line.params.max_length = 120.0;
  line.params.alpha = 0.5;  // distinct base joints: leg 0 alone is the shortest
  line.params.beta = 0.3;
  const StewartPlatform probe = StewartPlatform::from_parameters(line.params);
  Pose T = probe.home_pose();
  // Shift towards base anchor 0: strut 0 becomes the shortest.
  T.translation.head<2>() += 0.3 * probe.base_anchors().col(0).head<2>();
  LegVector q;
  Anchors w;
  probe.inverse_kinematics(T, q, w);
  int k = 0;
  q.minCoeff(&k);
  LegVector others = q;
  others[k] = 1e300;
  const double gap = others.minCoeff() - q[k];
  REQUIRE(gap > 0.5);
  line.centre = T;
  line.leg = k;
  line.direction = w.col(k).cross(Vector3d::UnitZ()).normalized();
  line.q0 = q[k];
  line.half_travel = 0.25 * gap;
  return line;
}

}  // namespace

TEST_CASE("validate_move agrees with dense sampling on random Stewart platforms and moves") {
  random_moves<StewartPlatform>([](std::mt19937_64& rng) { return random_stewart(rng); }, 1601);
}

TEST_CASE("validate_move agrees with dense sampling on random guideway hexapods and moves") {
  random_moves<GuidewayHexapod>([](std::mt19937_64& rng) { return random_guideway(rng); }, 1602);
}

/// Home turned by 1.5 rad about z: the two struts of each base pair cross (seen from above), so their
/// distance is smallest between the joints and changes along moves.
template <class Model>
Pose start_pose(const Model& model) {
  Pose T = model.home_pose();
  T.rotation = so3_exp(Vector3d(0.0, 0.0, 1.5));
  return T;
}

TEST_CASE("collisions and joint cones near their limits against dense sampling (both types)") {
  // Struts as thick as 0.97 of their smallest distance at home, cones 2 % wider than at home:
  // small random moves then cross these limits often.
  std::mt19937_64 rng(1604);
  const int moves = sample_count(24);
  auto run = [&](auto make) {
    int violations = 0;
    std::array<int, 16> reasons{};
    for (int k = 0; k < moves; ++k) {
      // Odd moves: cones only; even moves: thick struts only.
      const auto model = make(k % 2 ? 0.0 : kNoJointLimit, k % 2 ? 0.0 : 1.0);
      const Pose home = start_pose(model);
      const double size = model.characteristic_length();
      const Pose T_to = random_pose_near(rng, home, 0.15 * size, 0.15);
      compare_with_reference(model, home, T_to, Vector3d::Zero(), violations, reasons);
    }
    std::string tally;
    for (int r = 1; r < 16; ++r)
      if (reasons[r]) tally += std::string(" ") + to_string(static_cast<MoveLimit>(r)) + "=" + std::to_string(reasons[r]);
    MESSAGE(moves << " moves, " << violations << " infeasible:" << tally << "; at most " << reasons[0] << " evaluations");
    CHECK(reasons[static_cast<int>(MoveLimit::Collision)] > 0);
  };
  // cone = 0: set from the home pose (2 % wider); diameter = 1: set from the home pose (0.97).
  auto stewart = [](double cone, double diameter) {
    StewartParameters p;
    p.alpha = 0.3;
    p.beta = 0.8;
    p.min_length = 30.0;
    p.max_length = 120.0;
    StewartPlatform plain = StewartPlatform::from_parameters(p);
    const Pose home = start_pose(plain);
    const Anchors upper = (home.rotation * plain.platform_anchors()).colwise() + home.translation;
    double distance = 1e300, angle = 0.0;
    for (int i = 0; i < kNumLegs; ++i) {
      const Vector3d strut = upper.col(i) - plain.base_anchors().col(i);
      angle = std::max(angle, std::acos(strut.z() / strut.norm()));
      for (int j = i + 1; j < kNumLegs; ++j)
        distance = std::min(distance, detail::segment_distance(plain.base_anchors().col(i), upper.col(i), plain.base_anchors().col(j), upper.col(j)));
    }
    p.joint_half_angle = cone == 0.0 ? 1.02 * angle : cone;
    p.strut_diameter = diameter == 1.0 ? 0.97 * distance : diameter;
    return StewartPlatform::from_parameters(p);
  };
  run(stewart);
}

TEST_CASE("the sigma_min margin against dense sampling of sigma_min (both types)") {
  std::mt19937_64 rng(1605);
  const int moves = sample_count(16);
  auto run = [&](auto make) {
    int violations = 0, sigma_hits = 0;
    for (int k = 0; k < moves; ++k) {
      const auto model = make(rng);
      const Pose home = model.home_pose();
      if (model.check_constraints(home) != Constraint::None) continue;
      const double Lc = model.characteristic_length();
      auto sigma = [&](const Pose& T) {
        Matrix6d J;
        return model.jacobian(T, J) == Status::Ok ? kinematic_metrics(J, Lc).sigma_min : 0.0;
      };
      MoveOptions options;
      options.min_sigma = 0.97 * sigma(home);
      const Pose T_to = random_pose_near(rng, home, 0.4 * Lc, 0.4);
      const MoveValidation r = validate_move(model, home, T_to, options);
      REQUIRE(r.status == Status::Ok);
      const StraightMove move = StraightMove::between(home, T_to, Vector3d::Zero());
      auto bad = [&](double s) {
        const Pose T = move.at(s);
        return model.check_constraints(T) != Constraint::None || sigma(T) < options.min_sigma;
      };
      double reference = std::nan("");
      for (int i = 1; i <= kReferenceSamples && std::isnan(reference); ++i) {
        double lo = double(i - 1) / kReferenceSamples, hi = double(i) / kReferenceSamples;
        if (!bad(hi)) continue;
        while (hi - lo > 1e-13) ((bad(0.5 * (lo + hi))) ? hi : lo) = 0.5 * (lo + hi);
        reference = hi;
      }
      if (r.feasible) {
        CHECK(std::isnan(reference));
        continue;
      }
      ++violations;
      sigma_hits += r.reason == MoveLimit::SigmaMin;
      CHECK(r.margin < 0.0);
      if (!std::isnan(reference)) CHECK(r.first_violation <= reference + 1e-9);
      for (int i = 0; i < 200; ++i) CHECK_FALSE(bad(r.clean_until * i / 200.0));
      if (!bad(r.first_violation)) CHECK(std::abs(r.margin) < 1e-9);
    }
    MESSAGE(moves << " moves, " << violations << " infeasible, " << sigma_hits << " by sigma_min");
    CHECK(sigma_hits > 0);
  };
  run([](std::mt19937_64& g) { return random_stewart(g); });
  run([](std::mt19937_64& g) { return random_guideway(g); });
}

TEST_CASE("a violation window 1e-3 of the move wide is found, a clearance of 1e-6 passes") {
  const ShortLegLine line = short_leg_line();
  Pose from = line.centre, to = line.centre;
  from.translation -= line.half_travel * line.direction;
  to.translation += line.half_travel * line.direction;
  const double size = StewartPlatform::from_parameters(line.params).characteristic_length();
  // Window |d| < w, w = 1e-3 of the move's length 2 D / 2: q_0(w)^2 = q_0^2 + w^2 = min_length^2.
  const double w = 1e-3 * line.half_travel;
  for (const double width_factor : {1.0, 0.1}) {  // 1e-3 and 1e-4 of the move
    StewartParameters p = line.params;
    p.min_length = std::sqrt(line.q0 * line.q0 + width_factor * width_factor * w * w);
    const StewartPlatform model = StewartPlatform::from_parameters(p);
    // Sampling at 1/499 of the move steps over the window.
    const StraightMove move = StraightMove::between(from, to, Vector3d::Zero());
    CHECK(std::isnan(sampled_first_violation(model, move, 499)));
    const MoveValidation r = validate_move(model, from, to);
    MESSAGE("window " << width_factor * 1e-3 << ": " << r.evaluations << " evaluations, clean until " << r.clean_until);
    REQUIRE(r.status == Status::Ok);
    CHECK_FALSE(r.feasible);
    CHECK(r.reason == MoveLimit::MinStroke);
    CHECK(r.leg == line.leg);
    const double exact = 0.5 - 0.5 * width_factor * w / line.half_travel;  // where q_k = min_length first
    // q_k is known to rounding (~1e-14 q) and crosses min_length with slope dq/ds = 2 D w' / q there:
    // the crossing is defined to 1e-9 in s plus that rounding over the slope.
    const double slope = 2.0 * line.half_travel * width_factor * w / line.q0;
    const double located = 1.1e-9 + 64.0 * 2.2e-16 * line.q0 / slope;
    CHECK(r.first_violation >= exact - located);
    CHECK(r.first_violation <= exact + located);
    // The evaluation cap: the same move with 10 evaluations is undecided, never feasible.
    MoveOptions capped;
    capped.max_evaluations = 10;
    const MoveValidation u = validate_move(model, from, to, capped);
    CHECK(u.status == Status::MaxIterations);
    CHECK(u.reason == MoveLimit::Undecided);
    CHECK_FALSE(u.feasible);
    CHECK(u.clean_until < exact);
  }
  StewartParameters p = line.params;
  p.min_length = line.q0 - 1e-6 * size;  // clears the limit by 1e-6 of the platform size
  const StewartPlatform model = StewartPlatform::from_parameters(p);
  const MoveValidation r = validate_move(model, from, to);
  CHECK(r.status == Status::Ok);
  CHECK(r.feasible);
  CHECK(r.evaluations < 20000);
  MESSAGE("clearance 1e-6: " << r.evaluations << " evaluations");
}

TEST_CASE("rotation about a pivot, workspace box and sigma_min margin") {
  const StewartPlatform model = StewartPlatform::paper_type1();
  const Pose home = model.home_pose();
  MoveOptions options;
  options.pivot = Vector3d(10.0, 0.0, 0.0);
  // The pivot stays put along a pure rotation about it.
  const Pose turned = rotate_about(home, so3_exp(Vector3d(0.0, 0.0, 0.6)), home.transform(options.pivot));
  const StraightMove move = StraightMove::between(home, turned, options.pivot);
  for (double s : {0.0, 0.3, 1.0}) CHECK((move.at(s).transform(options.pivot) - home.transform(options.pivot)).norm() < 1e-12);
  // Workspace: a box on the pivot point, crossed half-way along a translation.
  Pose up = home;
  up.translation.z() += 10.0;
  options.pivot.setZero();
  options.workspace_max.z() = home.translation.z() + 5.0;
  MoveValidation r = validate_move(model, home, up, options);
  CHECK_FALSE(r.feasible);
  CHECK(r.reason == MoveLimit::Workspace);
  CHECK(r.leg == 2);
  CHECK(r.first_violation == doctest::Approx(0.5).epsilon(1e-8));
  // sigma_min: a margin above the home value fails at s = 0, one below passes a small move.
  options = MoveOptions{};
  Matrix6d J;
  model.jacobian(home, J);
  const double sigma = kinematic_metrics(J, model.characteristic_length()).sigma_min;
  options.min_sigma = 1.01 * sigma;
  r = validate_move(model, home, home, options);
  CHECK(r.reason == MoveLimit::SigmaMin);
  CHECK(r.first_violation == 0.0);
  options.min_sigma = 0.5 * sigma;
  Pose near = home;
  near.translation.x() += 1.0;
  r = validate_move(model, home, near, options);
  CHECK(r.feasible);
}

TEST_CASE("bad inputs and the evaluation cap") {
  const StewartPlatform model = StewartPlatform::paper_type1();
  const Pose home = model.home_pose();
  Pose bad = home;
  bad.translation.x() = std::nan("");
  MoveValidation r = validate_move(model, home, bad);
  CHECK(r.status == Status::InvalidInput);
  CHECK(r.reason == MoveLimit::InvalidPose);
  CHECK_FALSE(r.feasible);
  MoveOptions options;
  options.tolerance = 0.0;
  CHECK(validate_move(model, home, home, options).status == Status::InvalidInput);
  options = MoveOptions{};
  options.workspace_min.x() = 1.0;
  options.workspace_max.x() = 0.0;
  CHECK(validate_move(model, home, home, options).status == Status::InvalidInput);
  // A pivot beyond the coordinate range (its path would overflow): invalid, also for axis_limits
  // (found by fuzz_move_validation).
  options = MoveOptions{};
  options.pivot.y() = 8.5e297;
  CHECK(validate_move(model, home, home, options).status == Status::InvalidInput);
  CHECK(axis_limits(model, home, options).status == Status::InvalidInput);
  // The start infeasible: violation at s = 0.
  Pose low = home;
  low.translation.z() = 1.0;
  r = validate_move(model, low, home);
  CHECK(r.first_violation == 0.0);
  CHECK(r.reason == MoveLimit::MinStroke);
}

TEST_CASE("guideway: a slider window 1e-3 of the move wide is found, a clearance of 1e-6 passes") {
  // Along a line through home perpendicular to the gradient of slider 0's travel u_0, u_0 has a local
  // minimum at home (u_0(d) = u_0 + c d^2 / 2). Moving guideway 0's start towards the slider by
  // u_0 + depth makes the minimum-travel limit fail only where c d^2 / 2 < depth.
  const GuidewayHexapod base = GuidewayHexapod::paper_type2();
  const Pose home = base.home_pose();
  auto travel = [](const GuidewayHexapod& model, const Pose& T) {
    LegVector s;
    model.inverse_kinematics(T, s);
    return s[0] * model.guide_lengths()[0];
  };
  Matrix6d J;
  REQUIRE(base.jacobian(home, J) == Status::Ok);
  const Vector3d gradient = J.row(0).head<3>().transpose();
  const double half_travel = 1.0, u0 = travel(base, home);
  Vector3d direction = Vector3d::Zero();
  double curvature = 0.0;
  for (const Vector3d& axis : {Vector3d::UnitZ(), Vector3d::UnitX(), Vector3d::UnitY()}) {
    const Vector3d e = gradient.cross(axis).normalized();
    Pose plus = home, minus = home;
    plus.translation += 0.1 * e;
    minus.translation -= 0.1 * e;
    const double c = (travel(base, plus) + travel(base, minus) - 2.0 * u0) / 0.01;
    if (c > curvature) curvature = c, direction = e;
  }
  REQUIRE(curvature > 1e-3);
  Pose from = home, to = home;
  from.translation -= half_travel * direction;
  to.translation += half_travel * direction;
  const Vector3d rail = (base.geometry().guide_end.col(0) - base.geometry().guide_start.col(0)).normalized();
  auto shortened = [&](double shift) {
    GuidewayGeometry g = base.geometry();
    g.guide_start.col(0) += shift * rail;
    return GuidewayHexapod(g);
  };
  const double w = 1e-3 * half_travel;  // window |d| < w: 1e-3 of the move (length 2 D) wide
  const GuidewayHexapod narrow = shortened(u0 + 0.5 * curvature * w * w);
  CHECK(std::isnan(sampled_first_violation(narrow, StraightMove::between(from, to, Vector3d::Zero()), 499)));
  const MoveValidation r = validate_move(narrow, from, to);
  MESSAGE("guideway window 1e-3: " << r.evaluations << " evaluations, first violation " << r.first_violation);
  REQUIRE(r.status == Status::Ok);
  CHECK_FALSE(r.feasible);
  CHECK(r.reason == MoveLimit::MinSlider);
  CHECK(r.leg == 0);
  CHECK(r.first_violation > 0.4994);  // 0.4995 up to the curvature's finite-difference estimate
  CHECK(r.first_violation < 0.5);
  const GuidewayHexapod clear = shortened(u0 - 1e-6 * base.characteristic_length());
  const MoveValidation c = validate_move(clear, from, to);
  MESSAGE("guideway clearance 1e-6: " << c.evaluations << " evaluations");
  CHECK(c.status == Status::Ok);
  CHECK(c.feasible);
}
