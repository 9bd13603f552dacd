// solve_all: parameter homotopy from the stored start system, real extraction, Newton polish,
// merging of duplicates, completeness report (see all_solutions/solve_all.hpp).

#include "fk/build_model.hpp"
#include "hexapod/all_solutions/solve_all.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>

#include "fk/formulations.hpp"
#include "fk/newton.hpp"
#include "all_solutions/path_tracker_internal.hpp"
#include "hexapod/all_solutions/path_tracker.hpp"
#include "hexapod/all_solutions/start_system.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/model.hpp"
#include "hexapod/fk/options.hpp"
#include "hexapod/metrics.hpp"
#include "pose_distance.hpp"
#include "thread_pool.hpp"
#include "number_text.hpp"

namespace hexapod {
namespace {

using all_solutions::Complex;
using all_solutions::PathEnd;
using all_solutions::PathResult;
using all_solutions::StudyParameters;
using all_solutions::StudyVector;

// The target in normalised coordinates: anchors centred on their centroids and everything divided
// by `scale`, so that the homotopy works on numbers of order one.
struct Normalisation {
  Vector3d base_centre, platform_centre;
  double scale = 1.0;
};

StudyParameters target_parameters(const StewartPlatform& platform, const LegVector& lengths, Normalisation& n) {
  const Anchors& b = platform.base_anchors();
  const Anchors& p = platform.platform_anchors();
  n.base_centre = b.rowwise().mean();
  n.platform_centre = p.rowwise().mean();
  const Anchors bc = b.colwise() - n.base_centre, pc = p.colwise() - n.platform_centre;
  n.scale = std::max({bc.colwise().norm().maxCoeff(), pc.colwise().norm().maxCoeff(), lengths.maxCoeff()});
  StudyParameters P;
  for (int i = 0; i < 6; ++i) {
    P.base[i] = (bc.col(i) / n.scale).cast<Complex>();
    P.platform[i] = (pc.col(i) / n.scale).cast<Complex>();
    P.length_sq[i] = (lengths[i] / n.scale) * (lengths[i] / n.scale);
  }
  return P;
}

bool same_point(const StudyVector& a, const StudyVector& b) { return (a - b).norm() <= 1e-7 * (1.0 + a.norm()); }

// Appends x unless the same point is already there (same_point(x, y) for each y, in squares: one
// square root per call instead of two per point compared).
void add_distinct(std::vector<StudyVector>& points, const StudyVector& x) {
  const double bound = 1e-7 * (1.0 + x.norm());
  if (std::none_of(points.begin(), points.end(),
                   [&](const StudyVector& y) { return (x - y).squaredNorm() <= bound * bound; }))
    points.push_back(x);
}

// A real pose from a complex end point, or false when it is not (close to) real.
bool real_pose(const StudyVector& x, const Normalisation& n, double imaginary_tolerance, Pose& T) {
  int k = 0;
  for (int j = 1; j < 4; ++j)
    if (std::norm(x[j]) > std::norm(x[k])) k = j;  // the largest |x_k|, without hypot
  const StudyVector y = x / x[k];  // a real point of P^7 times a complex number: divide it out
  if (!(y.imag().norm() <= imaginary_tolerance * y.norm())) return false;
  Eigen::Vector4d e = y.head<4>().real(), g = y.tail<4>().real();
  const double ne = e.norm();
  e /= ne;
  g /= ne;
  // t = g e^-1 = g conj(e) for a unit quaternion: vector part of the product.
  const Vector3d ev = e.tail<3>(), gv = g.tail<3>();
  const Vector3d t = e[0] * gv - g[0] * ev - gv.cross(ev);
  T.rotation = rotation_from_quaternion(e);
  T.translation = n.scale * t + n.base_centre - T.rotation * n.platform_centre;
  return T.is_finite();
}

// Newton on the length residuals from a real end point: the FK's (fk/newton.hpp) on its length
// formulation, with the FK's tolerance. Returns max_i |q_i(T) - L_i| at the returned T, and J_q_x
// there in `J` (HUGE_VAL when the pose leaves the domain, e.g. a zero-length strut).
double polish(const detail::FkModel& model, const LegVector& lengths, Pose& T, Matrix6d& J) noexcept {
  const detail::LengthSO3Problem problem{model, lengths};
  detail::SolverSettings settings;
  settings.max_iterations = 20;
  settings.residual_tolerance = FkOptions{}.residual_tolerance * std::max(1.0, lengths.maxCoeff());
  settings.step_tolerance = 1e-15 * lengths.maxCoeff();
  detail::SolverCounters counters;
  detail::NewtonState<detail::LengthSO3Problem> newton;
  detail::newton(problem, T, settings, detail::NewtonRules{}, counters, newton);
  Vector6d r;
  if (newton.at_answer.valid) {
    r = newton.at_answer.r;
    J = newton.at_answer.J;
  } else if (!problem.jacobian(T, r, J)) {
    return HUGE_VAL;
  }
  return r.cwiseAbs().maxCoeff();
}

// Lengths beyond this many anchor sizes make the normalised instance nearly degenerate (anchors
// within 1/ratio of a point): paths go to infinity (1e6 x: all 40 of them on paper type 1).
constexpr double kFarLengthRatio = 1e3;

std::string incomplete_reason(const StewartPlatform& platform, const LegVector& lengths,
                              const AllSolutionsOptions& options, const AllSolutionsReport& r) {
  if (r.complete) return "";
  std::string reason;
  const auto spread = [](const Anchors& a) { return (a.colwise() - a.rowwise().mean()).colwise().norm().maxCoeff(); };
  const double size = std::max(spread(platform.base_anchors()), spread(platform.platform_anchors()));
  const double ratio = lengths.maxCoeff() / size;
  if (r.budget_exhausted)
    reason += "the work budget ran out (max_path_steps = " + std::to_string(options.max_path_steps) +
              " path-tracker steps; paths cut short count as failed); ";
  if (ratio > kFarLengthRatio)
    reason += "the lengths are " + detail::number(ratio) + " times the anchors' size: relative to them the anchors " +
              "nearly coincide, a near-degenerate instance whose solutions the homotopy loses to infinity (real " +
              "modes may be missing); ";
  reason += "found " + std::to_string(r.num_finite) + " of the 40 generic finite solutions (" +
            std::to_string(r.num_at_infinity) + " paths ended at infinity, " + std::to_string(r.num_singular) +
            " at singular points, " + std::to_string(r.num_failed) + " failed" +
            (ratio > kFarLengthRatio || r.budget_exhausted ? ")"
                                                           : "; a non-generic geometry, e.g. a 3-3 or a planar "
                                                             "layout, has fewer isolated solutions)");
  return reason;
}

// The two acceptance tolerances: NaN, zero, negative or infinite would accept no end point or
// every one, an empty or a meaningless answer with status Ok, so they are errors.
void check_options(const AllSolutionsOptions& options) {
  const auto check = [](double value, const char* name) {
    if (!(value > 0.0 && value < HUGE_VAL))
      throw InvalidOptions(std::string(name) + " must be finite and > 0 (got " + detail::number(value) + ")");
  };
  check(options.max_residual, "max_residual");
  check(options.imaginary_tolerance, "imaginary_tolerance");
}

}  // namespace

AllSolutionsResult solve_all(const StewartPlatform& platform, const LegVector& lengths,
                             const AllSolutionsOptions& options) {
  check_options(options);
  AllSolutionsResult result;
  // `lengths` are sensor readings; the homotopy and the polish work on the geometric lengths.
  const LegVector geometric = lengths - platform.length_offsets();
  if (!lengths.allFinite() || !(geometric.array() > 0.0).all()) {
    result.status = Status::InvalidInput;
    result.report.reason = "the lengths must be finite and > 0";
    return result;
  }
  const all_solutions::StartSystem& start = all_solutions::stored_start_system();
  Normalisation n;
  const StudyParameters target = target_parameters(platform, geometric, n);

  // Track every start solution. Then retry the paths that did not end at a finite solution or that
  // collided with another path (one of them jumped), until 40 distinct finite solutions are known or
  // the attempts run out: first along the same homotopy with shorter steps (which keeps the other
  // paths' end points, so a pair that jumped gets its two solutions back), then with new gammas.
  // Different gammas permute the end points, so the union of the finite end points of all attempts
  // is what counts.
  const std::size_t num_paths = start.solutions.size();
  std::vector<StudyVector> finite, candidates;  // distinct nonsingular / singular end points
  std::vector<PathEnd> ends(num_paths, PathEnd::Failed);
  std::vector<StudyVector> end_points(num_paths, StudyVector::Zero());
  std::vector<char> todo(num_paths, 1);
  const Complex gammas[] = {std::polar(1.0, 2.0), std::polar(1.0, -1.1), std::polar(1.0, 0.55)};
  all_solutions::PathTrackerOptions careful;  // for the retries: steps a third shorter, fewer rejected late
  careful.max_first_correction = 1e-2;
  careful.predictor_target = 3e-3;
  const int max_attempts = std::clamp(options.max_attempts, 1, 4);
  AllSolutionsReport& r = result.report;
  r.num_paths = static_cast<int>(num_paths);
  const long long budget = std::max<long long>(0, options.max_path_steps);
  for (int attempt = 0; attempt < max_attempts; ++attempt) {
    // Work budget: every path of this attempt gets at most its share of the steps left.
    const long long paths_to_track = std::count(todo.begin(), todo.end(), char{1});
    const long long share = (budget - r.path_steps) / std::max<long long>(1, paths_to_track);
    if (share < 1) {
      r.budget_exhausted = true;
      break;
    }
    all_solutions::PathTrackerOptions path_options = attempt == 0 ? all_solutions::PathTrackerOptions{} : careful;
    const bool capped = share < path_options.max_steps;
    if (capped) path_options.max_steps = static_cast<int>(share);
    r.attempts = attempt + 1;
    // The paths are independent: spread them over threads (each tracks its share eight at a time);
    // merge in path order (deterministic: a path's result depends neither on its lane nor on its
    // thread). The paths that take more steps on average are tracked first (all_solutions::
    // kLongPathsFirst), dealt out in turn to the threads' shares, so that the lanes run idle less
    // at the end.
    std::vector<std::size_t> longest_first;
    if (num_paths == std::size(all_solutions::detail::kLongPathsFirst)) {
      for (const int k : all_solutions::detail::kLongPathsFirst)
        if (todo[static_cast<std::size_t>(k)]) longest_first.push_back(static_cast<std::size_t>(k));
    } else {  // another start system: its own order
      for (std::size_t k = 0; k < num_paths; ++k)
        if (todo[k]) longest_first.push_back(k);
    }
    const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(1, options.num_threads)),
                                                      std::max<std::size_t>(1, longest_first.size() / 8));
    std::vector<std::size_t> order, share_begin;  // order: share 0's paths, then share 1's, ...
    for (std::size_t t = 0; t < threads; ++t) {
      share_begin.push_back(order.size());
      for (std::size_t j = t; j < longest_first.size(); j += threads) order.push_back(longest_first[j]);
    }
    share_begin.push_back(order.size());
    std::vector<StudyVector> x0(order.size());
    for (std::size_t j = 0; j < order.size(); ++j) x0[j] = start.solutions[order[j]];
    std::vector<PathResult> tracked(order.size());
    // `threads` fixed shares, taken from a counter by whichever workers could start.
    std::atomic<std::size_t> next_share{0};
    std::atomic<bool> stop{false};
    detail::run_threads(static_cast<unsigned>(threads), stop, [&](unsigned) {
      for (std::size_t t = next_share++; t < threads && !stop; t = next_share++) {
        const std::size_t first = share_begin[t], last = share_begin[t + 1];
        all_solutions::track_paths(start.parameters, target, start.chart, gammas[std::max(0, attempt - 1)],
                                   x0.data() + first, tracked.data() + first, last - first, path_options);
      }
    });
    std::vector<PathResult> paths(num_paths);
    for (std::size_t j = 0; j < order.size(); ++j) {
      paths[order[j]] = tracked[j];
      r.path_steps += tracked[j].steps;
      if (capped && tracked[j].end == PathEnd::Failed && tracked[j].steps >= path_options.max_steps)
        r.budget_exhausted = true;
    }
    for (std::size_t k = 0; k < num_paths; ++k) {
      if (!todo[k]) continue;
      const PathResult& path = paths[k];
      ends[k] = path.end;
      end_points[k] = path.x;
      if (path.end == PathEnd::Finite) {
        add_distinct(finite, path.x);
      } else if (path.end == PathEnd::Singular) {  // may be a real multiple solution: the polish decides
        add_distinct(candidates, path.x);
      }
    }
    if (finite.size() == static_cast<std::size_t>(all_solutions::kGenericSolutionCount)) break;
    // Next attempt: non-finite ends, and every path whose finite end another path shares.
    for (std::size_t k = 0; k < num_paths; ++k) {
      todo[k] = ends[k] != PathEnd::Finite;
      for (std::size_t j = 0; j < num_paths && !todo[k]; ++j)
        todo[k] = j != k && ends[j] == PathEnd::Finite && same_point(end_points[k], end_points[j]);
    }
  }
  r.num_finite = static_cast<int>(finite.size());
  r.num_at_infinity = static_cast<int>(std::count(ends.begin(), ends.end(), PathEnd::AtInfinity));
  r.num_singular = static_cast<int>(std::count(ends.begin(), ends.end(), PathEnd::Singular));
  r.num_failed = static_cast<int>(std::count(ends.begin(), ends.end(), PathEnd::Failed));
  result.report.complete = result.report.num_finite == all_solutions::kGenericSolutionCount;
  if (r.budget_exhausted) result.status = Status::MaxIterations;

  // Real solutions: real end points, polished and merged.
  candidates.insert(candidates.begin(), finite.begin(), finite.end());
  const double tolerance = options.max_residual * std::max(1.0, n.scale);
  const double merge = 1e-7 * n.scale;
  const double lc = platform.characteristic_length();
  detail::FkModel model;
  detail::build_fk_model(platform.base_anchors(), platform.platform_anchors(), platform.min_length(),
                         platform.max_length(), lc, false, model);
  for (const StudyVector& x : candidates) {
    Pose T;
    if (!real_pose(x, n, options.imaginary_tolerance, T)) continue;
    Matrix6d J;
    const double residual = polish(model, geometric, T, J);
    if (!(residual <= tolerance)) continue;
    if (std::any_of(result.solutions.begin(), result.solutions.end(), [&](const AssemblyMode& m) {
          // pose_distance >= |translation difference|: most pairs are told apart without a rotation log
          return (m.T_base_tool.translation - T.translation).norm() <= merge &&
                 detail::pose_distance(m.T_base_tool, T, lc) <= merge;
        }))
      continue;
    AssemblyMode mode;
    mode.T_base_tool = T;
    mode.residual_norm = residual;
    mode.sigma_min = kinematic_metrics(J, lc).sigma_min;
    mode.feasible = platform.check_constraints(T) == Constraint::None;
    result.solutions.push_back(mode);
  }
  std::sort(result.solutions.begin(), result.solutions.end(), [](const AssemblyMode& a, const AssemblyMode& b) {
    return a.T_base_tool.translation.z() > b.T_base_tool.translation.z();
  });
  result.report.num_real = static_cast<int>(result.solutions.size());
  result.report.reason = incomplete_reason(platform, lengths, options, result.report);
  return result;
}

