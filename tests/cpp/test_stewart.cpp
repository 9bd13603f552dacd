#include <doctest/doctest.h>

#include <hexapod/hexapod.hpp>
#include <limits>

#include "constraint_checks.hpp"
#include "test_support.hpp"

using namespace hexapod;


TEST_CASE("paper type 1 preset matches TABLE I") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  CHECK(s.min_length() == 45.0);
  CHECK(s.max_length() == 85.0);
  for (int i = 0; i < kNumLegs; ++i) {
    CHECK(s.base_anchors().col(i).norm() == doctest::Approx(50.0));
    CHECK(s.platform_anchors().col(i).norm() == doctest::Approx(25.0));
  }
  // alpha = beta = 0: a 3-3 platform, each base joint shared by legs 2k, 2k+1.
  CHECK((s.base_anchors().col(0) - s.base_anchors().col(1)).norm() < 1e-12);
  const Pose home = s.home_pose();
  LegVector q;
  CHECK(s.inverse_kinematics(home, q) == Status::Ok);
  for (int i = 0; i < kNumLegs; ++i) CHECK(q[i] == doctest::Approx(65.0).epsilon(1e-12));
}

TEST_CASE("inverse kinematics: eq. 15, stroke status, tool offset") {
  StewartParameters p;
  p.tool_length = 10.0;
  p.alpha = 0.2, p.beta = 0.3;
  const StewartPlatform s = StewartPlatform::from_parameters(p);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 100; ++k) {
    const Pose T = test::random_pose_near(rng, s.home_pose(), 5.0, 0.2);
    LegVector q;
    Anchors w;
    s.inverse_kinematics(T, q, w);
    for (int i = 0; i < kNumLegs; ++i) {
      // the plate joint is 10 below the tool tip along the platform's z axis
      const Vector3d plate = T.transform(s.geometry().platform_anchors.col(i) - Vector3d(0, 0, 10.0));
      CHECK(q[i] == doctest::Approx((plate - s.base_anchors().col(i)).norm()).epsilon(1e-14));
      CHECK((s.base_anchors().col(i) + q[i] * w.col(i) - plate).norm() < 1e-11);
    }
  }
  Pose far = s.home_pose();
  far.translation.z() += 100.0;
  LegVector q;
  CHECK(s.inverse_kinematics(far, q) == Status::Unreachable);
  CHECK(q.allFinite());
  CHECK(s.check_constraints(far) == Constraint::Stroke);
}

TEST_CASE("Jacobian matches central differences of IK on random poses (relative error <= 1e-6)") {
  StewartParameters p;
  p.alpha = 0.25, p.beta = 0.15, p.tool_length = 5.0;
  const StewartPlatform s = StewartPlatform::from_parameters(p);
  // a non-planar general 6-6 too
  StewartGeometry g = StewartPlatform::paper_type1().geometry();
  g.base_anchors.col(1) += Vector3d(3.0, -4.0, 2.0);
  g.platform_anchors.col(3) += Vector3d(-1.0, 2.0, -3.0);
  const StewartPlatform general(g);
  std::mt19937_64 rng(11);
  const int n = test::sample_count(1000);
  double worst = 0.0;
  for (const StewartPlatform* model : {&s, &general}) {
    for (int k = 0; k < n; ++k) {
      const Pose T = test::random_pose_near(rng, model->home_pose(), 10.0, 0.5);
      Matrix6d J;
      REQUIRE(model->jacobian(T, J) == Status::Ok);
      const Matrix6d numeric = test::numeric_jacobian(
          [&](const Pose& X) {
            LegVector q;
            model->inverse_kinematics(X, q);
            return q;
          },
          T);
      const double error = (J - numeric).norm() / J.norm();
      worst = std::max(worst, error);
    }
  }
  MESSAGE("worst relative Jacobian error: " << worst);
  CHECK(worst <= 1e-6);
}

TEST_CASE("bad input: NaN/Inf poses give InvalidInput, never a crash") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  Pose T = s.home_pose();
  T.translation.x() = std::numeric_limits<double>::quiet_NaN();
  LegVector q;
  Matrix6d J;
  CHECK(s.inverse_kinematics(T, q) == Status::InvalidInput);
  CHECK(s.jacobian(T, J) == Status::InvalidInput);
  CHECK(s.check_constraints(T) == Constraint::InvalidPose);
  T = s.home_pose();
  T.rotation(1, 1) = std::numeric_limits<double>::infinity();
  CHECK(s.inverse_kinematics(T, q) == Status::InvalidInput);
}

TEST_CASE("a strut of zero length makes the Jacobian singular") {
  const StewartPlatform s = StewartPlatform::paper_type1();
  Pose T;
  T.translation = s.base_anchors().col(0) - s.platform_anchors().col(0);
  Matrix6d J;
  CHECK(s.jacobian(T, J) == Status::SingularJacobian);
}

