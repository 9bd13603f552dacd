// Tracking: trajectories A/B, the trackers, and the simulation runner (thin; the loop is C++).
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/tracking/presets.hpp"
#include "hexapod/tracking/simulation.hpp"

namespace hexapod::bindings {
namespace {

PaperTrajectory trajectory_from(const py::handle& which) {
  if (py::isinstance<PaperTrajectory>(which)) return which.cast<PaperTrajectory>();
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
  py::class_<Tracker>(m, name, doc)
      .def(py::init([](const Model& model, const py::handle& pose, const TrackerOptions& options) {
             return Tracker(model, pose_from_object(pose, "initial_pose"), options);
           }),
           py::arg("model"), py::arg("initial_pose"), py::arg("options") = TrackerOptions{})
      .def(
          "update",
          [](Tracker& t, const py::handle& measurement) {
            TrackResult r;
            t.update(legs_from_object(measurement, "measurement"), r);
            return r;
          },
          py::arg("measurement"), "One control cycle; returns a TrackResult.")
      .def(
          "reset", [](Tracker& t, const py::handle& pose) { t.reset(pose_from_object(pose, "pose")); },
          py::arg("pose"))
      .def_property_readonly("pose", [](const Tracker& t) { return pose_to_array(t.pose()); })
      // A copy, not a reference into the tracker: `tracker.options.max_iterations = -1` must not
      // reach update() unvalidated. Changes go through set_options, which validates.
      .def_property_readonly(
          "options", [](const Tracker& t) { return TrackerOptions(t.options()); },
          "A copy of the options; change them with set_options (validated).")
      .def("set_options", &Tracker::set_options, py::arg("options"),
           "Validates (HexapodError naming the field; the tracker is unchanged then) and replaces the options.");
}

}  // namespace

/// simulate_tracking's result as a dict of per-cycle arrays, for either hexapod type.
template <class Model>
py::dict simulate_tracking_dict(const Model& platform, const py::handle& poses, double period,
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
  py::enum_<Predictor>(m, "Predictor", "Initial-guess predictor (eqs. 22-24 and quadratic).")
      .value("previous", Predictor::Previous)
      .value("linear", Predictor::Linear)
      .value("skip", Predictor::Skip)
      .value("midpoint", Predictor::Midpoint)
      .value("quadratic", Predictor::Quadratic);
  py::enum_<TrackStatus>(m, "TrackStatus", "Per-cycle verdict of a tracker; negative: measurement rejected.")
      .value("ok", TrackStatus::Ok)
      .value("near_singular", TrackStatus::NearSingular)
      .value("branch_jump", TrackStatus::BranchJump)
      .value("stalled", TrackStatus::Stalled)
      .value("invalid_input", TrackStatus::InvalidInput)
      .value("out_of_stroke", TrackStatus::OutOfStroke)
      .value("length_jump", TrackStatus::LengthJump)
      .value("failed", TrackStatus::Failed);
  py::enum_<PaperTrajectory>(m, "PaperTrajectory").value("A", PaperTrajectory::A).value("B", PaperTrajectory::B);

  py::class_<TrackerOptions>(m, "TrackerOptions", "Options of StewartTracker / GuidewayTracker (see tracker.hpp).")
      .def(py::init<>())
      .def_readwrite("predictor", &TrackerOptions::predictor)
      .def_readwrite("monitor_predictor", &TrackerOptions::monitor_predictor)
      .def_readwrite("guard_branch", &TrackerOptions::guard_branch)
      .def_readwrite("latch_branch_jump", &TrackerOptions::latch_branch_jump)
      .def_readwrite("max_iterations", &TrackerOptions::max_iterations)
      .def_readwrite("max_solves", &TrackerOptions::max_solves)
      .def_readwrite("residual_tolerance", &TrackerOptions::residual_tolerance)
      .def_readwrite("accept_residual", &TrackerOptions::accept_residual)
      .def_readwrite("near_singular_sigma", &TrackerOptions::near_singular_sigma)
      .def_readwrite("agreement_ratio", &TrackerOptions::agreement_ratio)
      .def_readwrite("agreement_floor", &TrackerOptions::agreement_floor)
      .def_readwrite("max_measurement_step", &TrackerOptions::max_measurement_step)
      .def_readwrite("max_gap", &TrackerOptions::max_gap)
      .def_readwrite("sigma_iterations", &TrackerOptions::sigma_iterations);

  py::class_<TrackResult>(m, "TrackResult")
      .def_property_readonly("T_base_platform", [](const TrackResult& r) { return pose_to_array(r.T_base_platform); })
      .def_property_readonly("pose", [](const TrackResult& r) { return pose_to_array(r.T_base_platform); })
      .def_property_readonly("prediction", [](const TrackResult& r) { return pose_to_array(r.prediction); })
      .def_readonly("status", &TrackResult::status)
      .def_readonly("iterations", &TrackResult::iterations)
      .def_readonly("solves", &TrackResult::solves)
      .def_readonly("candidates", &TrackResult::candidates)
      .def_readonly("residual_norm", &TrackResult::residual_norm)
      .def_readonly("sigma_min", &TrackResult::sigma_min)
      .def_readonly("disagreement", &TrackResult::disagreement)
      .def_readonly("allowed_disagreement", &TrackResult::allowed_disagreement);

  bind_tracker<StewartTracker, StewartPlatform>(m, "StewartTracker", "Real-time tracker: strut lengths -> pose.");
  bind_tracker<GuidewayTracker, GuidewayHexapod>(m, "GuidewayTracker", "Real-time tracker: slider parameters -> pose.");

  m.def(
      "paper_trajectory", [](const py::handle& which, double t) { return pose_to_array(paper_trajectory_pose(trajectory_from(which), t)); },
      py::arg("which"), py::arg("t"), "Pose (4x4) of movement 'A' (eq. 20) or 'B' (eq. 21) at time t [s].");
  m.def(
      "paper_trajectory_xyz_rpy_deg",
      [](const py::handle& which, double t) { return legs_to_array(paper_trajectory_xyz_rpy_deg(trajectory_from(which), t)); },
      py::arg("which"), py::arg("t"), "(x, y, z, alpha, beta, gamma) with the angles in degrees, as the paper.");
  m.def(
      "sample_paper_trajectory",
      [](const py::handle& which, double period, double duration) {
        return poses_to_array(sample_paper_trajectory(trajectory_from(which), period, duration));
      },
      py::arg("which"), py::arg("period") = kPaperPeriod, py::arg("duration") = kPaperDuration, "(N, 4, 4) samples.");
  m.def("division_point_hexapod", &division_point_hexapod, "The planar 6-6 of movements A and B (docs/tracking).");
  m.def("simulate_tracking", &simulate_tracking_dict<StewartPlatform>, py::arg("platform"), py::arg("poses"),
        py::arg("period") = kPaperPeriod, py::arg("options") = TrackerOptions{},
        py::arg("wrong_branch_error") = kWrongBranchError,
        "True poses (N,4,4) -> IK lengths -> tracker; per-cycle arrays (cycles 1..N-1) and counts.");
  m.def("simulate_tracking", &simulate_tracking_dict<GuidewayHexapod>, py::arg("platform"), py::arg("poses"),
        py::arg("period") = kPaperPeriod, py::arg("options") = TrackerOptions{},
        py::arg("wrong_branch_error") = kWrongBranchError,
        "The same for a GuidewayHexapod: true poses -> slider parameters -> GuidewayTracker.");
}

}  // namespace hexapod::bindings
