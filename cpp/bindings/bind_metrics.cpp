#include <pybind11/pybind11.h>

#include "batch.hpp"
#include "convert.hpp"
#include "hexapod/constraints.hpp"
#include "hexapod/metrics.hpp"

namespace hexapod::bindings {

namespace {

Matrix6d matrix6_from_array(const double* data) { return Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(data); }

}  // namespace

void bind_metrics(py::module_& m) {
  py::class_<KinematicMetrics>(m, "KinematicMetrics", "Singular-value measures of a Jacobian (paper eqs. 9-11).")
      .def_property_readonly("singular_values", [](const KinematicMetrics& k) { return legs_to_array(k.singular_values); })
      .def_readonly("condition_number", &KinematicMetrics::condition_number)
      .def_readonly("sigma_min", &KinematicMetrics::sigma_min)
      .def_readonly("sigma_max", &KinematicMetrics::sigma_max)
      .def_readonly("manipulability", &KinematicMetrics::manipulability)
      .def("__repr__", [](const KinematicMetrics& k) {
        return "KinematicMetrics(condition_number=" + std::to_string(k.condition_number) +
               ", sigma_min=" + std::to_string(k.sigma_min) + ", manipulability=" + std::to_string(k.manipulability) + ")";
      });

  m.def("kinematic_metrics", [](const py::handle& J, double characteristic_length) -> py::object {
        if (!(characteristic_length > 0.0) || !std::isfinite(characteristic_length))
          throw InvalidArgument("characteristic_length must be finite and > 0 (got " + std::to_string(characteristic_length) + ")");
        const Array a = as_array(J, "jacobian");
        const bool single = a.ndim() == 2 && a.shape(0) == 6 && a.shape(1) == 6;
        if (!single && !(a.ndim() == 3 && a.shape(1) == 6 && a.shape(2) == 6))
          throw InvalidArgument("jacobian: expected shape (6, 6) or (N, 6, 6); got " + shape_string(a));
        if (single) {
          const Matrix6d M = matrix6_from_array(a.data());
          if (!M.allFinite()) throw InvalidArgument("jacobian: must be finite");
          return py::cast(kinematic_metrics(M, characteristic_length));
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
        // One result with KinematicMetrics' attribute names (arrays) for a batch: hexapod.metrics_batch.
        return py::module_::import("hexapod.metrics_batch").attr("KinematicMetricsBatch")(sv, kappa, smin, smax, manip);
      }, py::arg("jacobian"), py::arg("characteristic_length") = 1.0,
      "Metrics of a (6,6) Jacobian, or a KinematicMetricsBatch (the same fields as arrays) for (N,6,6). The rotational columns are divided by\n"
      "characteristic_length first (1.0 = raw Jacobian); non-finite rows of a batch give NaN.");

  py::class_<JointLimits>(m, "JointLimits", "Joint cones (half-angles in radians, axes (6,3)) and strut diameter.")
      .def(py::init([](double base_half_angle, double platform_half_angle, py::object base_axes, py::object platform_axes,
                       double strut_diameter) {
             JointLimits limits;
             limits.base_half_angle = base_half_angle;
             limits.platform_half_angle = platform_half_angle;
             if (!base_axes.is_none()) limits.base_axes = anchors_from_object(base_axes, "base_axes");
             if (!platform_axes.is_none()) limits.platform_axes = anchors_from_object(platform_axes, "platform_axes");
             limits.strut_diameter = strut_diameter;
             validate_joint_limits(limits);
             return limits;
           }),
           py::arg("base_half_angle") = kNoJointLimit, py::arg("platform_half_angle") = kNoJointLimit,
           py::arg("base_axes") = py::none(), py::arg("platform_axes") = py::none(), py::arg("strut_diameter") = 0.0)
      .def_readonly("base_half_angle", &JointLimits::base_half_angle)
      .def_readonly("platform_half_angle", &JointLimits::platform_half_angle)
      .def_readonly("strut_diameter", &JointLimits::strut_diameter)
      .def_property_readonly("base_axes", [](const JointLimits& l) { return anchors_to_array(l.base_axes); })
      .def_property_readonly("platform_axes", [](const JointLimits& l) { return anchors_to_array(l.platform_axes); });
}

}  // namespace hexapod::bindings
