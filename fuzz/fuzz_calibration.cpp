// Fuzz target: calibration input (both hexapod types). calibrate() on 1-12 measured poses near the
// home pose (also non-rigid or non-finite ones) with the readings the nominal model predicts there,
// perturbed by noise, a constant offset or arbitrary / hostile values, under fuzzed options (free
// parameter selections, also unknown names or empty sets; Lengths or Poses residual; loss, scale,
// noise, iterations <= 12, tolerances, also out of range); then calibration_candidates() (count
// <= 12), select_calibration_poses() and calibration_design() on them.
// Contract: the set-up path throws only InvalidGeometry / InvalidOptions (std::invalid_argument);
// bad measurements (sizes differ, empty, non-finite, non-rigid, readings whose residuals overflow)
// always throw; a result's vectors
// have the sizes of its parameter_names and its residual matrices N x 6; fewer residuals than free
// parameters (6 N < n) is RankDeficient, never solved; RankDeficient and FkFailed leave the
// nominal parameters; a solved result (Ok, MaxIterations) has finite parameters, a finite model,
// finite singular values that pass the rank test, finite RMS and, with the linear loss, an RMS no
// larger than before; worst_poses distinct indices, at most num_worst. Candidates: 1..count poses,
// every one feasible; designs: distinct indices in range (k of them for a selection), descending
// non-negative singular values, identifiable exactly when sigma_min > rank_tolerance * sigma_max,
// and never with fewer than n residuals.
#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "contracts.hpp"
#include "hexapod/calibration/calibrate.hpp"
#include "hexapod/calibration/pose_selection.hpp"
#include "hexapod/errors.hpp"
#include "make_geometry.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

constexpr int kMaxPoses = 12;

const char* const kTokens[] = {"all",           "-length_offsets",   "base_anchors",    "platform_anchors",
                               "length_offsets", "platform_anchors[3]", "base_anchors[0].x", "-base_anchors",
                               "guide_start",   "guide_end",         "strut_length",    "-all",
                               "bogus",         "base_anchors[9]",   "-platform_anchors", "platform_anchors[1].z"};

std::vector<std::string> make_free(FuzzInput& in) {
  std::vector<std::string> free;
  if (in.byte() & 1) return free;  // the default set
  const int count = 1 + in.byte() % 3;
  for (int i = 0; i < count; ++i) free.emplace_back(kTokens[in.byte() % 16]);
  return free;
}

CalibrationOptions make_options(FuzzInput& in) {
  CalibrationOptions o;
  o.free_parameters = make_free(in);
  o.max_iterations = static_cast<int>(in.byte() % 8) - 1;  // 6 at most (robust losses: x 50 rounds)
  if (in.byte() & 1) {
    o.residual = static_cast<CalibrationResidual>(in.byte() % 3);  // 2: out of range
    o.position_noise = in.log_number(1e-6, 1e-1);
    o.rotation_noise = in.log_number(1e-6, 1e-1);
    o.loss = static_cast<CalibrationLoss>(in.byte() % 4);  // 3: out of range
    if (in.byte() & 1) o.loss_scale = in.log_number(1e-6, 1.0) * (in.byte() & 1 ? 1.0 : -1.0);
    o.tolerance = in.byte() & 1 ? in.log_number(1e-15, 1e-2) : o.tolerance;
    o.rank_tolerance = in.byte() & 1 ? in.number(-0.1, 1.1) : o.rank_tolerance;
    o.num_worst = static_cast<int>(in.byte() % 8) - 1;
  }
  return o;
}

bool all_finite(const StewartPlatform& m) {
  const auto& g = m.geometry();
  return g.base_anchors.allFinite() && g.platform_anchors.allFinite() && std::isfinite(g.min_length) &&
         std::isfinite(g.max_length);
}
bool all_finite(const GuidewayHexapod& m) {
  const auto& g = m.geometry();
  return g.guide_start.allFinite() && g.guide_end.allFinite() && g.platform_anchors.allFinite() &&
         std::isfinite(g.strut_length);
}

