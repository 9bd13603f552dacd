// Tracking: trajectories A/B, the trackers, and the simulation runner (thin; the loop is C++).
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "frames_argument.hpp"
#include "hexapod/framed.hpp"
#include "model_argument.hpp"
#include "value_class.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/tracking/presets.hpp"
#include "hexapod/tracking/simulation.hpp"

/// A trajectory argument: a PaperTrajectory member or its name "A" / "B".
HEXAPOD_TYPED_OBJECT(TrajectoryArgument, "PaperTrajectory | str")

namespace hexapod::bindings {
namespace {

PaperTrajectory trajectory_from(const py::handle& which) {
  py::detail::make_caster<PaperTrajectory> member;
  if (member.load(which, false)) return py::detail::cast_op<PaperTrajectory>(member);
  const std::string name = py::str(which);
  if (name == "A" || name == "a") return PaperTrajectory::A;
  if (name == "B" || name == "b") return PaperTrajectory::B;
  throw InvalidArgument("trajectory must be 'A' or 'B' (got '" + name + "')");
}

std::vector<Pose> poses_from(const py::handle& object) {
  const PoseBatch batch = pose_batch(object, "poses");
  std::vector<Pose> poses(static_cast<std::size_t>(batch.count));
  for (py::ssize_t k = 0; k < batch.count; ++k)
    if (!batch.read(k, poses[static_cast<std::size_t>(k)])) throw_bad_pose("poses", k, batch.single);
  return poses;
}

py::array_t<double> poses_to_array(const std::vector<Pose>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto a = out.mutable_unchecked<3>();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Matrix4d m = poses[k].matrix();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) a(static_cast<py::ssize_t>(k), i, j) = m(i, j);
  }
  return out;
}

template <class T, class F>
py::array_t<T> column(std::size_t n, F&& f) {
  py::array_t<T> out(static_cast<py::ssize_t>(n));
  auto a = out.template mutable_unchecked<1>();
  for (std::size_t k = 0; k < n; ++k) a(static_cast<py::ssize_t>(k)) = f(k);
  return out;
}

template <class Tracker, class Model>
void bind_tracker(py::module_& m, const char* name, const char* doc) {
  py::class_<Tracker> cls(m, name, doc);
  cls.def(py::init([](const Model& model, const ArrayLike& pose, const TrackerOptions& options, const OptionalFrames& frames) {
             const Pose T = pose_from_object(pose, "initial_pose");
             const std::optional<Frames> f = frames_argument(frames);
             return Tracker(model, f ? f->platform_from_user_tool(T) : T, options);
           }),
           py::arg("model"), py::arg("initial_pose"), py::arg("options") = TrackerOptions{}, py::kw_only(),
           py::arg("frames") = py::none(), (std::string("Starts at initial_pose. The pose property is always the platform pose in the base frame.") + kFramesDoc).c_str())
      .def(
          "update",
          [](Tracker& t, const ArrayLike& measurement, const OptionalFrames& frames_object) {
            const LegVector legs = legs_from_object(measurement, "measurement");
            const std::optional<Frames> frames = frames_argument(frames_object);
            TrackResult r;
            if (!frames) {
              t.update(legs, r);
              return r;
            }
            FramedTrackResult framed;  // framed.hpp: pose and prediction as the tool's in the user frame
            update(t, *frames, legs, framed);
            r = framed.track;
            r.T_base_platform = framed.T_user_tool;
            r.prediction = framed.prediction_user_tool;
            return r;
          },
          py::arg("measurement"), py::kw_only(), py::arg("frames") = py::none(),
          (std::string("One control cycle; returns a TrackResult.") + kFramesDoc).c_str())
      .def(
          "reset",
          [](Tracker& t, const ArrayLike& pose, const OptionalFrames& frames_object) {
            const Pose T = pose_from_object(pose, "pose");
            const std::optional<Frames> frames = frames_argument(frames_object);
            if (frames) reset(t, *frames, T);
            else t.reset(T);
          },
          py::arg("pose"), py::kw_only(), py::arg("frames") = py::none(),
          (std::string("Restarts from a known pose.") + kFramesDoc).c_str())
      .def_property_readonly("pose", [](const Tracker& t) { return pose_to_array(t.pose()); })
      // A copy, not a reference into the tracker: `tracker.options.max_iterations = -1` must not
      // reach update() unvalidated. Changes go through set_options, which validates.
      .def_property_readonly(
          "options", [](const Tracker& t) { return TrackerOptions(t.options()); },
          "A copy of the options; change them with set_options (validated).")
      .def("set_options", &Tracker::set_options, py::arg("options"),
           "Validates (HexapodError naming the field; the tracker is unchanged then) and replaces the options.");
  def_copy(cls);  // a copy carries the whole tracking state (history, latches): it continues identically
  def_repr(cls, {"pose", "options"});
}

}  // namespace

