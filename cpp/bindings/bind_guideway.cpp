#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>

#include "convert.hpp"
#include "hexapod/guideway.hpp"
#include "model_methods.hpp"
#include "value_class.hpp"

namespace hexapod::bindings {

namespace {

GuidewayHexapod guideway_from(const ArrayLike& start, const ArrayLike& end, const ArrayLike& platform,
                              double strut_length, const ArrayLike& tool_offset, SliderBranch branch,
                              const std::optional<JointLimits>& joint_limits) {
  GuidewayGeometry g;
  g.guide_start = anchors_from_object(start, "guide_start");
  g.guide_end = anchors_from_object(end, "guide_end");
  g.platform_anchors = anchors_from_object(platform, "platform_anchors");
  g.strut_length = strut_length;
  g.tool_offset = vector3_from_object(tool_offset, "tool_offset");
  g.branch = branch;
  if (joint_limits) g.joint_limits = *joint_limits;
  return GuidewayHexapod(g);
}

}  // namespace

void bind_guideway(py::module_& m) {
  py::native_enum<SliderBranch>(m, "SliderBranch", "enum.Enum",
                                "Which root of the slider quadratic is the joint (kept for every pose).")
      .value("NEAR_START", SliderBranch::NearStart)
      .value("NEAR_END", SliderBranch::NearEnd)
      .finalize();
  set_enum_method(m.attr("SliderBranch"), "__str__",
                  [](SliderBranch b) { return b == SliderBranch::NearStart ? "near_start" : "near_end"; });
  py::class_<GuidewayHexapod> cls(m, "GuidewayHexapod",
                                  "Hexapod with fixed-length struts whose base joints slide on guideways.");
  cls.def(py::init(&guideway_from), py::arg("guide_start"), py::arg("guide_end"), py::arg("platform_anchors"),
          py::arg("strut_length"), py::arg("tool_offset") = py::make_tuple(0.0, 0.0, 0.0),
          py::arg_v("branch", SliderBranch::NearStart, "SliderBranch.NEAR_START"), py::arg("joint_limits") = py::none(),
          "Guideway i runs from guide_start[i] (s = 0) to guide_end[i] (s = 1); all arrays (6,3). The\n"
          "properties of the same names return these values: GuidewayHexapod(m.guide_start, ...) is m.")
      .def_static("from_parameters",
                  [](double l, double r11, double r12, double h, double d, double rb2, double beta, double tool_length,
                     double gamma, double strut_diameter) {
                    GuidewayParameters p;
                    p.strut_length = l, p.outer_radius = r11, p.inner_radius = r12, p.height = h;
                    p.rail_distance = d, p.platform_radius = rb2, p.beta = beta, p.tool_length = tool_length;
                    p.joint_half_angle = gamma, p.strut_diameter = strut_diameter;
                    return GuidewayHexapod::from_parameters(p);
                  },
                  py::arg("strut_length") = 70.0, py::arg("outer_radius") = 75.0, py::arg("inner_radius") = 10.0,
                  py::arg("height") = 20.0, py::arg("rail_distance") = 3.5, py::arg("platform_radius") = 30.0,
                  py::arg("beta") = 0.0, py::arg("tool_length") = 0.0, py::arg("joint_half_angle") = kNoJointLimit,
                  py::arg("strut_diameter") = 0.0,
                  "The paper's parametrisation (l, r11, r12, h, d, r_b2, beta, L_tool); angles in radians.")
      .def_static("paper_type2", &GuidewayHexapod::paper_type2, "TABLE I, type 2.")
      .def_property_readonly("guide_start", [](const GuidewayHexapod& g) { return anchors_to_array(g.geometry().guide_start); })
      .def_property_readonly("guide_end", [](const GuidewayHexapod& g) { return anchors_to_array(g.geometry().guide_end); })
      .def_property_readonly("guide_lengths", [](const GuidewayHexapod& g) { return legs_to_array(g.guide_lengths()); })
      .def_property_readonly("strut_length", &GuidewayHexapod::strut_length)
      .def_property_readonly("branch", [](const GuidewayHexapod& g) { return g.geometry().branch; })
      .def("slider_points", [](const GuidewayHexapod& g, const ArrayLike& s) {
            const LegVector v = legs_from_object(s, "sliders");
            if (!v.allFinite()) throw InvalidArgument("sliders: must be finite");
            return anchors_to_array(g.slider_points(v));
          }, py::arg("sliders"), "Base joint positions (6,3) for slider parameters s.")
      .def("equivalent_stewart", [](const GuidewayHexapod& g, const ArrayLike& s) {
            return g.equivalent_stewart(legs_from_object(s, "sliders"));
          }, py::arg("sliders"), "The 6-6 Stewart platform with base anchors at the sliders and every strut of length l.")
      .def(py::pickle(
          [](const GuidewayHexapod& h) {  // state = the constructor's arguments and the sensor offsets
            const GuidewayGeometry& g = h.geometry();
            return py::dict(py::arg("guide_start") = anchors_to_array(g.guide_start),
                            py::arg("guide_end") = anchors_to_array(g.guide_end),
                            py::arg("platform_anchors") = anchors_to_array(g.platform_anchors),
                            py::arg("strut_length") = g.strut_length,
                            py::arg("tool_offset") = vector3_to_array(g.tool_offset), py::arg("branch") = g.branch,
                            py::arg("joint_limits") = g.joint_limits,
                            py::arg("length_offsets") = legs_to_array(h.length_offsets()));
          },
          [](const py::dict& d) {
            const GuidewayHexapod h = guideway_from(d["guide_start"], d["guide_end"], d["platform_anchors"],
                                                    d["strut_length"].cast<double>(), d["tool_offset"],
                                                    d["branch"].cast<SliderBranch>(), d["joint_limits"].cast<JointLimits>());
            // calibrated sensor offsets (absent from pickles made before they existed)
            return d.contains("length_offsets") ? h.with_length_offsets(legs_from_object(d["length_offsets"], "length_offsets")) : h;
          }));
  def_repr(cls, {"strut_length", "branch", "tool_offset", "characteristic_length"});
  add_pose_methods<GuidewayHexapod>(cls,
      "Slider parameters s (6,) in [0,1] at one pose, (N,6) for N poses, on the configured branch. Values\n"
      "outside [0,1] (off the guideway) or NaN (strut cannot reach the guideway line) mean unreachable.");
}

}  // namespace hexapod::bindings
