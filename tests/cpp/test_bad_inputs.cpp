// The bad-input catalogue (docs/bad_inputs.md), C++ side: each case gives the exact status or
// InvalidGeometry message, and the regressions found by the fuzz targets (fuzz/) stay fixed.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <string>

#include "hexapod/hexapod.hpp"

using namespace hexapod;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <class Geometry, class Model = StewartPlatform>
std::string message_of(const Geometry& g) {
  try {
    Model m(g);
  } catch (const InvalidGeometry& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("catalogue: non-finite poses give InvalidInput / InvalidPose on every pose entry point") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int entry = 0; entry < 12; ++entry) {
      Pose T = s.home_pose();
      if (entry < 3) T.translation[entry] = bad; else T.rotation((entry - 3) / 3, (entry - 3) % 3) = bad;
      LegVector q;
      Anchors w;
      Matrix6d J;
      CHECK(s.inverse_kinematics(T, q) == Status::InvalidInput);
      CHECK(s.inverse_kinematics(T, q, w) == Status::InvalidInput);
      CHECK(s.jacobian(T, J) == Status::InvalidInput);
      CHECK(s.check_constraints(T) == Constraint::InvalidPose);
      CHECK(g.inverse_kinematics(T, q) == Status::InvalidInput);
      CHECK(g.jacobian(T, J) == Status::InvalidInput);
      CHECK(g.check_constraints(T) == Constraint::InvalidPose);
    }
  }
}

TEST_CASE("catalogue: out-of-stroke and unreachable poses") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  Pose T = s.home_pose();
  T.translation.z() += 100.0;
  LegVector q;
  CHECK(s.inverse_kinematics(T, q) == Status::Unreachable);
  CHECK(q.allFinite());  // lengths are still written
  CHECK((q.array() > s.max_length()).all());
  CHECK(s.check_constraints(T) == Constraint::Stroke);
  Matrix6d J;
  CHECK(s.jacobian(T, J) == Status::Ok);  // the Jacobian exists whatever the stroke
}

TEST_CASE("regression (fuzz): Stewart IK and Jacobian stay exact for struts beyond 1e154 and below 1e-154") {
  StewartParameters p;  // a platform of size 1e-160: squares of its coordinates underflow
  p.base_radius = 2e-160, p.platform_radius = 1e-160, p.min_length = 0.0, p.max_length = 1e-159;
  const StewartPlatform tiny = StewartPlatform::from_parameters(p);
  CHECK(tiny.characteristic_length() == doctest::Approx(1e-160).epsilon(1e-12));
  Pose T;
  T.translation.z() = 2e-160;
  LegVector q;
  Matrix6d J;
  REQUIRE(tiny.inverse_kinematics(T, q) == Status::Ok);
  // Same shape as the paper platform scaled by 4e-162: lengths scale exactly.
  const StewartPlatform big = StewartPlatform::paper_type1();  // r1 = 50, r2 = 25
  Pose Tbig;
  Tbig.translation.z() = 50.0;
  LegVector qbig;
  big.inverse_kinematics(Tbig, qbig);
  for (int i = 0; i < kNumLegs; ++i) CHECK(q[i] == doctest::Approx(qbig[i] * 4e-162).epsilon(1e-12));
  REQUIRE(tiny.jacobian(T, J) == Status::Ok);
  for (int i = 0; i < kNumLegs; ++i) CHECK(J.row(i).head<3>().norm() == doctest::Approx(1.0).epsilon(1e-12));

  const StewartPlatform s = StewartPlatform::paper_type1();
  Pose far;
  far.translation = Vector3d(0.0, 0.0, 1e200);  // |strut|^2 overflows
  REQUIRE(s.inverse_kinematics(far, q) == Status::Unreachable);
  for (int i = 0; i < kNumLegs; ++i) CHECK(q[i] == doctest::Approx(1e200).epsilon(1e-12));  // not inf
  REQUIRE(s.jacobian(far, J) == Status::Ok);
  CHECK(J.allFinite());
  for (int i = 0; i < kNumLegs; ++i) CHECK(J.row(i).head<3>().norm() == doctest::Approx(1.0).epsilon(1e-12));
  far.translation = Vector3d(1.7e308, 0.0, 1.7e308);  // the strut itself overflows: out of the domain
  CHECK(s.jacobian(far, J) == Status::InvalidInput);
  CHECK(s.inverse_kinematics(far, q) == Status::Unreachable);
}

