#include <pybind11/pybind11.h>

#include "hexapod/constraints.hpp"
#include "hexapod/status.hpp"

namespace py = pybind11;

namespace hexapod::bindings {

void bind_status(py::module_& m) {
  py::enum_<Status>(m, "Status", "Outcome of a real-time call; negative values carry no answer.")
      .value("OK", Status::Ok)
      .value("MAX_ITERATIONS", Status::MaxIterations)
      .value("NEAR_SINGULAR", Status::NearSingular)
      .value("BRANCH_JUMP", Status::BranchJump)
      .value("INVALID_INPUT", Status::InvalidInput)
      .value("UNREACHABLE", Status::Unreachable)
      .value("SINGULAR_JACOBIAN", Status::SingularJacobian)
      .value("UNSUPPORTED", Status::Unsupported)
      .def_property_readonly("has_answer", [](Status s) { return has_answer(s); });
  py::enum_<Constraint>(m, "Constraint", "The first mechanical constraint a pose violates.")
      .value("NONE", Constraint::None)
      .value("STROKE", Constraint::Stroke)
      .value("SLIDER", Constraint::Slider)
      .value("BASE_JOINT", Constraint::BaseJoint)
      .value("PLATFORM_JOINT", Constraint::PlatformJoint)
      .value("COLLISION", Constraint::Collision)
      .value("INVALID_POSE", Constraint::InvalidPose);
}

}  // namespace hexapod::bindings
