#pragma once
// hexapod.KinematicMetrics: the metrics of one pose or of N poses, one type. As a numpy/scipy result
// whose fields take the batch shape of the input: for one pose (J (6,6), a 4x4 pose) the fields are
// floats and singular_values is (6,); for N poses each field is an array with N rows ((N,), and
// (N, 6) for singular_values). shape is () or (N,); a batch indexes like an array (m[k] is pose k's
// metrics, m[mask] / m[a:b] a batch); m["sigma_min"] reads a field and iteration gives the field names
// (as the former dict result did; len() counts the poses, as a pandas DataFrame's).
#include <pybind11/pybind11.h>

#include "convert.hpp"
#include "hexapod/metrics.hpp"

namespace hexapod::bindings {

/// The fields as Python objects, made once (floats, or arrays for a batch).
struct MetricsResult {
  py::object singular_values, condition_number, sigma_min, sigma_max, manipulability;
  bool single = true;
};

/// One pose's metrics.
MetricsResult metrics_result(const KinematicMetrics& metrics);
/// N poses' metrics from their arrays: singular_values (N, 6), the others (N,).
MetricsResult metrics_result(py::object singular_values, py::object condition_number, py::object sigma_min,
                             py::object sigma_max, py::object manipulability);

/// Binds the class (before any function that returns it, so that signatures name it).
void bind_metrics_result(py::module_& m);

}  // namespace hexapod::bindings