TEST_CASE("bad geometry: clear InvalidGeometry messages") {
  StewartGeometry good = StewartPlatform::paper_type1().geometry();
  auto message = [](const StewartGeometry& g) -> std::string {
    try {
      StewartPlatform s(g);
    } catch (const InvalidGeometry& e) {
      return e.what();
    }
    return "";
  };
  StewartGeometry g = good;
  g.min_length = 90.0;
  CHECK(message(g).find("max_length must be greater than min_length") != std::string::npos);
  g = good;
  g.base_anchors(0, 2) = std::numeric_limits<double>::quiet_NaN();
  CHECK(message(g).find("base_anchors[2] is not finite") != std::string::npos);
  g = good;
  g.platform_anchors.col(2) = g.platform_anchors.col(0);  // three legs in one platform joint
  CHECK(message(g).find("coincident anchors") != std::string::npos);
  g = good;
  for (int i = 0; i < kNumLegs; ++i) g.base_anchors.col(i) = Vector3d(i, 2.0 * i, 0.0);  // collinear
  CHECK(message(g).find("collinear") != std::string::npos);
  g = good;
  g.joint_limits.base_half_angle = -0.1;
  CHECK(message(g).find("base_half_angle") != std::string::npos);
  StewartParameters p;
  p.base_radius = -1.0;
  CHECK_THROWS_WITH_AS(StewartPlatform::from_parameters(p), doctest::Contains("base_radius (r1)"), InvalidGeometry);
  p = StewartParameters{};
  p.alpha = 3.0;
  CHECK_THROWS_WITH_AS(StewartPlatform::from_parameters(p), doctest::Contains("alpha"), InvalidGeometry);
}

TEST_CASE("joint cones and collisions are checked") {
  StewartParameters p;
  p.joint_half_angle = 0.2;  // tight cones: the home pose's struts lean about 42 deg
  const StewartPlatform tight = StewartPlatform::from_parameters(p);
  CHECK(tight.check_constraints(tight.home_pose()) == Constraint::BaseJoint);
  p.joint_half_angle = 1.2;
  const StewartPlatform loose = StewartPlatform::from_parameters(p);
  CHECK(loose.check_constraints(loose.home_pose()) == Constraint::None);
  p.joint_half_angle = kNoJointLimit;
  p.alpha = 0.3, p.beta = 0.3;
  p.strut_diameter = 100.0;  // struts this thick always touch
  const StewartPlatform thick = StewartPlatform::from_parameters(p);
  CHECK(thick.check_constraints(thick.home_pose()) == Constraint::Collision);
  CHECK(detail::segment_distance(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, 1, -1), Vector3d(0.5, 1, 1)) ==
        doctest::Approx(1.0));
  CHECK(detail::segment_distance(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 1, 0), Vector3d(3, 1, 0)) ==
        doctest::Approx(std::sqrt(2.0)));
}

// The bounding-box shortcut of the collision check (constraints.cpp) decides as segment_distance()
// does: random struts, diameters at and around the pair distances, and boxes exactly a diameter apart.
TEST_CASE("collision check with bounding boxes equals the plain segment-distance check") {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> coordinate(-10.0, 10.0), unit(0.0, 1.0);
  auto reference = [](const JointLimits& limits, const Anchors& lower, const Anchors& upper) {
    const double shared = 1e-9 * std::max(1.0, upper.cwiseAbs().maxCoeff());
    for (int i = 0; i < kNumLegs; ++i)
      for (int j = i + 1; j < kNumLegs; ++j) {
        if ((lower.col(i) - lower.col(j)).norm() < shared || (upper.col(i) - upper.col(j)).norm() < shared) continue;
        if (detail::segment_distance(lower.col(i), upper.col(i), lower.col(j), upper.col(j)) < limits.strut_diameter)
          return Constraint::Collision;
      }
    return Constraint::None;
  };
  int collisions = 0, clear = 0;
  for (int n = 0; n < 3000; ++n) {
    Anchors lower, upper;
    for (int i = 0; i < kNumLegs; ++i)
      for (int k = 0; k < 3; ++k) lower(k, i) = coordinate(rng), upper(k, i) = coordinate(rng);
    double d = std::numeric_limits<double>::infinity();  // the closest pair decides
    for (int i = 0; i < kNumLegs; ++i)
      for (int j = i + 1; j < kNumLegs; ++j)
        d = std::min(d, detail::segment_distance(lower.col(i), upper.col(i), lower.col(j), upper.col(j)));
    JointLimits limits;
    const double choices[] = {d, std::nextafter(d, 0.0), std::nextafter(d, 1e9), d * (1.0 + 1e-10), 20.0 * unit(rng)};
    limits.strut_diameter = std::max(choices[rng() % 5], 1e-3);
    const Constraint got = detail::check_joints_and_collisions(limits, lower, upper, Matrix3d::Identity());
    CHECK(got == reference(limits, lower, upper));
    (got == Constraint::Collision ? collisions : clear) += 1;
  }
  CHECK(collisions > 300);
  CHECK(clear > 300);
  // Two parallel struts whose boxes are exactly one diameter apart, the others far away.
  Anchors lower = Anchors::Zero(), upper = Anchors::Zero();
  for (int i = 0; i < kNumLegs; ++i) lower.col(i) = Vector3d(100.0 * i, 0.0, 0.0), upper.col(i) = Vector3d(100.0 * i, 0.0, 5.0);
  lower.col(1).x() = upper.col(1).x() = 0.75;
  JointLimits limits;
  for (double diameter : {0.75, std::nextafter(0.75, 1.0), std::nextafter(0.75, 0.0)}) {
    limits.strut_diameter = diameter;
    CHECK(detail::check_joints_and_collisions(limits, lower, upper, Matrix3d::Identity()) == reference(limits, lower, upper));
  }
}
