// Forward kinematics: options/result types, single solves, and batch solves with the loop in C++
// (GIL released), each solve timed with a steady clock for the static study.
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>
#include <vector>

#include <chrono>

#include "convert.hpp"
#include "frames_argument.hpp"
#include "hexapod/framed.hpp"
#include "interrupt.hpp"
#include "value_class.hpp"
#include "fk/solve_batch.hpp"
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

/// The initial guesses of a batch of n rows: one pose or n poses.
PoseBatch batch_guesses(const ArrayLike& guesses, py::ssize_t n) {
  PoseBatch g = pose_batch(guesses, "initial_guesses");
  if (!g.single && g.count != n)
    throw InvalidArgument("initial_guesses: expected one pose or " + std::to_string(n) + " poses; got " +
                          std::to_string(g.count));
  return g;
}

/// The arrays a batch solve returns, one row per length set (written with the GIL released).
struct FkBatchArrays {
  py::array_t<double> poses, residual, sigma, time_ns;
  py::array_t<int> status, iterations, evaluations;

  explicit FkBatchArrays(py::ssize_t n)
      : poses({n, py::ssize_t{4}, py::ssize_t{4}}), residual(n), sigma(n), time_ns(n), status(n), iterations(n),
        evaluations(n) {}

  void store(py::ssize_t row, const FkResult& r, double nanoseconds) {
    time_ns.mutable_at(row) = nanoseconds;
    Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(poses.mutable_data(row, 0, 0)) = r.T_base_platform.matrix();
    status.mutable_at(row) = static_cast<int>(r.status);
    iterations.mutable_at(row) = r.iterations;
    evaluations.mutable_at(row) = r.evaluations;
    residual.mutable_at(row) = r.residual_norm;
    sigma.mutable_at(row) = r.sigma_min;
  }

  py::dict to_dict() const {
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
};

/// Runs `solve(k, lengths, guess, result)` for every row; guesses are one pose or N poses, or with
/// warm_start the previous answer (the first row starts from the first guess).
template <class Solve>
py::dict batch(const char* name, const ArrayLike& lengths_object, const ArrayLike& guesses, bool warm_start,
               Solve solve) {
  const Array lengths = lengths_batch(lengths_object, name);
  const py::ssize_t n = lengths.shape(0);
  const PoseBatch g = batch_guesses(guesses, n);
  FkBatchArrays out(n);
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
      out.store(k, r, std::chrono::duration<double, std::nano>(t1 - t0).count());
      previous = has_answer(r.status) ? r.T_base_platform : guess;
    }
  }
  if (bad_guess >= 0) throw_bad_pose("initial_guesses", bad_guess, g.single);
  return out.to_dict();
}

/// ForwardKinematics::solve_batch (rows in SIMD lanes where the options allow, fk/solve_batch.cpp),
/// in chunks of kLaneChunk rows with Ctrl-C polled between them; the same arrays as batch(), with
/// time_ns each chunk's time shared evenly by its rows (a lane solves eight rows at once).
constexpr py::ssize_t kLaneChunk = 256;