/// simulate_tracking's result as a dict of per-cycle arrays, for either hexapod type.
template <class Model>
py::dict simulate_tracking_dict(const Model& platform, const ArrayLike& poses, double period,
                                const TrackerOptions& options, double wrong_branch_error) {
  const std::vector<Pose> truth = poses_from(poses);
  TrackingRun run;
  {
    py::gil_scoped_release release;
    run = simulate_tracking(platform, truth, period, options, wrong_branch_error);
  }
  const std::size_t n = run.time.size();
  py::array_t<double> error({static_cast<py::ssize_t>(n), py::ssize_t{6}});
  auto e = error.mutable_unchecked<2>();
  for (std::size_t k = 0; k < n; ++k)
    for (int i = 0; i < 6; ++i) e(static_cast<py::ssize_t>(k), i) = run.error[k][i];
  py::dict out;
  out["time"] = column<double>(n, [&](std::size_t k) { return run.time[k]; });
  out["estimate"] = poses_to_array(run.estimate);
  out["error"] = error;
  out["status"] = column<int>(n, [&](std::size_t k) { return static_cast<int>(run.status[k]); });
  out["iterations"] = column<int>(n, [&](std::size_t k) { return run.iterations[k]; });
  out["sigma_min"] = column<double>(n, [&](std::size_t k) { return run.sigma_min[k]; });
  out["disagreement"] = column<double>(n, [&](std::size_t k) { return run.disagreement[k]; });
  out["allowed_disagreement"] = column<double>(n, [&](std::size_t k) { return run.allowed_disagreement[k]; });
  out["silent_wrong"] = run.silent_wrong;
  out["wrong"] = run.wrong;
  out["flagged"] = run.flagged;
  out["max_error"] = run.max_error;
  out["max_iterations"] = run.max_iterations;
  return out;
}

