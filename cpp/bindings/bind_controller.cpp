// Controller features (issue 16): frames and pivot, certified move validation, axis limits, leg
// velocities and forces. Thin: argument conversion, one C++ call per pose, statuses to exceptions
// where Python has no status to read.
#include <pybind11/native_enum.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "convert.hpp"
#include "frames_argument.hpp"
#include "hexapod/framed.hpp"
#include "hexapod/axis_limits.hpp"
#include "hexapod/frames.hpp"
#include "hexapod/move_validation.hpp"
#include "hexapod/trajectory_validation.hpp"
#include "hexapod/velocity_statics.hpp"
#include "model_argument.hpp"
#include "value_class.hpp"

/// A frame argument: a Frame member or its name 'base', 'user', 'tool'.
HEXAPOD_TYPED_OBJECT(FrameArgument, "Frame | str")

namespace hexapod::bindings {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Vector3d finite_vector3(const py::handle& object, const char* name) {
  const Vector3d v = vector3_from_object(object, name);
  if (!v.allFinite()) throw InvalidArgument(std::string(name) + ": must be finite");
  return v;
}

Vector6d vector6_from_object(const py::handle& object, const char* name) {
  const Array a = as_array(object, name);
  if (a.ndim() != 1 || a.shape(0) != 6) throw InvalidArgument(std::string(name) + ": expected shape (6,); got " + shape_string(a));
  const Vector6d v = Eigen::Map<const Vector6d>(a.data());
  if (!v.allFinite()) throw InvalidArgument(std::string(name) + ": must be finite");
  return v;
}

py::array_t<double> vector6_to_array(const Vector6d& v) {
  py::array_t<double> out(6);
  Eigen::Map<Vector6d>(out.mutable_data()) = v;
  return out;
}

MoveOptions move_options(const OptionalArrayLike& pivot, double min_sigma, const OptionalFloat& characteristic_length,
                         const OptionalArrayLike& workspace_min, const OptionalArrayLike& workspace_max, double tolerance,
                         int max_evaluations) {
  MoveOptions o;
  if (!pivot.is_none()) o.pivot = finite_vector3(pivot, "pivot");
  if (!(o.pivot.cwiseAbs().maxCoeff() <= kMaxCoordinate))
    throw InvalidArgument("pivot coordinates must be at most 1e100 in magnitude");
  if (!(min_sigma >= 0.0) || !std::isfinite(min_sigma))
    throw InvalidArgument("min_sigma must be finite and >= 0 (got " + std::to_string(min_sigma) + ")");
  o.min_sigma = min_sigma;
  if (!characteristic_length.is_none()) {
    o.characteristic_length = cast_argument<double>(characteristic_length, "characteristic_length", "float or None");
    if (!(o.characteristic_length > 0.0) || !std::isfinite(o.characteristic_length))
      throw InvalidArgument("characteristic_length must be finite and > 0 (got " + std::to_string(o.characteristic_length) + ")");
  }
  if (!workspace_min.is_none()) o.workspace_min = vector3_from_object(workspace_min, "workspace_min");
  if (!workspace_max.is_none()) o.workspace_max = vector3_from_object(workspace_max, "workspace_max");
  if (o.workspace_min.array().isNaN().any() || o.workspace_max.array().isNaN().any() ||
      !(o.workspace_min.array() <= o.workspace_max.array()).all())
    throw InvalidArgument("workspace_min must be <= workspace_max on every axis (no NaN)");
  if (!(tolerance > 0.0) || !std::isfinite(tolerance))
    throw InvalidArgument("tolerance must be finite and > 0 (got " + std::to_string(tolerance) + ")");
  o.tolerance = tolerance;
  if (max_evaluations < 2) throw InvalidArgument("max_evaluations must be >= 2 (got " + std::to_string(max_evaluations) + ")");
  o.max_evaluations = max_evaluations;
  return o;
}

std::string describe(const MoveValidation& r) {
  std::ostringstream out;
  if (r.feasible) return "feasible";
  if (r.reason == MoveLimit::Undecided) {
    out << "undecided: evaluation cap hit; clean up to s = " << r.clean_until;
    return out.str();
  }
  if (r.reason == MoveLimit::InvalidPose) return "invalid input (non-finite or non-rigid pose, or bad options)";
  out << to_string(r.reason);
  if (r.reason == MoveLimit::Workspace) out << " (axis " << "xyz"[r.leg] << ")";
  else if (r.reason == MoveLimit::Collision) out << " of legs " << r.leg << " and " << r.other_leg;
  else if (r.leg >= 0) out << " of leg " << r.leg;
  out << " at s = " << r.first_violation << " (margin " << r.margin << ")";
  return out.str();
}

Pose pose_arg(const py::handle& object, const char* name) { return pose_from_object(object, name); }

std::vector<Pose> poses_arg(const py::handle& object, const char* name) {
  const PoseBatch batch = pose_batch(object, name);
  std::vector<Pose> poses(batch.count);
  for (py::ssize_t k = 0; k < batch.count; ++k)
    if (!batch.read(k, poses[k])) throw_bad_pose(name, k, batch.single);
  return poses;
}

std::vector<double> times_arg(const py::handle& object, size_t count) {
  const Array a = as_array(object, "times");
  if (a.ndim() != 1 || static_cast<size_t>(a.shape(0)) != count)
    throw InvalidArgument("times: expected shape (" + std::to_string(count) + ",) (one per pose); got " + shape_string(a));
  return std::vector<double>(a.data(), a.data() + count);
}

/// Applies f to one pose (4,4) or a batch (N,4,4) / (N,6); returns (4,4) or (N,4,4).
template <class F>
py::array_t<double> map_poses(const py::handle& object, const char* name, F&& f) {
  const PoseBatch batch = pose_batch(object, name);
  std::vector<py::ssize_t> shape = batch_shape(batch, {4, 4});
  py::array_t<double> out(shape);
  double* data = out.mutable_data();
  for (py::ssize_t k = 0; k < batch.count; ++k) {
    Pose T;
    if (!batch.read(k, T)) throw_bad_pose(name, k, batch.single);
    const Eigen::Matrix4d M = f(T).matrix();
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(data + 16 * k) = M;
  }
  return out;
}

Frame frame_arg(const FrameArgument& frame) {
  py::detail::make_caster<Frame> member;
  if (member.load(frame, false)) return py::detail::cast_op<Frame>(member);
  const std::string name = py::str(frame);
  if (name == "base") return Frame::Base;
  if (name == "user") return Frame::User;
  if (name == "tool") return Frame::Tool;
  throw InvalidArgument("frame must be 'base', 'user' or 'tool' (got '" + name + "')");
}

Frames frames_from(const OptionalArrayLike& user, const OptionalArrayLike& tool, const OptionalArrayLike& pivot) {
  Frames f;
  if (!user.is_none()) f.T_base_user = pose_arg(user, "T_base_user");
  if (!tool.is_none()) f.T_platform_tool = pose_arg(tool, "T_platform_tool");
  if (!pivot.is_none()) f.p_tool_pivot = finite_vector3(pivot, "pivot");
  return f;
}

py::array_t<double> limits_to_array(const Eigen::Matrix<double, 6, 2>& limits) {
  py::array_t<double> out({6, 2});
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 2; ++j) out.mutable_at(i, j) = limits(i, j);
  return out;
}

