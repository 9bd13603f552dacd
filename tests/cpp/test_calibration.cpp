// Kinematic calibration: analytic Jacobians against finite differences, recovery of known errors
// from noisy synthetic measurements (within the reported standard deviations), prediction of other
// poses, rank-deficient designs reported, robust loss, pose selection.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "calibration/parametrisation.hpp"
#include "calibration/problem.hpp"
#include "hexapod/calibration/calibrate.hpp"
#include "hexapod/calibration/pose_selection.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/presets.hpp"
#include "test_support.hpp"

using namespace hexapod;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

/// The "real machine": every parameter of the nominal one moved by N(0, error^2) (offsets included).
template <class Model>
Model perturbed(const Model& nominal, double error, std::uint64_t seed, const std::vector<int>& which) {
  using P = typename detail::ParametrisationOf<Model>::Type;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, error);
  VectorXd theta = P::values(nominal);
  for (int j : which) theta[j] += normal(rng);
  return P::build(nominal, theta);
}

template <class Model>
std::vector<int> indices(const Model& m, const std::vector<std::string>& tokens) {
  using P = typename detail::ParametrisationOf<Model>::Type;
  return detail::free_parameters_of<P>(tokens);
}

/// Readings of the true machine at the poses plus N(0, noise^2).
template <class Model>
std::vector<LegVector> measure(const Model& truth, const std::vector<Pose>& poses, double noise, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, noise);
  std::vector<LegVector> q(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    truth.inverse_kinematics(poses[k], q[k]);
    for (int i = 0; i < 6; ++i) q[k][i] += normal(rng);
  }
  return q;
}

template <class Model>
std::vector<Pose> poses_of(const Model& nominal, int count, std::uint64_t seed, double radius = NAN) {
  CandidateOptions o;
  o.count = count;
  o.seed = seed;
  o.radius = radius;
  return calibration_candidates(nominal, o);
}

/// Normalised errors (estimate - truth) / std of the free parameters.
template <class Model>
VectorXd normalised_errors(const CalibrationResult<Model>& r, const Model& truth, const std::vector<int>& free) {
  using P = typename detail::ParametrisationOf<Model>::Type;
  const VectorXd theta = P::values(truth);
  VectorXd z(static_cast<int>(free.size()));
  for (std::size_t j = 0; j < free.size(); ++j) z[j] = (r.parameters[j] - theta[free[j]]) / r.std[j];
  return z;
}

/// sqrt(mean((q_a - q_b)^2)) over fresh poses: how well one model predicts the other's readings.
template <class Model>
double prediction_rms(const Model& a, const Model& b, const std::vector<Pose>& poses) {
  double sum = 0.0;
  for (const Pose& T : poses) {
    LegVector qa, qb;
    a.inverse_kinematics(T, qa);
    b.inverse_kinematics(T, qb);
    sum += (qa - qb).squaredNorm();
  }
  return std::sqrt(sum / (6.0 * poses.size()));
}

/// Recovery within the reported std (a statistical test: with correct std the mean of z^2 is 1).
template <class Model>
void check_recovery(const Model& nominal, double error, double noise, int num_poses,
                    const std::vector<std::string>& free_tokens, std::uint64_t seed, double reading_scale = 1.0) {
  const std::vector<int> free = indices(nominal, free_tokens);
  const Model truth = perturbed(nominal, error, seed, free);
  const std::vector<Pose> poses = poses_of(nominal, num_poses, seed + 1);
  const std::vector<LegVector> q = measure(truth, poses, noise * reading_scale, seed + 2);
  CalibrationOptions o;
  o.free_parameters = free_tokens;
  const CalibrationResult<Model> r = calibrate(nominal, poses, q, o);
  INFO(r.message);
  REQUIRE(r.status == CalibrationStatus::Ok);
  CHECK(r.rms_after < r.rms_before);
  CHECK(r.rms_after / (noise * reading_scale) == doctest::Approx(1.0).epsilon(0.2));
  const VectorXd z = normalised_errors(r, truth, free);
  const double mean_z2 = z.squaredNorm() / z.size();
  INFO("mean z^2 = " << mean_z2 << ", max |z| = " << z.cwiseAbs().maxCoeff());
  CHECK(mean_z2 > 0.3);
  CHECK(mean_z2 < 2.5);
  CHECK(z.cwiseAbs().maxCoeff() < 4.5);
  // Other poses' readings predicted to the noise level (better than one measurement's noise).
  const std::vector<Pose> fresh = poses_of(nominal, 100, seed + 3);
  CHECK(prediction_rms(r.model, truth, fresh) < 0.7 * noise * reading_scale);
  CHECK(prediction_rms(nominal, truth, fresh) > 5.0 * noise * reading_scale);
}

}  // namespace

