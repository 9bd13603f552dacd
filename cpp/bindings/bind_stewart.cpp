#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "convert.hpp"
#include "hexapod/presets.hpp"
#include "hexapod/stewart.hpp"
#include "model_methods.hpp"
#include "value_class.hpp"

namespace hexapod::bindings {

namespace {

StewartPlatform stewart_from(const ArrayLike& base, const ArrayLike& platform, double min_length, double max_length,
                             const ArrayLike& tool_offset, const std::optional<JointLimits>& joint_limits) {
  StewartGeometry g;
  g.base_anchors = anchors_from_object(base, "base_anchors");
  g.platform_anchors = anchors_from_object(platform, "platform_anchors");
  g.min_length = min_length;
  g.max_length = max_length;
  g.tool_offset = vector3_from_object(tool_offset, "tool_offset");
  if (joint_limits) g.joint_limits = *joint_limits;
  return StewartPlatform(g);
}

}  // namespace

void bind_stewart(py::module_& m) {
  py::class_<StewartPlatform> cls(m, "StewartPlatform",
                                  "Standard Stewart platform with extensible struts (general 6-6 geometry).");
  cls.def(py::init(&stewart_from), py::arg("base_anchors"), py::arg("platform_anchors"), py::arg("min_length"),
          py::arg("max_length"), py::arg("tool_offset") = py::make_tuple(0.0, 0.0, 0.0),
          py::arg("joint_limits") = py::none(),
          "Anchors are (6,3): row i is leg i. Base anchors in the base frame, platform anchors in the plate\n"
          "frame; poses describe the tool frame (plate frame moved to tool_offset). The properties of the\n"
          "same names return these values: StewartPlatform(m.base_anchors, m.platform_anchors, ...) is m.")
      .def_static("from_parameters",
                  [](double r1, double r2, double alpha, double beta, double lmin, double lmax, double gamma,
                     double tool_length, double strut_diameter) {
                    StewartParameters p;
                    p.base_radius = r1, p.platform_radius = r2, p.alpha = alpha, p.beta = beta;
                    p.min_length = lmin, p.max_length = lmax, p.joint_half_angle = gamma;
                    p.tool_length = tool_length, p.strut_diameter = strut_diameter;
                    return StewartPlatform::from_parameters(p);
                  },
                  py::arg("base_radius") = 50.0, py::arg("platform_radius") = 25.0, py::arg("alpha") = 0.0,
                  py::arg("beta") = 0.0, py::arg("min_length") = 45.0, py::arg("max_length") = 85.0,
                  py::arg("joint_half_angle") = kNoJointLimit, py::arg("tool_length") = 0.0,
                  py::arg("strut_diameter") = 0.0,
                  "The paper's parametrisation (r1, r2, alpha, beta, l_min, l_max, gamma, L_tool); angles in radians.")
      .def_static("paper_type1", &StewartPlatform::paper_type1, "TABLE I, type 1.")
      .def_property_readonly("base_anchors", [](const StewartPlatform& s) { return anchors_to_array(s.base_anchors()); })
      .def_property_readonly("min_length", &StewartPlatform::min_length)
      .def_property_readonly("max_length", &StewartPlatform::max_length)
      .def(py::pickle(
          [](const StewartPlatform& s) {  // state = the constructor's arguments and the sensor offsets
            const StewartGeometry& g = s.geometry();
            return py::dict(py::arg("base_anchors") = anchors_to_array(g.base_anchors),
                            py::arg("platform_anchors") = anchors_to_array(g.platform_anchors),
                            py::arg("min_length") = g.min_length, py::arg("max_length") = g.max_length,
                            py::arg("tool_offset") = vector3_to_array(g.tool_offset),
                            py::arg("joint_limits") = g.joint_limits,
                            py::arg("length_offsets") = legs_to_array(s.length_offsets()));
          },
          [](const py::dict& d) {
            const StewartPlatform s = stewart_from(d["base_anchors"], d["platform_anchors"], d["min_length"].cast<double>(),
                                                   d["max_length"].cast<double>(), d["tool_offset"],
                                                   d["joint_limits"].cast<JointLimits>());
            // calibrated sensor offsets (absent from pickles made before they existed)
            return d.contains("length_offsets") ? s.with_length_offsets(legs_from_object(d["length_offsets"], "length_offsets")) : s;
          }));
  def_repr(cls, {"min_length", "max_length", "tool_offset", "characteristic_length"});
  m.def("industrial_hexapod", &industrial_hexapod, "The semi-regular planar industrial hexapod (home z = 0.5).");
  m.def("dietmaier_platform", &dietmaier_platform, "Dietmaier's 1998 platform: 40 real assembly modes.");
  m.def("dietmaier_lengths", [] { return legs_to_array(dietmaier_lengths()); }, "The lengths that give 40 real modes.");
  add_pose_methods<StewartPlatform>(cls,
      "Strut lengths (6,) at one pose, (N,6) for N poses. Poses are 4x4 matrices ((N,4,4)) or\n"
      "(x, y, z, roll, pitch, yaw) rows ((N,6)). Out-of-stroke lengths are returned as computed; reachable() tells.");
}

}  // namespace hexapod::bindings
