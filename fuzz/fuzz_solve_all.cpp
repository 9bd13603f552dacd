// Fuzz target: all assembly modes (solve_all, nearby_assembly_modes) on fuzzed geometries and
// lengths: reachable from a pose, perturbed (maybe no real solution), arbitrary, or hostile.
// Contract: a defined status, InvalidInput exactly for non-finite or non-positive lengths (and then
// no solutions); every solution is a finite rigid pose whose IK lengths match the input within its
// reported residual, which is within the documented tolerance max_residual * max(1, scale); finite
// sigma_min >= 0, feasible == (check_constraints == None); solutions distinct and sorted by
// descending z; consistent report counts (40 paths, num_finite <= 40, path ends <= 40, complete <=>
// num_finite == 40, attempts within max_attempts clamped to [1, 4]); when complete, a reachable
// well-conditioned pose is among the solutions (40 is the generic count: none may be missing).
// One solve is about 10 ms (more under the sanitizers): one solve per input, two one time in eight.
#include <algorithm>
#include <cmath>
#include <optional>

#include "contracts.hpp"
#include "hexapod/all_solutions/solve_all.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/metrics.hpp"
#include "make_geometry.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

constexpr int kPaths = 40;

double pose_distance(const Pose& a, const Pose& b, double characteristic_length) {
  const Vector6d e = pose_error(a, b);
  return std::hypot(e.head<3>().norm(), characteristic_length * e.tail<3>().norm());
}

// The normalisation scale solve_all documents: the largest centred anchor radius or length.
double problem_scale(const StewartPlatform& hexa, const LegVector& lengths) {
  const Anchors bc = hexa.base_anchors().colwise() - hexa.base_anchors().rowwise().mean();
  const Anchors pc = hexa.platform_anchors().colwise() - hexa.platform_anchors().rowwise().mean();
  return std::max({bc.colwise().norm().maxCoeff(), pc.colwise().norm().maxCoeff(), lengths.maxCoeff()});
}