py::dict lane_batch(const ForwardKinematics& fk, const ArrayLike& lengths_object, const ArrayLike& guesses,
                    const FkOptions& o) {
  const Array lengths = lengths_batch(lengths_object, "lengths");
  const py::ssize_t n = lengths.shape(0);
  const PoseBatch g = batch_guesses(guesses, n);
  FkBatchArrays out(n);
  py::ssize_t bad_guess = -1;
  {
    py::gil_scoped_release release;
    InterruptPoll interrupt(1);
    std::vector<LegVector> q(static_cast<std::size_t>(std::min(n, kLaneChunk)));
    std::vector<Pose> guess(g.single ? 1 : q.size());
    std::vector<FkResult> results(q.size());
    for (py::ssize_t start = 0; start < n && bad_guess < 0; start += kLaneChunk) {
      interrupt.poll();
      const py::ssize_t count = std::min(kLaneChunk, n - start);
      for (py::ssize_t k = 0; k < count; ++k) q[k] = row_of(lengths, start + k);
      for (py::ssize_t k = 0; k < (g.single ? 1 : count) && bad_guess < 0; ++k)
        if (!g.read(g.single ? 0 : start + k, guess[k])) bad_guess = g.single ? 0 : start + k;
      if (bad_guess >= 0) break;
      const auto t0 = std::chrono::steady_clock::now();
      fk.solve_batch(q.data(), static_cast<std::size_t>(count), guess.data(),
                     g.single ? BatchGuesses::One : BatchGuesses::PerRow, o, results.data());
      const auto t1 = std::chrono::steady_clock::now();
      const double shared = std::chrono::duration<double, std::nano>(t1 - t0).count() / double(count);
      for (py::ssize_t k = 0; k < count; ++k) out.store(start + k, results[k], shared);
    }
  }
  if (bad_guess >= 0) throw_bad_pose("initial_guesses", bad_guess, g.single);
  return out.to_dict();
}

const char* kLaneBatchDoc =
    "Batch solve: lengths (N,6); initial_guesses one pose or N poses; warm_start seeds each row with the\n"
    "previous answer. Returns a dict of arrays: poses (N,4,4), status (int, see Status), iterations,\n"
    "evaluations, residual_norm, sigma_min, time_ns. lanes=True (default): with length_so3 + newton_raphson\n"
    "and no warm_start, ForwardKinematics::solve_batch solves eight rows at a time in SIMD lanes (the same\n"
    "results, bit for bit) and time_ns is the batch's time shared evenly; otherwise (or lanes=False) one\n"
    "solve after another, each timed in C++.";

/// One solve of either FK; with frames (framed.hpp) the guess and the answer's pose are the tool's in
/// the user frame (the rest of the result is the solver's).
template <class Fk>
FkResult solve_one(const Fk& fk, const LegVector& legs, const ArrayLike& guess_object, const OptionalFkOptions& options,
                   const OptionalFrames& frames_object) {
  const Pose guess = pose_from_object(guess_object, "initial_guess");
  const std::optional<Frames> frames = frames_argument(frames_object);
  const bool own_options = !options.is_none();
  const FkOptions o = own_options ? cast_argument<FkOptions>(options, "options", "FkOptions or None") : FkOptions{};
  FkResult r;
  if (!frames) {
    if (own_options) fk.solve(legs, guess, o, r);
    else fk.solve(legs, guess, r);
    return r;
  }
  FramedFkResult framed;
  if (own_options) solve(fk, *frames, legs, guess, o, framed);
  else solve(fk, *frames, legs, guess, framed);
  r = framed.fk;
  r.T_base_platform = framed.T_user_tool;
  return r;
}

const char* kBatchDoc =
    "Batch solve: lengths (N,6); initial_guesses one pose or N poses; warm_start seeds each row with the\n"
    "previous answer. Returns a dict of arrays: poses (N,4,4), status (int, see Status), iterations,\n"
    "evaluations, residual_norm, sigma_min, time_ns (each solve timed in C++).";

}  // namespace

