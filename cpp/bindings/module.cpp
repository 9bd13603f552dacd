// hexapod._core: thin bindings. Types are converted, exceptions mapped, the GIL released in batches.
#include <pybind11/pybind11.h>

#include <cstdlib>
#include <stdexcept>

#include "hexapod/version.hpp"

namespace py = pybind11;

namespace hexapod::bindings {
void bind_status(py::module_& m);
void bind_pose(py::module_& m);
void bind_metrics(py::module_& m);
void bind_stewart(py::module_& m);
void bind_guideway(py::module_& m);
void bind_workspace(py::module_& m);
void bind_fk(py::module_& m);
void bind_all_solutions(py::module_& m);
void bind_tracking(py::module_& m);
void bind_rotation_projection(py::module_& m);  // nearest_rotation, rotation_defect

void bind_calibration(py::module_& m);

void bind_controller(py::module_& m);  // issue 16

void bind_timing(py::module_& m);  // issue 15: the C++ side of bench/bench_python_calls.py

void add_text_signatures(py::module_& m);
}  // namespace hexapod::bindings

PYBIND11_MODULE(_core, m) {
  m.doc() = "hexapod C++ core: kinematics of Stewart-platform manipulators";
  m.attr("__version__") = HEXAPOD_VERSION;  // project(hexapod VERSION ...) in CMakeLists.txt
  // Every std::invalid_argument (InvalidGeometry, bad array shapes, bad options) -> HexapodError.
  static PyObject* hexapod_error = PyErr_NewException("hexapod.HexapodError", PyExc_ValueError, nullptr);
  Py_INCREF(hexapod_error);
  m.add_object("HexapodError", py::handle(hexapod_error));
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(hexapod_error, e.what());
    }
  });
  // A wrong-typed argument that reaches a cast inside a binding is a TypeError, not pybind11's
  // RuntimeError (the bindings name the argument through cast_argument where they can).
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::cast_error& e) {
      PyErr_SetString(PyExc_TypeError, e.what());
    }
  });
  using namespace hexapod::bindings;
  bind_status(m);
  bind_pose(m);
  bind_metrics(m);
  bind_stewart(m);
  bind_guideway(m);
  bind_workspace(m);
  bind_fk(m);
  bind_all_solutions(m);
  bind_tracking(m);
  bind_rotation_projection(m);
  bind_calibration(m);  // after bind_stewart / bind_guideway: adds length_offsets to both

  bind_controller(m);  // issue 16: frames, validate_move, axis_limits, velocities/statics

  bind_timing(m);  // issue 15: _time_fk_solves, _time_tracker_updates (benchmark helpers)

  // Keep last: every function bound above gets a __text_signature__ (inspect.signature works).
  // scripts/stubs.py switches it off: pybind11-stubgen would read the untyped text signatures
  // instead of pybind11's typed ones.
  if (std::getenv("HEXAPOD_NO_TEXT_SIGNATURES") == nullptr) add_text_signatures(m);
}
