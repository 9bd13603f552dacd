#pragma once
// numpy <-> Eigen conversions shared by the bind_*.cpp files. Bad input raises hexapod.HexapodError
// (every std::invalid_argument is translated to it in module.cpp) with a message naming the argument.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cmath>
#include <string>
#include <vector>

#include "hexapod/pose.hpp"
#include "hexapod/status.hpp"
#include "hexapod/types.hpp"

namespace hexapod::bindings {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Accepts every object: the bindings check arrays themselves (as_array) so that errors name the argument.
inline bool accept_any_object(PyObject*) { return true; }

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
/// A pose restored from a pickled 4x4 array as it is (no rigidity check: a failed solve's last iterate
/// comes back bit for bit). Only the shape is checked.
Pose pose_from_state(const py::handle& object, const char* name);
/// A pose as a new 4x4 numpy array.
py::array_t<double> pose_to_array(const Pose& pose);

/// A batch of poses: (4,4), (N,4,4), (6,) or (N,6). `single` tells whether one pose was given.
/// read() is inline: it is the per-pose hot path of every batch loop (run with the GIL released).
struct PoseBatch {
  Array data;
  const double* values = nullptr;  ///< data.data(), fetched once
  py::ssize_t count = 0;
  bool single = false;
  bool matrices = true;  ///< 4x4 matrices (else xyz + rpy rows)
  /// Pose k; returns false (and leaves `pose` untouched) when it is not finite or not rigid.
  bool read(py::ssize_t k, Pose& pose) const noexcept {
    const double* p = values + k * (matrices ? 16 : 6);
    if (matrices) {
      if (!is_rigid_row_major(p)) return false;
      // Straight from the row-major buffer into the column-major pose.
      pose.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>, 0, Eigen::OuterStride<4>>(p);
      pose.translation << p[3], p[7], p[11];
      return true;
    }
    const Eigen::Map<const Vector6d> x(p);
    if (!x.allFinite()) return false;
    pose = pose_from_xyz_rpy(x);
    return true;
  }

  /// Rigid within 1e-6: last row (0, 0, 0, 1), R R^T = I (the same as R^T R = I, and the rows are
  /// contiguous) and det R = 1, finite translation. Every test is `|d| <= tolerance`, which a NaN
  /// fails; `&` instead of `&&` keeps the hot loop free of branches.
  static bool is_rigid_row_major(const double* p) noexcept {
    constexpr double tolerance = 1e-6;
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>, 0, Eigen::OuterStride<4>> R(p);
    const Eigen::Matrix3d gram_defect = R * R.transpose() - Eigen::Matrix3d::Identity();
    const Eigen::Vector4d last_row_defect(p[12], p[13], p[14], p[15] - 1.0);
    return (gram_defect.array().abs() <= tolerance).all() & (last_row_defect.array().abs() <= tolerance).all() &
           (std::abs(R.determinant() - 1.0) <= tolerance) & std::isfinite(p[3]) & std::isfinite(p[7]) &
           std::isfinite(p[11]);
  }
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
py::array_t<double> vector3_to_array(const Vector3d& vector);

/// Shape of a result: `single` drops the leading N.
std::vector<py::ssize_t> batch_shape(const PoseBatch& batch, std::vector<py::ssize_t> tail);

/// Raises InvalidArgument naming pose k of the batch.
[[noreturn]] void throw_bad_pose(const char* name, py::ssize_t k, bool single);

/// `object` as a T, or a TypeError naming the argument and what it takes, e.g.
/// "options: expected FkOptions or None, got dict" (pybind11's own cast_error is a RuntimeError).
template <class T>
T cast_argument(const py::handle& object, const char* name, const char* expected) {
  try {
    return object.cast<T>();
  } catch (const py::cast_error&) {
    throw py::type_error(std::string(name) + ": expected " + expected + ", got " +
                         std::string(py::str(py::type::handle_of(object).attr("__name__"))));
  }
}

/// The Python member of a native enum's `value`, looked up in the class's _value2member_map_
/// (fetched once per enum type): ~30 ns, where py::cast calls the Enum class (~400 ns, a visible
/// share of reading result.status after a 1 us solve). Falls back to py::cast.
template <class E>
py::object enum_member(E value) {
  PYBIND11_CONSTINIT static py::gil_safe_call_once_and_store<py::object> storage;
  const py::object& members =
      storage.call_once_and_store_result([value] { return py::type::handle_of(py::cast(value)).attr("_value2member_map_"); })
          .get_stored();
  const py::int_ key(static_cast<long>(value));
  if (PyObject* member = PyDict_GetItemWithError(members.ptr(), key.ptr())) return py::reinterpret_borrow<py::object>(member);
  PyErr_Clear();
  return py::cast(value);
}

}  // namespace hexapod::bindings

/// HEXAPOD_TYPED_OBJECT(Class, "hint"): a py::object argument or result that the binding checks
/// itself (any object loads), shown as `hint` in signatures and stubs. Use at global scope.
#define HEXAPOD_TYPED_OBJECT(Class, hint)                                        \
  namespace hexapod::bindings {                                                  \
  class Class : public py::object {                                              \
   public:                                                                       \
    PYBIND11_OBJECT_DEFAULT(Class, py::object, accept_any_object)                \
  };                                                                             \
  }                                                                              \
  template <>                                                                    \
  struct pybind11::detail::handle_type_name<hexapod::bindings::Class> {          \
    static constexpr auto name = pybind11::detail::const_name(hint);             \
  };

/// An array argument: anything numpy turns into an array (list, tuple, ndarray), converted by
/// as_array() and friends so that errors name the argument.
HEXAPOD_TYPED_OBJECT(ArrayLike, "numpy.typing.ArrayLike")
/// The same, where None means "not given".
HEXAPOD_TYPED_OBJECT(OptionalArrayLike, "numpy.typing.ArrayLike | None")
/// A number or None, checked by the binding (a wrong type raises HexapodError naming the argument).
HEXAPOD_TYPED_OBJECT(OptionalFloat, "float | None")
/// FkOptions or None, checked by the binding (a wrong type raises TypeError naming the argument).
HEXAPOD_TYPED_OBJECT(OptionalFkOptions, "hexapod._core.FkOptions | None")
/// Members of the result enums as enum_member() returns them, typed for the signatures and stubs.
HEXAPOD_TYPED_OBJECT(StatusMember, "hexapod._core.Status")
HEXAPOD_TYPED_OBJECT(TrackStatusMember, "hexapod._core.TrackStatus")