TEST_CASE("regression (fuzz): geometry coordinates beyond 1e100 are refused on the set-up path") {
  StewartGeometry g = StewartPlatform::paper_type1().geometry();
  g.platform_anchors *= 1e297;  // characteristic_length() used to overflow to inf
  CHECK(message_of(g).find("platform_anchors[0] exceeds the largest accepted coordinate 1e100") != std::string::npos);
  g = StewartPlatform::paper_type1().geometry();
  g.max_length = 1e101;
  CHECK(message_of(g).find("max_length exceeds the largest accepted length 1e100") != std::string::npos);
  g = StewartPlatform::paper_type1().geometry();
  g.tool_offset.z() = -1e101;
  CHECK(message_of(g).find("tool_offset exceeds") != std::string::npos);

  GuidewayGeometry gg = GuidewayHexapod::paper_type2().geometry();
  gg.guide_end(2, 0) = -9.47e302;  // the guideway length used to be accepted as inf
  CHECK(message_of<GuidewayGeometry, GuidewayHexapod>(gg).find("guideway 0 has an end point beyond") != std::string::npos);
  gg = GuidewayHexapod::paper_type2().geometry();
  gg.strut_length = kInf;
  CHECK(message_of<GuidewayGeometry, GuidewayHexapod>(gg).find("strut_length must be finite, > 0 and <= 1e100") !=
        std::string::npos);
  gg = GuidewayHexapod::paper_type2().geometry();
  gg.branch = static_cast<SliderBranch>(2);
  CHECK(message_of<GuidewayGeometry, GuidewayHexapod>(gg).find("branch must be NearStart or NearEnd") != std::string::npos);
}

TEST_CASE("regression: guideway Jacobian far off the guideways is refused, not garbage") {
  // Six parallel sloped guideways under the platform joints; moving the platform 1e13 along them
  // keeps every strut sphere on its line, but the joint position B(s) ~ 1e13 carries rounding
  // errors of ~1e-3, a relative 1e-5 of the strut (further out, ~1e19, the sphere misses the line
  // in rounding already: Unreachable).
  GuidewayGeometry geo = GuidewayHexapod::paper_type2().geometry();
  const Vector3d along = Vector3d(2.0, 0.0, 1.0).normalized();
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d joint = geo.platform_anchors.col(i);
    geo.guide_start.col(i) = Vector3d(joint.x(), joint.y(), 0.0) - 5.0 * along;
    geo.guide_end.col(i) = Vector3d(joint.x(), joint.y(), 0.0) + 5.0 * along;
  }
  const GuidewayHexapod g(geo);
  Pose T;
  T.translation = Vector3d(0.0, 0.0, 60.0);
  LegVector s;
  Matrix6d J;
  REQUIRE(g.inverse_kinematics(T, s) != Status::InvalidInput);
  REQUIRE(g.jacobian(T, J) == Status::Ok);  // near the guideways: an answer
  T.translation += 1e13 * along;
  CHECK(g.inverse_kinematics(T, s) == Status::Unreachable);  // s ~ 1e12: off the guideway
  CHECK(g.jacobian(T, J) == Status::InvalidInput);
  T.translation += 1e19 * along;
  CHECK(g.jacobian(T, J) == Status::Unreachable);
}

TEST_CASE("regression (fuzz): metrics with a tiny characteristic length say NaN, not 'singular'") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  Matrix6d J;
  REQUIRE(s.jacobian(s.home_pose(), J) == Status::Ok);
  const KinematicMetrics m = kinematic_metrics(J, 1e-310);  // rotational columns overflow to inf
  CHECK(std::isnan(m.sigma_min));
  CHECK(std::isnan(m.condition_number));
  CHECK(m.singular_values.array().isNaN().all());
  for (double bad : {0.0, -1.0, kNaN, kInf}) CHECK(std::isnan(kinematic_metrics(J, bad).condition_number));
}