/// Six (min-end, max-end) pairs as a list of tuples, and back (pickle).
template <class V>
py::list pairs_to_list(const std::array<std::array<V, 2>, 6>& pairs) {
  py::list rows;
  for (const auto& r : pairs) rows.append(py::make_tuple(r[0], r[1]));
  return rows;
}
template <class V>
void pairs_from_list(const py::handle& object, std::array<std::array<V, 2>, 6>& pairs, const char* name) {
  const auto rows = object.cast<std::vector<std::array<V, 2>>>();
  if (rows.size() != 6) throw InvalidArgument(std::string(name) + ": expected 6 pairs; got " + std::to_string(rows.size()));
  for (std::size_t i = 0; i < 6; ++i) pairs[i] = rows[i];
}

/// Raises for statuses without an answer.
void require_answer(Status status, const char* what) {
  if (!has_answer(status)) throw InvalidArgument(std::string(what) + ": " + to_string(status) + " at this pose");
}

#define HEXAPOD_MOVE_KWARGS                                                                                      \
  py::arg("pivot") = py::none(), py::kw_only(), py::arg("min_sigma") = 0.0,                                     \
      py::arg("characteristic_length") = py::none(), py::arg("workspace_min") = py::none(),                     \
      py::arg("workspace_max") = py::none(), py::arg("tolerance") = 1e-9, py::arg("max_evaluations") = 200000

}  // namespace

