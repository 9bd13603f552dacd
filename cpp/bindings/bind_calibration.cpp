// Calibration (hexapod/calibration/*.hpp): calibrate, pose selection, and the length_offsets of
// both hexapod types. Thin: converts, releases the GIL around the solve.
#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "hexapod/calibration/calibrate.hpp"
#include "hexapod/calibration/pose_selection.hpp"

namespace hexapod::bindings {
namespace {

/// The Python-facing result: one class for both hexapod types (the model is a Python object).
struct PyCalibrationResult {
  py::object model;
  CalibrationStatus status = CalibrationStatus::Ok;
  std::string message;
  std::vector<std::string> parameter_names, unidentifiable;
  Eigen::VectorXd nominal_parameters, parameters, std, singular_values, weights;
  Eigen::MatrixXd covariance, null_space, residuals_before, residuals_after;
  double rms_before = 0, rms_after = 0, max_before = 0, max_after = 0, noise_estimate = 0;
  std::vector<int> worst_poses;
  int iterations = 0;
};

template <class Model>
PyCalibrationResult to_python(CalibrationResult<Model>&& r) {
  PyCalibrationResult p;
  p.model = py::cast(r.model);
  p.status = r.status;
  p.message = std::move(r.message);
  p.parameter_names = std::move(r.parameter_names);
  p.unidentifiable = std::move(r.unidentifiable);
  p.nominal_parameters = std::move(r.nominal_parameters);
  p.parameters = std::move(r.parameters);
  p.std = std::move(r.std);
  p.singular_values = std::move(r.singular_values);
  p.weights = std::move(r.weights);
  p.covariance = std::move(r.covariance);
  p.null_space = std::move(r.null_space);
  p.residuals_before = std::move(r.residuals_before);
  p.residuals_after = std::move(r.residuals_after);
  p.rms_before = r.rms_before, p.rms_after = r.rms_after, p.max_before = r.max_before, p.max_after = r.max_after;
  p.noise_estimate = r.noise_estimate;
  p.worst_poses = std::move(r.worst_poses);
  p.iterations = r.iterations;
  return p;
}

std::vector<Pose> poses_from_object(const py::handle& object, const char* name) {
  const PoseBatch batch = pose_batch(object, name);
  std::vector<Pose> poses(static_cast<std::size_t>(batch.count));
  for (py::ssize_t k = 0; k < batch.count; ++k)
    if (!batch.read(k, poses[static_cast<std::size_t>(k)])) throw_bad_pose(name, k, batch.single);
  return poses;
}

std::vector<LegVector> legs_rows(const py::handle& object, const char* name) {
  const Array a = as_array(object, name);
  if (a.ndim() != 2 || a.shape(1) != kNumLegs)
    throw InvalidArgument(std::string(name) + ": expected shape (N, 6); got " + shape_string(a));
  std::vector<LegVector> rows(static_cast<std::size_t>(a.shape(0)));
  for (py::ssize_t k = 0; k < a.shape(0); ++k) rows[static_cast<std::size_t>(k)] = Eigen::Map<const LegVector>(a.data() + k * kNumLegs);
  return rows;
}

py::array_t<double> poses_to_array(const std::vector<Pose>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto v = out.mutable_unchecked<3>();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Matrix4d M = poses[k].matrix();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) v(static_cast<py::ssize_t>(k), i, j) = M(i, j);
  }
  return out;
}

template <class Model>
void bind_model_functions(py::module_& m) {
  m.def("calibrate",
        [](const Model& nominal, const py::handle& poses, const py::handle& lengths, const CalibrationOptions& options) {
          const std::vector<Pose> T = poses_from_object(poses, "poses");
          const std::vector<LegVector> q = legs_rows(lengths, "lengths");
          CalibrationResult<Model> r = [&] {
            py::gil_scoped_release release;
            return calibrate(nominal, T, q, options);
          }();
          return to_python(std::move(r));
        },
        py::arg("nominal"), py::arg("poses"), py::arg("lengths"), py::arg("options") = CalibrationOptions{},
        "Identifies the model from measured poses ((N,4,4) or (N,6) xyz-rpy) and leg readings (N,6).");
  m.def("calibration_parameter_names", [](const Model& model) { return calibration_parameter_names(model); },
        py::arg("model"), "Every calibration parameter name of this hexapod type (42 or 61).");
  m.def("calibration_candidates",
        [](const Model& model, const CandidateOptions& options) { return poses_to_array(calibration_candidates(model, options)); },
        py::arg("model"), py::arg("options") = CandidateOptions{},
        "Random feasible poses around the home pose (N,4,4): the working-area candidates for pose selection.");
  m.def("calibration_design",
        [](const Model& model, const py::handle& poses, std::vector<std::string> free, double rank_tolerance) {
          return calibration_design(model, poses_from_object(poses, "poses"), free, rank_tolerance);
        },
        py::arg("model"), py::arg("poses"), py::arg("free_parameters") = std::vector<std::string>{},
        py::arg("rank_tolerance") = 1e-6, "Identifiability of the calibration parameters from these poses.");
  m.def("select_calibration_poses",
        [](const Model& model, const py::handle& candidates, int k, std::vector<std::string> free) {
          const std::vector<Pose> c = poses_from_object(candidates, "candidates");
          py::gil_scoped_release release;
          return select_calibration_poses(model, c, k, free);
        },
        py::arg("model"), py::arg("candidates"), py::arg("k"), py::arg("free_parameters") = std::vector<std::string>{},
        "K candidates chosen D-optimally (greedy, then exchanges); indices into candidates.");
}

}  // namespace