TEST_CASE("reading Jacobians match central differences") {
  std::mt19937_64 rng(5);
  auto check = [&](const auto& model) {
    using Model = std::decay_t<decltype(model)>;
    using P = typename detail::ParametrisationOf<Model>::Type;
    const VectorXd theta = P::values(model);
    const double h = 1e-6 * P::scale(model);
    for (const Pose& T : poses_of(model, 5, 9)) {
      LegVector q, qp, qm;
      detail::ReadingJacobian J, unused;
      REQUIRE(P::readings(model, T, q, J));
      for (int j = 0; j < P::kCount; ++j) {
        VectorXd tp = theta, tm = theta;
        tp[j] += h, tm[j] -= h;
        P::readings(P::build(model, tp), T, qp, unused);
        P::readings(P::build(model, tm), T, qm, unused);
        const LegVector numeric = (qp - qm) / (2.0 * h);
        CHECK((numeric - J.col(j)).cwiseAbs().maxCoeff() < 1e-6 * (1.0 + J.col(j).cwiseAbs().maxCoeff()));
      }
    }
  };
  check(StewartPlatform::paper_type1().with_length_offsets(LegVector::Constant(0.3)));
  check(industrial_hexapod());
  check(GuidewayHexapod::paper_type2().with_length_offsets(LegVector::Constant(0.8)));
}

TEST_CASE("pose-residual Jacobian matches central differences") {
  auto check = [](const auto& nominal) {
    using Model = std::decay_t<decltype(nominal)>;
    using P = typename detail::ParametrisationOf<Model>::Type;
    const Model truth = perturbed(nominal, 1e-3 * P::scale(nominal), 21, indices(nominal, {"all"}));
    const std::vector<Pose> poses = poses_of(nominal, 6, 22);
    const std::vector<LegVector> q = measure(truth, poses, 0.0, 23);
    CalibrationOptions o;
    o.residual = CalibrationResidual::Poses;
    o.position_noise = 1e-3;
    o.rotation_noise = 1e-4;
    detail::Problem<P> problem{nominal, poses, q, o, indices(nominal, {"all"}), P::values(nominal), P::scale(nominal)};
    const VectorXd z = VectorXd::Constant(problem.cols(), 1e-4);
    VectorXd r, rp, rm;
    MatrixXd J;
    REQUIRE(problem.evaluate(z, r, &J).empty());
    const double h = 1e-7;
    for (int j = 0; j < problem.cols(); ++j) {
      VectorXd zp = z, zm = z;
      zp[j] += h, zm[j] -= h;
      REQUIRE(problem.evaluate(zp, rp, nullptr).empty());
      REQUIRE(problem.evaluate(zm, rm, nullptr).empty());
      const VectorXd numeric = (rp - rm) / (2.0 * h);
      CHECK((numeric - J.col(j)).cwiseAbs().maxCoeff() < 1e-5 * (1.0 + J.col(j).cwiseAbs().maxCoeff()));
    }
  };
  check(StewartPlatform::paper_type1());
  check(GuidewayHexapod::paper_type2());
}

TEST_CASE("Stewart: all 42 parameters recovered within their std, several geometries and scales") {
  check_recovery(StewartPlatform::paper_type1(), 0.3, 0.005, 60, {}, 100);  // size 50, 0.3 errors
  check_recovery(industrial_hexapod(), 2e-3, 1e-5, 60, {}, 200);          // size ~0.5
  StewartParameters p;
  p.base_radius = 800.0, p.platform_radius = 300.0, p.alpha = 0.3, p.beta = 0.5;
  p.min_length = 700.0, p.max_length = 1300.0;
  check_recovery(StewartPlatform::from_parameters(p), 2.0, 0.02, 80, {}, 300);  // size ~1000
}