void check_descending(const Eigen::VectorXd& s) {
  HEXAPOD_FUZZ_CHECK(!s.array().isNaN().any());
  for (int i = 0; i < s.size(); ++i) HEXAPOD_FUZZ_CHECK(s[i] >= 0.0);
  for (int i = 0; i + 1 < s.size(); ++i) HEXAPOD_FUZZ_CHECK(s[i] >= s[i + 1]);
}

template <class Model>
void check_result(const CalibrationOptions& o, int N, const CalibrationResult<Model>& r) {
  const int n = static_cast<int>(r.parameter_names.size());
  HEXAPOD_FUZZ_CHECK(n >= 1);
  HEXAPOD_FUZZ_CHECK(r.nominal_parameters.size() == n && r.parameters.size() == n && r.std.size() == n);
  HEXAPOD_FUZZ_CHECK(r.weights.size() == N);
  const int s = static_cast<int>(r.status);
  HEXAPOD_FUZZ_CHECK(s >= -2 && s <= 1);
  if (r.status == CalibrationStatus::FkFailed) {
    HEXAPOD_FUZZ_CHECK(!r.message.empty());
    HEXAPOD_FUZZ_CHECK(r.parameters == r.nominal_parameters);
    return;
  }
  HEXAPOD_FUZZ_CHECK(r.residuals_before.rows() == N && r.residuals_before.cols() == 6);
  HEXAPOD_FUZZ_CHECK(r.residuals_after.rows() == N && r.residuals_after.cols() == 6);
  HEXAPOD_FUZZ_CHECK(static_cast<int>(r.worst_poses.size()) <= std::min(N, o.num_worst));
  std::set<int> seen;
  for (int k : r.worst_poses) HEXAPOD_FUZZ_CHECK(k >= 0 && k < N && seen.insert(k).second);
  if (6 * N < n) HEXAPOD_FUZZ_CHECK(r.status == CalibrationStatus::RankDeficient);
  if (r.status == CalibrationStatus::RankDeficient) {
    HEXAPOD_FUZZ_CHECK(!r.unidentifiable.empty() && !r.message.empty());
    HEXAPOD_FUZZ_CHECK(r.null_space.rows() == n && r.null_space.cols() == static_cast<int>(r.unidentifiable.size()));
    HEXAPOD_FUZZ_CHECK(r.parameters == r.nominal_parameters);
    return;
  }
  // Solved: a finite answer that passed the rank test.
  HEXAPOD_FUZZ_CHECK(r.parameters.allFinite());
  HEXAPOD_FUZZ_CHECK(all_finite(r.model));
  HEXAPOD_FUZZ_CHECK(r.singular_values.size() == n && r.singular_values.allFinite());
  check_descending(r.singular_values);
  HEXAPOD_FUZZ_CHECK(r.singular_values[n - 1] > o.rank_tolerance * r.singular_values[0]);
  HEXAPOD_FUZZ_CHECK(std::isfinite(r.rms_after) && std::isfinite(r.max_after) && r.rms_after >= 0.0);
  if (o.loss == CalibrationLoss::Linear && std::isfinite(r.rms_before))
    HEXAPOD_FUZZ_CHECK(r.rms_after <= r.rms_before * (1.0 + 1e-9) + 1e-300);
  HEXAPOD_FUZZ_CHECK(r.iterations >= 0);
  if (r.status == CalibrationStatus::Ok) HEXAPOD_FUZZ_CHECK(r.message.empty());
}

void check_design(const CalibrationDesign& d, int candidates, int expected, int n_max, double rank_tolerance) {
  HEXAPOD_FUZZ_CHECK(static_cast<int>(d.indices.size()) == expected);
  std::set<int> seen;
  for (int k : d.indices) HEXAPOD_FUZZ_CHECK(k >= 0 && k < candidates && seen.insert(k).second);
  check_descending(d.singular_values);
  HEXAPOD_FUZZ_CHECK(d.singular_values.size() >= 1 && d.singular_values.size() <= n_max);
  const double top = d.singular_values[0];
  HEXAPOD_FUZZ_CHECK(!std::isnan(d.log_det) && d.log_det < HUGE_VAL);
  HEXAPOD_FUZZ_CHECK(d.sigma_min >= 0.0 && !std::isnan(d.condition_number));
  HEXAPOD_FUZZ_CHECK(d.identifiable == (d.sigma_min > rank_tolerance * top));
  if (d.identifiable) HEXAPOD_FUZZ_CHECK(std::isfinite(d.log_det) && std::isfinite(d.condition_number));
}

