#include "convert.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace hexapod::bindings {

Array as_array(const py::handle& object, const char* name) {
  if (object.is_none()) throw InvalidArgument(std::string(name) + ": expected an array of numbers, got None");
  // An aligned, C-contiguous float64 array is used as it is (PyArray_FromAny costs ~0.2 us a call
  // even when it has nothing to convert: the per-call overhead of fk.solve and tracker.update).
  // Exactly ndarray: a subclass is converted to a base-class array as before.
  if (Py_TYPE(object.ptr()) == py::detail::npy_api::get().PyArray_Type_ && Array::check_(object) &&
      py::detail::check_flags(object.ptr(), py::detail::npy_api::NPY_ARRAY_ALIGNED_))
    return py::reinterpret_borrow<Array>(object);
  // Complex input would be cast to its real part (numpy only warns): refuse it instead.
  if (py::isinstance<py::array>(object) && py::reinterpret_borrow<py::array>(object).dtype().kind() == 'c')
    throw InvalidArgument(std::string(name) + ": expected real numbers, got a complex array");
  Array array = Array::ensure(object);
  if (!array) {
    // pybind11 cleared the reason. Out of memory (or Ctrl-C) while converting is not "not numbers":
    // convert once more through numpy (failures only) to say so, or to keep that exception.
    try {
      py::module_::import("numpy").attr("asarray")(object, "float64");
    } catch (py::error_already_set& error) {
      if (error.matches(PyExc_MemoryError)) {
        const py::ssize_t size = py::isinstance<py::array>(object) ? py::reinterpret_borrow<py::array>(object).size() : -1;
        const std::string what = std::string(name) + ": out of memory while converting the input to a float64 array" +
                                 (size >= 0 ? " of " + std::to_string(size) + " numbers" : std::string());
        PyErr_SetString(PyExc_MemoryError, what.c_str());
        throw py::error_already_set();
      }
      if (!error.matches(PyExc_TypeError) && !error.matches(PyExc_ValueError)) throw;
    }
    PyErr_Clear();
    throw InvalidArgument(std::string(name) + ": expected an array of numbers, got " +
                          std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
  return array;
}

std::string shape_string(const Array& array) {
  std::ostringstream s;
  s << "(";
  for (py::ssize_t i = 0; i < array.ndim(); ++i) s << (i ? ", " : "") << array.shape(i);
  s << (array.ndim() == 1 ? ",)" : ")");
  return s.str();
}

void throw_bad_pose(const char* name, py::ssize_t k, bool single) {
  std::ostringstream s;
  s << name;
  if (!single) s << "[" << k << "]";
  s << ": not a valid pose (non-finite entries, or a 4x4 matrix that is not rigid: last row must be "
       "(0, 0, 0, 1) and the rotation orthonormal with det +1 within 1e-6)";
  throw InvalidArgument(s.str());
}

PoseBatch pose_batch(const py::handle& object, const char* name) {
  PoseBatch batch;
  batch.data = as_array(object, name);
  batch.values = batch.data.data();
  const Array& a = batch.data;
  if (a.ndim() == 2 && a.shape(0) == 4 && a.shape(1) == 4) {
    batch.single = true, batch.count = 1;
  } else if (a.ndim() == 3 && a.shape(1) == 4 && a.shape(2) == 4) {
    batch.count = a.shape(0);
  } else if (a.ndim() == 1 && a.shape(0) == 6) {
    batch.single = true, batch.matrices = false, batch.count = 1;
  } else if (a.ndim() == 2 && a.shape(1) == 6) {
    batch.matrices = false, batch.count = a.shape(0);
  } else {
    throw InvalidArgument(std::string(name) + ": expected shape (4, 4), (N, 4, 4), (6,) or (N, 6) "
                          "[x, y, z, roll, pitch, yaw]; got " + shape_string(a));
  }
  return batch;
}

Pose pose_from_object(const py::handle& object, const char* name) {
  const PoseBatch batch = pose_batch(object, name);
  if (!batch.single)
    throw InvalidArgument(std::string(name) + ": expected one pose, shape (4, 4) or (6,); got " +
                          shape_string(batch.data));
  Pose pose;
  if (!batch.read(0, pose)) throw_bad_pose(name, 0, true);
  return pose;
}

Pose pose_from_state(const py::handle& object, const char* name) {
  const Array a = as_array(object, name);
  if (a.ndim() != 2 || a.shape(0) != 4 || a.shape(1) != 4)
    throw InvalidArgument(std::string(name) + ": expected shape (4, 4); got " + shape_string(a));
  const Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>> m(a.data());
  Pose pose;
  pose.rotation = m.topLeftCorner<3, 3>();
  pose.translation = m.topRightCorner<3, 1>();
  return pose;
}

py::array_t<double> pose_to_array(const Pose& pose) {
  py::array_t<double> out({4, 4});
  Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(out.mutable_data()) = pose.matrix();
  return out;
}

LegVector legs_from_object(const py::handle& object, const char* name) {
  const Array a = as_array(object, name);
  if (a.ndim() != 1 || a.shape(0) != kNumLegs)
    throw InvalidArgument(std::string(name) + ": expected shape (6,), one value per leg; got " + shape_string(a));
  return Eigen::Map<const LegVector>(a.data());
}

Anchors anchors_from_object(const py::handle& object, const char* name) {
  const Array a = as_array(object, name);
  if (a.ndim() != 2 || a.shape(0) != kNumLegs || a.shape(1) != 3)
    throw InvalidArgument(std::string(name) + ": expected shape (6, 3), one row per leg; got " + shape_string(a));
  return Eigen::Map<const Eigen::Matrix<double, 3, kNumLegs>>(a.data());  // row-major (6,3) == col-major 3x6
}

py::array_t<double> anchors_to_array(const Anchors& anchors) {
  py::array_t<double> out({kNumLegs, 3});
  Eigen::Map<Anchors>(out.mutable_data()) = anchors;
  return out;
}

py::array_t<double> legs_to_array(const LegVector& legs) {
  py::array_t<double> out(kNumLegs);
  Eigen::Map<LegVector>(out.mutable_data()) = legs;
  return out;
}

py::array_t<double> matrix6_to_array(const Matrix6d& matrix) {
  py::array_t<double> out({6, 6});
  Eigen::Map<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(out.mutable_data()) = matrix;
  return out;
}

Vector3d vector3_from_object(const py::handle& object, const char* name) {
  const Array a = as_array(object, name);
  if (a.ndim() != 1 || a.shape(0) != 3)
    throw InvalidArgument(std::string(name) + ": expected shape (3,); got " + shape_string(a));
  return Eigen::Map<const Vector3d>(a.data());
}

py::array_t<double> vector3_to_array(const Vector3d& vector) {
  py::array_t<double> out(3);
  Eigen::Map<Vector3d>(out.mutable_data()) = vector;
  return out;
}

std::vector<py::ssize_t> batch_shape(const PoseBatch& batch, std::vector<py::ssize_t> tail) {
  if (!batch.single) tail.insert(tail.begin(), batch.count);
  return tail;
}

}  // namespace hexapod::bindings
