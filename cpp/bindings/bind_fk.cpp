// Forward kinematics: options/result types, single solves, and batch solves with the loop in C++
// (GIL released), each solve timed with a steady clock for the static study.
#include <pybind11/pybind11.h>

#include <chrono>

#include "convert.hpp"
#include "interrupt.hpp"
#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/fk/guideway_fk.hpp"
#ifdef HEXAPOD_WITH_NLOPT
#include "hexapod/nlopt/nlopt_fk.hpp"
#endif

namespace hexapod::bindings {
namespace {

LegVector row_of(const Array& a, py::ssize_t k) { return Eigen::Map<const LegVector>(a.data() + k * kNumLegs); }

Array lengths_batch(const py::handle& object, const char* name) {
  Array a = as_array(object, name);
  if (a.ndim() != 2 || a.shape(1) != kNumLegs)
    throw InvalidArgument(std::string(name) + ": expected shape (N, 6); got " + shape_string(a));
  return a;
}

/// Runs `solve(k, lengths, guess, result)` for every row; guesses are one pose or N poses, or with
/// warm_start the previous answer (the first row starts from the first guess).
template <class Solve>
py::dict batch(const char* name, const py::handle& lengths_object, const py::handle& guesses, bool warm_start,
               Solve solve) {
  const Array lengths = lengths_batch(lengths_object, name);
  const py::ssize_t n = lengths.shape(0);
  const PoseBatch g = pose_batch(guesses, "initial_guesses");
  if (!g.single && g.count != n)
    throw InvalidArgument("initial_guesses: expected one pose or " + std::to_string(n) + " poses; got " +
                          std::to_string(g.count));
  py::array_t<double> poses({n, py::ssize_t{4}, py::ssize_t{4}}), residual(n), sigma(n), time_ns(n);
  py::array_t<int> status(n), iterations(n), evaluations(n);
  py::ssize_t bad_guess = -1;
  {
    py::gil_scoped_release release;
    InterruptPoll interrupt(8);  // Ctrl-C: KeyboardInterrupt, the arrays are dropped
    Pose previous;
    for (py::ssize_t k = 0; k < n; ++k) {
      interrupt.poll();
      Pose guess;
      if (warm_start && k > 0) {
        guess = previous;
      } else if (!g.read(g.single ? 0 : k, guess)) {
        bad_guess = k;
        break;
      }
      FkResult r;
      const auto t0 = std::chrono::steady_clock::now();
      solve(row_of(lengths, k), guess, r);
      const auto t1 = std::chrono::steady_clock::now();
      time_ns.mutable_at(k) = std::chrono::duration<double, std::nano>(t1 - t0).count();
      Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(poses.mutable_data(k, 0, 0)) = r.T_base_platform.matrix();
      status.mutable_at(k) = static_cast<int>(r.status);
      iterations.mutable_at(k) = r.iterations;
      evaluations.mutable_at(k) = r.evaluations;
      residual.mutable_at(k) = r.residual_norm;
      sigma.mutable_at(k) = r.sigma_min;
      previous = has_answer(r.status) ? r.T_base_platform : guess;
    }
  }
  if (bad_guess >= 0) throw_bad_pose("initial_guesses", bad_guess, g.single);
  py::dict out;
  out["poses"] = poses;
  out["status"] = status;
  out["iterations"] = iterations;
  out["evaluations"] = evaluations;
  out["residual_norm"] = residual;
  out["sigma_min"] = sigma;
  out["time_ns"] = time_ns;
  return out;
}

const char* kBatchDoc =
    "Batch solve: lengths (N,6); initial_guesses one pose or N poses; warm_start seeds each row with the\n"
    "previous answer. Returns a dict of arrays: poses (N,4,4), status (int, see Status), iterations,\n"
    "evaluations, residual_norm, sigma_min, time_ns (each solve timed in C++).";

}  // namespace

void bind_fk(py::module_& m) {
  py::enum_<Formulation>(m, "Formulation", "Forward-kinematics formulation (unknowns and residuals).")
      .value("LENGTH_SO3", Formulation::LengthSO3)
      .value("SQUARED_RPY", Formulation::SquaredRpy)
      .value("CANONICAL", Formulation::Canonical)
      .value("SQUARED_QUATERNION", Formulation::SquaredQuaternion)
      .def("__str__", [](Formulation f) { return to_string(f); });
  py::enum_<Algorithm>(m, "Algorithm", "Hand-written, real-time-safe forward-kinematics algorithm.")
      .value("NEWTON_RAPHSON", Algorithm::NewtonRaphson)
      .value("NEWTON_CONSTANT_JACOBIAN", Algorithm::NewtonConstantJacobian)
      .value("HOOKE_JEEVES", Algorithm::HookeJeeves)
      .value("STEEPEST_DESCENT", Algorithm::SteepestDescent)
      .value("FLETCHER_POWELL", Algorithm::FletcherPowell)
      .value("LEVENBERG_MARQUARDT", Algorithm::LevenbergMarquardt)
      .def("__str__", [](Algorithm a) { return to_string(a); });

  py::class_<FkOptions>(m, "FkOptions", "Options of a forward-kinematics solve (see fk/options.hpp).")
      .def(py::init([](Formulation f, Algorithm a, int max_iterations, int max_evaluations, double residual_tolerance,
                       double step_tolerance, double accept_tolerance, bool check_stroke, bool compute_sigma_min,
                       double near_singular_sigma) {
             FkOptions o;
             o.formulation = f, o.algorithm = a, o.max_iterations = max_iterations, o.max_evaluations = max_evaluations;
             o.residual_tolerance = residual_tolerance, o.step_tolerance = step_tolerance;
             o.accept_tolerance = accept_tolerance, o.check_stroke = check_stroke;
             o.compute_sigma_min = compute_sigma_min, o.near_singular_sigma = near_singular_sigma;
             validate_fk_options(o);
             return o;
           }),
           py::arg("formulation") = Formulation::LengthSO3, py::arg("algorithm") = Algorithm::NewtonRaphson,
           py::arg("max_iterations") = FkOptions{}.max_iterations, py::arg("max_evaluations") = FkOptions{}.max_evaluations,
           py::arg("residual_tolerance") = FkOptions{}.residual_tolerance,
           py::arg("step_tolerance") = FkOptions{}.step_tolerance, py::arg("accept_tolerance") = FkOptions{}.accept_tolerance,
           py::arg("check_stroke") = true, py::arg("compute_sigma_min") = true,
           py::arg("near_singular_sigma") = FkOptions{}.near_singular_sigma)
      .def_readwrite("formulation", &FkOptions::formulation)
      .def_readwrite("algorithm", &FkOptions::algorithm)
      .def_readwrite("max_iterations", &FkOptions::max_iterations)
      .def_readwrite("max_evaluations", &FkOptions::max_evaluations)
      .def_readwrite("residual_tolerance", &FkOptions::residual_tolerance)
      .def_readwrite("step_tolerance", &FkOptions::step_tolerance)
      .def_readwrite("accept_tolerance", &FkOptions::accept_tolerance)
      .def_readwrite("check_stroke", &FkOptions::check_stroke)
      .def_readwrite("compute_sigma_min", &FkOptions::compute_sigma_min)
      .def_readwrite("near_singular_sigma", &FkOptions::near_singular_sigma);

  py::class_<FkResult>(m, "FkResult", "Answer of a forward-kinematics solve; check status before using pose.")
      .def_property_readonly("pose", [](const FkResult& r) { return pose_to_array(r.T_base_platform); })
      .def_readonly("status", &FkResult::status)
      .def_readonly("iterations", &FkResult::iterations)
      .def_readonly("evaluations", &FkResult::evaluations)
      .def_readonly("residual_norm", &FkResult::residual_norm)
      .def_readonly("sigma_min", &FkResult::sigma_min)
      .def("__repr__", [](const FkResult& r) {
        return std::string("FkResult(status=") + to_string(r.status) + ", iterations=" + std::to_string(r.iterations) +
               ", residual_norm=" + std::to_string(r.residual_norm) + ")";
      });

  py::class_<ForwardKinematics>(m, "ForwardKinematics", "Forward kinematics of a StewartPlatform (lengths -> pose).")
      .def(py::init<const StewartPlatform&, const FkOptions&>(), py::arg("platform"), py::arg("options") = FkOptions{})
      .def_property_readonly("options", &ForwardKinematics::options)
      .def("supports", &ForwardKinematics::supports, py::arg("formulation"))
      .def(
          "solve",
          [](const ForwardKinematics& fk, const py::handle& lengths, const py::handle& guess, py::object options) {
            const LegVector q = legs_from_object(lengths, "lengths");
            const Pose g = pose_from_object(guess, "initial_guess");
            FkResult r;
            if (options.is_none()) fk.solve(q, g, r);
            else fk.solve(q, g, cast_argument<FkOptions>(options, "options", "FkOptions or None"), r);
            return r;
          },
          py::arg("lengths"), py::arg("initial_guess"), py::arg("options") = py::none(),
          "One solve; non-convergence is result.status, not an exception.")
      .def(
          "solve_batch",
          [](const ForwardKinematics& fk, const py::handle& lengths, const py::handle& guesses, py::object options,
             bool warm_start) {
            const FkOptions o = options.is_none() ? fk.options() : cast_argument<FkOptions>(options, "options", "FkOptions or None");
            return batch("lengths", lengths, guesses, warm_start,
                         [&](const LegVector& q, const Pose& g, FkResult& r) { fk.solve(q, g, o, r); });
          },
          py::arg("lengths"), py::arg("initial_guesses"), py::arg("options") = py::none(), py::arg("warm_start") = false,
          kBatchDoc);

  py::class_<GuidewayForwardKinematics>(m, "GuidewayForwardKinematics",
                                        "Forward kinematics of a GuidewayHexapod (slider parameters -> pose).")
      .def(py::init<const GuidewayHexapod&, const FkOptions&>(), py::arg("hexapod"), py::arg("options") = FkOptions{})
      .def(
          "solve",
          [](const GuidewayForwardKinematics& fk, const py::handle& sliders, const py::handle& guess, py::object options) {
            const LegVector s = legs_from_object(sliders, "sliders");
            const Pose g = pose_from_object(guess, "initial_guess");
            FkResult r;
            if (options.is_none()) fk.solve(s, g, r);
            else fk.solve(s, g, cast_argument<FkOptions>(options, "options", "FkOptions or None"), r);
            return r;
          },
          py::arg("sliders"), py::arg("initial_guess"), py::arg("options") = py::none())
      .def(
          "solve_batch",
          [](const GuidewayForwardKinematics& fk, const py::handle& sliders, const py::handle& guesses,
             py::object options, bool warm_start) {
            const FkOptions o = options.is_none() ? fk.options() : cast_argument<FkOptions>(options, "options", "FkOptions or None");
            return batch("sliders", sliders, guesses, warm_start,
                         [&](const LegVector& s, const Pose& g, FkResult& r) { fk.solve(s, g, o, r); });
          },
          py::arg("sliders"), py::arg("initial_guesses"), py::arg("options") = py::none(), py::arg("warm_start") = false,
          kBatchDoc);

#ifdef HEXAPOD_WITH_NLOPT
  py::enum_<nlopt::NloptAlgorithm>(m, "NloptAlgorithm", "NLopt comparator (not real-time).")
      .value("PRAXIS", nlopt::NloptAlgorithm::Praxis)
      .value("BOBYQA", nlopt::NloptAlgorithm::Bobyqa)
      .value("NELDERMEAD", nlopt::NloptAlgorithm::NelderMead)
      .value("LBFGS", nlopt::NloptAlgorithm::Lbfgs)
      .def("__str__", [](nlopt::NloptAlgorithm a) { return nlopt::to_string(a); });
  m.def(
      "solve_nlopt_batch",
      [](const ForwardKinematics& fk, const py::handle& lengths, const py::handle& guesses,
         nlopt::NloptAlgorithm algorithm, const FkOptions& options, unsigned long seed) {
        nlopt::NloptFkOptions o;
        o.algorithm = algorithm;
        o.fk = options;
        o.seed = seed;
        return batch("lengths", lengths, guesses, false, [&](const LegVector& q, const Pose& g, FkResult& r) {
          r = nlopt::solve_forward_kinematics(fk, q, g, o);
        });
      },
      py::arg("fk"), py::arg("lengths"), py::arg("initial_guesses"), py::arg("algorithm"),
      py::arg("options") = FkOptions{}, py::arg("seed") = nlopt::NloptFkOptions{}.seed,
      "NLopt comparators (NOT real-time) on the same formulations; same result arrays as solve_batch.");
#endif
}

}  // namespace hexapod::bindings