TEST_CASE("Stewart: a subset (offsets only) and the pose residual") {
  check_recovery(StewartPlatform::paper_type1(), 0.5, 0.005, 30, {"length_offsets"}, 400);
  // FK residuals weighted by the pose noise: poses measured with noise, readings exact.
  const StewartPlatform nominal = StewartPlatform::paper_type1();
  const std::vector<int> free = indices(nominal, {});
  const StewartPlatform truth = perturbed(nominal, 0.3, 500, free);
  std::vector<Pose> poses = poses_of(nominal, 60, 501);
  const std::vector<LegVector> q = measure(truth, poses, 0.0, 502);
  std::mt19937_64 rng(503);
  std::normal_distribution<double> normal(0.0, 1.0);
  const double sp = 0.002, sr = 2e-5;
  for (Pose& T : poses) {
    Vector6d noise;
    for (int i = 0; i < 6; ++i) noise[i] = normal(rng) * (i < 3 ? sp : sr);
    T = retract(T, noise);
  }
  CalibrationOptions o;
  o.residual = CalibrationResidual::Poses;
  o.position_noise = sp;
  o.rotation_noise = sr;
  const CalibrationResult<StewartPlatform> r = calibrate(nominal, poses, q, o);
  INFO(r.message);
  REQUIRE(r.status == CalibrationStatus::Ok);
  CHECK(r.rms_after == doctest::Approx(1.0).epsilon(0.2));  // in units of the noise
  const VectorXd z = normalised_errors(r, truth, free);
  INFO("mean z^2 = " << z.squaredNorm() / z.size());
  CHECK(z.squaredNorm() / z.size() < 2.0);
  CHECK(z.cwiseAbs().maxCoeff() < 4.5);
}

TEST_CASE("Guideway: rails and joints (offsets fixed), or offsets and joints (rails fixed)") {
  const GuidewayHexapod nominal = GuidewayHexapod::paper_type2();
  const double to_s = 1.0 / nominal.guide_lengths().mean();  // readings are slider parameters
  check_recovery(nominal, 0.2, 0.003, 80, {}, 600, to_s);
  check_recovery(nominal, 0.2, 0.003, 40, {"platform_anchors", "length_offsets", "strut_length"}, 700, to_s);
}

TEST_CASE("rank-deficient designs are reported, not solved") {
  const StewartPlatform nominal = StewartPlatform::paper_type1();
  const StewartPlatform truth = perturbed(nominal, 0.3, 800, indices(nominal, {}));
  SUBCASE("translations only: platform and base joints cannot be told apart") {
    std::vector<Pose> poses = poses_of(nominal, 40, 801);
    for (Pose& T : poses) T.rotation.setIdentity();
    const CalibrationResult<StewartPlatform> r = calibrate(nominal, poses, measure(truth, poses, 0.005, 802));
    CHECK(r.status == CalibrationStatus::RankDeficient);
    CHECK(r.unidentifiable.size() == 18);
    CHECK(r.null_space.cols() == 18);
    CHECK(r.message.find("not solved") != std::string::npos);
    CHECK(r.unidentifiable.front().find("base_anchors[0].x") != std::string::npos);
    CHECK(r.unidentifiable.front().find("platform_anchors[0].x") != std::string::npos);
    CHECK(r.parameters == r.nominal_parameters);
    CHECK(std::isnan(r.std[0]));
  }
  SUBCASE("rotations about z only: the z components of both joints together") {
    std::vector<Pose> poses = poses_of(nominal, 40, 807);
    for (Pose& T : poses) T.rotation = rotation_from_rpy(Vector3d(0.0, 0.0, rpy_from_rotation(T.rotation).z()));
    const CalibrationResult<StewartPlatform> r = calibrate(nominal, poses, measure(truth, poses, 0.005, 808));
    CHECK(r.status == CalibrationStatus::RankDeficient);
    REQUIRE(r.unidentifiable.size() == 6);
    CHECK(r.unidentifiable.front().find("base_anchors[0].z") != std::string::npos);
    CHECK(r.unidentifiable.front().find("platform_anchors[0].z") != std::string::npos);
  }
  SUBCASE("too few poses") {
    const std::vector<Pose> poses = poses_of(nominal, 5, 803);
    const CalibrationResult<StewartPlatform> r = calibrate(nominal, poses, measure(truth, poses, 0.005, 804));
    CHECK(r.status == CalibrationStatus::RankDeficient);
    CHECK(r.message.find("only 30 equations for 42 parameters") != std::string::npos);
  }
  SUBCASE("guideway: a sensor offset and its rail's position along itself") {
    const GuidewayHexapod g = GuidewayHexapod::paper_type2();
    const std::vector<Pose> poses = poses_of(g, 60, 805);
    CalibrationOptions o;
    o.free_parameters = {"all"};
    const CalibrationResult<GuidewayHexapod> r = calibrate(g, poses, measure(g, poses, 1e-4, 806), o);
    CHECK(r.status == CalibrationStatus::RankDeficient);
    CHECK(r.unidentifiable.size() == 6);
  }
}

