#pragma once
// Kinematic evaluation (paper section III): the working area over a cone of tool orientations and
// the condition number, smallest singular value and |det J| averaged over it.
//
// A grid point t belongs to the working area when, for EVERY sampled tool axis inside the cone of
// half-angle cone_half_angle around +z, some pose with that tool axis is feasible
// (check_constraints() == None and a finite Jacobian). The pose for tool axis a is
// R = R_tilt(a) * Rz(spin): R_tilt(a) is the smallest rotation taking +z to a (no rotation about
// the tool axis); spin = 0 is tried first and, with spin_search, then +d, -d, +2d, -2d, ... up to
// spin_range (the paper's "no rotation whenever such orientation was feasible").
//
// Set-up path: evaluate_workspace() validates its options and throws InvalidOptions naming the
// field; it allocates and runs on several threads. Results do not depend on the thread count.

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hexapod/guideway.hpp"
#include "hexapod/stewart.hpp"
#include "hexapod/types.hpp"

namespace hexapod {

/// What the evaluation samples. Angles in radians. Defaults are the project's documented choices
/// (docs/results/evaluation/README.md shows how each one moves the paper's numbers).
struct WorkspaceOptions {
  /// Grid of tool-tip positions: lower + step * (i, j, k), every point <= upper (+1e-9 step).
  /// With auto_bounds the box is default_bounds() of the hexapod, snapped outwards to multiples of
  /// step (so grids of steps h and h/2 are nested). A box with lower.z == upper.z is a plane.
  bool auto_bounds = true;
  Vector3d lower = Vector3d::Zero();
  Vector3d upper = Vector3d::Zero();
  double step = 1.0;

  /// Tool axes: +z, plus tilt_levels rings at tilt cone_half_angle * k / tilt_levels
  /// (k = 1..tilt_levels), each with `azimuths` axes at azimuth 2 pi j / azimuths.
  /// Defaults: 45 deg, 3 rings x 16 = 49 axes. tilt_levels = 0 gives the vertical axis only.
  double cone_half_angle = 0.7853981633974483;
  int tilt_levels = 3;
  int azimuths = 16;

  /// The 6th-DOF rule. spin_step must be > 0 when spin_search is on.
  bool spin_search = true;
  double spin_range = 1.0471975511965976;  ///< 60 deg: covers the 120 deg symmetry of the presets
  double spin_step = 0.08726646259971647;  ///< 5 deg

  /// Rotational Jacobian columns are divided by this length before the SVD (see metrics.hpp);
  /// <= 0 means the hexapod's characteristic_length(); 1 gives the raw Jacobian.
  double characteristic_length = 0.0;

  /// A pose whose (normalised) condition number exceeds this is treated as singular, i.e. not
  /// feasible: the spin search goes on, and a point with no usable spin for some axis is outside
  /// (PointLimit::Singular). Infinity keeps every pose with sigma_min > 0.
  double max_condition_number = 1000.0;

  /// Worker threads; 0 = std::thread::hardware_concurrency().
  int threads = 0;

  /// Skip the grid points that a conservative reach bound proves outside (a leg misses its stroke
  /// or guideway by a margin far above rounding, at every spin of the first tool axis tried; see
  /// cpp/src/workspace_pruning.hpp): the results are bit-identical either way. false visits every
  /// point (benchmarks, tests).
  bool prune_outside = true;
};

/// Why a grid point is outside the working area: the constraint (values of Constraint) violated at
/// spin 0 by the first infeasible tool axis, axes taken outer ring first; or Singular when the
/// constraints hold for some spin but no such spin has condition number <= max_condition_number.
/// Points no orientation can reach (a leg's reach misses its base joint or guideway) are rejected
/// before the orientation search, as Stroke (type 1) or Slider (type 2).
enum class PointLimit : std::uint8_t {
  Inside = 0,
  Stroke = 1,
  Slider = 2,
  BaseJoint = 3,
  PlatformJoint = 4,
  Collision = 5,
  InvalidPose = 6,
  Singular = 7,
};
const char* to_string(PointLimit limit) noexcept;

/// Mean, minimum and maximum of one measure's per-point averages over the working area.
struct MetricSummary {
  double mean = 0.0;
  double min = 0.0;
  double max = 0.0;
};

struct WorkspaceResult {
  Vector3d origin = Vector3d::Zero();  ///< position of grid point (0, 0, 0)
  double step = 1.0;
  std::array<int, 3> shape{{0, 0, 0}};  ///< (nx, ny, nz); arrays below are C-ordered [ix][iy][iz]
  std::vector<std::uint8_t> limit;      ///< PointLimit per grid point
  /// Per-point averages over the orientations (NaN outside the working area).
  std::vector<double> condition_number;
  std::vector<double> sigma_min;
  std::vector<double> manipulability;

