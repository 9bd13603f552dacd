#include <doctest/doctest.h>

#include <hexapod/hexapod.hpp>
#include <limits>

#include "test_support.hpp"

using namespace hexapod;

TEST_CASE("guideway IK: |A_i - B_i(s_i)| = l with s in [0, 1] on the NearStart branch") {
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  std::mt19937_64 rng(5);
  int reachable = 0;
  const int n = test::sample_count(1000, 250);
  for (int k = 0; k < n; ++k) {
    const Pose T = test::random_pose_near(rng, g.home_pose(), 15.0, 0.3);
    LegVector s;
    const Status status = g.inverse_kinematics(T, s);
    if (status != Status::Ok) continue;
    ++reachable;
    const Anchors B = g.slider_points(s);
    for (int i = 0; i < kNumLegs; ++i) {
      CHECK(s[i] >= 0.0);
      CHECK(s[i] <= 1.0);
      CHECK((T.transform(g.platform_anchors().col(i)) - B.col(i)).norm() == doctest::Approx(70.0).epsilon(1e-13));
    }
    // the other root lies further along the guideway
    GuidewayGeometry other = g.geometry();
    other.branch = SliderBranch::NearEnd;
    LegVector s_far;
    GuidewayHexapod(other).inverse_kinematics(T, s_far);
    CHECK((s_far.array() >= s.array()).all());
  }
  CHECK(reachable > n / 4);
}

TEST_CASE("guideway Jacobian J = L^-1 K matches central differences of the slider travel") {
  GuidewayParameters p;
  p.beta = 0.2, p.tool_length = 4.0;
  const GuidewayHexapod g = GuidewayHexapod::from_parameters(p);
  std::mt19937_64 rng(6);
  const int n = test::sample_count(1000, 250);
  double worst = 0.0;
  int tested = 0;
  for (int k = 0; k < n; ++k) {
    const Pose T = test::random_pose_near(rng, g.home_pose(), 10.0, 0.3);
    Matrix6d J;
    if (g.jacobian(T, J) != Status::Ok) continue;
    const Matrix6d numeric = test::numeric_jacobian(
        [&](const Pose& X) {
          LegVector s;
          g.inverse_kinematics(X, s);
          return LegVector(s.cwiseProduct(g.guide_lengths()));
        },
        T);
    worst = std::max(worst, (J - numeric).norm() / J.norm());
    ++tested;
  }
  MESSAGE("worst relative Jacobian error: " << worst << " over " << tested << " poses");
  CHECK(tested >= n / 2);
  CHECK(worst <= 1e-6);
}

TEST_CASE("guideway: unreachable, singular and invalid poses have their own status") {
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  LegVector s;
  Matrix6d J;
  Pose high = g.home_pose();
  high.translation.z() += 500.0;  // no strut reaches its guideway line
  CHECK(g.inverse_kinematics(high, s) == Status::Unreachable);
  CHECK(std::isnan(s[0]));
  CHECK(g.jacobian(high, J) == Status::Unreachable);
  CHECK(g.check_constraints(high) == Constraint::Slider);
  Pose nan_pose = g.home_pose();
  nan_pose.rotation(0, 0) = std::numeric_limits<double>::quiet_NaN();
  CHECK(g.inverse_kinematics(nan_pose, s) == Status::InvalidInput);
  CHECK(g.jacobian(nan_pose, J) == Status::InvalidInput);

  // Struts perpendicular to their guideways: horizontal guideways along x, each platform joint straight
  // above its guideway's middle at height l -> w . l = 0, reported and not divided through.
  GuidewayGeometry flat = g.geometry();
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d joint = g.geometry().platform_anchors.col(i);
    flat.guide_start.col(i) = Vector3d(joint.x() - 5.0, joint.y(), 0.0);
    flat.guide_end.col(i) = Vector3d(joint.x() + 5.0, joint.y(), 0.0);
  }
  Pose above;
  above.translation = Vector3d(0.0, 0.0, 70.0);
  const GuidewayHexapod perpendicular(flat);
  CHECK(perpendicular.inverse_kinematics(above, s) == Status::Ok);
  CHECK(perpendicular.jacobian(above, J) == Status::SingularJacobian);
}

TEST_CASE("equivalent 6-6 Stewart platform reproduces the guideway's strut lengths") {
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  const Pose T = retract(g.home_pose(), (Vector6d() << 2.0, -1.0, 3.0, 0.05, -0.02, 0.1).finished());
  LegVector s;
  REQUIRE(g.inverse_kinematics(T, s) == Status::Ok);
  const StewartPlatform equivalent = g.equivalent_stewart(s);
  LegVector q;
  CHECK(equivalent.inverse_kinematics(T, q) == Status::Ok);
  for (int i = 0; i < kNumLegs; ++i) CHECK(q[i] == doctest::Approx(70.0).epsilon(1e-12));
  CHECK_THROWS_AS(g.equivalent_stewart(LegVector::Constant(std::numeric_limits<double>::quiet_NaN())), InvalidGeometry);
}

TEST_CASE("guideway bad geometry: zero-length guideway, non-positive strut length") {
  GuidewayGeometry geo = GuidewayHexapod::paper_type2().geometry();
  geo.guide_end.col(3) = geo.guide_start.col(3);
  CHECK_THROWS_WITH_AS(GuidewayHexapod{geo}, doctest::Contains("guideway 3 has zero length"), InvalidGeometry);
  geo = GuidewayHexapod::paper_type2().geometry();
  geo.strut_length = 0.0;
  CHECK_THROWS_WITH_AS(GuidewayHexapod{geo}, doctest::Contains("strut_length"), InvalidGeometry);
  GuidewayParameters p;
  p.rail_distance = 50.0;
  CHECK_THROWS_WITH_AS(GuidewayHexapod::from_parameters(p), doctest::Contains("rail_distance (d)"), InvalidGeometry);
}