void bind_tracking(py::module_& m) {
  py::native_enum<Predictor>(m, "Predictor", "enum.Enum",
                             "Initial-guess predictor (eqs. 22-24 and quadratic); str() is the short name.")
      .value("PREVIOUS", Predictor::Previous)
      .value("LINEAR", Predictor::Linear)
      .value("SKIP", Predictor::Skip)
      .value("MIDPOINT", Predictor::Midpoint)
      .value("QUADRATIC", Predictor::Quadratic)
      .finalize();
  set_enum_method(m.attr("Predictor"), "__str__", [](Predictor p) { return to_string(p); });
  py::native_enum<TrackStatus>(m, "TrackStatus", "enum.IntEnum",
                               "Per-cycle verdict of a tracker; negative: measurement rejected.")
      .value("OK", TrackStatus::Ok)
      .value("NEAR_SINGULAR", TrackStatus::NearSingular)
      .value("BRANCH_JUMP", TrackStatus::BranchJump)
      .value("STALLED", TrackStatus::Stalled)
      .value("INVALID_INPUT", TrackStatus::InvalidInput)
      .value("OUT_OF_STROKE", TrackStatus::OutOfStroke)
      .value("LENGTH_JUMP", TrackStatus::LengthJump)
      .value("FAILED", TrackStatus::Failed)
      .finalize();
  py::native_enum<PaperTrajectory>(m, "PaperTrajectory", "enum.Enum", "The paper's test movements (eqs. 20, 21).")
      .value("A", PaperTrajectory::A)
      .value("B", PaperTrajectory::B)
      .finalize();
  set_enum_method(m.attr("PaperTrajectory"), "__str__",
                  [](PaperTrajectory t) { return t == PaperTrajectory::A ? "A" : "B"; });

  py::class_<TrackerOptions> options(m, "TrackerOptions", "Options of StewartTracker / GuidewayTracker (see tracker.hpp).");
  def_options(options, [](const TrackerOptions& o) { validate_tracker_options(o); },
              field("predictor", &TrackerOptions::predictor, "the seed of the first solve"),
              field("monitor_predictor", &TrackerOptions::monitor_predictor, "the motion the answer is checked against"),
              field("guard_branch", &TrackerOptions::guard_branch, "re-solve from alternative seeds when the monitor warns"),
              field("latch_branch_jump", &TrackerOptions::latch_branch_jump, "stay BRANCH_JUMP until reset()"),
              field("max_iterations", &TrackerOptions::max_iterations, "Newton iterations per solve"),
              field("max_solves", &TrackerOptions::max_solves, "solves per cycle (1 + alternatives)"),
              field("residual_tolerance", &TrackerOptions::residual_tolerance),
              field("accept_residual", &TrackerOptions::accept_residual),
              field("near_singular_sigma", &TrackerOptions::near_singular_sigma),
              field("agreement_ratio", &TrackerOptions::agreement_ratio),
              field("agreement_floor", &TrackerOptions::agreement_floor),
              field("max_measurement_step", &TrackerOptions::max_measurement_step, "NaN: derived from the geometry"),
              field("max_gap", &TrackerOptions::max_gap),
              field("sigma_iterations", &TrackerOptions::sigma_iterations));

  py::class_<TrackResult> result(m, "TrackResult", "Answer of one tracker cycle; check status before using pose.");
  result.def_property_readonly("T_base_platform", [](const TrackResult& r) { return pose_to_array(r.T_base_platform); })
      .def_property_readonly("pose", [](const TrackResult& r) { return pose_to_array(r.T_base_platform); })
      .def_property_readonly("prediction", [](const TrackResult& r) { return pose_to_array(r.prediction); })
      .def_property_readonly("status", [](const TrackResult& r) { return TrackStatusMember(enum_member(r.status)); })
      .def_readonly("iterations", &TrackResult::iterations)
      .def_readonly("solves", &TrackResult::solves)
      .def_readonly("candidates", &TrackResult::candidates)
      .def_readonly("residual_norm", &TrackResult::residual_norm)
      .def_readonly("sigma_min", &TrackResult::sigma_min)
      .def_readonly("disagreement", &TrackResult::disagreement)
      .def_readonly("allowed_disagreement", &TrackResult::allowed_disagreement)
      .def(py::pickle(
          [](const TrackResult& r) {
            return py::dict(py::arg("pose") = pose_to_array(r.T_base_platform), py::arg("status") = r.status,
                            py::arg("prediction") = pose_to_array(r.prediction), py::arg("iterations") = r.iterations,
                            py::arg("solves") = r.solves, py::arg("candidates") = r.candidates,
                            py::arg("residual_norm") = r.residual_norm, py::arg("sigma_min") = r.sigma_min,
                            py::arg("disagreement") = r.disagreement,
                            py::arg("allowed_disagreement") = r.allowed_disagreement);
          },
          [](const py::dict& d) {
            TrackResult r;
            r.T_base_platform = pose_from_state(d["pose"], "pose");
            r.status = d["status"].cast<TrackStatus>();
            r.prediction = pose_from_state(d["prediction"], "prediction");
            r.iterations = d["iterations"].cast<int>();
            r.solves = d["solves"].cast<int>();
            r.candidates = d["candidates"].cast<int>();
            r.residual_norm = d["residual_norm"].cast<double>();
            r.sigma_min = d["sigma_min"].cast<double>();
            r.disagreement = d["disagreement"].cast<double>();
            r.allowed_disagreement = d["allowed_disagreement"].cast<double>();
            return r;
          }));
  def_copy(result);
  def_repr(result, {"status", "iterations", "solves", "candidates", "residual_norm", "sigma_min", "disagreement",
                    "allowed_disagreement", "pose"});

  bind_tracker<StewartTracker, StewartPlatform>(m, "StewartTracker", "Real-time tracker: strut lengths -> pose.");
  bind_tracker<GuidewayTracker, GuidewayHexapod>(m, "GuidewayTracker", "Real-time tracker: slider parameters -> pose.");

  m.def(
      "paper_trajectory", [](const TrajectoryArgument& which, double t) { return pose_to_array(paper_trajectory_pose(trajectory_from(which), t)); },
      py::arg("which"), py::arg("t"), "Pose (4x4) of movement 'A' (eq. 20) or 'B' (eq. 21) at time t [s].");
  m.def(
      "paper_trajectory_xyz_rpy_deg",
      [](const TrajectoryArgument& which, double t) { return legs_to_array(paper_trajectory_xyz_rpy_deg(trajectory_from(which), t)); },
      py::arg("which"), py::arg("t"), "(x, y, z, alpha, beta, gamma) with the angles in degrees, as the paper.");
  m.def(
      "sample_paper_trajectory",
      [](const TrajectoryArgument& which, double period, double duration) {
        return poses_to_array(sample_paper_trajectory(trajectory_from(which), period, duration));
      },
      py::arg("which"), py::arg("period") = kPaperPeriod, py::arg("duration") = kPaperDuration, "(N, 4, 4) samples.");
  m.def("division_point_hexapod", &division_point_hexapod, "The planar 6-6 of movements A and B (docs/tracking).");
  // One function for both types (one signature): the C++ overload by the platform's type.
  m.def(
      "simulate_tracking",
      [](const ModelArgument& platform, const ArrayLike& poses, double period, const TrackerOptions& options,
         double wrong_branch_error) {
        return with_model(platform, [&](const auto& model) {
          return simulate_tracking_dict(model, poses, period, options, wrong_branch_error);
        }, "platform");
      },
      py::arg("platform"), py::arg("poses"), py::arg("period") = kPaperPeriod, py::arg("options") = TrackerOptions{},
      py::arg("wrong_branch_error") = kWrongBranchError,
      "True poses (N,4,4) -> IK lengths (slider parameters for a GuidewayHexapod) -> StewartTracker (GuidewayTracker);\n"
      "per-cycle arrays (cycles 1..N-1) and counts.");
}

}  // namespace hexapod::bindings