  std::size_t inside_count = 0;
  double volume = 0.0;  ///< inside_count * step^3 (a plane's area is inside_count * step^2)
  int orientations = 0;                    ///< tool axes per point
  std::size_t spun_orientations = 0;       ///< (point, axis) pairs of the working area that needed spin != 0
  double characteristic_length = 1.0;      ///< the length actually used
  MetricSummary condition_number_summary;  ///< NaN when the working area is empty
  MetricSummary sigma_min_summary;
  MetricSummary manipulability_summary;
  bool cancelled = false;  ///< the run was stopped through WorkspaceProgress::cancel

  std::size_t size() const noexcept { return limit.size(); }
  Vector3d point(int ix, int iy, int iz) const noexcept { return origin + step * Vector3d(ix, iy, iz); }
};

/// Shared with a caller that wants to watch or stop the run: workers add to `done` after every
/// grid line (a line = all z of one (ix, iy)); `total` is set before the first line starts.
/// Setting `cancel` stops the workers at their next line (the result then has cancelled = true).
struct WorkspaceProgress {
  std::atomic<std::size_t> done{0};
  std::atomic<std::size_t> total{0};
  std::atomic<bool> cancel{false};
};

/// A box that holds every reachable tool point of the platform above its base (the tool tip at or
/// above the lowest base joint / guideway end): the intersection of the boxes around each leg's
/// reach (type 1: l_max + |p_i|; type 2: the guideway segment swept by l + |p_i|). The box is
/// empty (lower > upper) when the reaches do not meet: evaluate_workspace() then answers an empty
/// grid (shape 0 x 0 x 0, volume 0).
std::array<Vector3d, 2> default_bounds(const StewartPlatform& hexapod);
std::array<Vector3d, 2> default_bounds(const GuidewayHexapod& hexapod);

/// `bounds` snapped outwards to multiples of `step` (with a slack of 1e-9 steps, so that a bound on
/// a multiple up to rounding stays there): the box auto_bounds evaluates, grid_bounds(default_bounds(h), step).
std::array<Vector3d, 2> grid_bounds(const std::array<Vector3d, 2>& bounds, double step);

/// The tool-axis rotations R_tilt(a) of the options (vertical first, then ring by ring).
/// Throws InvalidOptions.
std::vector<Matrix3d> orientation_samples(const WorkspaceOptions& options);

/// Throws InvalidOptions naming the first bad field (step > 0, finite and <= 1e100, cone_half_angle in
/// (0, pi/2), max_condition_number > 1, tilt_levels >= 0, azimuths >= 1, spin_range >= 0, spin_step > 0, threads >= 0,
/// lower <= upper, at most 50 million grid points).
void validate(const WorkspaceOptions& options);

WorkspaceResult evaluate_workspace(const StewartPlatform& hexapod, const WorkspaceOptions& options,
                                   WorkspaceProgress* progress = nullptr);
WorkspaceResult evaluate_workspace(const GuidewayHexapod& hexapod, const WorkspaceOptions& options,
                                   WorkspaceProgress* progress = nullptr);

}  // namespace hexapod
