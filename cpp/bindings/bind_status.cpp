#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>

#include "hexapod/constraints.hpp"
#include "hexapod/status.hpp"
#include "value_class.hpp"

namespace py = pybind11;

namespace hexapod::bindings {

void bind_status(py::module_& m) {
  // Codes that also come back as int arrays from the batch calls: IntEnum, so `codes == Status.OK` works.
  py::native_enum<Status>(m, "Status", "enum.IntEnum", "Outcome of a real-time call; negative values carry no answer.")
      .value("OK", Status::Ok)
      .value("MAX_ITERATIONS", Status::MaxIterations)
      .value("NEAR_SINGULAR", Status::NearSingular)
      .value("BRANCH_JUMP", Status::BranchJump)
      .value("INVALID_INPUT", Status::InvalidInput)
      .value("UNREACHABLE", Status::Unreachable)
      .value("SINGULAR_JACOBIAN", Status::SingularJacobian)
      .value("UNSUPPORTED", Status::Unsupported)
      .finalize();
  set_enum_property(m.attr("Status"), "has_answer", [](Status s) { return has_answer(s); },
                    "True when an answer was produced (value >= 0).");
  py::native_enum<Constraint>(m, "Constraint", "enum.IntEnum", "The first mechanical constraint a pose violates.")
      .value("NONE", Constraint::None)
      .value("STROKE", Constraint::Stroke)
      .value("SLIDER", Constraint::Slider)
      .value("BASE_JOINT", Constraint::BaseJoint)
      .value("PLATFORM_JOINT", Constraint::PlatformJoint)
      .value("COLLISION", Constraint::Collision)
      .value("INVALID_POSE", Constraint::InvalidPose)
      .finalize();
}

}  // namespace hexapod::bindings
