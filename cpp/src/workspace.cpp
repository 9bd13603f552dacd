// The working-area evaluation (workspace.hpp) in one place: options and orientation samples,
// the grid, the exact necessary-condition filters that reject most grid points before the spin
// search, the per-line evaluation, the threaded driver and the summary. The driver is a template
// over the hexapod type (anything with check_constraints(T), jacobian(T, J) and
// characteristic_length()); its two instances are the public evaluate_workspace() overloads.
// Beside it: the spin screen (workspace_spin_screen.hpp) and the skipping of the points a bound
// proves outside (workspace_pruning.hpp, WorkspaceOptions::prune_outside).
#include "hexapod/workspace.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "hexapod/errors.hpp"
#include "hexapod/metrics.hpp"
#include "hexapod/pose.hpp"
#include "number_text.hpp"
#include "thread_pool.hpp"
#include "workspace_pruning.hpp"
#include "workspace_spin_screen.hpp"

namespace hexapod {

namespace {

constexpr double kMaxGridPoints = 5e7;
constexpr double kGridSlack = 1e-9;  // in steps: a bound that is a multiple of the step is included

void require(bool ok, const std::string& field, double value, const char* rule) {
  if (!ok) throw InvalidOptions(field + " " + rule + " (got " + detail::number(value) + ")");
}

double points_along(double lower, double upper, double step) {
  return std::floor((upper - lower) / step + kGridSlack) + 1.0;
}

}  // namespace

const char* to_string(PointLimit limit) noexcept {
  switch (limit) {
    case PointLimit::Inside: return "inside";
    case PointLimit::Stroke: return "stroke";
    case PointLimit::Slider: return "slider";
    case PointLimit::BaseJoint: return "base_joint";
    case PointLimit::PlatformJoint: return "platform_joint";
    case PointLimit::Collision: return "collision";
    case PointLimit::InvalidPose: return "invalid_pose";
    case PointLimit::Singular: return "singular";
  }
  return "unknown";
}

void validate(const WorkspaceOptions& o) {
  require(std::isfinite(o.step) && o.step > 0.0, "step", o.step, "must be finite and > 0");
  // A bigger step than any coordinate is meaningless, and step^3 (the volume) would overflow
  // (found by fuzz_workspace: step 2e307 gave volume = inf).
  require(o.step <= kMaxCoordinate, "step", o.step, "must be <= 1e100 (the largest accepted coordinate)");
  require(std::isfinite(o.cone_half_angle) && o.cone_half_angle > 0.0 && o.cone_half_angle < M_PI / 2,
          "cone_half_angle", o.cone_half_angle, "must lie in (0, pi/2) rad, i.e. (0, 90) deg");
  require(o.tilt_levels >= 0 && o.tilt_levels <= 1000, "tilt_levels", o.tilt_levels, "must lie in [0, 1000]");
  require(o.azimuths >= 1 && o.azimuths <= 10000, "azimuths", o.azimuths, "must lie in [1, 10000]");
  require(std::isfinite(o.spin_range) && o.spin_range >= 0.0 && o.spin_range <= M_PI, "spin_range", o.spin_range,
          "must lie in [0, pi]");
  if (o.spin_search)
    require(std::isfinite(o.spin_step) && o.spin_step > 0.0, "spin_step", o.spin_step,
            "must be finite and > 0 when spin_search is on");
  require(std::isfinite(o.characteristic_length), "characteristic_length", o.characteristic_length,
          "must be finite (<= 0 = the hexapod's own)");
  require(o.max_condition_number > 1.0, "max_condition_number", o.max_condition_number,
          "must be > 1 (infinity = no limit)");
  require(o.threads >= 0, "threads", o.threads, "must be >= 0 (0 = all cores)");
  if (o.auto_bounds) return;
  const char* axis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    require(std::isfinite(o.lower[k]), std::string("lower.") + axis[k], o.lower[k], "must be finite");
    require(std::isfinite(o.upper[k]), std::string("upper.") + axis[k], o.upper[k], "must be finite");
    if (!(o.upper[k] >= o.lower[k]))
      throw InvalidOptions(std::string("empty grid: upper.") + axis[k] + " = " + detail::number(o.upper[k]) +
                           " is below lower." + axis[k] + " = " + detail::number(o.lower[k]));
  }
  double points = 1.0;
  for (int k = 0; k < 3; ++k) points *= std::floor((o.upper[k] - o.lower[k]) / o.step + kGridSlack) + 1.0;
  require(points <= kMaxGridPoints, "step", o.step, "gives more than 50 million grid points in the given bounds");
}

