#include "metrics_result.hpp"

#include <pybind11/numpy.h>

#include <string>
#include <utility>

#include "value_class.hpp"

/// A field of a batch or of one pose, typed for the signatures and stubs.
HEXAPOD_TYPED_OBJECT(MetricValue, "typing.Any")  // float or array: see docs/python_api.md (no union)
HEXAPOD_TYPED_OBJECT(MetricsKey, "str | int | slice | numpy.typing.ArrayLike")
HEXAPOD_TYPED_OBJECT(FieldNames, "collections.abc.Iterator[str]")
HEXAPOD_TYPED_OBJECT(MetricsShape, "tuple[int, ...]")

namespace hexapod::bindings {
namespace {

const char* const kMetricFieldList = "singular_values, condition_number, sigma_min, sigma_max, manipulability";

py::object metric_field(const MetricsResult& r, const std::string& name) {
  if (name == "singular_values") return r.singular_values;
  if (name == "condition_number") return r.condition_number;
  if (name == "sigma_min") return r.sigma_min;
  if (name == "sigma_max") return r.sigma_max;
  if (name == "manipulability") return r.manipulability;
  throw py::key_error(std::string(py::repr(py::str(name))) + " (fields: " + kMetricFieldList + ")");
}

py::float_ metric_number(const py::handle& value, const char* name) {
  const Array a = as_array(value, name);
  if (a.ndim() != 0)
    throw InvalidArgument(std::string(name) + ": expected a number (one pose, as condition_number); got shape " +
                          shape_string(a));
  return py::float_(*a.data());
}

/// The five fields as given to the constructor or __setstate__: one pose when condition_number is a
/// number, else N poses; every shape is checked against it.
MetricsResult metrics_from_fields(const py::object& singular_values, const py::object& condition_number,
                                  const py::object& sigma_min, const py::object& sigma_max,
                                  const py::object& manipulability) {
  const Array kappa = as_array(condition_number, "condition_number");
  if (kappa.ndim() == 0) {
    MetricsResult r;
    r.singular_values = legs_to_array(legs_from_object(singular_values, "singular_values"));
    r.condition_number = py::float_(*kappa.data());
    r.sigma_min = metric_number(sigma_min, "sigma_min");
    r.sigma_max = metric_number(sigma_max, "sigma_max");
    r.manipulability = metric_number(manipulability, "manipulability");
    return r;
  }
  if (kappa.ndim() != 1)
    throw InvalidArgument("condition_number: expected a number (one pose) or shape (N,); got " + shape_string(kappa));
  const py::ssize_t n = kappa.shape(0);
  const auto column = [n](const py::object& value, const char* name) -> py::object {
    Array a = as_array(value, name);
    if (a.ndim() != 1 || a.shape(0) != n)
      throw InvalidArgument(std::string(name) + ": expected shape (" + std::to_string(n) +
                            ",), as condition_number; got " + shape_string(a));
    return std::move(a);
  };
  Array sv = as_array(singular_values, "singular_values");
  if (sv.ndim() != 2 || sv.shape(0) != n || sv.shape(1) != 6)
    throw InvalidArgument("singular_values: expected shape (" + std::to_string(n) + ", 6), as condition_number; got " +
                          shape_string(sv));
  return metrics_result(std::move(sv), kappa, column(sigma_min, "sigma_min"), column(sigma_max, "sigma_max"),
                        column(manipulability, "manipulability"));
}

/// m[key]: a field by name; for a batch, numpy indexing of every field (an int gives one pose's
/// metrics, a slice / boolean mask / int array a batch). numpy checks the key (IndexError).
MetricsResult metrics_item(const MetricsResult& r, const py::object& key) {
  if (r.single)
    throw py::type_error("the metrics of one pose (shape ()) cannot be indexed; read a field: m.sigma_min or "
                         "m[\"sigma_min\"]");
  if (key.is_none() || key.ptr() == Py_Ellipsis || py::isinstance<py::tuple>(key) || py::isinstance<py::bool_>(key))
    throw py::type_error("KinematicMetrics index: expected an int, a slice, a boolean mask or an array of ints; got " +
                         std::string(py::str(py::type::handle_of(key).attr("__name__"))));
  const py::object kappa = r.condition_number[key];
  if (!py::isinstance<py::array>(kappa)) {  // one pose: numpy gave a scalar
    MetricsResult one;
    one.singular_values = legs_to_array(legs_from_object(r.singular_values[key], "singular_values"));
    // Python floats, as for one pose (py::float_ of a numpy.float64, a float subclass, would keep it).
    one.condition_number = py::float_(kappa.cast<double>());
    one.sigma_min = py::float_(py::object(r.sigma_min[key]).cast<double>());
    one.sigma_max = py::float_(py::object(r.sigma_max[key]).cast<double>());
    one.manipulability = py::float_(py::object(r.manipulability[key]).cast<double>());
    return one;
  }
  if (py::reinterpret_borrow<py::array>(kappa).ndim() != 1)
    throw py::type_error("KinematicMetrics index: expected an int, a slice, a boolean mask or an array of ints "
                         "(one dimension)");
  return metrics_result(r.singular_values[key], kappa, r.sigma_min[key], r.sigma_max[key], r.manipulability[key]);
}

py::ssize_t metrics_length(const MetricsResult& r) {
  if (r.single) throw py::type_error("len() of the metrics of one pose (shape ())");
  return py::reinterpret_borrow<py::array>(r.condition_number).shape(0);
}

py::object deep_copy(const py::object& value) {
  return py::isinstance<py::array>(value) ? value.attr("copy")() : value;  // floats are immutable
}

}  // namespace

MetricsResult metrics_result(const KinematicMetrics& metrics) {
  MetricsResult r;
  r.singular_values = legs_to_array(metrics.singular_values);
  r.condition_number = py::float_(metrics.condition_number);
  r.sigma_min = py::float_(metrics.sigma_min);
  r.sigma_max = py::float_(metrics.sigma_max);
  r.manipulability = py::float_(metrics.manipulability);
  return r;
}

MetricsResult metrics_result(py::object singular_values, py::object condition_number, py::object sigma_min,
                             py::object sigma_max, py::object manipulability) {
  MetricsResult r;
  r.single = false;
  r.singular_values = std::move(singular_values);
  r.condition_number = std::move(condition_number);
  r.sigma_min = std::move(sigma_min);
  r.sigma_max = std::move(sigma_max);
  r.manipulability = std::move(manipulability);
  return r;
}

void bind_metrics_result(py::module_& m) {
  py::class_<MetricsResult> cls(
      m, "KinematicMetrics",
      "Singular-value measures of a Jacobian (paper eqs. 9-11), of one pose or of N poses: for one pose the\n"
      "fields are floats and singular_values (6,); for N poses each field has N rows ((N,), (N, 6)). shape is\n"
      "() or (N,); a batch indexes like an array (m[k]: pose k, m[mask] / m[a:b]: a batch) and len() counts its\n"
      "poses; m[\"sigma_min\"] reads a field, iteration and keys() give the field names (dict(m) works).\n"
      "NaN where a pose has no answer.");
  cls.def(py::init([](const ArrayLike& singular_values, const ArrayLike& condition_number, const ArrayLike& sigma_min,
                      const ArrayLike& sigma_max, const ArrayLike& manipulability) {
            return metrics_from_fields(singular_values, condition_number, sigma_min, sigma_max, manipulability);
          }),
          py::arg("singular_values"), py::arg("condition_number"),
          py::arg("sigma_min"), py::arg("sigma_max"), py::arg("manipulability"),
          "The fields of one pose (numbers, singular_values (6,)) or of N poses (arrays (N,), (N, 6)).")
      .def_property_readonly(
          "singular_values",
          [](const MetricsResult& r) { return py::reinterpret_borrow<py::array_t<double>>(r.singular_values); },
          "descending: (6,) for one pose, (N, 6) for N")
      .def_property_readonly("condition_number", [](const MetricsResult& r) { return MetricValue(r.condition_number); },
                             "sigma_max / sigma_min")
      .def_property_readonly("sigma_min", [](const MetricsResult& r) { return MetricValue(r.sigma_min); })
      .def_property_readonly("sigma_max", [](const MetricsResult& r) { return MetricValue(r.sigma_max); })
      .def_property_readonly("manipulability", [](const MetricsResult& r) { return MetricValue(r.manipulability); },
                             "|det J|")
      .def_property_readonly(
          "shape",
          [](const MetricsResult& r) { return MetricsShape(r.single ? py::tuple() : py::make_tuple(metrics_length(r))); },
          "() for one pose, (N,) for N poses")
      .def("__len__", &metrics_length)
      .def(
          "__getitem__",
          [](const MetricsResult& r, const MetricsKey& key) -> py::object {
            if (py::isinstance<py::str>(key)) return metric_field(r, key.cast<std::string>());
            return py::cast(metrics_item(r, key));
          },
          py::arg("key"), "m[\"sigma_min\"]: a field; m[k], m[mask], m[a:b]: pose k's metrics or a batch")
      .def(
          "__iter__",
          [](const MetricsResult&) {
            return FieldNames(py::iter(py::make_tuple("singular_values", "condition_number", "sigma_min", "sigma_max",
                                                      "manipulability")));
          },
          "The field names, as the former dict result (pandas-like: len() counts poses, m[k] is pose k)")
      .def(
          "keys",
          [](const MetricsResult&) {
            return std::vector<std::string>{"singular_values", "condition_number", "sigma_min", "sigma_max",
                                            "manipulability"};
          },
          "The field names (dict(m) and **m work, as for the former dict result)")
      .def(py::pickle(
          [](const MetricsResult& r) {
            return py::dict(py::arg("singular_values") = r.singular_values,
                            py::arg("condition_number") = r.condition_number, py::arg("sigma_min") = r.sigma_min,
                            py::arg("sigma_max") = r.sigma_max, py::arg("manipulability") = r.manipulability);
          },
          [](const py::dict& d) {
            return metrics_from_fields(d["singular_values"], d["condition_number"], d["sigma_min"], d["sigma_max"],
                                       d["manipulability"]);
          }))
      .def("__copy__", [](const MetricsResult& r) { return MetricsResult(r); })
      .def(
          "__deepcopy__",
          [](const MetricsResult& r, const py::dict&) {
            MetricsResult c = r;
            for (py::object* field :
                 {&c.singular_values, &c.condition_number, &c.sigma_min, &c.sigma_max, &c.manipulability})
              *field = deep_copy(*field);
            return c;
          },
          py::arg("memo"))
      .def("__repr__", [](const py::object& self) {
        std::vector<std::string> names{"condition_number", "sigma_min", "sigma_max", "manipulability",
                                       "singular_values"};
        if (!self.cast<const MetricsResult&>().single) names.insert(names.begin(), "shape");
        return repr_attributes(self, names);
      });
}

}  // namespace hexapod::bindings
