#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "hexapod/pose.hpp"

namespace hexapod::bindings {

namespace {

Matrix3d rotation_from_object(const py::handle& object, const char* name) {
  const Array a = as_array(object, name);
  if (a.ndim() != 2 || a.shape(0) != 3 || a.shape(1) != 3)
    throw InvalidArgument(std::string(name) + ": expected shape (3, 3); got " + shape_string(a));
  const Matrix3d r = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data());
  if (!r.allFinite() || rotation_defect(r) > 1e-6)
    throw InvalidArgument(std::string(name) + ": not a rotation matrix (non-finite, or not orthonormal with det +1 within 1e-6)");
  return r;
}

py::array_t<double> vector_to_array(const Eigen::VectorXd& v) {
  py::array_t<double> out(v.size());
  Eigen::Map<Eigen::VectorXd>(out.mutable_data(), v.size()) = v;
  return out;
}

py::array_t<double> rotation_to_array(const Matrix3d& r) {
  py::array_t<double> out({3, 3});
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(out.mutable_data()) = r;
  return out;
}

Eigen::Vector4d quaternion_from_object(const py::handle& object) {
  const Array a = as_array(object, "quaternion");
  if (a.ndim() != 1 || a.shape(0) != 4)
    throw InvalidArgument("quaternion: expected shape (4,) as (w, x, y, z); got " + shape_string(a));
  const Eigen::Vector4d q = Eigen::Map<const Eigen::Vector4d>(a.data());
  if (!q.allFinite() || !(q.norm() > 1e-12)) throw InvalidArgument("quaternion: must be finite and non-zero");
  return q;
}

Vector3d finite3(const py::handle& object, const char* name) {
  const Vector3d v = vector3_from_object(object, name);
  if (!v.allFinite()) throw InvalidArgument(std::string(name) + ": must be finite");
  return v;
}

}  // namespace

void bind_pose(py::module_& m) {
  m.def("pose_from_rpy", [](const ArrayLike& t, const ArrayLike& rpy) {
        Pose p;
        p.translation = finite3(t, "translation");
        p.rotation = rotation_from_rpy(finite3(rpy, "rpy"));
        return pose_to_array(p);
      }, py::arg("translation"), py::arg("rpy"),
      "4x4 pose from a translation and roll-pitch-yaw angles (radians): R = Rz(yaw) Ry(pitch) Rx(roll).");
  m.def("rpy_from_pose", [](const ArrayLike& T) {
        const Pose p = pose_from_object(T);
        return py::make_tuple(vector_to_array(p.translation), vector_to_array(rpy_from_rotation(p.rotation)));
      }, py::arg("pose"), "(translation, rpy) of a 4x4 pose; pitch in [-pi/2, pi/2], roll = 0 at gimbal lock.");
  m.def("pose_from_xyz_rpy", [](const ArrayLike& x) { return pose_to_array(pose_from_object(x, "xyz_rpy")); },
        py::arg("xyz_rpy"), "4x4 pose from (x, y, z, roll, pitch, yaw), the paper's X1 vector.");
  m.def("xyz_rpy_from_pose", [](const ArrayLike& T) { return vector_to_array(xyz_rpy_from_pose(pose_from_object(T))); },
        py::arg("pose"));
  m.def("rotation_from_rpy", [](const ArrayLike& rpy) { return rotation_to_array(rotation_from_rpy(finite3(rpy, "rpy"))); },
        py::arg("rpy"));
  m.def("rpy_from_rotation", [](const ArrayLike& R) { return vector_to_array(rpy_from_rotation(rotation_from_object(R, "rotation"))); },
        py::arg("rotation"));
  m.def("pose_from_quaternion", [](const ArrayLike& t, const ArrayLike& q) {
        Pose p;
        p.translation = finite3(t, "translation");
        p.rotation = rotation_from_quaternion(quaternion_from_object(q));
        return pose_to_array(p);
      }, py::arg("translation"), py::arg("quaternion"), "4x4 pose from a translation and a quaternion (w, x, y, z).");
  m.def("quaternion_from_pose", [](const ArrayLike& T) {
        return vector_to_array(quaternion_from_rotation(pose_from_object(T).rotation));
      }, py::arg("pose"), "Unit quaternion (w, x, y, z), w >= 0, of a pose's rotation.");
  m.def("rotation_from_quaternion", [](const ArrayLike& q) { return rotation_to_array(rotation_from_quaternion(quaternion_from_object(q))); },
        py::arg("quaternion"));
  m.def("quaternion_from_rotation", [](const ArrayLike& R) { return vector_to_array(quaternion_from_rotation(rotation_from_object(R, "rotation"))); },
        py::arg("rotation"));
  m.def("pose_from_rotation_vector", [](const ArrayLike& t, const ArrayLike& v) {
        Pose p;
        p.translation = finite3(t, "translation");
        p.rotation = so3_exp(finite3(v, "rotation_vector"));
        return pose_to_array(p);
      }, py::arg("translation"), py::arg("rotation_vector"), "4x4 pose from a translation and a rotation vector (axis * angle).");
  m.def("rotation_vector_from_pose", [](const ArrayLike& T) { return vector_to_array(so3_log(pose_from_object(T).rotation)); },
        py::arg("pose"), "Rotation vector (axis * angle, angle in [0, pi]) of a pose's rotation.");
  m.def("so3_exp", [](const ArrayLike& v) { return rotation_to_array(so3_exp(finite3(v, "rotation_vector"))); },
        py::arg("rotation_vector"));
  m.def("so3_log", [](const ArrayLike& R) { return vector_to_array(so3_log(rotation_from_object(R, "rotation"))); },
        py::arg("rotation"));
  m.def("pose_error", [](const ArrayLike& a, const ArrayLike& b) {
        return vector_to_array(pose_error(pose_from_object(a, "a"), pose_from_object(b, "b")));
      }, py::arg("a"), py::arg("b"), "Twist (ta - tb, log(Ra Rb^T)) from b to a, base frame.");
  m.def("retract", [](const ArrayLike& T, const ArrayLike& twist) {
        const Array a = as_array(twist, "twist");
        if (a.ndim() != 1 || a.shape(0) != 6) throw InvalidArgument("twist: expected shape (6,) as (v, w); got " + shape_string(a));
        const Vector6d x = Eigen::Map<const Vector6d>(a.data());
        if (!x.allFinite()) throw InvalidArgument("twist: must be finite");
        return pose_to_array(retract(pose_from_object(T), x));
      }, py::arg("pose"), py::arg("twist"), "Applies a base-frame twist (v, w): (t + v, exp(w) R).");
}

}  // namespace hexapod::bindings
