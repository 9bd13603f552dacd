// Fuzz target: the working-area evaluation (evaluate_workspace, both hexapod types) on tiny grids
// with fuzzed geometries, orientation cones and options, some of them out of range.
// Contract: validate() and evaluate_workspace() throw InvalidOptions (a std::invalid_argument)
// exactly when an option breaks a documented rule, and nothing else ever; otherwise the shape is
// non-negative and matches every per-point array; limits are PointLimit values; inside_count
// counts the Inside points and volume = inside_count * step^3, both finite and non-negative;
// orientations = 1 + tilt_levels * azimuths; per-point averages are NaN outside and, inside,
// finite with 1 <= kappa <= max_condition_number, sigma_min > 0 and manipulability >= 0;
// summaries NaN for an empty area, else min <= mean <= max. Work is bounded: grids of at most a
// few hundred points and a few hundred orientations x spins per point; bigger (valid) requests
// are only validated.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <stdexcept>

#include "contracts.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/workspace.hpp"
#include "make_geometry.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

constexpr double kMaxPoints = 200;    // grid points evaluated per input
constexpr double kMaxPoses = 3000;    // (points x axes x spins) evaluated per input

// The documented rules of validate() (workspace.hpp), written independently of it.
bool options_valid(const WorkspaceOptions& o) {
  const bool ok = std::isfinite(o.step) && o.step > 0.0 && o.step <= 1e100 && std::isfinite(o.cone_half_angle) &&
                  o.cone_half_angle > 0.0 && o.cone_half_angle < M_PI / 2 && o.tilt_levels >= 0 &&
                  o.tilt_levels <= 1000 && o.azimuths >= 1 && o.azimuths <= 10000 && std::isfinite(o.spin_range) &&
                  o.spin_range >= 0.0 && o.spin_range <= M_PI &&
                  (!o.spin_search || (std::isfinite(o.spin_step) && o.spin_step > 0.0)) &&
                  std::isfinite(o.characteristic_length) && o.max_condition_number > 1.0 && o.threads >= 0;
  if (!ok || o.auto_bounds) return ok;
  double points = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(o.lower[k]) || !std::isfinite(o.upper[k]) || !(o.upper[k] >= o.lower[k])) return false;
    points *= std::floor((o.upper[k] - o.lower[k]) / o.step + 1e-9) + 1.0;
  }
  return points <= 5e7;
}

// Grid points the evaluation would visit (an upper estimate for auto bounds: snapping adds one
// step per side).
double grid_points(const WorkspaceOptions& o, const std::array<Vector3d, 2>& auto_box) {
  const Vector3d lo = o.auto_bounds ? auto_box[0] : o.lower, hi = o.auto_bounds ? auto_box[1] : o.upper;
  double points = 1.0;
  for (int k = 0; k < 3; ++k) points *= std::max(0.0, std::floor((hi[k] - lo[k]) / o.step + 1e-9) + 3.0);
  return points;
}

double axes(const WorkspaceOptions& o) { return 1.0 + std::max(0, o.tilt_levels) * std::max(1, o.azimuths); }

double spins(const WorkspaceOptions& o) {
  return o.spin_search ? 1.0 + 2.0 * std::floor(o.spin_range / o.spin_step * (1.0 + 1e-12)) : 1.0;
}

void check_summary(const MetricSummary& s, std::size_t inside) {
  if (inside == 0) {
    HEXAPOD_FUZZ_CHECK(std::isnan(s.mean) && std::isnan(s.min) && std::isnan(s.max));
    return;
  }
  HEXAPOD_FUZZ_CHECK(!std::isnan(s.mean) && !std::isnan(s.min) && !std::isnan(s.max));
  HEXAPOD_FUZZ_CHECK(s.min <= s.max);
  HEXAPOD_FUZZ_CHECK(s.mean >= s.min * (1.0 - 1e-12) && s.mean <= s.max * (1.0 + 1e-12));
}