void check_result(const StewartPlatform& hexa, const LegVector& q, const AllSolutionsOptions& o,
                  const AllSolutionsResult& r) {
  const bool valid = q.allFinite() && (q.array() > 0.0).all();
  HEXAPOD_FUZZ_CHECK(hexapod::fuzz::is_defined(r.status));
  HEXAPOD_FUZZ_CHECK((r.status == Status::InvalidInput) == !valid);
  if (!valid) {
    HEXAPOD_FUZZ_CHECK(r.solutions.empty());
    return;
  }
  const AllSolutionsReport& rep = r.report;
  // Ok, or MaxIterations exactly when the work budget ended the tracking (issue 20).
  HEXAPOD_FUZZ_CHECK(r.status == (rep.budget_exhausted ? Status::MaxIterations : Status::Ok));
  HEXAPOD_FUZZ_CHECK(rep.path_steps >= 0 && rep.path_steps <= std::max<long long>(0, o.max_path_steps));
  HEXAPOD_FUZZ_CHECK(rep.reason.empty() == rep.complete);
  HEXAPOD_FUZZ_CHECK(rep.num_paths == kPaths);
  HEXAPOD_FUZZ_CHECK(rep.num_finite >= 0 && rep.num_finite <= kPaths);
  HEXAPOD_FUZZ_CHECK(rep.num_at_infinity >= 0 && rep.num_singular >= 0 && rep.num_failed >= 0);
  HEXAPOD_FUZZ_CHECK(rep.num_at_infinity + rep.num_singular + rep.num_failed <= kPaths);
  // Each path is counted once, by the end of its last attempt.
  HEXAPOD_FUZZ_CHECK(rep.complete == (rep.num_finite == kPaths));
  HEXAPOD_FUZZ_CHECK(rep.attempts >= 1 && rep.attempts <= std::clamp(o.max_attempts, 1, 4));
  HEXAPOD_FUZZ_CHECK(rep.num_real == static_cast<int>(r.solutions.size()));
  HEXAPOD_FUZZ_CHECK(rep.num_real <= kPaths);

  const double scale = problem_scale(hexa, q);
  const double tolerance = o.max_residual * std::max(1.0, scale);
  const double lc = hexa.characteristic_length();
  for (std::size_t k = 0; k < r.solutions.size(); ++k) {
    const AssemblyMode& m = r.solutions[k];
    HEXAPOD_FUZZ_CHECK(m.T_base_tool.is_finite());
    HEXAPOD_FUZZ_CHECK(rotation_defect(m.T_base_tool.rotation) < 1e-9);
    HEXAPOD_FUZZ_CHECK(std::isfinite(m.residual_norm) && m.residual_norm >= 0.0 && m.residual_norm <= tolerance);
    LegVector back;
    HEXAPOD_FUZZ_CHECK(hexa.inverse_kinematics(m.T_base_tool, back) != Status::InvalidInput);
    const double size = std::max({scale, m.T_base_tool.translation.cwiseAbs().maxCoeff(),
                                  hexa.base_anchors().cwiseAbs().maxCoeff()});
    HEXAPOD_FUZZ_CHECK((back - q).cwiseAbs().maxCoeff() <= m.residual_norm + 1e-12 * size);
    HEXAPOD_FUZZ_CHECK(std::isfinite(m.sigma_min) && m.sigma_min >= 0.0);
    HEXAPOD_FUZZ_CHECK(m.feasible == (hexa.check_constraints(m.T_base_tool) == Constraint::None));
    if (k > 0) {
      HEXAPOD_FUZZ_CHECK(r.solutions[k - 1].T_base_tool.translation.z() >= m.T_base_tool.translation.z());
    }
    for (std::size_t j = 0; j < k; ++j)  // distinct (solve_all merges closer than 1e-7 scale)
      HEXAPOD_FUZZ_CHECK(pose_distance(r.solutions[j].T_base_tool, m.T_base_tool, lc) > 1e-7 * scale);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  double scale = 1.0;
  const std::optional<StewartPlatform> hexa = hexapod::fuzz::make_platform(in, scale);
  if (!hexa) return 0;
  AllSolutionsOptions o;
  if (in.byte() % 4 == 1) {  // fuzzed options (the defaults three times in four)
    o.max_attempts = static_cast<int>(in.byte() % 8) - 2;  // clamped to [1, 4]
    o.max_residual = in.log_number(1e-14, 1e-3);
    o.imaginary_tolerance = in.log_number(1e-9, 1e-2);
    const auto valid = [](double t) { return t > 0.0 && t < HUGE_VAL; };
    if (!valid(o.max_residual) || !valid(o.imaginary_tolerance)) {  // an error, never a silent empty answer
      // The options are checked first, whatever the lengths.
      HEXAPOD_FUZZ_CHECK(hexapod::fuzz::throws_invalid_options([&] { solve_all(*hexa, LegVector::Ones(), o); }));
      return 0;
    }
  }
  const Pose home = hexa->home_pose();
  Pose truth = in.pose(0.3 * scale, -0.3 * scale, 0.3 * scale);
  truth.translation += home.translation;
  LegVector q;
  hexa->inverse_kinematics(truth, q);
  const uint8_t mode = in.byte() % 4;
  if (mode == 1) {
    for (int i = 0; i < kNumLegs; ++i) q[i] *= 1.0 + in.number(-0.05, 0.05);  // maybe no real solution
  } else if (mode == 2) {
    for (int i = 0; i < kNumLegs; ++i) q[i] = scale * in.number(-0.5, 4.0);  // arbitrary, some <= 0
  }
  const AllSolutionsResult r = solve_all(*hexa, q, o);
  check_result(*hexa, q, o, r);

  // Reachable lengths of a well-conditioned rigid pose and a complete answer: the pose is found.
  const bool rigid_truth = truth.is_finite() && rotation_defect(truth.rotation) < 1e-12;
  if (mode == 0 && r.status == Status::Ok && r.report.complete && rigid_truth) {
    Matrix6d J;
    if (hexa->jacobian(truth, J) == Status::Ok &&
        kinematic_metrics(J, hexa->characteristic_length()).sigma_min > 1e-3 * std::max(1.0, q.maxCoeff())) {
      const double lc = hexa->characteristic_length(), s = problem_scale(*hexa, q);
      const bool found = std::any_of(r.solutions.begin(), r.solutions.end(), [&](const AssemblyMode& m) {
        return pose_distance(m.T_base_tool, truth, lc) <= 1e-6 * s;
      });
      HEXAPOD_FUZZ_CHECK(found);
    }
  }

  // nearby_assembly_modes (a second solve: one time in eight): sorted by distance, within the
  // bound, nothing for a non-finite current pose; a negative or NaN bound is InvalidOptions.
  if (in.byte() % 8 == 3) {
    const Pose current = in.pose(scale, -scale, 3.0 * scale);
    const double max_distance = in.byte() & 1 ? in.log_number(1e-3 * scale, 1e3 * scale) : HUGE_VAL;
    if (!(max_distance >= 0.0)) {  // negative or NaN: an error, never a silent empty answer
      const auto nearby = [&] { nearby_assembly_modes(*hexa, q, current, max_distance, o); };
      HEXAPOD_FUZZ_CHECK(hexapod::fuzz::throws_invalid_options(nearby));
      return 0;
    }
    const std::vector<NearbyAssemblyMode> near = nearby_assembly_modes(*hexa, q, current, max_distance, o);
    if (!current.is_finite()) HEXAPOD_FUZZ_CHECK(near.empty());
    HEXAPOD_FUZZ_CHECK(near.size() <= r.solutions.size());
    for (std::size_t k = 0; k < near.size(); ++k) {
      HEXAPOD_FUZZ_CHECK(std::isfinite(near[k].distance) && near[k].distance >= 0.0 &&
                         near[k].distance <= max_distance);
      HEXAPOD_FUZZ_CHECK(near[k].error.allFinite());
      if (k > 0) HEXAPOD_FUZZ_CHECK(near[k - 1].distance <= near[k].distance);
    }
  }
  return 0;
}
