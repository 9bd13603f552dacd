// All assembly modes (hexapod/all_solutions/solve_all.hpp): solve_all, the batch form, nearby modes.
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>

#include "convert.hpp"
#include "interrupt.hpp"
#include "value_class.hpp"
#include "hexapod/all_solutions/homotopy.hpp"
#include "hexapod/all_solutions/solve_all.hpp"

namespace hexapod::bindings {

namespace {

AllSolutionsOptions make_options(int max_attempts, int num_threads = 1, long long max_path_steps = kDefaultMaxPathSteps) {
  if (max_path_steps < 1)
    throw InvalidArgument("max_path_steps must be >= 1 (got " + std::to_string(max_path_steps) + ")");
  if (max_attempts < 1 || max_attempts > 4)
    throw InvalidArgument("max_attempts must be in [1, 4] (got " + std::to_string(max_attempts) + ")");
  if (num_threads < 1 || num_threads > 64)
    throw InvalidArgument("num_threads must be in [1, 64] (got " + std::to_string(num_threads) + ")");
  AllSolutionsOptions options;
  options.max_attempts = max_attempts;
  options.num_threads = num_threads;
  options.max_path_steps = max_path_steps;
  return options;
}

py::dict mode_state(const AssemblyMode& a) {
  return py::dict(py::arg("pose") = pose_to_array(a.T_base_tool), py::arg("residual_norm") = a.residual_norm,
                  py::arg("sigma_min") = a.sigma_min, py::arg("feasible") = a.feasible);
}

AssemblyMode mode_from_state(const py::dict& d) {
  AssemblyMode a;
  a.T_base_tool = pose_from_state(d["pose"], "pose");
  a.residual_norm = d["residual_norm"].cast<double>();
  a.sigma_min = d["sigma_min"].cast<double>();
  a.feasible = d["feasible"].cast<bool>();
  return a;
}

}  // namespace

void bind_all_solutions(py::module_& m) {
  py::class_<AssemblyMode> mode(m, "AssemblyMode", "One real forward-kinematics solution.");
  mode.def_property_readonly("pose", [](const AssemblyMode& a) { return pose_to_array(a.T_base_tool); },
                             "T_base_tool, 4x4")
      .def_readonly("residual_norm", &AssemblyMode::residual_norm, "max_i |q_i(T) - L_i|")
      .def_readonly("sigma_min", &AssemblyMode::sigma_min,
                    "smallest singular value of J_q_x (rotation / characteristic length); 0 = singular")
      .def_readonly("feasible", &AssemblyMode::feasible, "check_constraints(pose) == NONE")
      .def(py::pickle(&mode_state, &mode_from_state));
  def_copy(mode);
  def_repr(mode, {"residual_norm", "sigma_min", "feasible", "pose"});
  py::class_<AllSolutionsReport> report(m, "AllSolutionsReport", "How complete a solve_all answer is.");
  report.def_readonly("num_paths", &AllSolutionsReport::num_paths)
      .def_readonly("num_finite", &AllSolutionsReport::num_finite, "distinct finite nonsingular complex solutions")
      .def_readonly("num_real", &AllSolutionsReport::num_real)
      .def_readonly("num_at_infinity", &AllSolutionsReport::num_at_infinity)
      .def_readonly("num_singular", &AllSolutionsReport::num_singular)
      .def_readonly("num_failed", &AllSolutionsReport::num_failed)
      .def_readonly("attempts", &AllSolutionsReport::attempts)
      .def_readonly("complete", &AllSolutionsReport::complete, "40 distinct nonsingular finite solutions found")
      .def_readonly("path_steps", &AllSolutionsReport::path_steps, "path-tracker steps taken (the work done)")
      .def_readonly("budget_exhausted", &AllSolutionsReport::budget_exhausted,
                    "max_path_steps stopped the tracking early (status MAX_ITERATIONS; modes may be missing)")
      .def_readonly("reason", &AllSolutionsReport::reason, "why complete is False, in words ('' when complete)")
      .def(py::pickle(
          [](const AllSolutionsReport& r) {
            return py::dict(py::arg("num_paths") = r.num_paths, py::arg("num_finite") = r.num_finite,
                            py::arg("num_real") = r.num_real, py::arg("num_at_infinity") = r.num_at_infinity,
                            py::arg("num_singular") = r.num_singular, py::arg("num_failed") = r.num_failed,
                            py::arg("attempts") = r.attempts, py::arg("complete") = r.complete,
                            py::arg("path_steps") = r.path_steps, py::arg("budget_exhausted") = r.budget_exhausted,
                            py::arg("reason") = r.reason);
          },
          [](const py::dict& d) {
            AllSolutionsReport r;
            r.num_paths = d["num_paths"].cast<int>(), r.num_finite = d["num_finite"].cast<int>();
            r.num_real = d["num_real"].cast<int>(), r.num_at_infinity = d["num_at_infinity"].cast<int>();
            r.num_singular = d["num_singular"].cast<int>(), r.num_failed = d["num_failed"].cast<int>();
            r.attempts = d["attempts"].cast<int>(), r.complete = d["complete"].cast<bool>();
            r.path_steps = d["path_steps"].cast<long long>();
            r.budget_exhausted = d["budget_exhausted"].cast<bool>(), r.reason = d["reason"].cast<std::string>();
            return r;
          }));
  def_copy(report);
  def_repr(report, {"num_paths", "num_finite", "num_real", "num_at_infinity", "num_singular", "num_failed", "attempts",
                    "complete", "path_steps", "budget_exhausted", "reason"});
  py::class_<AllSolutionsResult> result(m, "AllSolutionsResult", "Every real assembly mode of one length set.");
  result.def_readonly("status", &AllSolutionsResult::status)
      .def_readonly("solutions", &AllSolutionsResult::solutions, "real solutions, by descending z")
      .def_readonly("report", &AllSolutionsResult::report)
      .def_property_readonly("poses", [](const AllSolutionsResult& r) {
        py::array_t<double> out({static_cast<py::ssize_t>(r.solutions.size()), py::ssize_t{4}, py::ssize_t{4}});
        auto view = out.mutable_unchecked<3>();
        for (std::size_t k = 0; k < r.solutions.size(); ++k) {
          const Eigen::Matrix4d T = r.solutions[k].T_base_tool.matrix();
          for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j) view(static_cast<py::ssize_t>(k), i, j) = T(i, j);
        }
        return out;
      }, "(N,4,4) poses of the real solutions")
      .def("__len__", [](const AllSolutionsResult& r) { return r.solutions.size(); })
      .def(py::pickle(
          [](const AllSolutionsResult& r) {
            return py::dict(py::arg("status") = r.status, py::arg("solutions") = r.solutions,
                            py::arg("report") = r.report);
          },
          [](const py::dict& d) {
            AllSolutionsResult r;
            r.status = d["status"].cast<Status>();
            r.solutions = d["solutions"].cast<std::vector<AssemblyMode>>();
            r.report = d["report"].cast<AllSolutionsReport>();
            return r;
          }));
  def_copy(result);
  def_repr(result, {"status", "report", "solutions"});
  py::class_<NearbyAssemblyMode> nearby(m, "NearbyAssemblyMode", "An assembly mode and its distance from the current pose.");
  nearby.def_readonly("mode", &NearbyAssemblyMode::mode)
      .def_property_readonly("pose", [](const NearbyAssemblyMode& n) { return pose_to_array(n.mode.T_base_tool); })
      .def_property_readonly("error", [](const NearbyAssemblyMode& n) {
        py::array_t<double> out(6);
        for (int i = 0; i < 6; ++i) out.mutable_data()[i] = n.error[i];
        return out;
      }, "pose_error(mode, current): (dt, rotation vector)")
      .def_readonly("distance", &NearbyAssemblyMode::distance,
                    "sqrt(|dt|^2 + (characteristic_length |dtheta|)^2)")
      .def(py::pickle(
          [](const NearbyAssemblyMode& n) {
            return py::dict(py::arg("mode") = n.mode, py::arg("error") = legs_to_array(n.error),
                            py::arg("distance") = n.distance);
          },
          [](const py::dict& d) {
            NearbyAssemblyMode n;
            n.mode = d["mode"].cast<AssemblyMode>();
            n.error = legs_from_object(d["error"], "error");
            n.distance = d["distance"].cast<double>();
            return n;
          }));
  def_copy(nearby);
  def_repr(nearby, {"distance", "error", "mode"});

