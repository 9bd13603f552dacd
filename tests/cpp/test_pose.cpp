#include <doctest/doctest.h>

#include <cmath>
#include <hexapod/pose.hpp>

#include "test_support.hpp"

using namespace hexapod;

TEST_CASE("rpy follows the paper: R = Rz(yaw) Ry(pitch) Rx(roll), fixed axes") {
  const double r = 0.3, p = -0.4, y = 1.1;
  const Matrix3d expected = Eigen::AngleAxisd(y, Vector3d::UnitZ()).toRotationMatrix() *
                            Eigen::AngleAxisd(p, Vector3d::UnitY()).toRotationMatrix() *
                            Eigen::AngleAxisd(r, Vector3d::UnitX()).toRotationMatrix();
  CHECK((rotation_from_rpy(Vector3d(r, p, y)) - expected).norm() < 1e-15);
  CHECK((rpy_from_rotation(expected) - Vector3d(r, p, y)).norm() < 1e-14);
}

TEST_CASE("rpy round trips, including angles beyond +-pi and gimbal-lock neighbourhoods") {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> wide(-3.0 * M_PI, 3.0 * M_PI), tiny(-1e-9, 1e-9);
  const int n = test::sample_count(2000);
  for (int k = 0; k < n; ++k) {
    Vector3d rpy(wide(rng), wide(rng), wide(rng));
    if (k % 4 == 1) rpy.y() = M_PI / 2 + tiny(rng);   // near gimbal lock
    if (k % 4 == 2) rpy.y() = -M_PI / 2 + tiny(rng);
    if (k % 4 == 3) rpy.y() = (k % 8 == 3 ? 1 : -1) * M_PI / 2;  // exactly at it
    const Matrix3d R = rotation_from_rpy(rpy);
    const Vector3d back = rpy_from_rotation(R);
    CHECK((rotation_from_rpy(back) - R).cwiseAbs().maxCoeff() < 1e-14);  // near lock only R is defined
    CHECK(std::abs(back.y()) <= M_PI / 2 + 1e-12);
    CHECK(std::abs(back.x()) <= M_PI + 1e-12);
    CHECK(std::abs(back.z()) <= M_PI + 1e-12);
    if (k % 4 == 0 && std::abs(std::cos(rpy.y())) > 0.1) {  // away from the lock the angles come back
      CHECK((rotation_from_rpy(back) - rotation_from_rpy(Vector3d(std::remainder(rpy.x(), 2 * M_PI), std::remainder(rpy.y(), 2 * M_PI), std::remainder(rpy.z(), 2 * M_PI)))).norm() < 1e-13);
    }
  }
}

TEST_CASE("quaternions and rotation vectors round trip; the log is accurate near 0 and pi") {
  std::mt19937_64 rng(2);
  const int n = test::sample_count(2000);
  for (int k = 0; k < n; ++k) {
    const Matrix3d R = test::random_rotation(rng);
    const Eigen::Vector4d q = quaternion_from_rotation(R);
    CHECK(q[0] >= 0.0);
    CHECK(std::abs(q.norm() - 1.0) < 1e-14);
    CHECK((rotation_from_quaternion(q) - R).cwiseAbs().maxCoeff() < 1e-14);
    const Vector3d v = so3_log(R);
    CHECK(v.norm() <= M_PI + 1e-12);
    CHECK((so3_exp(v) - R).cwiseAbs().maxCoeff() < 1e-13);
  }
  for (double angle : {0.0, 1e-12, 1e-7, 1.0, M_PI - 1e-7, M_PI}) {
    const Vector3d axis = Vector3d(1, -2, 0.5).normalized();
    const Vector3d v = so3_log(so3_exp(angle * axis));
    CHECK(std::abs(v.norm() - angle) < 1e-12);
    if (angle > 0.0 && angle < M_PI) CHECK((v.normalized() - axis).norm() < 1e-6);
  }
}

TEST_CASE("pose algebra: inverse, composition, retract and pose_error agree") {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 200; ++k) {
    Pose a, b;
    a.rotation = test::random_rotation(rng), a.translation = Vector3d::Random();
    b.rotation = test::random_rotation(rng), b.translation = Vector3d::Random();
    const Pose identity = a * a.inverse();
    CHECK((identity.rotation - Matrix3d::Identity()).norm() < 1e-14);
    CHECK(identity.translation.norm() < 1e-14);
    const Vector3d x(0.1, -0.2, 0.3);
    CHECK(((a * b).transform(x) - a.transform(b.transform(x))).norm() < 1e-14);
    CHECK(((a * b).matrix() - a.matrix() * b.matrix()).norm() < 1e-14);
    const Pose c = retract(b, pose_error(a, b));
    CHECK(pose_error(c, a).norm() < 1e-13);
  }
}

TEST_CASE("rigid-matrix check rejects what is not a pose") {
  Eigen::Matrix4d m = Pose::identity().matrix();
  CHECK(is_rigid_matrix(m));
  m(3, 0) = 1.0;
  CHECK_FALSE(is_rigid_matrix(m));
  m = Pose::identity().matrix();
  m(0, 0) = 2.0;
  CHECK_FALSE(is_rigid_matrix(m));
  m = Pose::identity().matrix();
  m(0, 0) = -1.0;  // a reflection: det = -1
  CHECK_FALSE(is_rigid_matrix(m));
  m = Pose::identity().matrix();
  m(1, 3) = std::nan("");
  CHECK_FALSE(is_rigid_matrix(m));
  CHECK((nearest_rotation(rotation_from_rpy(Vector3d(0.1, 0.2, 0.3)) * 1.001) -
         rotation_from_rpy(Vector3d(0.1, 0.2, 0.3))).norm() < 1e-12);
}
