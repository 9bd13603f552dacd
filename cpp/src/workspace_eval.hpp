#pragma once
// Private: the working-area evaluation, written once for any hexapod type that offers
// check_constraints(T), jacobian(T, J) and characteristic_length().

#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include "hexapod/metrics.hpp"
#include "hexapod/pose.hpp"
#include "hexapod/workspace.hpp"
#include "thread_pool.hpp"

namespace hexapod::detail {

/// Grid shape and origin of validated options whose bounds are already resolved.
struct GridLayout {
  Vector3d origin;
  std::array<int, 3> shape;
};
GridLayout grid_layout(const Vector3d& lower, const Vector3d& upper, double step);

/// Bounds snapped outwards to multiples of step.
std::array<Vector3d, 2> snap_bounds(const std::array<Vector3d, 2>& bounds, double step);

/// The spins tried for every tool axis, in order: 0, +d, -d, +2d, -2d, ... (|spin| <= range).
std::vector<double> spin_sequence(const WorkspaceOptions& options);

/// A necessary condition for any orientation to be feasible at tool point t (the leg reach alone);
/// false -> the point is outside, with the limit it returns through `limit`.
bool may_reach(const StewartPlatform& hexapod, const Vector3d& t, PointLimit& limit) noexcept;
bool may_reach(const GuidewayHexapod& hexapod, const Vector3d& t, PointLimit& limit) noexcept;

/// A necessary condition for tool axis R_axis * z at point t to be feasible with SOME spin: every
/// platform joint then lies on a known circle, and each leg's reach must meet that circle.
bool axis_may_work(const StewartPlatform& hexapod, const Vector3d& t, const Matrix3d& R_axis) noexcept;
bool axis_may_work(const GuidewayHexapod& hexapod, const Vector3d& t, const Matrix3d& R_axis) noexcept;

/// The three measures of one pose (J's rotational columns divided by `length`), from the
/// eigenvalues of J^T J: about 3x faster than the SVD of kinematic_metrics(), with a relative error
/// near 1e-16 kappa^2; poses with kappa > 1e4 (or a non-positive eigenvalue) fall back to
/// kinematic_metrics(), so near-singular poses are judged exactly as there.
KinematicMetrics pose_measures(const Matrix6d& J, double length) noexcept;

/// Fills the per-point summaries and the volume from the per-point arrays (serial, fixed order).
void summarise(WorkspaceResult& result);

struct LineSettings {
  double characteristic_length;
  double max_condition_number;
};

/// Evaluates one line of the grid (all iz of one (ix, iy)). `rotations` holds axes x spins
/// rotations, axis-major; `axis_order` the axes in evaluation order.
template <class Hexapod>
void evaluate_line(const Hexapod& hexapod, const std::vector<Matrix3d>& rotations, int spins,
                   const std::vector<int>& axis_order, const LineSettings& settings, int ix, int iy, WorkspaceResult& result,
                   std::vector<int>& chosen, std::size_t& spun) {
  const int axes = static_cast<int>(axis_order.size());
  const int nz = result.shape[2];
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int iz = 0; iz < nz; ++iz) {
    const std::size_t index = (static_cast<std::size_t>(ix) * result.shape[1] + iy) * nz + iz;
    Pose T;
    T.translation = result.point(ix, iy, iz);
    // Pass 1, constraints only: the point is rejected at its first infeasible axis.
    PointLimit limit = PointLimit::Inside;
    if (!may_reach(hexapod, T.translation, limit)) {
      result.limit[index] = static_cast<std::uint8_t>(limit);
      result.condition_number[index] = result.sigma_min[index] = result.manipulability[index] = nan;
      continue;
    }
    for (int a : axis_order) {
      chosen[a] = -1;
      Constraint first = Constraint::None;
      if (spins > 1 && !axis_may_work(hexapod, T.translation, rotations[static_cast<std::size_t>(a) * spins])) {
        T.rotation = rotations[static_cast<std::size_t>(a) * spins];  // report spin 0's reason
        limit = static_cast<PointLimit>(hexapod.check_constraints(T));
        if (limit == PointLimit::Inside) limit = PointLimit::Stroke;  // unreachable: the filter is exact-safe
        break;
      }
      for (int k = 0; k < spins; ++k) {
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
        const KinematicMetrics m = pose_measures(J, settings.characteristic_length);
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

  const LineSettings settings{result.characteristic_length, options.max_condition_number};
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
  run_threads(threads, failed, worker);

  result.cancelled = stopped.load();
  for (std::size_t s : spun) result.spun_orientations += s;
  summarise(result);
  return result;
}

}  // namespace hexapod::detail
