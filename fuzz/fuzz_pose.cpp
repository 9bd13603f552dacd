// Fuzz target: the pose helpers every binding call goes through (matrix checks, rpy, quaternions,
// SO(3) exp/log, retract, pose_error). Contract: finite input -> finite output; round trips hold
// for rotations; is_rigid_matrix() accepts only what pose_from_matrix() can use.
#include <cmath>

#include "contracts.hpp"
#include "hexapod/pose.hpp"

using namespace hexapod;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  hexapod::fuzz::FuzzInput in(data, size);
  const Vector3d rpy(in.number(-4, 4), in.number(-2, 2), in.number(-4, 4));
  const Matrix3d R = rotation_from_rpy(rpy);
  if (rpy.allFinite()) {
    HEXAPOD_FUZZ_CHECK(R.allFinite() && rotation_defect(R) < 1e-12);
    const Vector3d back = rpy_from_rotation(R);
    HEXAPOD_FUZZ_CHECK(back.allFinite() && (rotation_from_rpy(back) - R).cwiseAbs().maxCoeff() < 1e-9);
    const Vector3d v = so3_log(R);
    HEXAPOD_FUZZ_CHECK(v.allFinite() && v.norm() <= M_PI + 1e-12);
    HEXAPOD_FUZZ_CHECK((so3_exp(v) - R).cwiseAbs().maxCoeff() < 1e-9);
    const Eigen::Vector4d qt = quaternion_from_rotation(R);
    HEXAPOD_FUZZ_CHECK(qt.allFinite() && qt[0] >= 0.0 && std::abs(qt.norm() - 1.0) < 1e-12);
    HEXAPOD_FUZZ_CHECK((rotation_from_quaternion(qt) - R).cwiseAbs().maxCoeff() < 1e-9);
  }
  const Eigen::Vector4d quat(in.number(-1, 1), in.number(-1, 1), in.number(-1, 1), in.number(-1, 1));
  const Matrix3d Rq = rotation_from_quaternion(quat);
  if (quat.allFinite()) HEXAPOD_FUZZ_CHECK(Rq.allFinite() && rotation_defect(Rq) < 1e-9);

  const Vector3d w(in.number(-10, 10), in.number(-10, 10), in.number(-10, 10));
  const Matrix3d E = so3_exp(w);
  if (w.allFinite()) {
    HEXAPOD_FUZZ_CHECK(E.allFinite() && rotation_defect(E) < 1e-9);
    HEXAPOD_FUZZ_CHECK((so3_exp(so3_log(E)) - E).cwiseAbs().maxCoeff() < 1e-8);
  }

  // An arbitrary 4x4 matrix: rigid ones round-trip, others are rejected; nothing crashes.
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  const uint8_t mode = in.byte() % 3;
  if (mode == 0) {
    M.topLeftCorner<3, 3>() = R;
  } else if (mode == 1) {
    for (int i = 0; i < 16; ++i) M(i / 4, i % 4) = in.number(-1.5, 1.5);
  } else {
    M.topLeftCorner<3, 3>() = R + 1e-7 * Matrix3d::Constant(in.number(-1, 1));
  }
  M.topRightCorner<3, 1>() = Vector3d(in.number(-1e3, 1e3), in.number(-1e3, 1e3), in.number(-1e3, 1e3));
  if (is_rigid_matrix(M)) {
    HEXAPOD_FUZZ_CHECK(M.allFinite());
    const Pose P = pose_from_matrix(M);
    HEXAPOD_FUZZ_CHECK(P.is_finite() && rotation_defect(P.rotation) < 1e-5);
    const Matrix3d N = nearest_rotation(P.rotation);
    HEXAPOD_FUZZ_CHECK(N.allFinite() && rotation_defect(N) < 1e-12);
    const Vector6d twist = (Vector6d() << in.number(-1, 1), in.number(-1, 1), in.number(-1, 1), in.number(-3, 3),
                            in.number(-3, 3), in.number(-3, 3)).finished();
    if (twist.allFinite()) {
      Pose Q = P;
      Q.rotation = N;
      const Pose moved = retract(Q, twist);
      HEXAPOD_FUZZ_CHECK(moved.rotation.allFinite() && rotation_defect(moved.rotation) < 1e-9);
      if (Q.translation.cwiseAbs().maxCoeff() > 1e300 || twist.cwiseAbs().maxCoeff() > 1e300) return 0;  // t + v may overflow
      HEXAPOD_FUZZ_CHECK(moved.is_finite());
      const Vector6d e = pose_error(moved, Q);
      HEXAPOD_FUZZ_CHECK(e.allFinite());
      HEXAPOD_FUZZ_CHECK(pose_error(retract(Q, e), moved).norm() < 1e-6 * (1.0 + Q.translation.norm()));
    }
  } else if (M.allFinite() && M.row(3) == Eigen::RowVector4d(0, 0, 0, 1)) {
    HEXAPOD_FUZZ_CHECK(!(rotation_defect(M.topLeftCorner<3, 3>()) <= 1e-6));  // NaN: rejected too
  }
  return 0;
}
