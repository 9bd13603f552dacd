#include "hexapod/pose.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <limits>

#include "safe_norm.hpp"

namespace hexapod {

Pose Pose::inverse() const noexcept {
  Pose out;
  out.rotation = rotation.transpose();
  out.translation = -(out.rotation * translation);
  return out;
}

Pose Pose::operator*(const Pose& other) const noexcept {
  Pose out;
  out.rotation = rotation * other.rotation;
  out.translation = rotation * other.translation + translation;
  return out;
}

Eigen::Matrix4d Pose::matrix() const noexcept {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation;
  m.topRightCorner<3, 1>() = translation;
  return m;
}

Pose pose_from_matrix(const Eigen::Matrix4d& matrix) noexcept {
  Pose out;
  out.rotation = matrix.topLeftCorner<3, 3>();
  out.translation = matrix.topRightCorner<3, 1>();
  return out;
}

double rotation_defect(const Matrix3d& rotation) noexcept {
  const double orthogonality = (rotation.transpose() * rotation - Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double defect = orthogonality + std::abs(rotation.determinant() - 1.0);
  // Finite entries near 1e300 overflow to inf - inf in the determinant: NaN would pass every
  // "defect > tolerance" check (found by fuzz_move_validation), so NaN reads as infinitely far.
  return std::isnan(defect) ? std::numeric_limits<double>::infinity() : defect;
}

bool is_rigid_matrix(const Eigen::Matrix4d& matrix, double tolerance) noexcept {
  if (!matrix.allFinite()) return false;
  const Eigen::RowVector4d last_row(0.0, 0.0, 0.0, 1.0);
  if ((matrix.row(3) - last_row).cwiseAbs().maxCoeff() > tolerance) return false;
  return rotation_defect(matrix.topLeftCorner<3, 3>()) <= tolerance;
}

Matrix3d nearest_rotation(const Matrix3d& matrix) noexcept {
  Eigen::JacobiSVD<Matrix3d> svd(matrix, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Matrix3d d = Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

Matrix3d rotation_from_rpy(const Vector3d& rpy) noexcept {
  return (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

Vector3d rpy_from_rotation(const Matrix3d& r) noexcept {
  // R = Rz(y) Ry(p) Rx(r). Yaw from the first column, then Rz(-yaw) R = Ry(p) Rx(r) gives pitch and roll
  // from entries of order one, so R is reproduced to rounding even next to gimbal lock, where yaw
  // itself is ill-defined (at |pitch| = pi/2 exactly, yaw = 0 and roll carries the rotation).
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const Matrix3d rest = Eigen::AngleAxisd(-yaw, Vector3d::UnitZ()).toRotationMatrix() * r;
  const double pitch = std::atan2(-rest(2, 0), rest(0, 0));
  const double roll = std::atan2(-rest(1, 2), rest(1, 1));
  return Vector3d(roll, pitch, yaw);
}

Pose pose_from_xyz_rpy(const Vector6d& xyz_rpy) noexcept {
  Pose out;
  out.translation = xyz_rpy.head<3>();
  out.rotation = rotation_from_rpy(xyz_rpy.tail<3>());
  return out;
}

Vector6d xyz_rpy_from_pose(const Pose& pose) noexcept {
  Vector6d out;
  out << pose.translation, rpy_from_rotation(pose.rotation);
  return out;
}

Matrix3d rotation_from_quaternion(const Eigen::Vector4d& wxyz) noexcept {
  // Scale by the largest entry first: the norm of a tiny (denormal) quaternion is too coarse to
  // divide by, and that of a huge one overflows.
  if (!wxyz.allFinite()) return Matrix3d::Identity();
  const double scale = wxyz.cwiseAbs().maxCoeff();
  if (!(scale > 0.0)) return Matrix3d::Identity();
  const Eigen::Vector4d u = wxyz / scale;
  const double norm = u.norm();
  const Eigen::Quaterniond q(u[0] / norm, u[1] / norm, u[2] / norm, u[3] / norm);
  return q.toRotationMatrix();
}

Eigen::Vector4d quaternion_from_rotation(const Matrix3d& rotation) noexcept {
  Eigen::Quaterniond q(rotation);
  q.normalize();
  Eigen::Vector4d out(q.w(), q.x(), q.y(), q.z());
  return out[0] < 0.0 ? Eigen::Vector4d(-out) : out;
}

Matrix3d skew(const Vector3d& v) noexcept {
  Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

Matrix3d so3_exp(const Vector3d& w) noexcept {
  const double theta2 = w.squaredNorm();
  const Matrix3d k = skew(w);
  double a, b;  // R = I + a [w]x + b [w]x^2
  if (theta2 < 1e-12) {
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  } else if (!(theta2 < 1e16)) {
    // Huge angles (or an overflowing theta2): unit axis and the angle reduced modulo 2 pi, so the
    // result stays a rotation; NaN/Inf input gives NaN.
    const double scale = w.cwiseAbs().maxCoeff();
    if (!std::isfinite(scale)) return Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
    const Vector3d scaled = w / scale;
    const double n = scaled.norm(), theta = scale * n;
    const Matrix3d axis = skew(scaled / n);
    // Beyond 1e308 the angle is meaningless anyway (its ulp exceeds 2 pi); any rotation about the axis is as good.
    const double angle = std::isfinite(theta) ? std::fmod(theta, 2.0 * M_PI) : std::fmod(std::fmod(scale, 2.0 * M_PI) * n, 2.0 * M_PI);
    return Matrix3d::Identity() + std::sin(angle) * axis + (1.0 - std::cos(angle)) * (axis * axis);
  } else {
    const double theta = std::sqrt(theta2);
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  }
  return Matrix3d::Identity() + a * k + b * (k * k);
}

Vector3d so3_log(const Matrix3d& rotation) noexcept {
  // Through the quaternion: Eigen's conversion is stable for every angle, including pi.
  Eigen::Quaterniond q(rotation);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Vector3d v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v / q.w();  // angle ~ 2 s / w; avoids 0/0
  return (2.0 * std::atan2(s, q.w()) / s) * v;
}

Pose retract(const Pose& pose, const Vector6d& twist) noexcept {
  Pose out;
  out.translation = pose.translation + twist.head<3>();
  out.rotation = so3_exp(twist.tail<3>()) * pose.rotation;
  return out;
}

Vector6d pose_error(const Pose& a, const Pose& b) noexcept {
  Vector6d out;
  out << a.translation - b.translation, so3_log(a.rotation * b.rotation.transpose());
  return out;
}

}  // namespace hexapod