void bind_controller(py::module_& m) {
  // A reason code (as Constraint and PointLimit): IntEnum.
  py::native_enum<MoveLimit>(m, "MoveLimit", "enum.IntEnum", "Why a move or trajectory is not feasible (see move_validation.hpp).")
      .value("NONE", MoveLimit::None)
      .value("MIN_STROKE", MoveLimit::MinStroke)
      .value("MAX_STROKE", MoveLimit::MaxStroke)
      .value("MIN_SLIDER", MoveLimit::MinSlider)
      .value("MAX_SLIDER", MoveLimit::MaxSlider)
      .value("SLIDER_BRANCH", MoveLimit::SliderBranch)
      .value("BASE_JOINT", MoveLimit::BaseJoint)
      .value("PLATFORM_JOINT", MoveLimit::PlatformJoint)
      .value("COLLISION", MoveLimit::Collision)
      .value("WORKSPACE", MoveLimit::Workspace)
      .value("SIGMA_MIN", MoveLimit::SigmaMin)
      .value("LEG_SPEED", MoveLimit::LegSpeed)
      .value("LEG_ACCELERATION", MoveLimit::LegAcceleration)
      .value("INVALID_POSE", MoveLimit::InvalidPose)
      .value("UNDECIDED", MoveLimit::Undecided)
      .finalize();
  set_enum_property(m.attr("MoveLimit"), "label", [](MoveLimit l) { return std::string(to_string(l)); },
                    "Short name, e.g. 'max_stroke'.");

  py::class_<MoveValidation> validation(m, "MoveValidation", "Result of validate_move / validate_trajectory.");
  def_result(validation, field("feasible", &MoveValidation::feasible), field("reason", &MoveValidation::reason, "A MoveLimit (NONE when feasible)."),
             field("status", &MoveValidation::status),
             field("first_violation", &MoveValidation::first_violation,
                   "s of the first infeasible pose (a time for trajectories); NaN when feasible."),
             field("clean_until", &MoveValidation::clean_until, "[0, clean_until] is proved feasible."),
             field("leg", &MoveValidation::leg, "Leg of the violation, -1 when none (the axis 0-2 for WORKSPACE)."),
             field("other_leg", &MoveValidation::other_leg, "The second strut of a COLLISION, else -1."),
             field("margin", &MoveValidation::margin), field("evaluations", &MoveValidation::evaluations));
  validation.def_property_readonly("message", [](const MoveValidation& r) { return describe(r); }, "One line for people.")
      .def("__bool__", [](const MoveValidation& r) { return r.feasible; });

  m.def("validate_move",
        [](const ModelArgument& model, const ArrayLike& T_from, const ArrayLike& T_to, const OptionalArrayLike& pivot, double min_sigma,
           const OptionalFloat& length, const OptionalArrayLike& wmin, const OptionalArrayLike& wmax, double tolerance, int max_evaluations,
           const OptionalFrames& frames_object) {
          const MoveOptions o = move_options(pivot, min_sigma, length, wmin, wmax, tolerance, max_evaluations);
          const Pose a = pose_arg(T_from, "T_from"), b = pose_arg(T_to, "T_to");
          const std::optional<Frames> frames = frames_argument(frames_object);
          if (frames && !pivot.is_none())
            throw InvalidArgument("pivot: with frames the pivot is frames.pivot (in the tool frame); pass pivot=None");
          return with_model(model, [&](const auto& mdl) {
            py::gil_scoped_release release;
            return frames ? validate_move(mdl, *frames, a, b, o) : validate_move(mdl, a, b, o);
          });
        },
        py::arg("model"), py::arg("T_from"), py::arg("T_to"), HEXAPOD_MOVE_KWARGS, py::arg("frames") = py::none(),
        "Certified check of the straight move T_from -> T_to (translation of the pivot linear in s, rotation on the\n"
        "geodesic about the pivot; pivot in the platform frame, default its origin). Every constraint of the model\n"
        "(stroke or slider range, joint cones, strut collisions) plus optional min_sigma and a workspace box on the\n"
        "pivot's base-frame position. No violation between samples is missed (docs/controller.md). With frames (a\n"
        "Frames), T_from and T_to are tool poses in the user frame and the pivot is frames.pivot (pivot must be None);\n"
        "the move is the same motion in every frame.");

  m.def("validate_trajectory",
        [](const ModelArgument& model, const ArrayLike& poses, const ArrayLike& times, const OptionalArrayLike& pivot, double min_sigma,
           const OptionalFloat& length, const OptionalArrayLike& wmin, const OptionalArrayLike& wmax, double tolerance, int max_evaluations,
           double max_leg_speed, double max_leg_acceleration, const OptionalFrames& frames_object) {
          TrajectoryLimits limits;
          limits.move = move_options(pivot, min_sigma, length, wmin, wmax, tolerance, max_evaluations);
          limits.max_leg_speed = max_leg_speed;
          limits.max_leg_acceleration = max_leg_acceleration;
          const std::vector<Pose> p = poses_arg(poses, "poses");
          const std::vector<double> t = times_arg(times, p.size());
          const std::optional<Frames> frames = frames_argument(frames_object);
          if (frames && !pivot.is_none())
            throw InvalidArgument("pivot: with frames the pivot is frames.pivot (in the tool frame); pass pivot=None");
          return with_model(model, [&](const auto& mdl) {
            return frames ? validate_trajectory(mdl, *frames, p, t, limits) : validate_trajectory(mdl, p, t, limits);
          });
        },
        py::arg("model"), py::arg("poses"), py::arg("times"), HEXAPOD_MOVE_KWARGS, py::arg("max_leg_speed") = kInf,
        py::arg("max_leg_acceleration") = kInf, py::arg("frames") = py::none(),
        "Validates poses (N,4,4) at increasing times (N,): each segment a certified straight move, plus leg speed and\n"
        "acceleration limits on divided differences. first_violation is a time. With frames (a Frames), the poses\n"
        "are tool poses in the user frame and the pivot is frames.pivot (pivot must be None).");

  py::class_<ConstraintMargins> margins(m, "ConstraintMargins", "Smallest margin of each kind at one pose (negative = violated).");
  def_result(margins, field("stroke", &ConstraintMargins::stroke), field("joint", &ConstraintMargins::joint),
             field("collision", &ConstraintMargins::collision), field("sigma", &ConstraintMargins::sigma),
             field("workspace", &ConstraintMargins::workspace));

  m.def("move_margins",
        [](const ModelArgument& model, const ArrayLike& T_from, const ArrayLike& T_to, const ArrayLike& s, const OptionalArrayLike& pivot,
           double min_sigma, const OptionalFloat& length, const OptionalArrayLike& wmin, const OptionalArrayLike& wmax) {
          const MoveOptions o = move_options(pivot, min_sigma, length, wmin, wmax, 1e-9, 200000);
          const StraightMove move = StraightMove::between(pose_arg(T_from, "T_from"), pose_arg(T_to, "T_to"), o.pivot);
          const Array grid = as_array(s, "s");
          if (grid.ndim() != 1) throw InvalidArgument("s: expected shape (N,); got " + shape_string(grid));
          const py::ssize_t n = grid.shape(0);
          py::dict out;
          std::vector<py::array_t<double>> columns(5, py::array_t<double>(0));
          for (auto& c : columns) c = py::array_t<double>(n);
          with_model(model, [&](const auto& mdl) {
            for (py::ssize_t k = 0; k < n; ++k) {
              const ConstraintMargins c = constraint_margins(mdl, move.at(grid.data()[k]), o);
              const double values[5] = {c.stroke, c.joint, c.collision, c.sigma, c.workspace};
              for (int j = 0; j < 5; ++j) columns[j].mutable_data()[k] = values[j];
            }
            return 0;
          });
          const char* names[5] = {"stroke", "joint", "collision", "sigma", "workspace"};
          for (int j = 0; j < 5; ++j) out[names[j]] = columns[j];
          return out;
        },
        py::arg("model"), py::arg("T_from"), py::arg("T_to"), py::arg("s"), py::arg("pivot") = py::none(), py::kw_only(),
        py::arg("min_sigma") = 0.0, py::arg("characteristic_length") = py::none(), py::arg("workspace_min") = py::none(),
        py::arg("workspace_max") = py::none(),
        "Smallest margin of each kind along the move at the parameters s (N,): a dict of (N,) arrays 'stroke'\n"
        "(length; slider travel for the guideway), 'joint' (strut . axis - cos(cone) |strut|, length), 'collision'\n"
        "(distance - diameter), 'sigma' (sigma_min - min_sigma), 'workspace'. +inf where a check is off.");

  py::class_<AxisLimits> limits(m, "AxisLimits", "Result of axis_limits_result: limits (6, 2) and what stops each end.");
  limits.def_property_readonly("limits", [](const AxisLimits& a) { return limits_to_array(a.limits); })
      .def_readonly("status", &AxisLimits::status)
      .def_property_readonly("reason", [](const AxisLimits& a) { return pairs_to_list(a.reason); },
                             "Six (min-end, max-end) pairs of MoveLimit.")
      .def_property_readonly("leg", [](const AxisLimits& a) { return pairs_to_list(a.leg); })
      .def_property_readonly("other_leg", [](const AxisLimits& a) { return pairs_to_list(a.other_leg); },
                             "The second strut of COLLISION ends (else -1).")
      .def_property_readonly("evaluations", [](const AxisLimits& a) { return pairs_to_list(a.evaluations); },
                             "Poses evaluated by each end's search.")
      .def(py::pickle(
          [](const AxisLimits& a) {
            return py::dict(py::arg("limits") = limits_to_array(a.limits), py::arg("status") = a.status,
                            py::arg("reason") = pairs_to_list(a.reason), py::arg("leg") = pairs_to_list(a.leg),
                            py::arg("other_leg") = pairs_to_list(a.other_leg),
                            py::arg("evaluations") = pairs_to_list(a.evaluations));
          },
          [](const py::dict& d) {
            AxisLimits a;
            const Array l = as_array(d["limits"], "limits");
            if (l.ndim() != 2 || l.shape(0) != 6 || l.shape(1) != 2)
              throw InvalidArgument("limits: expected shape (6, 2); got " + shape_string(l));
            for (int i = 0; i < 6; ++i)
              for (int j = 0; j < 2; ++j) a.limits(i, j) = l.at(i, j);
            a.status = d["status"].cast<Status>();
            pairs_from_list(d["reason"], a.reason, "reason");
            pairs_from_list(d["leg"], a.leg, "leg");
            pairs_from_list(d["other_leg"], a.other_leg, "other_leg");
            pairs_from_list(d["evaluations"], a.evaluations, "evaluations");
            return a;
          }));
  def_copy(limits);
  def_repr(limits, {"status", "limits", "reason", "leg", "other_leg"});

  auto limits_of = [](const ModelArgument& model, const ArrayLike& T, const OptionalArrayLike& pivot, double min_sigma, const OptionalFloat& length,
                      const OptionalArrayLike& wmin, const OptionalArrayLike& wmax, double tolerance, int max_evaluations) {
    const MoveOptions o = move_options(pivot, min_sigma, length, wmin, wmax, tolerance, max_evaluations);
    const Pose pose = pose_arg(T, "T");
    return with_model(model, [&](const auto& mdl) {
      py::gil_scoped_release release;
      return axis_limits(mdl, pose, o);
    });
  };
  m.def("axis_limits_result", limits_of, py::arg("model"), py::arg("T"), HEXAPOD_MOVE_KWARGS,
        "axis_limits with the reasons and legs of each end and the status (UNREACHABLE at an infeasible pose).");
  m.def("axis_limits",
        [limits_of](const ModelArgument& model, const ArrayLike& T, const OptionalArrayLike& pivot, double min_sigma, const OptionalFloat& length,
                    const OptionalArrayLike& wmin, const OptionalArrayLike& wmax, double tolerance, int max_evaluations) {
          const AxisLimits a = limits_of(model, T, pivot, min_sigma, length, wmin, wmax, tolerance, max_evaluations);
          if (a.status == Status::Unreachable)
            throw InvalidArgument(std::string("axis_limits: the pose itself violates ") + to_string(a.reason[0][0]) +
                                  (a.leg[0][0] >= 0 ? " of leg " + std::to_string(a.leg[0][0]) : std::string()));
          return limits_to_array(a.limits);
        },
        py::arg("model"), py::arg("T"), HEXAPOD_MOVE_KWARGS,
        "(6, 2) array of [min, max] displacement (0 inside) along x, y, z of the base (the pivot translated) and\n"
        "about the base x, y, z axes through the pivot (radians, searched up to +-pi) keeping every constraint,\n"
        "the other five coordinates held. Raises HexapodError when the pose itself is infeasible.");

  // --- frames ---
  py::native_enum<Frame>(m, "Frame", "enum.Enum", "Axes a relative move, twist or wrench is expressed in; str() is the short name.")
      .value("BASE", Frame::Base)
      .value("USER", Frame::User)
      .value("TOOL", Frame::Tool)
      .finalize();
  set_enum_method(m.attr("Frame"), "__str__", [](Frame f) { return to_string(f); });
  py::class_<Frames> frames(m, "Frames",
                     "Base, user (work) and tool frames and the pivot point (see frames.hpp). Poses are 4x4 arrays;\n"
                     "'platform' poses are the model's poses (T_base_platform).");
  frames.def(py::init(&frames_from),
           py::arg("T_base_user") = py::none(), py::arg("T_platform_tool") = py::none(), py::arg("pivot") = py::none())
      .def_property("T_base_user", [](const Frames& f) { return pose_to_array(f.T_base_user); },
                    [](Frames& f, const ArrayLike& T) { f.T_base_user = pose_arg(T, "T_base_user"); })
      .def_property("T_platform_tool", [](const Frames& f) { return pose_to_array(f.T_platform_tool); },
                    [](Frames& f, const ArrayLike& T) { f.T_platform_tool = pose_arg(T, "T_platform_tool"); })
      .def_property("pivot", [](const Frames& f) { return vector3_to_array(f.p_tool_pivot); },
                    [](Frames& f, const ArrayLike& p) { f.p_tool_pivot = finite_vector3(p, "pivot"); }, "Pivot point in the tool frame.")
      .def("pivot_in_platform", [](const Frames& f) { const Vector3d p = f.pivot_in_platform(); return py::array_t<double>(3, p.data()); })
      .def("pivot_in_base", [](const Frames& f, const ArrayLike& T) {
        const Vector3d p = f.pivot_in_base(pose_arg(T, "T_base_platform"));
        return py::array_t<double>(3, p.data());
      }, py::arg("T_base_platform"))
      .def("platform_from_user_tool", [](const Frames& f, const ArrayLike& T) { return map_poses(T, "T_user_tool", [&](const Pose& P) { return f.platform_from_user_tool(P); }); },
           py::arg("T_user_tool"),
           "The model pose for a tool pose in the user frame; (4,4) or a batch (N,4,4): feed it to inverse_kinematics,\n"
           "the FK solvers' initial guesses or the trackers, and convert their poses back with user_tool_from_platform.")
      .def("user_tool_from_platform", [](const Frames& f, const ArrayLike& T) { return map_poses(T, "T_base_platform", [&](const Pose& P) { return f.user_tool_from_platform(P); }); },
           py::arg("T_base_platform"))
      .def("base_tool_from_platform", [](const Frames& f, const ArrayLike& T) { return map_poses(T, "T_base_platform", [&](const Pose& P) { return f.base_tool_from_platform(P); }); },
           py::arg("T_base_platform"))
      .def("platform_from_base_tool", [](const Frames& f, const ArrayLike& T) { return map_poses(T, "T_base_tool", [&](const Pose& P) { return f.platform_from_base_tool(P); }); },
           py::arg("T_base_tool"))
      .def("displace", [](const Frames& f, const ArrayLike& T, const ArrayLike& delta, const FrameArgument& frame) {
             return pose_to_array(f.displace(pose_arg(T, "T_base_platform"), pose_arg(delta, "delta"), frame_arg(frame)));
           }, py::arg("T_base_platform"), py::arg("delta"), py::arg_v("frame", Frame::Base, "Frame.BASE"),
           "Applies a relative move (translation of the pivot, rotation about it) given in the axes of frame (a Frame or 'base', 'user', 'tool').")
      .def("platform_twist", [](const Frames& f, const ArrayLike& T, const ArrayLike& x, const FrameArgument& frame) {
             return vector6_to_array(f.platform_twist(pose_arg(T, "T_base_platform"), vector6_from_object(x, "twist"), frame_arg(frame)));
           }, py::arg("T_base_platform"), py::arg("twist"), py::arg_v("frame", Frame::Base, "Frame.BASE"),
           "Twist (v, w) of the pivot in the frame's axes -> the model's twist (base axes, platform origin).")
      .def("platform_wrench", [](const Frames& f, const ArrayLike& T, const ArrayLike& w, const FrameArgument& frame) {
             return vector6_to_array(f.platform_wrench(pose_arg(T, "T_base_platform"), vector6_from_object(w, "wrench"), frame_arg(frame)));
           }, py::arg("T_base_platform"), py::arg("wrench"), py::arg_v("frame", Frame::Base, "Frame.BASE"),
           "Wrench (f, moment about the pivot) in the frame's axes -> the model's wrench (base axes, about the platform origin).")
      .def(py::pickle(
          [](const Frames& f) {  // state = the constructor's arguments
            return py::dict(py::arg("T_base_user") = pose_to_array(f.T_base_user),
                            py::arg("T_platform_tool") = pose_to_array(f.T_platform_tool),
                            py::arg("pivot") = vector3_to_array(f.p_tool_pivot));
          },
          [](const py::dict& d) { return frames_from(d["T_base_user"], d["T_platform_tool"], d["pivot"]); }));
  def_copy(frames);
  def_repr(frames, {"T_base_user", "T_platform_tool", "pivot"});

  // --- velocities and statics ---
  m.def("leg_rates_from_twist", [](const ModelArgument& model, const ArrayLike& T, const ArrayLike& twist) {
          const Pose pose = pose_arg(T, "T");
          const Vector6d x = vector6_from_object(twist, "twist");
          LegVector out;
          require_answer(with_model(model, [&](const auto& mdl) { return leg_rates_from_twist(mdl, pose, x, out); }), "leg_rates_from_twist");
          return legs_to_array(out);
        }, py::arg("model"), py::arg("T"), py::arg("twist"), "J x: strut length rates (slider travel rates) for a twist (v, w).");
  m.def("twist_from_leg_rates", [](const ModelArgument& model, const ArrayLike& T, const ArrayLike& rates) {
          const Pose pose = pose_arg(T, "T");
          const LegVector r = legs_from_object(rates, "leg_rates");
          Vector6d out;
          require_answer(with_model(model, [&](const auto& mdl) { return twist_from_leg_rates(mdl, pose, r, out); }), "twist_from_leg_rates");
          return vector6_to_array(out);
        }, py::arg("model"), py::arg("T"), py::arg("leg_rates"), "J^-1 qdot; raises at a singular pose.");
  m.def("leg_forces_from_wrench", [](const ModelArgument& model, const ArrayLike& T, const ArrayLike& wrench) {
          const Pose pose = pose_arg(T, "T");
          const Vector6d w = vector6_from_object(wrench, "wrench");
          LegVector out;
          require_answer(with_model(model, [&](const auto& mdl) { return leg_forces_from_wrench(mdl, pose, w, out); }), "leg_forces_from_wrench");
          return legs_to_array(out);
        }, py::arg("model"), py::arg("T"), py::arg("wrench"),
        "f with J^T f = w: the leg forces that exert the wrench w on the platform (f > 0 pushes it from the base).");
  m.def("wrench_from_leg_forces", [](const ModelArgument& model, const ArrayLike& T, const ArrayLike& forces) {
          const Pose pose = pose_arg(T, "T");
          const LegVector f = legs_from_object(forces, "leg_forces");
          Vector6d out;
          require_answer(with_model(model, [&](const auto& mdl) { return wrench_from_leg_forces(mdl, pose, f, out); }), "wrench_from_leg_forces");
          return vector6_to_array(out);
        }, py::arg("model"), py::arg("T"), py::arg("leg_forces"), "J^T f.");

  py::class_<TrajectoryPeaks> peaks(m, "TrajectoryPeaks", "Peak leg speed, acceleration and force along a trajectory, with where.");
  def_result(peaks, field("peak_speed", &TrajectoryPeaks::peak_speed), field("speed_leg", &TrajectoryPeaks::speed_leg),
             field("speed_time", &TrajectoryPeaks::speed_time),
             field("peak_acceleration", &TrajectoryPeaks::peak_acceleration),
             field("acceleration_leg", &TrajectoryPeaks::acceleration_leg),
             field("acceleration_time", &TrajectoryPeaks::acceleration_time),
             field("peak_force", &TrajectoryPeaks::peak_force), field("force_leg", &TrajectoryPeaks::force_leg),
             field("force_time", &TrajectoryPeaks::force_time), field("status", &TrajectoryPeaks::status),
             field("bad_sample", &TrajectoryPeaks::bad_sample));
  m.def("trajectory_peaks", [](const ModelArgument& model, const ArrayLike& poses, const ArrayLike& times, const OptionalArrayLike& wrench) {
          const std::vector<Pose> p = poses_arg(poses, "poses");
          const std::vector<double> t = times_arg(times, p.size());
          const Vector6d w = wrench.is_none() ? Vector6d::Zero() : vector6_from_object(wrench, "wrench");
          return with_model(model, [&](const auto& mdl) { return trajectory_peaks(mdl, p, t, w); });
        }, py::arg("model"), py::arg("poses"), py::arg("times"), py::arg("wrench") = py::none(),
        "Peaks along poses (N,4,4) at times (N,): speeds from divided differences, forces J^-T w for the constant wrench.");
}

}  // namespace hexapod::bindings
