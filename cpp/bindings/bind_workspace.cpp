// Python bindings of the kinematic evaluation (workspace.hpp). The run happens on a C++ thread
// with the GIL released; the calling thread polls its progress and calls back into Python with
// the GIL held, so a progress bar (or Ctrl-C) works while the workers run.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/native_enum.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <system_error>
#include <thread>

#include "convert.hpp"
#include "hexapod/workspace.hpp"
#include "hexapod/errors.hpp"
#include "number_text.hpp"
#include "value_class.hpp"

/// progress(done, total), or None.
HEXAPOD_TYPED_OBJECT(ProgressArgument, "collections.abc.Callable[[int, int], object] | None")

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
WorkspaceResult evaluate(const Hexapod& hexapod, const WorkspaceOptions& options, const ProgressArgument& progress) {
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
  std::mutex mutex;
  std::condition_variable done;
  bool finished = false;
  {
    py::gil_scoped_release release;
    auto run = [&] {
      try {
        result = evaluate_workspace(hexapod, options, &state);
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      finished = true;
      done.notify_one();
    };
    std::thread runner;
    try {
      runner = std::thread(run);
    } catch (const std::system_error&) {  // no thread to spare: run here (not interruptible then)
      run();
    }
    try {
      // A short evaluation returns as soon as it is done (it slept 50 ms first: every call took at
      // least 50 ms, found by fuzz_design_family); a long one reports progress and looks for Ctrl-C
      // every 50 ms.
      std::unique_lock<std::mutex> lock(mutex);
      while (!done.wait_for(lock, std::chrono::milliseconds(50), [&] { return finished; })) {
        lock.unlock();
        {
          py::gil_scoped_acquire acquire;
          if (PyErr_CheckSignals() != 0) throw py::error_already_set();
          if (callback) callback(state.done.load(), state.total.load());
        }
        lock.lock();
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

template <class T>
py::array_t<T> copy_of(const std::vector<T>& values) {
  return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

template <class T>
std::vector<T> vector_from_state(const py::handle& object, std::size_t size, const char* name) {
  const auto array = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(object);
  if (!array || array.ndim() != 1 || static_cast<std::size_t>(array.size()) != size)
    throw InvalidArgument(std::string("WorkspaceResult pickle: ") + name + " must have " + std::to_string(size) +
                          " values");
  return std::vector<T>(array.data(), array.data() + size);
}

py::dict workspace_state(const WorkspaceResult& r) {
  py::dict d;
  d["origin"] = r.origin, d["step"] = r.step, d["shape"] = py::make_tuple(r.shape[0], r.shape[1], r.shape[2]);
  d["limit"] = copy_of(r.limit), d["condition_number"] = copy_of(r.condition_number);
  d["sigma_min"] = copy_of(r.sigma_min), d["manipulability"] = copy_of(r.manipulability);
  d["inside_count"] = r.inside_count, d["volume"] = r.volume, d["orientations"] = r.orientations;
  d["spun_orientations"] = r.spun_orientations, d["characteristic_length"] = r.characteristic_length;
  d["condition_number_summary"] = r.condition_number_summary, d["sigma_min_summary"] = r.sigma_min_summary;
  d["manipulability_summary"] = r.manipulability_summary, d["cancelled"] = r.cancelled;
  return d;
}

WorkspaceResult workspace_from_state(const py::dict& d) {
  WorkspaceResult r;
  r.origin = d["origin"].cast<Vector3d>();
  r.step = d["step"].cast<double>();
  r.shape = d["shape"].cast<std::array<int, 3>>();
  if (r.shape[0] < 0 || r.shape[1] < 0 || r.shape[2] < 0)
    throw InvalidArgument("WorkspaceResult pickle: negative shape");
  const std::size_t n = static_cast<std::size_t>(r.shape[0]) * r.shape[1] * r.shape[2];
  r.limit = vector_from_state<std::uint8_t>(d["limit"], n, "limit");
  r.condition_number = vector_from_state<double>(d["condition_number"], n, "condition_number");
  r.sigma_min = vector_from_state<double>(d["sigma_min"], n, "sigma_min");
  r.manipulability = vector_from_state<double>(d["manipulability"], n, "manipulability");
  r.inside_count = d["inside_count"].cast<std::size_t>();
  r.volume = d["volume"].cast<double>();
  r.orientations = d["orientations"].cast<int>();
  r.spun_orientations = d["spun_orientations"].cast<std::size_t>();
  r.characteristic_length = d["characteristic_length"].cast<double>();
  r.condition_number_summary = d["condition_number_summary"].cast<MetricSummary>();
  r.sigma_min_summary = d["sigma_min_summary"].cast<MetricSummary>();
  r.manipulability_summary = d["manipulability_summary"].cast<MetricSummary>();
  r.cancelled = d["cancelled"].cast<bool>();
  return r;
}

}  // namespace

void bind_workspace(py::module_& m) {
  py::native_enum<PointLimit>(m, "PointLimit", "enum.IntEnum", "Why a grid point is outside the working area.")
      .value("INSIDE", PointLimit::Inside)
      .value("STROKE", PointLimit::Stroke)
      .value("SLIDER", PointLimit::Slider)
      .value("BASE_JOINT", PointLimit::BaseJoint)
      .value("PLATFORM_JOINT", PointLimit::PlatformJoint)
      .value("COLLISION", PointLimit::Collision)
      .value("INVALID_POSE", PointLimit::InvalidPose)
      .value("SINGULAR", PointLimit::Singular)
      .finalize();

  py::class_<WorkspaceOptions> options(m, "WorkspaceOptions",
                                       "Grid, orientation sampling, spin rule and Jacobian normalisation of the "
                                       "kinematic evaluation (angles in radians). See docs/results/evaluation/README.md.");
  def_options(options, [](const WorkspaceOptions& o) { validate(o); },
              field("auto_bounds", &WorkspaceOptions::auto_bounds, "grid bounds from default_bounds() (else lower/upper)"),
              field("lower", &WorkspaceOptions::lower), field("upper", &WorkspaceOptions::upper),
              field("step", &WorkspaceOptions::step), field("cone_half_angle", &WorkspaceOptions::cone_half_angle),
              field("tilt_levels", &WorkspaceOptions::tilt_levels), field("azimuths", &WorkspaceOptions::azimuths),
              field("spin_search", &WorkspaceOptions::spin_search), field("spin_range", &WorkspaceOptions::spin_range),
              field("spin_step", &WorkspaceOptions::spin_step),
              field("characteristic_length", &WorkspaceOptions::characteristic_length, "0: the platform's own"),
              field("max_condition_number", &WorkspaceOptions::max_condition_number),
              field("threads", &WorkspaceOptions::threads, "0: every core"),
              field("prune_outside", &WorkspaceOptions::prune_outside,
                    "skip points a reach bound proves outside (same results; False visits every point)"));
  options.def("validate", [](const WorkspaceOptions& o) { validate(o); }, "Raises HexapodError naming a bad field.");

  py::class_<MetricSummary> summary(m, "MetricSummary", "Mean, min and max of a metric over the working area.");
  summary.def(py::init([](double mean, double min, double max) { return MetricSummary{mean, min, max}; }),
              py::kw_only(), py::arg("mean") = 0.0, py::arg("min") = 0.0, py::arg("max") = 0.0)
      .def_readonly("mean", &MetricSummary::mean)
      .def_readonly("min", &MetricSummary::min)
      .def_readonly("max", &MetricSummary::max)
      .def(py::pickle(
          [](const MetricSummary& s) { return py::dict(py::arg("mean") = s.mean, py::arg("min") = s.min, py::arg("max") = s.max); },
          [](const py::dict& d) {
            return MetricSummary{d["mean"].cast<double>(), d["min"].cast<double>(), d["max"].cast<double>()};
          }));
  def_copy(summary);
  def_repr(summary, {"mean", "min", "max"});

  py::class_<WorkspaceResult> result(m, "WorkspaceResult",
                              "Per-point arrays have shape (nx, ny, nz); point (i, j, k) is origin + step*(i, j, k).");
  result.def_readonly("origin", &WorkspaceResult::origin)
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
      .def_readonly("cancelled", &WorkspaceResult::cancelled)
      .def(py::pickle(&workspace_state, &workspace_from_state));
  def_copy(result);
  def_repr(result, {"shape", "inside_count", "volume", "orientations", "spun_orientations", "characteristic_length",
                    "condition_number_summary", "sigma_min_summary", "manipulability_summary", "cancelled"});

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