std::vector<Matrix3d> orientation_samples(const WorkspaceOptions& o) {
  validate(o);
  std::vector<Matrix3d> samples;
  samples.reserve(1 + static_cast<std::size_t>(o.tilt_levels) * o.azimuths);
  samples.push_back(Matrix3d::Identity());
  for (int k = 1; k <= o.tilt_levels; ++k) {
    const double tilt = o.cone_half_angle * k / o.tilt_levels;
    for (int j = 0; j < o.azimuths; ++j) {
      const double azimuth = 2.0 * M_PI * j / o.azimuths;
      // Smallest rotation taking +z to the tool axis: about the horizontal axis z x a.
      const Vector3d hinge(-std::sin(azimuth), std::cos(azimuth), 0.0);
      samples.push_back(Eigen::AngleAxisd(tilt, hinge).toRotationMatrix());
    }
  }
  return samples;
}

std::array<Vector3d, 2> default_bounds(const StewartPlatform& hexapod) {
  const Anchors& b = hexapod.base_anchors();
  Vector3d lo = Vector3d::Constant(-std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = 0; i < kNumLegs; ++i) {
    // The stroke bounds the readings; the geometric length is the reading minus the sensor offset.
    const double reach = hexapod.max_length() - hexapod.length_offsets()[i] + hexapod.platform_anchors().col(i).norm();
    lo = lo.cwiseMax(b.col(i) - Vector3d::Constant(reach));
    hi = hi.cwiseMin(b.col(i) + Vector3d::Constant(reach));
  }
  lo.z() = std::max(lo.z(), b.row(2).minCoeff());
  return {{lo, hi}};
}

std::array<Vector3d, 2> default_bounds(const GuidewayHexapod& hexapod) {
  // The slider readings 0 and 1 (with the sensor offsets these need not be guide_start / guide_end).
  const Anchors start = hexapod.slider_points(LegVector::Zero()), end = hexapod.slider_points(LegVector::Ones());
  Vector3d lo = Vector3d::Constant(-std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = 0; i < kNumLegs; ++i) {
    const double reach = hexapod.strut_length() + hexapod.platform_anchors().col(i).norm();
    lo = lo.cwiseMax(start.col(i).cwiseMin(end.col(i)) - Vector3d::Constant(reach));
    hi = hi.cwiseMin(start.col(i).cwiseMax(end.col(i)) + Vector3d::Constant(reach));
  }
  lo.z() = std::max(lo.z(), std::min(start.row(2).minCoeff(), end.row(2).minCoeff()));
  return {{lo, hi}};
}