TEST_CASE("regression (fuzz): manipulability of an extreme spread is a number, not inf * 0 = NaN") {
  Matrix6d J = Matrix6d::Zero();
  J.diagonal() << 1e200, 1e200, 1e-200, 1e-200, 1e-150, 1e-150;
  const KinematicMetrics m = kinematic_metrics(J);
  CHECK(m.manipulability == doctest::Approx(1e-300).epsilon(1e-9));
  J.diagonal() << 1e300, 1e300, 1e300, 1e-300, 1e-300, 0.0;
  CHECK(kinematic_metrics(J).manipulability == 0.0);
}

TEST_CASE("regression (fuzz): so3_exp of a huge rotation vector is still a rotation") {
  for (const Vector3d w : {Vector3d(1e200, 0, 0), Vector3d(1.7976931348623157e308, 1.7976931348623157e308, -10.0),
                           Vector3d(3e8, -2e8, 1e9)}) {
    const Matrix3d R = so3_exp(w);
    CHECK(R.allFinite());
    CHECK(rotation_defect(R) < 1e-12);
  }
  CHECK(so3_exp(Vector3d(kNaN, 0, 0)).array().isNaN().all());
  // Found by the long fuzz run: a tiny quaternion's plain norm underflowed into denormals.
  const Matrix3d Rq = rotation_from_quaternion(Eigen::Vector4d(0, 0, 0, -8.682380022189075e-162));
  CHECK(rotation_defect(Rq) < 1e-12);
  CHECK(Rq.isApprox(rotation_from_quaternion(Eigen::Vector4d(0, 0, 0, -1))));
  const double d = std::numeric_limits<double>::denorm_min();  // the norm itself rounds to 2 d here
  CHECK(rotation_from_quaternion(Eigen::Vector4d(d, 0, d, d)).isApprox(rotation_from_quaternion(Eigen::Vector4d(1, 0, 1, 1))));
  // Continuity at the switch to the reduced form.
  const Vector3d axis = Vector3d(1, 2, 3).normalized();
  CHECK((so3_exp(axis * (1e8 - 1e-3)) - so3_exp(axis * (1e8 + 1e-3))).norm() < 1e-2);
}

TEST_CASE("regression: a strut shorter than 1e-9 of the geometry size makes the Jacobian singular") {
  StewartParameters p;
  p.alpha = 0.3, p.beta = 0.4;  // coordinates that do not cancel exactly
  const StewartPlatform s = StewartPlatform::from_parameters(p);
  Pose T;
  T.translation = s.base_anchors().col(0) - s.platform_anchors().col(0);  // strut 0 ~ rounding noise long
  Matrix6d J;
  CHECK(s.jacobian(T, J) == Status::SingularJacobian);
  T.translation.z() += 1e-9;  // 2e-11 of the size 50
  CHECK(s.jacobian(T, J) == Status::SingularJacobian);
  T.translation.z() += 1e-4;
  REQUIRE(s.jacobian(T, J) == Status::Ok);
  CHECK(J.row(0).head<3>().isApprox(Vector3d::UnitZ().transpose(), 1e-9));
}

// --- Guideway FK and tracker, workspace evaluation (catalogue rows added with their fuzz targets) ---

