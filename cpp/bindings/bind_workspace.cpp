// Python bindings of the kinematic evaluation (workspace.hpp). The run happens on a C++ thread
// with the GIL released; the calling thread polls its progress and calls back into Python with
// the GIL held, so a progress bar (or Ctrl-C) works while the workers run.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <exception>
#include <memory>
#include <system_error>
#include <thread>

#include "hexapod/workspace.hpp"
#include "hexapod/errors.hpp"
#include "paired_layout.hpp"   // detail::number

namespace hexapod::bindings {

namespace py = pybind11;

namespace {

using ProgressCallback = std::function<void(std::size_t, std::size_t)>;

/// A read-only numpy view of one per-point array, kept alive by the result object.
template <class T>
py::array view(const WorkspaceResult& r, const std::vector<T>& values, py::handle owner) {
  const std::vector<py::ssize_t> shape{r.shape[0], r.shape[1], r.shape[2]};
  py::array_t<T> array(shape, values.data(), owner);
  py::detail::array_proxy(array.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(array);
}

template <class Hexapod>
WorkspaceResult evaluate(const Hexapod& hexapod, const WorkspaceOptions& options, const py::object& progress) {
  validate(options);  // bad options raise before any thread starts
  ProgressCallback callback;
  if (!progress.is_none()) {
    if (!PyCallable_Check(progress.ptr()))  // else pybind11 would raise RuntimeError (cast_error)
      throw py::type_error("progress: expected a callable progress(done, total) or None, got " +
                           std::string(py::str(py::type::handle_of(progress).attr("__name__"))));
    callback = progress.cast<ProgressCallback>();
  }
  WorkspaceProgress state;
  WorkspaceResult result;
  std::exception_ptr failure;
  std::atomic<bool> finished{false};
  {
    py::gil_scoped_release release;
    auto run = [&] {
      try {
        result = evaluate_workspace(hexapod, options, &state);
      } catch (...) {
        failure = std::current_exception();
      }
      finished = true;
    };
    std::thread runner;
    try {
      runner = std::thread(run);
    } catch (const std::system_error&) {  // no thread to spare: run here (not interruptible then)
      run();
    }
    try {
      while (!finished.load()) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
        if (callback) callback(state.done.load(), state.total.load());
      }
    } catch (...) {
      state.cancel = true;  // Ctrl-C or an exception in the callback: stop the workers first
      if (runner.joinable()) runner.join();
      throw;
    }
    if (runner.joinable()) runner.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (callback) callback(state.done.load(), state.total.load());
  return result;
}

}  // namespace

void bind_workspace(py::module_& m) {
  py::enum_<PointLimit>(m, "PointLimit", "Why a grid point is outside the working area.")
      .value("Inside", PointLimit::Inside)
      .value("Stroke", PointLimit::Stroke)
      .value("Slider", PointLimit::Slider)
      .value("BaseJoint", PointLimit::BaseJoint)
      .value("PlatformJoint", PointLimit::PlatformJoint)
      .value("Collision", PointLimit::Collision)
      .value("InvalidPose", PointLimit::InvalidPose)
      .value("Singular", PointLimit::Singular);

  py::class_<WorkspaceOptions>(m, "WorkspaceOptions",
                               "Grid, orientation sampling, spin rule and Jacobian normalisation of the "
                               "kinematic evaluation (angles in radians). See docs/results/evaluation/README.md.")
      .def(py::init<>())
      .def_readwrite("auto_bounds", &WorkspaceOptions::auto_bounds)
      .def_readwrite("lower", &WorkspaceOptions::lower)
      .def_readwrite("upper", &WorkspaceOptions::upper)
      .def_readwrite("step", &WorkspaceOptions::step)
      .def_readwrite("cone_half_angle", &WorkspaceOptions::cone_half_angle)
      .def_readwrite("tilt_levels", &WorkspaceOptions::tilt_levels)
      .def_readwrite("azimuths", &WorkspaceOptions::azimuths)
      .def_readwrite("spin_search", &WorkspaceOptions::spin_search)
      .def_readwrite("spin_range", &WorkspaceOptions::spin_range)
      .def_readwrite("spin_step", &WorkspaceOptions::spin_step)
      .def_readwrite("characteristic_length", &WorkspaceOptions::characteristic_length)
      .def_readwrite("max_condition_number", &WorkspaceOptions::max_condition_number)
      .def_readwrite("threads", &WorkspaceOptions::threads)
      .def("validate", [](const WorkspaceOptions& o) { validate(o); }, "Raises HexapodError naming a bad field.");

  py::class_<MetricSummary>(m, "MetricSummary")
      .def_readonly("mean", &MetricSummary::mean)
      .def_readonly("min", &MetricSummary::min)
      .def_readonly("max", &MetricSummary::max)
      .def("__repr__", [](const MetricSummary& s) {
        return "MetricSummary(mean=" + std::to_string(s.mean) + ", min=" + std::to_string(s.min) +
               ", max=" + std::to_string(s.max) + ")";
      });

  py::class_<WorkspaceResult>(m, "WorkspaceResult",
                              "Per-point arrays have shape (nx, ny, nz); point (i, j, k) is origin + step*(i, j, k).")
      .def_readonly("origin", &WorkspaceResult::origin)
      .def_readonly("step", &WorkspaceResult::step)
      .def_property_readonly("shape", [](const WorkspaceResult& r) { return py::make_tuple(r.shape[0], r.shape[1], r.shape[2]); })
      .def_property_readonly("limit", [](py::object self) {
        const auto& r = self.cast<const WorkspaceResult&>();
        return view(r, r.limit, self);
      })
      .def_property_readonly("condition_number", [](py::object self) {
        const auto& r = self.cast<const WorkspaceResult&>();
        return view(r, r.condition_number, self);
      })
      .def_property_readonly("sigma_min", [](py::object self) {
        const auto& r = self.cast<const WorkspaceResult&>();
        return view(r, r.sigma_min, self);
      })
      .def_property_readonly("manipulability", [](py::object self) {
        const auto& r = self.cast<const WorkspaceResult&>();
        return view(r, r.manipulability, self);
      })
      .def_readonly("inside_count", &WorkspaceResult::inside_count)
      .def_readonly("volume", &WorkspaceResult::volume)
      .def_readonly("orientations", &WorkspaceResult::orientations)
      .def_readonly("spun_orientations", &WorkspaceResult::spun_orientations)
      .def_readonly("characteristic_length", &WorkspaceResult::characteristic_length)
      .def_readonly("condition_number_summary", &WorkspaceResult::condition_number_summary)
      .def_readonly("sigma_min_summary", &WorkspaceResult::sigma_min_summary)
      .def_readonly("manipulability_summary", &WorkspaceResult::manipulability_summary)
      .def_readonly("cancelled", &WorkspaceResult::cancelled);

  m.def("orientation_samples", [](const WorkspaceOptions& o) { return orientation_samples(o); },
        "Tool-axis rotations R_tilt (vertical first, then ring by ring), a list of 3x3 arrays.");
  // With a step: the box the evaluation's auto_bounds uses (snapped outwards to multiples of step,
  // with the evaluation's slack), so that Python slices the same grid as the C++ run.
  const auto bounds = [](const auto& h, const py::object& step) {
    if (step.is_none()) return default_bounds(h);
    const double s = step.cast<double>();
    if (!(s > 0.0) || !std::isfinite(s)) throw InvalidOptions("step must be finite and > 0 (got " + detail::number(s) + ")");
    return grid_bounds(default_bounds(h), s);
  };
  m.def("default_bounds", [bounds](const StewartPlatform& h, const py::object& step) { return bounds(h, step); },
        py::arg("hexapod"), py::arg("step") = py::none(),
        "The automatic evaluation box (lower, upper); with step, snapped outwards as auto_bounds does.");
  m.def("default_bounds", [bounds](const GuidewayHexapod& h, const py::object& step) { return bounds(h, step); },
        py::arg("hexapod"), py::arg("step") = py::none());
  m.def("evaluate_workspace", &evaluate<StewartPlatform>, py::arg("hexapod"), py::arg("options"),
        py::arg("progress") = py::none(),
        "Working area and averaged metrics. progress(done, total) is called about every 50 ms from the "
        "calling thread (GIL held); Ctrl-C stops the workers.");
  m.def("evaluate_workspace", &evaluate<GuidewayHexapod>, py::arg("hexapod"), py::arg("options"),
        py::arg("progress") = py::none());
}

}  // namespace hexapod::bindings