std::vector<AllSolutionsResult> solve_all_batch(const StewartPlatform& platform, const std::vector<LegVector>& lengths,
                                                int num_threads, const AllSolutionsOptions& options,
                                                const std::atomic<bool>* cancel) {
  if (num_threads < 0 || num_threads > kMaxBatchThreads)
    throw InvalidOptions("num_threads must be in [0, " + std::to_string(kMaxBatchThreads) +
                         "] (0 = all cores; got " + std::to_string(num_threads) + ")");
  check_options(options);  // here, not once per row inside the workers
  std::vector<AllSolutionsResult> results(lengths.size());
  if (lengths.empty()) return results;
  all_solutions::stored_start_system();  // build the static start system before the threads start
  AllSolutionsOptions one_thread = options;  // the batch is spread over threads, not each solve
  one_thread.num_threads = 1;
  // Rows from a shared counter: the result does not depend on how many threads could be started.
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto cancelled = [&] { return stop.load() || (cancel && cancel->load(std::memory_order_relaxed)); };
  detail::run_threads(detail::thread_count(num_threads, lengths.size(), kMaxBatchThreads), stop, [&](unsigned) {
    for (std::size_t i = next++; i < lengths.size() && !cancelled(); i = next++)
      results[i] = solve_all(platform, lengths[i], one_thread);
  });
  if (cancelled()) results.clear();  // no partial answer
  return results;
}

std::vector<NearbyAssemblyMode> nearby_assembly_modes(const StewartPlatform& platform, const LegVector& lengths,
                                                      const Pose& current, double max_distance,
                                                      const AllSolutionsOptions& options) {
  // NaN compares false with every distance: it used to answer an empty list, as if no mode existed.
  if (!(max_distance >= 0.0))
    throw InvalidOptions("max_distance must be >= 0 (infinity = every mode; got " + detail::number(max_distance) + ")");
  std::vector<NearbyAssemblyMode> modes;
  if (!current.is_finite()) return modes;
  const AllSolutionsResult all = solve_all(platform, lengths, options);
  const double lc = platform.characteristic_length();
  for (const AssemblyMode& m : all.solutions) {
    NearbyAssemblyMode nearby;
    nearby.mode = m;
    nearby.error = pose_error(m.T_base_tool, current);
    nearby.distance = detail::twist_norm(nearby.error, lc);
    if (nearby.distance <= max_distance) modes.push_back(nearby);
  }
  std::sort(modes.begin(), modes.end(),
            [](const NearbyAssemblyMode& a, const NearbyAssemblyMode& b) { return a.distance < b.distance; });
  return modes;
}

}  // namespace hexapod
