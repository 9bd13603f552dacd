#include <pybind11/pybind11.h>

#include "batch.hpp"
#include "convert.hpp"
#include "hexapod/constraints.hpp"
#include "hexapod/metrics.hpp"
#include "metrics_result.hpp"
#include "value_class.hpp"

namespace hexapod::bindings {

namespace {

Matrix6d matrix6_from_array(const double* data) { return Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(data); }

JointLimits joint_limits_from(double base_half_angle, double platform_half_angle, const OptionalArrayLike& base_axes,
                              const OptionalArrayLike& platform_axes, double strut_diameter) {
  JointLimits limits;
  limits.base_half_angle = base_half_angle;
  limits.platform_half_angle = platform_half_angle;
  if (!base_axes.is_none()) limits.base_axes = anchors_from_object(base_axes, "base_axes");
  if (!platform_axes.is_none()) limits.platform_axes = anchors_from_object(platform_axes, "platform_axes");
  limits.strut_diameter = strut_diameter;
  validate_joint_limits(limits);
  return limits;
}

}  // namespace

void bind_metrics(py::module_& m) {
  bind_metrics_result(m);  // KinematicMetrics: one pose or N poses (metrics_result.hpp)

  m.def("kinematic_metrics", [](const ArrayLike& J, double characteristic_length) {
        if (!(characteristic_length > 0.0) || !std::isfinite(characteristic_length))
          throw InvalidArgument("characteristic_length must be finite and > 0 (got " + std::to_string(characteristic_length) + ")");
        const Array a = as_array(J, "jacobian");
        const bool single = a.ndim() == 2 && a.shape(0) == 6 && a.shape(1) == 6;
        if (!single && !(a.ndim() == 3 && a.shape(1) == 6 && a.shape(2) == 6))
          throw InvalidArgument("jacobian: expected shape (6, 6) or (N, 6, 6); got " + shape_string(a));
        if (single) {
          const Matrix6d M = matrix6_from_array(a.data());
          if (!M.allFinite()) throw InvalidArgument("jacobian: must be finite");
          return metrics_result(kinematic_metrics(M, characteristic_length));
        }
        const py::ssize_t n = a.shape(0);
        py::array_t<double> sv({n, py::ssize_t(6)}), kappa(n), smin(n), smax(n), manip(n);
        {
          py::gil_scoped_release release;
          for (py::ssize_t k = 0; k < n; ++k) {
            const KinematicMetrics r = kinematic_metrics(matrix6_from_array(a.data() + 36 * k), characteristic_length);
            Eigen::Map<Vector6d>(sv.mutable_data() + 6 * k) = r.singular_values;
            kappa.mutable_data()[k] = r.condition_number, smin.mutable_data()[k] = r.sigma_min;
            smax.mutable_data()[k] = r.sigma_max, manip.mutable_data()[k] = r.manipulability;
          }
        }
        return metrics_result(sv, kappa, smin, smax, manip);
      }, py::arg("jacobian"), py::arg("characteristic_length") = 1.0,
      "KinematicMetrics of a (6,6) Jacobian (fields: floats), or of (N,6,6) Jacobians (fields: arrays with N rows). The rotational columns are divided by\n"
      "characteristic_length first (1.0 = raw Jacobian); non-finite rows of a batch give NaN.");

  py::class_<JointLimits> limits(m, "JointLimits", "Joint cones (half-angles in radians, axes (6,3)) and strut diameter.");
  limits
      .def(py::init(&joint_limits_from), py::arg("base_half_angle") = kNoJointLimit,
           py::arg("platform_half_angle") = kNoJointLimit, py::arg("base_axes") = py::none(),
           py::arg("platform_axes") = py::none(), py::arg("strut_diameter") = 0.0,
           "Axes default to +z (base) and -z (platform) for every joint; a half-angle of pi switches a cone off.")
      .def_readonly("base_half_angle", &JointLimits::base_half_angle)
      .def_readonly("platform_half_angle", &JointLimits::platform_half_angle)
      .def_readonly("strut_diameter", &JointLimits::strut_diameter)
      .def_property_readonly("base_axes", [](const JointLimits& l) { return anchors_to_array(l.base_axes); })
      .def_property_readonly("platform_axes", [](const JointLimits& l) { return anchors_to_array(l.platform_axes); })
      .def(py::pickle(
          [](const JointLimits& l) {  // state = the constructor's arguments
            return py::dict(py::arg("base_half_angle") = l.base_half_angle,
                            py::arg("platform_half_angle") = l.platform_half_angle,
                            py::arg("base_axes") = anchors_to_array(l.base_axes),
                            py::arg("platform_axes") = anchors_to_array(l.platform_axes),
                            py::arg("strut_diameter") = l.strut_diameter);
          },
          [](const py::dict& d) {
            return joint_limits_from(d["base_half_angle"].cast<double>(), d["platform_half_angle"].cast<double>(),
                                     d["base_axes"], d["platform_axes"], d["strut_diameter"].cast<double>());
          }));
  def_eq(limits, [](const JointLimits& a, const JointLimits& b) {
    return a.base_half_angle == b.base_half_angle && a.platform_half_angle == b.platform_half_angle &&
           a.base_axes == b.base_axes && a.platform_axes == b.platform_axes && a.strut_diameter == b.strut_diameter;
  });
  def_copy(limits);
  def_repr(limits, {"base_half_angle", "platform_half_angle", "strut_diameter", "base_axes", "platform_axes"});
}

}  // namespace hexapod::bindings
