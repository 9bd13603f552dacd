#pragma once
// A `model` argument that takes either hexapod type: one Python function (one signature, one
// docstring) instead of two overloads, dispatched to the C++ overload of the model's type.
#include <pybind11/pybind11.h>

#include <string>

#include "convert.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"

/// A StewartPlatform or a GuidewayHexapod, checked by with_model (TypeError otherwise).
HEXAPOD_TYPED_OBJECT(ModelArgument, "hexapod._core.StewartPlatform | hexapod._core.GuidewayHexapod")

namespace hexapod::bindings {

/// Calls f(model) with the C++ model behind a Python StewartPlatform or GuidewayHexapod.
template <class F>
auto with_model(const py::handle& model, F&& f, const char* name = "model") {
  if (py::isinstance<StewartPlatform>(model)) return f(model.cast<const StewartPlatform&>());
  if (py::isinstance<GuidewayHexapod>(model)) return f(model.cast<const GuidewayHexapod&>());
  throw py::type_error(std::string(name) + ": expected a StewartPlatform or GuidewayHexapod, got " +
                       std::string(py::str(py::type::of(model).attr("__name__"))));
}

}  // namespace hexapod::bindings