template <class Model>
void fuzz_one(FuzzInput& in, const Model& hexa, double scale) {
  const Pose home = hexa.home_pose();
  if (!home.is_finite()) return;
  const int N = 1 + in.byte() % kMaxPoses;
  std::vector<Pose> poses;
  std::vector<LegVector> readings;
  bool measurements_ok = true;
  const uint8_t reading_mode = in.byte() % 4;
  const double offset = in.number(-0.01, 0.01) * scale;
  for (int k = 0; k < N && !in.empty(); ++k) {
    Pose T = in.pose(0.1 * scale, -0.1 * scale, 0.1 * scale);
    T.translation += home.translation;
    LegVector q;
    hexa.inverse_kinematics(T, q);
    if (reading_mode == 1) for (int i = 0; i < 6; ++i) q[i] += in.number(-1e-4, 1e-4) * scale;  // noise
    if (reading_mode == 2) q.array() += offset;                                                  // an offset
    if (reading_mode == 3) q[in.byte() % 6] = in.number(-2.0, 2.0) * scale;                      // a wild value
    measurements_ok &= T.is_finite() && rotation_defect(T.rotation) <= 1e-6 && q.allFinite();
    poses.push_back(T);
    readings.push_back(q);
  }
  if (poses.empty()) return;
  const int n_poses = static_cast<int>(poses.size());
  if (in.byte() % 16 == 0) readings.pop_back(), measurements_ok = false;  // sizes differ
  const CalibrationOptions o = make_options(in);
  try {
    const CalibrationResult<Model> r = calibrate(hexa, poses, readings, o);
    HEXAPOD_FUZZ_CHECK(measurements_ok);
    check_result(o, n_poses, r);
  } catch (const std::invalid_argument&) {  // InvalidGeometry (measurements) or InvalidOptions
  }

  // Pose selection on a few candidates.
  CandidateOptions co;
  co.count = static_cast<int>(in.byte() % 9);  // 0: refused
  if (in.byte() & 1) co.max_angle = in.number(-0.1, 1.7);
  if (in.byte() & 1) co.radius = in.number(-0.01, 0.5) * scale;
  co.seed = in.byte();
  std::vector<Pose> candidates;
  try {
    candidates = calibration_candidates(hexa, co);
  } catch (const InvalidOptions&) {
    return;
  }
  HEXAPOD_FUZZ_CHECK(!candidates.empty() && static_cast<int>(candidates.size()) <= co.count);
  for (const Pose& T : candidates) HEXAPOD_FUZZ_CHECK(hexa.check_constraints(T) == Constraint::None);
  const std::vector<std::string> free = make_free(in);
  const int n_max = std::is_same_v<Model, StewartPlatform> ? 42 : 61;
  const int c = static_cast<int>(candidates.size());
  const int k = static_cast<int>(in.byte() % (c + 2));  // 0 and c + 1: refused
  try {
    const CalibrationDesign d = select_calibration_poses(hexa, candidates, k, free);
    HEXAPOD_FUZZ_CHECK(k >= 1 && k <= c);
    check_design(d, c, k, n_max, 1e-6);
    // With the default free set (42 parameters; the guideway's 55: all but the offsets), fewer
    // than n residuals cannot identify them.
    const int n_default = std::is_same_v<Model, StewartPlatform> ? 42 : 55;
    if (free.empty() && 6 * k < n_default) HEXAPOD_FUZZ_CHECK(!d.identifiable);
  } catch (const InvalidOptions&) {
  }
  const double tolerance = in.byte() & 1 ? in.number(-0.1, 1.1) : 1e-6;
  try {
    const CalibrationDesign d = calibration_design(hexa, candidates, free, tolerance);
    HEXAPOD_FUZZ_CHECK(tolerance > 0.0 && tolerance < 1.0);
    check_design(d, c, c, n_max, tolerance);
  } catch (const InvalidOptions&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  hexapod::fuzz::with_fuzzed_hexapod(in, [&](const auto& hexa, double scale) { fuzz_one(in, hexa, scale); });
  return 0;
}