namespace {

// ---- the grid -------------------------------------------------------------------------------

/// Grid shape and origin of validated options whose bounds are already resolved.
struct GridLayout {
  Vector3d origin;
  std::array<int, 3> shape;
};

GridLayout grid_layout(const Vector3d& lower, const Vector3d& upper, double step) {
  GridLayout layout;
  layout.origin = lower;
  // Counts in double first, cast to int only once the total is known to be small (a huge count
  // was cast to int before the check: undefined). An empty box (auto bounds of legs whose reaches
  // never meet) has no grid point; it was a negative shape. Both found by fuzz_workspace.
  std::array<double, 3> count;
  double points = 1.0;
  for (int k = 0; k < 3; ++k) {
    const double along = points_along(lower[k], upper[k], step);
    count[k] = along >= 1.0 ? along : 0.0;
  }
  if (count[0] == 0.0 || count[1] == 0.0 || count[2] == 0.0) count = {0.0, 0.0, 0.0};
  for (double c : count) points *= c;
  if (!(points <= kMaxGridPoints))
    throw InvalidOptions("step " + detail::number(step) + " gives more than 50 million grid points in the bounds");
  for (int k = 0; k < 3; ++k) layout.shape[k] = static_cast<int>(count[k]);
  return layout;
}

std::array<Vector3d, 2> snap_bounds(const std::array<Vector3d, 2>& bounds, double step) {
  std::array<Vector3d, 2> snapped;
  for (int k = 0; k < 3; ++k) {
    snapped[0][k] = step * std::floor(bounds[0][k] / step + kGridSlack);
    snapped[1][k] = step * std::ceil(bounds[1][k] / step - kGridSlack);
  }
  return snapped;
}

/// The spins tried for every tool axis, in order: 0, +d, -d, +2d, -2d, ... (|spin| <= range).
std::vector<double> spin_sequence(const WorkspaceOptions& o) {
  std::vector<double> spins{0.0};
  if (!o.spin_search) return spins;
  for (int k = 1; k * o.spin_step <= o.spin_range * (1.0 + 1e-12); ++k) {
    spins.push_back(k * o.spin_step);
    spins.push_back(-k * o.spin_step);
  }
  return spins;
}

// ---- exact necessary conditions (a point or axis they reject is infeasible) --------------------

/// The guideway ends at the slider readings 0 and 1, computed once per line (unused for type 1).
struct SliderEnds {
  Anchors start = Anchors::Zero(), end = Anchors::Zero();
};
SliderEnds slider_ends(const StewartPlatform&) noexcept { return {}; }
SliderEnds slider_ends(const GuidewayHexapod& hexapod) noexcept {
  return {hexapod.slider_points(LegVector::Zero()), hexapod.slider_points(LegVector::Ones())};
}

/// A necessary condition for any orientation to be feasible at tool point t (the leg reach alone);
/// false -> the point is outside, with the limit it returns through `limit`.
bool may_reach(const StewartPlatform& hexapod, const SliderEnds&, const Vector3d& t, PointLimit& limit) noexcept {
  // |t + R p_i - b_i| in [l_min, l_max] for some R needs |t - b_i| in [l_min - |p_i|, l_max + |p_i|].
  for (int i = 0; i < kNumLegs; ++i) {
    const double d = (t - hexapod.base_anchors().col(i)).norm(), p = hexapod.platform_anchors().col(i).norm();
    const double offset = hexapod.length_offsets()[i];  // the stroke bounds readings = length + offset
    if (d > hexapod.max_length() - offset + p || d < hexapod.min_length() - offset - p) {
      limit = PointLimit::Stroke;
      return false;
    }
  }
  return true;
}

bool may_reach(const GuidewayHexapod& hexapod, const SliderEnds& ends, const Vector3d& t, PointLimit& limit) noexcept {
  // |t + R p_i - B_i(s)| = l for some R and s in [0, 1] needs a point of the guideway segment at a
  // distance in [l - |p_i|, l + |p_i|] from t: nearest <= l + |p_i| and farthest (an end) >= l - |p_i|.
  const Anchors& start = ends.start;
  const Anchors& end = ends.end;
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d a = start.col(i), b = end.col(i), ab = b - a;
    const double s = std::clamp((t - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double nearest = (t - (a + s * ab)).norm(), farthest = std::max((t - a).norm(), (t - b).norm());
    const double l = hexapod.strut_length(), p = hexapod.platform_anchors().col(i).norm();
    if (nearest > l + p || farthest < l - p) {
      limit = PointLimit::Slider;
      return false;
    }
  }
  return true;
}
/// Distances from point x to the circle (centre c, unit normal n, radius rho): [nearest, farthest].
std::array<double, 2> circle_distances(const Vector3d& x, const Vector3d& c, const Vector3d& n, double rho) noexcept {
  const Vector3d d = x - c;
  const double h = d.dot(n), r = (d - h * n).norm();
  // sqrt, not hypot (a libm call, 7 % of the evaluation): the operands are lengths of the
  // geometry (<= 1e100 by validation), their squares cannot overflow.
  return {{std::sqrt(h * h + (r - rho) * (r - rho)), std::sqrt(h * h + (r + rho) * (r + rho))}};
}

/// A necessary condition for tool axis R_axis * z at point t to be feasible with SOME spin: every
/// platform joint then lies on a known circle, and each leg's reach must meet that circle.
bool axis_may_work(const StewartPlatform& hexapod, const SliderEnds&, const Vector3d& t, const Matrix3d& R_axis) noexcept {
  // With R = R_axis Rz(spin), joint i runs on the circle centre t + R_axis (0, 0, p_iz), normal
  // R_axis z, radius |p_i,xy|: some strut length on it must lie in the stroke.
  const Vector3d n = R_axis.col(2);
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d p = hexapod.platform_anchors().col(i);
    const auto d = circle_distances(hexapod.base_anchors().col(i), t + p.z() * n, n, p.head<2>().norm());
    const double offset = hexapod.length_offsets()[i];
    if (d[1] < hexapod.min_length() - offset || d[0] > hexapod.max_length() - offset) return false;
  }
  return true;
}

bool axis_may_work(const GuidewayHexapod& hexapod, const SliderEnds& ends, const Vector3d& t,
                   const Matrix3d& R_axis) noexcept {
  // Some joint position on the circle (as above) and some slider position on the guideway segment
  // must be exactly l apart: l must lie between a lower bound of their nearest distance and their
  // farthest distance (reached at a guideway end).
  const Anchors& start = ends.start;
  const Anchors& end = ends.end;
  const Vector3d n = R_axis.col(2);
  const double l = hexapod.strut_length();
  for (int i = 0; i < kNumLegs; ++i) {
    const Vector3d p = hexapod.platform_anchors().col(i);
    const Vector3d c = t + p.z() * n;
    const double rho = p.head<2>().norm();
    const Vector3d a = start.col(i), b = end.col(i), ab = b - a;
    const double farthest = std::max(circle_distances(a, c, n, rho)[1], circle_distances(b, c, n, rho)[1]);
    const double s = std::clamp((c - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    const double ha = (a - c).dot(n), hb = (b - c).dot(n);
    const double off_plane = ha * hb <= 0.0 ? 0.0 : std::min(std::abs(ha), std::abs(hb));
    const double nearest_bound = std::max((c - (a + s * ab)).norm() - rho, off_plane);
    if (l > farthest || l < nearest_bound) return false;
  }
  return true;
}

// ---- evaluation of the grid lines ----------------------------------------------------------

struct LineSettings {
  double characteristic_length;
  double max_condition_number;
  detail::SpinTable spin_table;
  const detail::OutsideBound* outside = nullptr;  ///< null: visit every point
};

/// The spin-by-spin bound is refined only below this many steps of proven radius (the cheap
/// bounds cover the rest; measured: fewest bound evaluations x cost for the paper presets).
constexpr double kPruneWantedSteps = 2.0;

/// Evaluates one line of the grid (all iz of one (ix, iy)). `rotations` holds axes x spins
/// rotations, axis-major; `axis_order` the axes in evaluation order.
template <class Hexapod>
void evaluate_line(const Hexapod& hexapod, const std::vector<Matrix3d>& rotations, int spins,
                   const std::vector<int>& axis_order, const LineSettings& settings, int ix, int iy, WorkspaceResult& result,
                   std::vector<int>& chosen, std::size_t& spun) {
  detail::SpinScreen<Hexapod> screen(hexapod);
  const SliderEnds ends = slider_ends(hexapod);
  const int axes = static_cast<int>(axis_order.size());
  const int nz = result.shape[2];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  int proven_until = -1;  // points iz <= proven_until are proven outside (settings.outside)
  for (int iz = 0; iz < nz; ++iz) {
    const std::size_t index = (static_cast<std::size_t>(ix) * result.shape[1] + iy) * nz + iz;
    Pose T;
    T.translation = result.point(ix, iy, iz);
    if (settings.outside && iz > proven_until) {
      const double radius = settings.outside->proven_outside_radius(T.translation, kPruneWantedSteps * result.step);
      // The points above t within the radius: iz + j for j * step <= radius.
      if (radius >= 0.0) proven_until = iz + static_cast<int>(std::min<double>(std::floor(radius / result.step), nz));
    }
    if (iz <= proven_until) {
      result.limit[index] = static_cast<std::uint8_t>(settings.outside->limit());
      result.condition_number[index] = result.sigma_min[index] = result.manipulability[index] = nan;
      continue;
    }
    // Pass 1, constraints only: the point is rejected at its first infeasible axis.
    PointLimit limit = PointLimit::Inside;
    if (!may_reach(hexapod, ends, T.translation, limit)) {
      result.limit[index] = static_cast<std::uint8_t>(limit);
      result.condition_number[index] = result.sigma_min[index] = result.manipulability[index] = nan;
      continue;
    }
    for (int a : axis_order) {
      chosen[a] = -1;
      Constraint first = Constraint::None;
      if (spins > 1 && !axis_may_work(hexapod, ends, T.translation, rotations[static_cast<std::size_t>(a) * spins])) {
        T.rotation = rotations[static_cast<std::size_t>(a) * spins];  // report spin 0's reason
        limit = static_cast<PointLimit>(hexapod.check_constraints(T));
        if (limit == PointLimit::Inside) limit = PointLimit::Stroke;  // unreachable: the filter is exact-safe
        break;
      }
      for (int k = 0; k < spins; ++k) {
        // Spin 0 failed: screen the other spins of this axis at once (most points that get here
        // are outside, and their failing axis would otherwise cost a check per spin).
        if (k == 1) screen.prepare(T.translation, rotations[static_cast<std::size_t>(a) * spins]);
        if (k > 0 && screen.rules_out(settings.spin_table.cos[static_cast<std::size_t>(k)],
                                      settings.spin_table.sin[static_cast<std::size_t>(k)]))
          continue;
        T.rotation = rotations[static_cast<std::size_t>(a) * spins + k];
        const Constraint c = hexapod.check_constraints(T);
        if (c == Constraint::None) {
          chosen[a] = k;
          break;
        }
        if (k == 0) first = c;
      }
      if (chosen[a] < 0) {
        limit = static_cast<PointLimit>(first);
        break;
      }
    }
    // Pass 2: the measures, averaged over the axes. A chosen spin that is (nearly) singular is
    // replaced by the next feasible, well-conditioned spin of the sequence.
    double sum_kappa = 0.0, sum_sigma = 0.0, sum_det = 0.0;
    std::size_t point_spun = 0;
    for (int a = 0; a < axes && limit == PointLimit::Inside; ++a) {
      bool usable = false;
      for (int k = chosen[a]; k < spins && !usable; ++k) {
        T.rotation = rotations[static_cast<std::size_t>(a) * spins + k];
        if (k != chosen[a] && hexapod.check_constraints(T) != Constraint::None) continue;
        Matrix6d J;
        if (hexapod.jacobian(T, J) != Status::Ok) continue;
        const KinematicMetrics m = kinematic_metrics(J, settings.characteristic_length);
        if (!(m.condition_number <= settings.max_condition_number) || !(m.sigma_min > 0.0)) continue;
        usable = true;
        sum_kappa += m.condition_number;
        sum_sigma += m.sigma_min;
        sum_det += m.manipulability;
        point_spun += k != 0;
      }
      if (!usable) limit = PointLimit::Singular;
    }
    result.limit[index] = static_cast<std::uint8_t>(limit);
    const bool inside = limit == PointLimit::Inside;
    result.condition_number[index] = inside ? sum_kappa / axes : nan;
    result.sigma_min[index] = inside ? sum_sigma / axes : nan;
    result.manipulability[index] = inside ? sum_det / axes : nan;
    if (inside) spun += point_spun;
  }
}

/// Fills the per-point summaries and the volume from the per-point arrays (serial, fixed order).
void summarise(WorkspaceResult& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto summary = [&](const std::vector<double>& values) {
    MetricSummary s{0.0, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (r.limit[i] != 0) continue;
      s.mean += values[i];
      s.min = std::min(s.min, values[i]);
      s.max = std::max(s.max, values[i]);
    }
    if (r.inside_count == 0) return MetricSummary{nan, nan, nan};
    s.mean /= static_cast<double>(r.inside_count);
    return s;
  };
  r.inside_count = 0;
  for (std::uint8_t limit : r.limit) r.inside_count += limit == 0;
  r.volume = static_cast<double>(r.inside_count) * r.step * r.step * r.step;
  r.condition_number_summary = summary(r.condition_number);
  r.sigma_min_summary = summary(r.sigma_min);
  r.manipulability_summary = summary(r.manipulability);
}

/// The whole evaluation: grid, orientations, lines handed out to the threads, summary.
template <class Hexapod>
WorkspaceResult evaluate_workspace_impl(const Hexapod& hexapod, const WorkspaceOptions& options,
                                        WorkspaceProgress* progress) {
  validate(options);
  std::array<Vector3d, 2> bounds{{options.lower, options.upper}};
  if (options.auto_bounds) bounds = snap_bounds(default_bounds(hexapod), options.step);
  const GridLayout layout = grid_layout(bounds[0], bounds[1], options.step);

  WorkspaceResult result;
  result.origin = layout.origin;
  result.step = options.step;
  result.shape = layout.shape;
  const std::size_t n = static_cast<std::size_t>(layout.shape[0]) * layout.shape[1] * layout.shape[2];
  result.limit.assign(n, 0);
  result.condition_number.assign(n, 0.0);
  result.sigma_min.assign(n, 0.0);
  result.manipulability.assign(n, 0.0);
  result.characteristic_length =
      options.characteristic_length > 0.0 ? options.characteristic_length : hexapod.characteristic_length();

  const std::vector<Matrix3d> axes = orientation_samples(options);
  const std::vector<double> spins = spin_sequence(options);
  result.orientations = static_cast<int>(axes.size());
  std::vector<Matrix3d> rotations;
  rotations.reserve(axes.size() * spins.size());
  for (const Matrix3d& R : axes)
    for (double spin : spins) rotations.push_back(R * Eigen::AngleAxisd(spin, Vector3d::UnitZ()).toRotationMatrix());
  // The outer ring fails most often: test it first so that rejected points cost little.
  std::vector<int> axis_order(axes.size());
  for (std::size_t a = 0; a < axes.size(); ++a) axis_order[a] = static_cast<int>(axes.size() - 1 - a);

  const std::size_t lines = static_cast<std::size_t>(layout.shape[0]) * layout.shape[1];
  if (progress) {
    progress->done.store(0);
    progress->total.store(lines);
  }
  unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads) : std::thread::hardware_concurrency();
  threads = std::max(1u, std::min<unsigned>(threads, static_cast<unsigned>(std::min<std::size_t>(lines, 1024))));

  LineSettings settings{result.characteristic_length, options.max_condition_number, {}, nullptr};
  std::vector<Matrix3d> first_axis(rotations.begin() + static_cast<std::ptrdiff_t>(axis_order[0] * spins.size()),
                                   rotations.begin() + static_cast<std::ptrdiff_t>((axis_order[0] + 1) * spins.size()));
  const detail::OutsideBound outside(hexapod, first_axis);
  if (options.prune_outside) settings.outside = &outside;
  for (double spin : spins) {
    settings.spin_table.cos.push_back(std::cos(spin));
    settings.spin_table.sin.push_back(std::sin(spin));
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stopped{false}, failed{false};
  std::vector<std::size_t> spun(threads, 0);
  auto worker = [&](unsigned id) {
    std::vector<int> chosen(axes.size(), 0);
    for (std::size_t line = next++; line < lines; line = next++) {
      if (failed.load(std::memory_order_relaxed)) return;  // another worker threw (e.g. bad_alloc)
      if (progress && progress->cancel.load(std::memory_order_relaxed)) {
        stopped = true;
        return;
      }
      const int ix = static_cast<int>(line / layout.shape[1]), iy = static_cast<int>(line % layout.shape[1]);
      evaluate_line(hexapod, rotations, static_cast<int>(spins.size()), axis_order, settings, ix, iy, result, chosen,
                    spun[id]);
      if (progress) progress->done.fetch_add(1, std::memory_order_relaxed);
    }
  };
  // Joined on every path; threads that cannot be started leave their lines to the others.
  detail::run_threads(threads, failed, worker);

  result.cancelled = stopped.load();
  for (std::size_t s : spun) result.spun_orientations += s;
  summarise(result);
  return result;
}

}  // namespace

std::array<Vector3d, 2> grid_bounds(const std::array<Vector3d, 2>& bounds, double step) {
  return snap_bounds(bounds, step);
}

WorkspaceResult evaluate_workspace(const StewartPlatform& hexapod, const WorkspaceOptions& options,
                                   WorkspaceProgress* progress) {
  return evaluate_workspace_impl(hexapod, options, progress);
}

WorkspaceResult evaluate_workspace(const GuidewayHexapod& hexapod, const WorkspaceOptions& options,
                                   WorkspaceProgress* progress) {
  return evaluate_workspace_impl(hexapod, options, progress);
}

}  // namespace hexapod