void bind_fk(py::module_& m) {
  py::native_enum<Formulation>(m, "Formulation", "enum.Enum",
                               "Forward-kinematics formulation (unknowns and residuals); str() is the short name.")
      .value("LENGTH_SO3", Formulation::LengthSO3)
      .value("SQUARED_RPY", Formulation::SquaredRpy)
      .value("CANONICAL", Formulation::Canonical)
      .value("SQUARED_QUATERNION", Formulation::SquaredQuaternion)
      .finalize();
  set_enum_method(m.attr("Formulation"), "__str__", [](Formulation f) { return to_string(f); });
  py::native_enum<Algorithm>(m, "Algorithm", "enum.Enum",
                             "Hand-written, real-time-safe forward-kinematics algorithm; str() is the short name.")
      .value("NEWTON_RAPHSON", Algorithm::NewtonRaphson)
      .value("NEWTON_CONSTANT_JACOBIAN", Algorithm::NewtonConstantJacobian)
      .value("HOOKE_JEEVES", Algorithm::HookeJeeves)
      .value("STEEPEST_DESCENT", Algorithm::SteepestDescent)
      .value("FLETCHER_POWELL", Algorithm::FletcherPowell)
      .value("LEVENBERG_MARQUARDT", Algorithm::LevenbergMarquardt)
      .finalize();
  set_enum_method(m.attr("Algorithm"), "__str__", [](Algorithm a) { return to_string(a); });

  py::class_<FkOptions> options(m, "FkOptions", "Options of a forward-kinematics solve (see fk/options.hpp).");
  def_options(
      options,
      [](const FkOptions& o) { validate_fk_options(o); },
      field("formulation", &FkOptions::formulation), field("algorithm", &FkOptions::algorithm),
      field("max_iterations", &FkOptions::max_iterations, "bound on Newton-type iterations"),
      field("max_evaluations", &FkOptions::max_evaluations, "bound on residual evaluations (every algorithm)"),
      field("residual_tolerance", &FkOptions::residual_tolerance),
      field("step_tolerance", &FkOptions::step_tolerance), field("accept_tolerance", &FkOptions::accept_tolerance),
      field("check_stroke", &FkOptions::check_stroke), field("compute_sigma_min", &FkOptions::compute_sigma_min),
      field("near_singular_sigma", &FkOptions::near_singular_sigma));

  py::class_<FkResult> result(m, "FkResult", "Answer of a forward-kinematics solve; check status before using pose.");
  result.def_property_readonly("pose", [](const FkResult& r) { return pose_to_array(r.T_base_platform); })
      .def_property_readonly("status", [](const FkResult& r) { return StatusMember(enum_member(r.status)); })
      .def_readonly("iterations", &FkResult::iterations)
      .def_readonly("evaluations", &FkResult::evaluations)
      .def_readonly("residual_norm", &FkResult::residual_norm)
      .def_readonly("sigma_min", &FkResult::sigma_min)
      .def(py::pickle(
          [](const FkResult& r) {
            return py::dict(py::arg("pose") = pose_to_array(r.T_base_platform), py::arg("status") = r.status,
                            py::arg("iterations") = r.iterations, py::arg("evaluations") = r.evaluations,
                            py::arg("residual_norm") = r.residual_norm, py::arg("sigma_min") = r.sigma_min);
          },
          [](const py::dict& d) {
            FkResult r;
            r.T_base_platform = pose_from_state(d["pose"], "pose");
            r.status = d["status"].cast<Status>();
            r.iterations = d["iterations"].cast<int>();
            r.evaluations = d["evaluations"].cast<int>();
            r.residual_norm = d["residual_norm"].cast<double>();
            r.sigma_min = d["sigma_min"].cast<double>();
            return r;
          }));
  def_copy(result);
  def_repr(result, {"status", "iterations", "evaluations", "residual_norm", "sigma_min", "pose"});

  py::class_<ForwardKinematics> fk(m, "ForwardKinematics", "Forward kinematics of a StewartPlatform (lengths -> pose).");
  fk.def(py::init<const StewartPlatform&, const FkOptions&>(), py::arg("platform"), py::arg("options") = FkOptions{})
      .def_property_readonly("options", &ForwardKinematics::options)
      .def("supports", &ForwardKinematics::supports, py::arg("formulation"))
      .def(
          "solve",
          [](const ForwardKinematics& fk, const ArrayLike& lengths, const ArrayLike& guess,
             const OptionalFkOptions& options, const OptionalFrames& frames) {
            return solve_one(fk, legs_from_object(lengths, "lengths"), guess, options, frames);
          },
          py::arg("lengths"), py::arg("initial_guess"), py::arg("options") = py::none(), py::kw_only(),
          py::arg("frames") = py::none(),
          (std::string("One solve; non-convergence is result.status, not an exception.") + kFramesDoc).c_str())
      .def(
          "solve_batch",
          [](const ForwardKinematics& fk, const ArrayLike& lengths, const ArrayLike& guesses,
             const OptionalFkOptions& options, bool warm_start, bool lanes) {
            const FkOptions o =
                options.is_none() ? fk.options() : cast_argument<FkOptions>(options, "options", "FkOptions or None");
            // Only what runs in lanes takes the chunks: a slow scalar solve keeps its per-row Ctrl-C poll.
            if (lanes && !warm_start && detail::lanes_support(o)) return lane_batch(fk, lengths, guesses, o);
            return batch("lengths", lengths, guesses, warm_start,
                         [&](const LegVector& q, const Pose& g, FkResult& r) { fk.solve(q, g, o, r); });
          },
          py::arg("lengths"), py::arg("initial_guesses"), py::arg("options") = py::none(), py::arg("warm_start") = false,
          py::arg("lanes") = true, kLaneBatchDoc);
  def_copy(fk);
  def_repr(fk, {"options"});

  py::class_<GuidewayForwardKinematics> guideway_fk(m, "GuidewayForwardKinematics",
                                                    "Forward kinematics of a GuidewayHexapod (slider parameters -> pose).");
  guideway_fk
      .def_property_readonly("options", &GuidewayForwardKinematics::options)
      .def(py::init<const GuidewayHexapod&, const FkOptions&>(), py::arg("hexapod"), py::arg("options") = FkOptions{})
      .def(
          "solve",
          [](const GuidewayForwardKinematics& fk, const ArrayLike& sliders, const ArrayLike& guess,
             const OptionalFkOptions& options, const OptionalFrames& frames) {
            return solve_one(fk, legs_from_object(sliders, "sliders"), guess, options, frames);
          },
          py::arg("sliders"), py::arg("initial_guess"), py::arg("options") = py::none(), py::kw_only(),
          py::arg("frames") = py::none(), (std::string("One solve, as ForwardKinematics.solve.") + kFramesDoc).c_str())
      .def(
          "solve_batch",
          [](const GuidewayForwardKinematics& fk, const ArrayLike& sliders, const ArrayLike& guesses,
             const OptionalFkOptions& options, bool warm_start) {
            const FkOptions o =
                options.is_none() ? fk.options() : cast_argument<FkOptions>(options, "options", "FkOptions or None");
            return batch("sliders", sliders, guesses, warm_start,
                         [&](const LegVector& s, const Pose& g, FkResult& r) { fk.solve(s, g, o, r); });
          },
          py::arg("sliders"), py::arg("initial_guesses"), py::arg("options") = py::none(), py::arg("warm_start") = false,
          kBatchDoc);
  def_copy(guideway_fk);
  def_repr(guideway_fk, {"options"});

#ifdef HEXAPOD_WITH_NLOPT
  py::native_enum<nlopt::NloptAlgorithm>(m, "NloptAlgorithm", "enum.Enum",
                                         "NLopt comparator (not real-time); str() is the short name.")
      .value("PRAXIS", nlopt::NloptAlgorithm::Praxis)
      .value("BOBYQA", nlopt::NloptAlgorithm::Bobyqa)
      .value("NELDER_MEAD", nlopt::NloptAlgorithm::NelderMead)
      .value("LBFGS", nlopt::NloptAlgorithm::Lbfgs)
      .finalize();
  set_enum_method(m.attr("NloptAlgorithm"), "__str__", [](nlopt::NloptAlgorithm a) { return nlopt::to_string(a); });
  m.def(
      "solve_nlopt_batch",
      [](const ForwardKinematics& fk, const ArrayLike& lengths, const ArrayLike& guesses,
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