TEST_CASE("robust loss: outlier poses are named and do not spoil the answer") {
  const StewartPlatform nominal = StewartPlatform::paper_type1();
  const std::vector<int> free = indices(nominal, {});
  const StewartPlatform truth = perturbed(nominal, 0.3, 900, free);
  const std::vector<Pose> poses = poses_of(nominal, 60, 901);
  std::vector<LegVector> q = measure(truth, poses, 0.005, 902);
  const std::vector<int> outliers = {7, 33, 50};
  for (int k : outliers) q[k] += LegVector::Constant(0.5);  // 100 x the noise
  const CalibrationResult<StewartPlatform> linear = calibrate(nominal, poses, q);
  CalibrationOptions o;
  o.loss = CalibrationLoss::Huber;
  const CalibrationResult<StewartPlatform> huber = calibrate(nominal, poses, q, o);
  o.loss = CalibrationLoss::Cauchy;
  const CalibrationResult<StewartPlatform> cauchy = calibrate(nominal, poses, q, o);
  const std::vector<Pose> fresh = poses_of(nominal, 100, 903);
  const double e_linear = prediction_rms(linear.model, truth, fresh), e_cauchy = prediction_rms(cauchy.model, truth, fresh);
  CHECK(e_cauchy < 0.005);
  CHECK(prediction_rms(huber.model, truth, fresh) < 0.5 * e_linear);
  CHECK(e_cauchy < 0.2 * e_linear);
  for (int k : outliers) {
    CHECK(cauchy.weights[k] < 0.01);
    CHECK(std::find(cauchy.worst_poses.begin(), cauchy.worst_poses.begin() + 3, k) != cauchy.worst_poses.begin() + 3);
  }
}

TEST_CASE("D-optimal pose selection beats the first K candidates") {
  const StewartPlatform nominal = StewartPlatform::paper_type1();
  const std::vector<Pose> candidates = poses_of(nominal, 200, 1000);
  const CalibrationDesign chosen = select_calibration_poses(nominal, candidates, 12);
  std::vector<Pose> first(candidates.begin(), candidates.begin() + 12), picked;
  for (int k : chosen.indices) picked.push_back(candidates[k]);
  const CalibrationDesign naive = calibration_design(nominal, first);
  CHECK(chosen.indices.size() == 12);
  CHECK(chosen.identifiable);
  CHECK(chosen.log_det > naive.log_det + 1.0);
  CHECK(calibration_design(nominal, picked).log_det == doctest::Approx(chosen.log_det).epsilon(1e-9));
  CHECK_THROWS_AS(select_calibration_poses(nominal, candidates, 0), InvalidOptions);
  CHECK_THROWS_AS(select_calibration_poses(nominal, candidates, 201), InvalidOptions);
}

TEST_CASE("bad measurements and options name the item") {
  const StewartPlatform nominal = StewartPlatform::paper_type1();
  const std::vector<Pose> poses = poses_of(nominal, 10, 1100);
  std::vector<LegVector> q = measure(nominal, poses, 0.0, 1101);
  CHECK_THROWS_WITH_AS(calibrate(nominal, poses, std::vector<LegVector>(q.begin(), q.end() - 1)),
                       doctest::Contains("differ in number"), InvalidGeometry);
  q[4][2] = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH_AS(calibrate(nominal, poses, q), doctest::Contains("measured_lengths[4]"), InvalidGeometry);
  q = measure(nominal, poses, 0.0, 1101);
  CalibrationOptions o;
  o.free_parameters = {"base_anchor"};
  CHECK_THROWS_WITH_AS(calibrate(nominal, poses, q, o), doctest::Contains("'base_anchor' names no parameter"), InvalidOptions);
  o = {};
  o.residual = CalibrationResidual::Poses;
  CHECK_THROWS_WITH_AS(calibrate(nominal, poses, q, o), doctest::Contains("position_noise"), InvalidOptions);
  o = {};
  o.residual = CalibrationResidual::Poses;
  o.position_noise = o.rotation_noise = 1e-3;
  std::vector<LegVector> unreachable = q;
  unreachable[6] = LegVector::Constant(1e-3);  // no pose has these strut lengths
  const CalibrationResult<StewartPlatform> failed = calibrate(nominal, poses, unreachable, o);
  CHECK(failed.status == CalibrationStatus::FkFailed);
  CHECK(failed.message.find("measured_lengths[6]") != std::string::npos);
  o = {};
  o.free_parameters = {"all", "-length_offsets", "-platform_anchors[2]"};
  const CalibrationResult<StewartPlatform> r = calibrate(nominal, poses, q, o);
  CHECK(r.parameter_names.size() == 33);
  o.free_parameters = {"-length_offsets"};  // removals only: from the default set
  CHECK(calibrate(nominal, poses, q, o).parameter_names.size() == 36);
  CHECK(r.rms_before < 1e-12);  // the nominal model explains exact readings
}