  m.def("solve_all",
        [](const StewartPlatform& platform, const ArrayLike& lengths, int max_attempts, int num_threads,
           long long max_path_steps) {
          const LegVector L = legs_from_object(lengths, "lengths");
          const AllSolutionsOptions options = make_options(max_attempts, num_threads, max_path_steps);
          py::gil_scoped_release release;
          return solve_all(platform, L, options);
        },
        py::arg("platform"), py::arg("lengths"), py::arg("max_attempts") = 3, py::arg("num_threads") = 1,
        py::arg("max_path_steps") = kDefaultMaxPathSteps,
        "Every real forward-kinematics solution (assembly mode) for strut lengths (6,), with a\n"
        "completeness report. Parameter homotopy in Study parameters from a stored generic start system.\n"
        "Lengths with no real solution give an empty list; NaN/Inf/non-positive lengths give\n"
        "status INVALID_INPUT. num_threads threads share the 40 paths (same result). max_path_steps bounds\n"
        "the work (path-tracker steps); when it runs out, status is MAX_ITERATIONS and\n"
        "report.budget_exhausted is set. report.reason says why an answer is not complete.");
  m.def("solve_all_batch",
        [](const StewartPlatform& platform, const ArrayLike& lengths, int num_threads, int max_attempts,
           long long max_path_steps) {
          const Array a = as_array(lengths, "lengths");
          if (a.ndim() != 2 || a.shape(1) != 6)
            throw InvalidArgument("lengths must have shape (N, 6), got " + shape_string(a));
          std::vector<LegVector> sets(static_cast<std::size_t>(a.shape(0)));
          for (py::ssize_t k = 0; k < a.shape(0); ++k)
            for (int i = 0; i < 6; ++i) sets[static_cast<std::size_t>(k)][i] = a.at(k, i);
          const AllSolutionsOptions options = make_options(max_attempts, 1, max_path_steps);
          // On a helper thread, so that Ctrl-C stops the workers (KeyboardInterrupt, no partial list).
          return run_interruptible<std::vector<AllSolutionsResult>>([&](const std::atomic<bool>& cancel) {
            return solve_all_batch(platform, sets, num_threads, options, &cancel);
          });
        },
        py::arg("platform"), py::arg("lengths"), py::arg("num_threads") = 0, py::arg("max_attempts") = 3,
        py::arg("max_path_steps") = kDefaultMaxPathSteps,
        "solve_all for each row of lengths (N, 6), spread over num_threads threads (0 = all cores, at\n"
        "most 64). Ctrl-C stops it within about one solve per thread (KeyboardInterrupt).");
  m.def("path_tracker_kernels", &all_solutions::path_tracker_kernels,
        "The instruction set of solve_all's eight-lane path-tracker kernels on this CPU: 'avx512', 'avx2'\n"
        "or 'sse2' (the environment variable HEXAPOD_LANE_KERNELS=baseline|avx2|avx512, read once, can\n"
        "choose another).");
  m.def("nearby_assembly_modes",
        [](const StewartPlatform& platform, const ArrayLike& lengths, const ArrayLike& current, double max_distance) {
          const LegVector L = legs_from_object(lengths, "lengths");
          const Pose T = pose_from_object(current, "current");
          py::gil_scoped_release release;
          return nearby_assembly_modes(platform, L, T, max_distance);
        },
        py::arg("platform"), py::arg("lengths"), py::arg("current"),
        py::arg("max_distance") = std::numeric_limits<double>::infinity(),
        "The assembly modes for lengths sorted by distance from the current pose (the first is normally\n"
        "the current branch): for a tracker that flags an ambiguous branch.");
}

}  // namespace hexapod::bindings
