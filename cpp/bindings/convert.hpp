#pragma once
// numpy <-> Eigen conversions shared by the bind_*.cpp files. Bad input raises hexapod.HexapodError
// (every std::invalid_argument is translated to it in module.cpp) with a message naming the argument.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"
#include "hexapod/types.hpp"

namespace hexapod::bindings {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Raised for bad arguments in the bindings; becomes hexapod.HexapodError.
class InvalidArgument : public std::invalid_argument {
 public:
  explicit InvalidArgument(const std::string& message) : std::invalid_argument(message) {}
};

/// Any array-like as a C-contiguous float64 array; raises InvalidArgument when not numeric.
Array as_array(const py::handle& object, const char* name);
std::string shape_string(const Array& array);

/// A pose: a 4x4 homogeneous matrix (rigid within 1e-6) or (x, y, z, roll, pitch, yaw).
Pose pose_from_object(const py::handle& object, const char* name = "pose");
/// A pose as a new 4x4 numpy array.
py::array_t<double> pose_to_array(const Pose& pose);

/// A batch of poses: (4,4), (N,4,4), (6,) or (N,6). `single` tells whether one pose was given.
/// Reading happens in C++ with the GIL released by the caller-supplied loop; see for_each_pose().
struct PoseBatch {
  Array data;
  py::ssize_t count = 0;
  bool single = false;
  bool matrices = true;  ///< 4x4 matrices (else xyz + rpy rows)
  /// Pose k; returns false (and leaves `pose` untouched) when it is not finite or not rigid.
  bool read(py::ssize_t k, Pose& pose) const noexcept;
};
PoseBatch pose_batch(const py::handle& object, const char* name = "poses");

/// Six values, one per leg: shape (6,).
LegVector legs_from_object(const py::handle& object, const char* name);
/// Anchors given as (6, 3) rows (Python convention) -> 3x6 columns (C++ convention).
Anchors anchors_from_object(const py::handle& object, const char* name);
py::array_t<double> anchors_to_array(const Anchors& anchors);
py::array_t<double> legs_to_array(const LegVector& legs);
py::array_t<double> matrix6_to_array(const Matrix6d& matrix);
Vector3d vector3_from_object(const py::handle& object, const char* name);

/// Shape of a result: `single` drops the leading N.
std::vector<py::ssize_t> batch_shape(const PoseBatch& batch, std::vector<py::ssize_t> tail);

/// Raises InvalidArgument naming pose k of the batch.
[[noreturn]] void throw_bad_pose(const char* name, py::ssize_t k, bool single);

}  // namespace hexapod::bindings