void bind_calibration(py::module_& m) {
  py::enum_<CalibrationResidual>(m, "CalibrationResidual", "What calibrate() minimises.")
      .value("LENGTHS", CalibrationResidual::Lengths)
      .value("POSES", CalibrationResidual::Poses);
  py::enum_<CalibrationLoss>(m, "CalibrationLoss", "Loss on each pose's residual (IRLS).")
      .value("LINEAR", CalibrationLoss::Linear)
      .value("HUBER", CalibrationLoss::Huber)
      .value("CAUCHY", CalibrationLoss::Cauchy);
  py::enum_<CalibrationStatus>(m, "CalibrationStatus", "Outcome of calibrate(); negative: not solved.")
      .value("OK", CalibrationStatus::Ok)
      .value("MAX_ITERATIONS", CalibrationStatus::MaxIterations)
      .value("RANK_DEFICIENT", CalibrationStatus::RankDeficient)
      .value("FK_FAILED", CalibrationStatus::FkFailed);

  py::class_<CalibrationOptions>(m, "CalibrationOptions", "Options of calibrate() (see calibrate.hpp).")
      .def(py::init<>())
      .def_readwrite("free_parameters", &CalibrationOptions::free_parameters)
      .def_readwrite("residual", &CalibrationOptions::residual)
      .def_readwrite("position_noise", &CalibrationOptions::position_noise)
      .def_readwrite("rotation_noise", &CalibrationOptions::rotation_noise)
      .def_readwrite("loss", &CalibrationOptions::loss)
      .def_readwrite("loss_scale", &CalibrationOptions::loss_scale)
      .def_readwrite("max_iterations", &CalibrationOptions::max_iterations)
      .def_readwrite("tolerance", &CalibrationOptions::tolerance)
      .def_readwrite("rank_tolerance", &CalibrationOptions::rank_tolerance)
      .def_readwrite("num_worst", &CalibrationOptions::num_worst);

  py::class_<PyCalibrationResult>(m, "CoreCalibrationResult", "calibrate()'s answer (wrapped by hexapod.CalibrationResult).")
      .def_readonly("model", &PyCalibrationResult::model)
      .def_readonly("status", &PyCalibrationResult::status)
      .def_readonly("message", &PyCalibrationResult::message)
      .def_readonly("parameter_names", &PyCalibrationResult::parameter_names)
      .def_readonly("nominal_parameters", &PyCalibrationResult::nominal_parameters)
      .def_readonly("parameters", &PyCalibrationResult::parameters)
      .def_readonly("std", &PyCalibrationResult::std)
      .def_readonly("covariance", &PyCalibrationResult::covariance)
      .def_readonly("singular_values", &PyCalibrationResult::singular_values)
      .def_readonly("unidentifiable", &PyCalibrationResult::unidentifiable)
      .def_readonly("null_space", &PyCalibrationResult::null_space)
      .def_readonly("rms_before", &PyCalibrationResult::rms_before)
      .def_readonly("rms_after", &PyCalibrationResult::rms_after)
      .def_readonly("max_before", &PyCalibrationResult::max_before)
      .def_readonly("max_after", &PyCalibrationResult::max_after)
      .def_readonly("noise_estimate", &PyCalibrationResult::noise_estimate)
      .def_readonly("residuals_before", &PyCalibrationResult::residuals_before)
      .def_readonly("residuals_after", &PyCalibrationResult::residuals_after)
      .def_readonly("weights", &PyCalibrationResult::weights)
      .def_readonly("worst_poses", &PyCalibrationResult::worst_poses)
      .def_readonly("iterations", &PyCalibrationResult::iterations);

  py::class_<CandidateOptions>(m, "CandidateOptions", "Working-area candidates for pose selection.")
      .def(py::init<>())
      .def_readwrite("count", &CandidateOptions::count)
      .def_readwrite("max_angle", &CandidateOptions::max_angle)
      .def_readwrite("radius", &CandidateOptions::radius)
      .def_readwrite("seed", &CandidateOptions::seed);
  py::class_<CalibrationDesign>(m, "CalibrationDesign", "How well a set of poses identifies the parameters.")
      .def_readonly("indices", &CalibrationDesign::indices)
      .def_readonly("singular_values", &CalibrationDesign::singular_values)
      .def_readonly("log_det", &CalibrationDesign::log_det)
      .def_readonly("observability_index", &CalibrationDesign::observability_index)
      .def_readonly("sigma_min", &CalibrationDesign::sigma_min)
      .def_readonly("condition_number", &CalibrationDesign::condition_number)
      .def_readonly("identifiable", &CalibrationDesign::identifiable);

  bind_model_functions<StewartPlatform>(m);
  bind_model_functions<GuidewayHexapod>(m);

  // length_offsets of both types (sensor zero offsets; docs/calibration.md)
  auto offsets = [](auto& cls) {
    using Model = typename std::decay_t<decltype(cls)>::type;
    cls.def_property_readonly("length_offsets", [](const Model& model) { return legs_to_array(model.length_offsets()); },
                              "Sensor offsets (6,): reading = geometric length + offset (guideway: travel + offset).")
        .def("with_length_offsets",
             [](const Model& model, const py::handle& o) { return model.with_length_offsets(legs_from_object(o, "length_offsets")); },
             py::arg("length_offsets"), "The same model with these sensor offsets (6,).");
  };
  py::class_<StewartPlatform> stewart = py::reinterpret_borrow<py::class_<StewartPlatform>>(m.attr("StewartPlatform"));
  py::class_<GuidewayHexapod> guideway = py::reinterpret_borrow<py::class_<GuidewayHexapod>>(m.attr("GuidewayHexapod"));
  offsets(stewart);
  offsets(guideway);
}

}  // namespace hexapod::bindings
