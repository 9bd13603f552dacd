// Calibration (hexapod/calibration/*.hpp): calibrate, pose selection, and the length_offsets of
// both hexapod types. Thin: converts, releases the GIL around the solve.
#include <pybind11/eigen.h>
#include <pybind11/native_enum.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "convert.hpp"
#include "model_argument.hpp"
#include "value_class.hpp"
#include "hexapod/calibration/calibrate.hpp"
#include "hexapod/calibration/pose_selection.hpp"

namespace hexapod::bindings {
namespace {

/// The Python-facing result: one class for both hexapod types (the model is a Python object).
struct PyCalibrationResult {
  ModelArgument model;  // a StewartPlatform or GuidewayHexapod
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
  p.model = ModelArgument(py::cast(r.model));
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

}  // namespace

void bind_calibration(py::module_& m) {
  py::native_enum<CalibrationResidual>(m, "CalibrationResidual", "enum.Enum", "What calibrate() minimises.")
      .value("LENGTHS", CalibrationResidual::Lengths)
      .value("POSES", CalibrationResidual::Poses)
      .finalize();
  py::native_enum<CalibrationLoss>(m, "CalibrationLoss", "enum.Enum", "Loss on each pose's residual (IRLS).")
      .value("LINEAR", CalibrationLoss::Linear)
      .value("HUBER", CalibrationLoss::Huber)
      .value("CAUCHY", CalibrationLoss::Cauchy)
      .finalize();
  // A status code (negative: not solved, as Status): IntEnum, so `int(status) >= 0` works.
  py::native_enum<CalibrationStatus>(m, "CalibrationStatus", "enum.IntEnum", "Outcome of calibrate(); negative: not solved.")
      .value("OK", CalibrationStatus::Ok)
      .value("MAX_ITERATIONS", CalibrationStatus::MaxIterations)
      .value("RANK_DEFICIENT", CalibrationStatus::RankDeficient)
      .value("FK_FAILED", CalibrationStatus::FkFailed)
      .finalize();

  py::class_<CalibrationOptions> options(m, "CalibrationOptions", "Options of calibrate() (see calibrate.hpp).");
  def_options(options, [](const CalibrationOptions&) {},  // checked by calibrate(), with the measurements
              field("free_parameters", &CalibrationOptions::free_parameters, "names, points, groups, 'all', '-name'; [] = default set"),
              field("residual", &CalibrationOptions::residual),
              field("position_noise", &CalibrationOptions::position_noise, "Poses residual: position noise (length)"),
              field("rotation_noise", &CalibrationOptions::rotation_noise, "Poses residual: rotation noise (radians)"),
              field("loss", &CalibrationOptions::loss),
              field("loss_scale", &CalibrationOptions::loss_scale, "NaN: 2.5 times a robust noise estimate"),
              field("max_iterations", &CalibrationOptions::max_iterations),
              field("tolerance", &CalibrationOptions::tolerance),
              field("rank_tolerance", &CalibrationOptions::rank_tolerance),
              field("num_worst", &CalibrationOptions::num_worst));

  py::class_<PyCalibrationResult> result(m, "CoreCalibrationResult", "calibrate()'s answer (wrapped by hexapod.CalibrationResult).");
  def_result(result, field("model", &PyCalibrationResult::model), field("status", &PyCalibrationResult::status),
             field("message", &PyCalibrationResult::message),
             field("parameter_names", &PyCalibrationResult::parameter_names),
             field("nominal_parameters", &PyCalibrationResult::nominal_parameters),
             field("parameters", &PyCalibrationResult::parameters), field("std", &PyCalibrationResult::std),
             field("covariance", &PyCalibrationResult::covariance),
             field("singular_values", &PyCalibrationResult::singular_values),
             field("unidentifiable", &PyCalibrationResult::unidentifiable),
             field("null_space", &PyCalibrationResult::null_space),
             field("rms_before", &PyCalibrationResult::rms_before), field("rms_after", &PyCalibrationResult::rms_after),
             field("max_before", &PyCalibrationResult::max_before), field("max_after", &PyCalibrationResult::max_after),
             field("noise_estimate", &PyCalibrationResult::noise_estimate),
             field("residuals_before", &PyCalibrationResult::residuals_before),
             field("residuals_after", &PyCalibrationResult::residuals_after),
             field("weights", &PyCalibrationResult::weights), field("worst_poses", &PyCalibrationResult::worst_poses),
             field("iterations", &PyCalibrationResult::iterations));

  py::class_<CandidateOptions> candidates(m, "CandidateOptions", "Working-area candidates for pose selection.");
  def_options(candidates, [](const CandidateOptions&) {},  // checked by calibration_candidates()
              field("count", &CandidateOptions::count), field("max_angle", &CandidateOptions::max_angle, "radians"),
              field("radius", &CandidateOptions::radius, "NaN: 0.3 of the stroke / of the mean guideway length"),
              field("seed", &CandidateOptions::seed));
  py::class_<CalibrationDesign> design(m, "CalibrationDesign", "How well a set of poses identifies the parameters.");
  def_result(design, field("indices", &CalibrationDesign::indices),
             field("singular_values", &CalibrationDesign::singular_values),
             field("log_det", &CalibrationDesign::log_det),
             field("observability_index", &CalibrationDesign::observability_index),
             field("sigma_min", &CalibrationDesign::sigma_min),
             field("condition_number", &CalibrationDesign::condition_number),
             field("identifiable", &CalibrationDesign::identifiable));

  // One function per call for both hexapod types (one signature; the C++ overload by the model's type).
  m.def("calibrate",
        [](const ModelArgument& nominal, const ArrayLike& poses, const ArrayLike& lengths, const CalibrationOptions& options) {
          const std::vector<Pose> T = poses_from_object(poses, "poses");
          const std::vector<LegVector> q = legs_rows(lengths, "lengths");
          return with_model(nominal, [&](const auto& model) {
            auto r = [&] {
              py::gil_scoped_release release;
              return calibrate(model, T, q, options);
            }();
            return to_python(std::move(r));
          }, "nominal");
        },
        py::arg("nominal"), py::arg("poses"), py::arg("lengths"), py::arg("options") = CalibrationOptions{},
        "Identifies the model from measured poses ((N,4,4) or (N,6) xyz-rpy) and leg readings (N,6).");
  m.def("calibration_parameter_names",
        [](const ModelArgument& model) {
          return with_model(model, [](const auto& mdl) { return calibration_parameter_names(mdl); });
        },
        py::arg("model"), "Every calibration parameter name of this hexapod type (42 or 61).");
  m.def("calibration_candidates",
        [](const ModelArgument& model, const CandidateOptions& options) {
          return with_model(model, [&](const auto& mdl) { return poses_to_array(calibration_candidates(mdl, options)); });
        },
        py::arg("model"), py::arg("options") = CandidateOptions{},
        "Random feasible poses around the home pose (N,4,4): the working-area candidates for pose selection.");
  m.def("calibration_design",
        [](const ModelArgument& model, const ArrayLike& poses, const std::vector<std::string>& free, double rank_tolerance) {
          const std::vector<Pose> p = poses_from_object(poses, "poses");
          return with_model(model, [&](const auto& mdl) { return calibration_design(mdl, p, free, rank_tolerance); });
        },
        py::arg("model"), py::arg("poses"), py::arg("free_parameters") = std::vector<std::string>{},
        py::arg("rank_tolerance") = 1e-6, "Identifiability of the calibration parameters from these poses.");
  m.def("select_calibration_poses",
        [](const ModelArgument& model, const ArrayLike& candidates, int k, const std::vector<std::string>& free) {
          const std::vector<Pose> c = poses_from_object(candidates, "candidates");
          return with_model(model, [&](const auto& mdl) {
            py::gil_scoped_release release;
            return select_calibration_poses(mdl, c, k, free);
          });
        },
        py::arg("model"), py::arg("candidates"), py::arg("k"), py::arg("free_parameters") = std::vector<std::string>{},
        "K candidates chosen D-optimally (greedy, then exchanges); indices into candidates.");

  // length_offsets of both types (sensor zero offsets; docs/calibration.md)
  auto offsets = [](auto& cls) {
    using Model = typename std::decay_t<decltype(cls)>::type;
    cls.def_property_readonly("length_offsets", [](const Model& model) { return legs_to_array(model.length_offsets()); },
                              "Sensor offsets (6,): reading = geometric length + offset (guideway: travel + offset).")
        .def("with_length_offsets",
             [](const Model& model, const ArrayLike& o) { return model.with_length_offsets(legs_from_object(o, "length_offsets")); },
             py::arg("length_offsets"), "The same model with these sensor offsets (6,).");
  };
  py::class_<StewartPlatform> stewart = py::reinterpret_borrow<py::class_<StewartPlatform>>(m.attr("StewartPlatform"));
  py::class_<GuidewayHexapod> guideway = py::reinterpret_borrow<py::class_<GuidewayHexapod>>(m.attr("GuidewayHexapod"));
  offsets(stewart);
  offsets(guideway);
}

}  // namespace hexapod::bindings
