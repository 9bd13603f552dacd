#pragma once
// The pose-batch methods both hexapod classes share in Python.

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

#include "batch.hpp"
#include "frames_argument.hpp"
#include "hexapod/framed.hpp"
#include "value_class.hpp"

// metrics, check_constraints and reachable return one value for one pose and arrays for N poses:
// typed Any in the stubs (a union would force an isinstance() check on every caller).

namespace hexapod::bindings {

template <class Model, class PyClass>
void add_pose_methods(PyClass& cls, const char* ik_doc) {
  cls.def("inverse_kinematics",
          [](const Model& m, const ArrayLike& poses, const OptionalFrames& frames_object) {
            const std::optional<Frames> frames = frames_argument(frames_object);
            if (!frames) return batch_inverse_kinematics(m, poses);
            return map_poses(
                poses, {kNumLegs},
                [&](const Pose& T_user_tool, double* row) {  // framed.hpp: the same algebra as C++ callers get
                  LegVector q;
                  if (inverse_kinematics(m, *frames, T_user_tool, q) == Status::InvalidInput) return false;
                  Eigen::Map<LegVector>{row} = q;
                  return true;
                },
                false, "inverse_kinematics");
          },
          py::arg("poses"), py::kw_only(), py::arg("frames") = py::none(), (std::string(ik_doc) + kFramesDoc).c_str())
      .def("jacobian", [](const Model& m, const ArrayLike& poses) { return batch_jacobian(m, poses); }, py::arg("poses"),
           "Jacobian (6,6) at one pose, (N,6,6) for N poses (NaN where singular). Twist (v, w) in the base frame.")
      .def("metrics",
           [](const Model& m, const ArrayLike& poses, const OptionalFloat& length) {
             return batch_metrics(m, poses, length);
           },
           py::arg("poses"), py::arg("characteristic_length") = py::none(),
           "KinematicMetrics of the Jacobian at one pose (fields: floats), or at N poses (fields: arrays with N rows). The rotational\n"
           "columns are divided by characteristic_length (default: the platform's characteristic_length).")
      .def("check_constraints",
           [](const Model& m, const ArrayLike& poses) { return batch_constraints(m, poses); },
           py::arg("poses"), "First violated Constraint at one pose, or an int array of Constraint codes for N poses.")
      .def("reachable",
           [](const Model& m, const ArrayLike& poses) -> py::object {
             py::object c = batch_constraints(m, poses);
             if (!py::isinstance<py::array>(c)) return py::bool_(c.cast<Constraint>() == Constraint::None);
             return c.attr("__eq__")(0);
           },
           py::arg("poses"), "True where every constraint holds (stroke or slider range, joint cones, collisions).")
      .def("home_pose", [](const Model& m) { return pose_to_array(m.home_pose()); })
      .def_property_readonly("platform_anchors", [](const Model& m) { return anchors_to_array(m.geometry().platform_anchors); },
                             "Platform joints (6,3) in the plate frame, as the constructor takes them.")
      .def_property_readonly("platform_anchors_in_tool_frame",
                             [](const Model& m) { return anchors_to_array(m.platform_anchors()); },
                             "Platform joints (6,3) in the tool (pose) frame: platform_anchors - tool_offset (C++:\n"
                             "platform_anchors()). The points that inverse_kinematics moves with the pose.")
      .def_property_readonly("characteristic_length", &Model::characteristic_length)
      .def_property_readonly("tool_offset", [](const Model& m) { return vector3_to_array(m.geometry().tool_offset); },
                             "Tool tip (3,) in the plate frame.")
      .def_property_readonly("joint_limits", [](const Model& m) { return m.geometry().joint_limits; });
  def_copy(cls);
}

}  // namespace hexapod::bindings