void check_result(const WorkspaceOptions& o, double own_length, const WorkspaceResult& r) {
  HEXAPOD_FUZZ_CHECK(!r.cancelled);
  HEXAPOD_FUZZ_CHECK(r.shape[0] >= 0 && r.shape[1] >= 0 && r.shape[2] >= 0);
  const std::size_t n = static_cast<std::size_t>(r.shape[0]) * r.shape[1] * r.shape[2];
  HEXAPOD_FUZZ_CHECK(r.limit.size() == n && r.condition_number.size() == n && r.sigma_min.size() == n &&
                     r.manipulability.size() == n);
  HEXAPOD_FUZZ_CHECK(r.orientations == 1 + o.tilt_levels * o.azimuths);
  HEXAPOD_FUZZ_CHECK(r.step == o.step && r.origin.allFinite());
  HEXAPOD_FUZZ_CHECK(r.characteristic_length == (o.characteristic_length > 0.0 ? o.characteristic_length : own_length));
  std::size_t inside = 0;
  for (std::size_t i = 0; i < n; ++i) {
    HEXAPOD_FUZZ_CHECK(r.limit[i] <= static_cast<std::uint8_t>(PointLimit::Singular));
    if (r.limit[i] != static_cast<std::uint8_t>(PointLimit::Inside)) {
      HEXAPOD_FUZZ_CHECK(std::isnan(r.condition_number[i]) && std::isnan(r.sigma_min[i]) &&
                         std::isnan(r.manipulability[i]));
      continue;
    }
    ++inside;
    HEXAPOD_FUZZ_CHECK(std::isfinite(r.condition_number[i]) && r.condition_number[i] >= 1.0 - 1e-12 &&
                       r.condition_number[i] <= o.max_condition_number * (1.0 + 1e-12));
    HEXAPOD_FUZZ_CHECK(std::isfinite(r.sigma_min[i]) && r.sigma_min[i] > 0.0);
    HEXAPOD_FUZZ_CHECK(r.manipulability[i] >= 0.0);  // may overflow to inf for an extreme length
  }
  HEXAPOD_FUZZ_CHECK(r.inside_count == inside);
  HEXAPOD_FUZZ_CHECK(r.spun_orientations <= inside * static_cast<std::size_t>(r.orientations));
  HEXAPOD_FUZZ_CHECK(std::isfinite(r.volume) && r.volume >= 0.0);
  HEXAPOD_FUZZ_CHECK(r.volume == static_cast<double>(inside) * o.step * o.step * o.step);
  check_summary(r.condition_number_summary, inside);
  check_summary(r.sigma_min_summary, inside);
  check_summary(r.manipulability_summary, inside);
}

WorkspaceOptions make_options(FuzzInput& in, double scale, const Pose& home) {
  WorkspaceOptions o;
  o.threads = in.byte() % 3;  // 0: all cores (two here)
  o.cone_half_angle = in.number(0.0, 1.7);  // > pi/2 is out of range
  o.tilt_levels = static_cast<int>(in.byte() % 4) - 1;
  o.azimuths = static_cast<int>(in.byte() % 7) - 1;
  o.spin_search = in.byte() & 1;
  o.spin_range = in.number(-0.1, 1.2);
  o.spin_step = in.number(-0.05, 0.6);
  const uint8_t length_mode = in.byte() % 4;
  if (length_mode == 1) o.characteristic_length = scale * in.number(-1.0, 2.0);
  if (length_mode == 2) o.characteristic_length = in.log_number(1e-6, 1e6);
  if (in.byte() & 1) o.max_condition_number = in.byte() & 1 ? HUGE_VAL : in.log_number(0.5, 1e6);
  o.auto_bounds = in.byte() % 3 == 0;
  if (o.auto_bounds) {
    o.step = scale * in.log_number(0.3, 10.0);  // coarse: a handful of points per axis
  } else {  // a box around the home position, also empty or inverted
    const double half = scale * in.number(-0.1, 0.6);
    for (int k = 0; k < 3; ++k) {
      o.lower[k] = home.translation[k] - half + scale * in.number(-0.1, 0.1);
      o.upper[k] = home.translation[k] + half;
    }
    o.step = scale * in.log_number(0.05, 2.0);
  }
  return o;
}

template <class Hexapod>
void fuzz_one(FuzzInput& in, const Hexapod& hexa, double scale, const Pose& home) {
  const WorkspaceOptions o = make_options(in, scale, home);
  const bool valid = options_valid(o);
  bool threw = false;
  try {
    validate(o);
  } catch (const InvalidOptions&) {
    threw = true;
  }
  HEXAPOD_FUZZ_CHECK(threw == !valid);
  const double points = grid_points(o, default_bounds(hexa));
  if (valid && !(points <= kMaxPoints && points * axes(o) * spins(o) <= kMaxPoses)) return;  // too much work
  std::optional<WorkspaceResult> r;
  try {
    r.emplace(evaluate_workspace(hexa, o));
  } catch (const std::invalid_argument&) {  // InvalidOptions, or InvalidGeometry
    HEXAPOD_FUZZ_CHECK(!valid);
    return;
  }
  HEXAPOD_FUZZ_CHECK(valid);
  check_result(o, hexa.characteristic_length(), *r);
  // The proven-outside skipping (prune_outside, on by default) must change nothing: the full scan
  // gives the same bits (docs/evaluation_pruning.md).
  WorkspaceOptions full = o;
  full.prune_outside = false;
  const WorkspaceResult f = evaluate_workspace(hexa, full);
  auto same_bits = [](const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
  };
  HEXAPOD_FUZZ_CHECK(f.limit == r->limit && f.spun_orientations == r->spun_orientations);
  HEXAPOD_FUZZ_CHECK(same_bits(f.condition_number, r->condition_number) && same_bits(f.sigma_min, r->sigma_min) &&
                     same_bits(f.manipulability, r->manipulability));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  hexapod::fuzz::with_fuzzed_hexapod(in, [&](const auto& hexa, double scale) { fuzz_one(in, hexa, scale, hexapod::fuzz::start_pose(hexa)); });
  return 0;
}