namespace {
std::string workspace_message(const StewartPlatform& s, const WorkspaceOptions& o) {
  try {
    evaluate_workspace(s, o);
  } catch (const InvalidOptions& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("regression (fuzz): guideway FK refuses bad options and guesses before looking at the stroke") {
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  const GuidewayForwardKinematics fk(g);
  const Pose home = g.home_pose();
  LegVector s;
  REQUIRE(g.inverse_kinematics(home, s) == Status::Ok);
  LegVector outside = s;
  outside[4] = 1.2;
  FkResult r;
  CHECK(fk.solve(outside, home, r) == Status::Unreachable);
  Pose guess = home;
  guess.translation.x() = kNaN;
  CHECK(fk.solve(outside, guess, r) == Status::InvalidInput);  // was Unreachable
  FkOptions bad;
  bad.max_iterations = 0;
  CHECK(fk.solve(outside, home, bad, r) == Status::InvalidInput);  // was Unreachable
  CHECK(r.status == Status::InvalidInput);
  guess = home;
  guess.rotation(0, 1) = 0.5;  // not a rotation: as ForwardKinematics
  CHECK(fk.solve(s, guess, r) == Status::InvalidInput);
}

TEST_CASE("catalogue: guideway FK and tracker bad input") {
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  const Pose home = g.home_pose();
  LegVector s;
  REQUIRE(g.inverse_kinematics(home, s) == Status::Ok);
  const GuidewayForwardKinematics fk(g);
  FkResult r;
  for (double v : {kNaN, kInf, -kInf}) {
    LegVector bad = s;
    bad[2] = v;
    CHECK(fk.solve(bad, home, r) == Status::InvalidInput);
  }
  LegVector below = s;
  below[0] = -0.01;
  CHECK(fk.solve(below, home, r) == Status::Unreachable);
  FkOptions canonical;
  canonical.formulation = Formulation::Canonical;
  LegVector uneven = s;
  uneven[0] += 0.1;  // slider points no longer coplanar with the others' plane
  CHECK(fk.solve(uneven, home, canonical, r) == Status::Unsupported);
  FkOptions nan_tolerance;
  nan_tolerance.residual_tolerance = kNaN;
  CHECK_THROWS_WITH_AS(GuidewayForwardKinematics(g, nan_tolerance), doctest::Contains("FkOptions out of range"),
                       InvalidGeometry);

  GuidewayTracker tracker(g, home);
  TrackResult t;
  CHECK(tracker.update(s, t) == TrackStatus::Ok);
  LegVector bad = s;
  bad[3] = kNaN;
  CHECK(tracker.update(bad, t) == TrackStatus::InvalidInput);
  CHECK(t.T_base_platform.translation == tracker.pose().translation);  // held
  bad = s;
  bad[3] = 1.5;
  CHECK(tracker.update(bad, t) == TrackStatus::OutOfStroke);
  bad = s;
  bad[3] += 0.4;  // more than the default 0.05 per cycle, even after two missed cycles
  CHECK(tracker.update(bad, t) == TrackStatus::LengthJump);
  Pose skew = home;
  skew.rotation(0, 1) = 0.5;
  CHECK(!tracker.reset(skew));
  CHECK_THROWS_WITH_AS(GuidewayTracker(g, skew), doctest::Contains("initial_pose is not a rigid pose"), InvalidGeometry);
  TrackerOptions o;
  o.max_solves = 0;
  CHECK_THROWS_WITH_AS(GuidewayTracker(g, home, o), doctest::Contains("TrackerOptions.max_solves must be in [1, 8]"),
                       InvalidGeometry);
}

TEST_CASE("regression (fuzz): workspace grids: empty auto box, huge step, counts checked before the int cast") {
  // Legs whose reaches never meet: base anchors 200 apart, struts at most 10 long.
  StewartParameters p;
  p.base_radius = 100.0;
  p.platform_radius = 1.0;
  p.min_length = 1.0;
  p.max_length = 10.0;
  const StewartPlatform far = StewartPlatform::from_parameters(p);
  const auto box = default_bounds(far);
  CHECK(box[0].x() > box[1].x());
  WorkspaceOptions o;
  o.step = 5.0;
  o.threads = 1;
  const WorkspaceResult r = evaluate_workspace(far, o);  // was a negative grid shape
  CHECK(r.shape == std::array<int, 3>{{0, 0, 0}});
  CHECK(r.size() == 0);
  CHECK(r.inside_count == 0);
  CHECK(r.volume == 0.0);
  CHECK(std::isnan(r.condition_number_summary.mean));

  const StewartPlatform type1 = StewartPlatform::paper_type1();
  o = WorkspaceOptions{};
  o.step = 2e307;  // valid before: volume = step^3 = inf
  CHECK(workspace_message(type1, o) == "step must be <= 1e100 (the largest accepted coordinate) (got 2e+307)");
  o.step = 1e-9;  // auto bounds: ~1e11 points per axis, cast to int before the check (undefined)
  CHECK(workspace_message(type1, o).find("more than 50 million grid points") != std::string::npos);
}

TEST_CASE("catalogue: workspace options out of range") {
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  WorkspaceOptions o;
  o.spin_range = 4.0;
  CHECK(workspace_message(type1, o).find("spin_range must lie in [0, pi]") == 0);
  o = WorkspaceOptions{};
  o.tilt_levels = -1;
  CHECK(workspace_message(type1, o).find("tilt_levels must lie in [0, 1000]") == 0);
  o = WorkspaceOptions{};
  o.characteristic_length = kNaN;
  CHECK(workspace_message(type1, o).find("characteristic_length must be finite") == 0);
  o = WorkspaceOptions{};
  o.auto_bounds = false;
  o.lower = Vector3d(0, 0, kNaN);
  CHECK(workspace_message(type1, o).find("lower.z must be finite") == 0);
  o.lower = Vector3d(-1e6, -1e6, 0);
  o.upper = Vector3d(1e6, 1e6, 100);
  o.step = 1.0;
  CHECK(workspace_message(type1, o).find("more than 50 million grid points in the given bounds") !=
        std::string::npos);
  o = WorkspaceOptions{};
  o.max_condition_number = kNaN;
  CHECK(workspace_message(type1, o).find("max_condition_number must be > 1") == 0);
}

TEST_CASE("regression (fuzz): F2 'converged' on its own error is Ok only when the length residual meets the tolerance") {
  // Found by the long fuzz_fk run: the paper's parametrisation at size 0.42, F2 + Fletcher-Powell,
  // residual_tolerance 2.1e-7: Ok with a length residual of 9.6e-7 (F2's error is in length units
  // only to first order). Now MaxIterations unless the true residual is within the tolerance.
  StewartGeometry g;
  g.base_anchors << 0.31679402063704903, 0.31679402063704903, -0.017417404569376786, -0.29937661606767213,
      -0.29937661606767224, -0.017417404569377033, -0.16278922665903539, 0.16278922665903539, 0.35574628296821387,
      0.1929570563091785, -0.19295705630917831, -0.35574628296821381, 0, 0, 0, 0, 0, 0;
  g.platform_anchors << 0.35622596516778832, 0.35622596516778832, 0.20798617356117238, -0.56421213872896059,
      -0.56421213872896059, 0.20798617356117213, -0.44582890346848292, 0.44582890346848292, 0.53141518705717672,
      0.085586283588693801, -0.085586283588693676, -0.53141518705717672, 0.05755307802091874, 0.05755307802091874,
      0.05755307802091874, 0.05755307802091874, 0.05755307802091874, 0.05755307802091874;
  g.min_length = 1.1707100400757924;
  g.max_length = 2.2576452835634666;
  const StewartPlatform s(g);
  LegVector q;
  q << 2.2519422715740496, 1.9876598955556026, 1.7807434472124033, 1.3221789075850126, 1.4687131052652442,
      2.2481385478650173;
  Pose guess;
  guess.translation = Vector3d(0, 0, 1.6326358816470645);
  FkOptions o;
  o.formulation = Formulation::Canonical;
  o.algorithm = Algorithm::FletcherPowell;
  o.max_iterations = 247;
  o.max_evaluations = 9725;
  o.residual_tolerance = 2.1002478193380274e-07;
  o.accept_tolerance = 7.8380711450747888e-11;
  o.step_tolerance = 1.4608792759654842e-10;
  o.near_singular_sigma = 0.0081437845590217727;
  FkResult r;
  const Status status = ForwardKinematics(s, o).solve(q, guess, r);
  const double bound = o.residual_tolerance * q.maxCoeff();
  CHECK((status == Status::Ok || status == Status::NearSingular) == (r.residual_norm <= bound));
  // Every formulation and algorithm: an answer always meets the tolerance on the lengths.
  for (int f = 0; f < kNumFormulations; ++f)
    for (int a = 0; a < kNumAlgorithms; ++a) {
      o.formulation = static_cast<Formulation>(f);
      o.algorithm = static_cast<Algorithm>(a);
      const Status st = ForwardKinematics(s, o).solve(q, guess, r);
      if (st == Status::Ok || st == Status::NearSingular) CHECK(r.residual_norm <= bound);
    }
}

TEST_CASE("catalogue: FkOptions out of range: one rule set, one message for both FK constructors") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  auto message = [&](const FkOptions& o) {
    CHECK(check_fk_options(o) == Status::InvalidInput);
    std::string stewart, guideway;
    try {
      ForwardKinematics fk(s, o);
    } catch (const InvalidGeometry& e) {
      stewart = e.what();
    }
    try {
      GuidewayForwardKinematics fk(g, o);
    } catch (const InvalidGeometry& e) {
      guideway = e.what();
    }
    CHECK(stewart == guideway);
    return stewart;
  };
  FkOptions o;
  CHECK(check_fk_options(o) == Status::Ok);
  CHECK_NOTHROW(validate_fk_options(o));
  o.max_iterations = 0;
  CHECK(message(o) == "FkOptions out of range (max_iterations 0: must be in [1, 10000])");
  // Above the caps: the work of one real-time solve stays bounded whatever the options.
  o.max_iterations = kMaxFkIterations + 1;
  CHECK(message(o) == "FkOptions out of range (max_iterations 10001: must be in [1, 10000])");
  CHECK(check_fk_options(o) == Status::InvalidInput);
  o = FkOptions{};
  o.max_evaluations = 2147483647;
  CHECK(message(o) == "FkOptions out of range (max_evaluations 2147483647: must be in [1, 1000000])");
  o = FkOptions{};
  o.max_iterations = kMaxFkIterations;
  o.max_evaluations = kMaxFkEvaluations;
  CHECK(check_fk_options(o) == Status::Ok);
  o = FkOptions{};
  o.accept_tolerance = -kInf;
  CHECK(message(o) == "FkOptions out of range (accept_tolerance -inf: must be finite and >= 0)");
  o = FkOptions{};
  o.algorithm = static_cast<Algorithm>(kNumAlgorithms);
  CHECK(message(o) == "FkOptions out of range (algorithm 6: is not an Algorithm)");
}
TEST_CASE("regression (fuzz): a finite matrix whose products overflow is not a rotation") {
  // Entries near 1e300 overflow the determinant to inf - inf: rotation_defect was NaN, which
  // passed every "defect > 1e-6" check (found by fuzz_move_validation).
  Matrix3d huge;
  huge << 1e300, -1e300, 1e300, 1e300, 1e300, -1e300, -1e300, 1e300, 1e300;
  CHECK(std::isinf(rotation_defect(huge)));
  Matrix3d nan_matrix = Matrix3d::Identity();
  nan_matrix(0, 1) = kNaN;
  CHECK(std::isinf(rotation_defect(nan_matrix)));
  const StewartPlatform s = StewartPlatform::paper_type1();
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  Pose bad = s.home_pose();
  bad.rotation = huge;
  const MoveValidation ms = validate_move(s, s.home_pose(), bad);
  CHECK(ms.status == Status::InvalidInput);
  CHECK(ms.reason == MoveLimit::InvalidPose);
  Pose bad_g = g.home_pose();
  bad_g.rotation = huge;
  CHECK(validate_move(g, g.home_pose(), bad_g).status == Status::InvalidInput);
  CHECK(axis_limits(s, bad).status == Status::InvalidInput);
  LegVector q;
  s.inverse_kinematics(s.home_pose(), q);
  CHECK_THROWS_AS(calibrate(s, {bad}, {q}), InvalidGeometry);
}

TEST_CASE("regression (fuzz): calibrate refuses readings whose residuals overflow") {
  // A reading of -8.8e300 made every residual infinite: calibrate() answered Ok with rms inf
  // (found by fuzz_calibration). Now the set-up path names the pose.
  const StewartPlatform s = StewartPlatform::paper_type1();
  std::vector<Pose> poses;
  std::vector<LegVector> readings;
  for (int k = 0; k < 8; ++k) {
    Pose T = s.home_pose();
    T.translation += 0.01 * Vector3d(k % 2, (k / 2) % 2, (k / 4) % 2);
    LegVector q;
    s.inverse_kinematics(T, q);
    poses.push_back(T);
    readings.push_back(q);
  }
  readings[3][2] = -8.75631e300;
  CHECK_THROWS_WITH_AS(calibrate(s, poses, readings), doctest::Contains("measured_lengths[3] is out of range"),
                       InvalidGeometry);
  readings[3][2] = readings[2][2];
  CHECK_NOTHROW(calibrate(s, poses, readings));
}
