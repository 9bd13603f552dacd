// The sigma_min constraint of validate_move (min_sigma) against a dense reference with root
// refinement, on random geometries and moves of both types: narrow windows where sigma_min dips
// below the margin are found and located, moves clearing it by a little pass (in few evaluations,
// thanks to the second-order bound), sensor offsets do not loosen the bounds.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "controller_test_util.hpp"
#include "hexapod/metrics.hpp"
#include "hexapod/move_validation.hpp"
#include "move_margins.hpp"

using namespace hexapod;
using namespace hexapod::test;

namespace {

template <class Model>
double sigma_at(const Model& model, const Pose& T, double Lc) {
  Matrix6d J;
  return model.jacobian(T, J) == Status::Ok ? kinematic_metrics(J, Lc).sigma_min : 0.0;
}

/// The smallest sigma_min along a move: a dense grid, then golden-section refinement around the
/// smallest sample. Returns s* and sets sigma_star.
template <class Model>
double sigma_minimum(const Model& model, const StraightMove& move, double Lc, double& sigma_star) {
  constexpr int kGrid = 1000;
  int best = 0;
  double best_value = 1e300;
  for (int k = 0; k <= kGrid; ++k) {
    const double v = sigma_at(model, move.at(double(k) / kGrid), Lc);
    if (v < best_value) best_value = v, best = k;
  }
  double lo = std::max(0.0, double(best - 1) / kGrid), hi = std::min(1.0, double(best + 1) / kGrid);
  const double phi = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - phi * (hi - lo), x2 = lo + phi * (hi - lo);
  double f1 = sigma_at(model, move.at(x1), Lc), f2 = sigma_at(model, move.at(x2), Lc);
  while (hi - lo > 1e-10) {
    if (f1 < f2) hi = x2, x2 = x1, f2 = f1, x1 = hi - phi * (hi - lo), f1 = sigma_at(model, move.at(x1), Lc);
    else lo = x1, x1 = x2, f1 = f2, x2 = lo + phi * (hi - lo), f2 = sigma_at(model, move.at(x2), Lc);
  }
  const double s = 0.5 * (lo + hi);
  sigma_star = std::min({sigma_at(model, move.at(s), Lc), f1, f2});
  return s;
}

/// Root of sigma(s) = level between a feasible `good` and an infeasible `bad` s, to 1e-13.
template <class Model>
double crossing(const Model& model, const StraightMove& move, double Lc, double level, double good, double bad) {
  while (std::abs(bad - good) > 1e-13) {
    const double mid = 0.5 * (good + bad);
    (sigma_at(model, move.at(mid), Lc) < level ? bad : good) = mid;
  }
  return bad;
}

struct Tally {
  int windows = 0, clearances = 0, max_window_evaluations = 0, max_clearance_evaluations = 0;
};

/// One move with an interior minimum of sigma_min: a window `width` wide below the margin is found
/// at its left end, and a margin 1e-6 (relative) below the minimum passes.
template <class Model>
void check_window_and_clearance(const Model& model, const Pose& T_from, const Pose& T_to, double width, Tally& tally) {
  const double Lc = model.characteristic_length();
  const StraightMove move = StraightMove::between(T_from, T_to, Vector3d::Zero());
  double sigma_star = 0.0;
  const double s_star = sigma_minimum(model, move, Lc, sigma_star);
  if (!(sigma_star > 1e-3) || s_star < 0.05 || s_star > 0.95) return;  // want a clear interior minimum
  // Curvature of sigma at the minimum (central difference) sets the margin whose window is `width` wide.
  const double step = 1e-3;
  const double c = (sigma_at(model, move.at(s_star - step), Lc) + sigma_at(model, move.at(s_star + step), Lc) - 2.0 * sigma_star) /
                   (step * step);
  if (!(c > 1e-3)) return;  // a kink (two singular values crossing) or a flat minimum: skip
  MoveOptions options;
  options.min_sigma = sigma_star + 0.125 * c * width * width;  // sigma ~ sigma* + c/2 (s - s*)^2
  const double left = crossing(model, move, Lc, options.min_sigma, s_star - 0.05, s_star);
  const double right = crossing(model, move, Lc, options.min_sigma, s_star + 0.05, s_star);
  if (!(right - left > 0.5 * width && right - left < 2.0 * width)) return;  // not the quadratic dip assumed
  const MoveValidation r = validate_move(model, T_from, T_to, options);
  REQUIRE(r.status == Status::Ok);
  CHECK_FALSE(r.feasible);
  CHECK(r.reason == MoveLimit::SigmaMin);
  CHECK(r.margin < 0.0);
  CHECK(r.clean_until <= r.first_violation);
  // Located to the tolerance plus the rounding of sigma (~1e-15) over its slope at the crossing.
  const double slope = c * 0.5 * (right - left);
  const double located = 1.1e-9 + 1e-14 / slope;
  CHECK(r.first_violation >= left - located);
  CHECK(r.first_violation <= left + located);
  ++tally.windows;
  tally.max_window_evaluations = std::max(tally.max_window_evaluations, r.evaluations);

  options.min_sigma = sigma_star * (1.0 - 1e-6);
  const MoveValidation pass = validate_move(model, T_from, T_to, options);
  CHECK(pass.status == Status::Ok);
  CHECK(pass.feasible);
  ++tally.clearances;
  tally.max_clearance_evaluations = std::max(tally.max_clearance_evaluations, pass.evaluations);
}

/// A move through a pose M near home along a twist xi orthogonal to the gradient of sigma_min at M:
/// between retract(M, -xi) and retract(M, beta xi) the straight move passes M at s = 1 / (1 + beta)
/// with tangent (1 + beta) xi, so that s (not a dyadic point of the search) is a critical point of
/// sigma_min, a minimum when sigma_min curves upwards along xi. False when no such direction was found.
template <class Model>
bool move_with_interior_minimum(const Model& model, std::mt19937_64& rng, Pose& T_from, Pose& T_to) {
  const Pose home = model.home_pose();
  const double Lc = model.characteristic_length();
  const Pose M = random_pose_near(rng, home, 0.1 * Lc, 0.15);
  Vector6d gradient, xi;
  for (int k = 0; k < 6; ++k) {
    const double h = k < 3 ? 1e-6 * Lc : 1e-6;
    const Vector6d e = Vector6d::Unit(k) * h;
    gradient[k] = (sigma_at(model, retract(M, e), Lc) - sigma_at(model, retract(M, -e), Lc)) / (2.0 * h);
  }
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  // sigma_min, a minimum of smooth functions, curves downwards along most lines: try directions
  // (orthogonal to the gradient in the metric where Lc is a unit of length) until one curves upwards.
  Vector6d scale;
  scale << Vector3d::Constant(Lc), Vector3d::Ones();
  const Vector6d g_scaled = gradient.cwiseProduct(scale);
  const double sigma_M = sigma_at(model, M, Lc);
  for (int tries = 0; tries < 30; ++tries) {
    Vector6d xi_scaled;
    for (int k = 0; k < 6; ++k) xi_scaled[k] = (k < 3 ? 0.15 : 0.25) * unit(rng);
    xi = (xi_scaled - g_scaled * (g_scaled.dot(xi_scaled) / g_scaled.squaredNorm())).cwiseProduct(scale);
    if (sigma_at(model, retract(M, 0.05 * xi), Lc) + sigma_at(model, retract(M, -0.05 * xi), Lc) > 2.0 * sigma_M) {
      const double beta = 0.6 + unit(rng) * 0.3 + 0.5;  // in [0.8, 1.4]: M at s in [0.42, 0.56]
      T_from = retract(M, -xi);
      T_to = retract(M, beta * xi);
      return true;
    }
  }
  return false;
}

template <class Model, class Make>
void random_windows(Make make, uint64_t seed, double width) {
  std::mt19937_64 rng(seed);
  Tally tally;
  const int wanted = sample_count(6, 2);
  // Random moves with an interior minimum that are feasible are rare: the cap does not shrink with `wanted`.
  for (int attempt = 0; tally.windows < wanted && attempt < 200 * std::max(wanted, 6); ++attempt) {
    const Model model = make(rng);
    const Pose home = model.home_pose();
    const double Lc = model.characteristic_length();
    Pose T_from, T_to;
    if (!move_with_interior_minimum(model, rng, T_from, T_to)) continue;
    if (!validate_move(model, T_from, T_to).feasible) continue;
    check_window_and_clearance(model, T_from, T_to, width, tally);
  }
  MESSAGE(tally.windows << " windows " << width << " wide found (at most " << tally.max_window_evaluations
                        << " evaluations), " << tally.clearances << " clearances of 1e-6 passed (at most "
                        << tally.max_clearance_evaluations << " evaluations)");
  CHECK(tally.windows == wanted);
  CHECK(tally.clearances == wanted);
}

StewartPlatform loose_stewart(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  StewartParameters p;
  p.base_radius = 30.0 + 50.0 * u(rng);
  p.platform_radius = 15.0 + 25.0 * u(rng);
  p.alpha = 0.5 * u(rng);
  p.beta = 0.5 * u(rng);
  p.min_length = 1.0;  // stroke, cones and struts out of the way: sigma_min alone decides
  p.max_length = 500.0;
  p.tool_length = 20.0 * (u(rng) - 0.5);
  return StewartPlatform::from_parameters(p);
}

GuidewayHexapod loose_guideway(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GuidewayParameters p;
  p.strut_length = 60.0 + 20.0 * u(rng);
  p.outer_radius = 65.0 + 20.0 * u(rng);
  p.inner_radius = 5.0 + 10.0 * u(rng);
  p.height = 10.0 + 20.0 * u(rng);
  p.platform_radius = 20.0 + 15.0 * u(rng);
  return GuidewayHexapod::from_parameters(p);
}

}  // namespace

TEST_CASE("sigma_min: narrow windows on random Stewart platforms are found, small clearances pass") {
  random_windows<StewartPlatform>(loose_stewart, 1701, 1e-3);
  random_windows<StewartPlatform>(loose_stewart, 1702, 1e-4);
}

TEST_CASE("sigma_min: narrow windows on random guideway hexapods are found, small clearances pass") {
  random_windows<GuidewayHexapod>(loose_guideway, 1703, 1e-3);
  random_windows<GuidewayHexapod>(loose_guideway, 1704, 1e-4);
}

TEST_CASE("sigma_min with sensor offsets: the bounds use geometric lengths, not readings") {
  // Large positive offsets would make readings-as-lengths overestimate the strut length and
  // underestimate the unit-strut rate; the certified answer must not change with the offsets.
  std::mt19937_64 rng(1705);
  const StewartPlatform plain = loose_stewart(rng);
  const StewartPlatform offset = plain.with_length_offsets(LegVector::Constant(100.0));
  const Pose home = plain.home_pose();
  const double Lc = plain.characteristic_length();
  int compared = 0;
  for (int k = 0; k < 20 && compared < 5; ++k) {
    const Pose T_from = random_pose_near(rng, home, 0.15 * Lc, 0.25);
    const Pose T_to = random_pose_near(rng, home, 0.15 * Lc, 0.25);
    double sigma_star = 0.0;
    sigma_minimum(plain, StraightMove::between(T_from, T_to, Vector3d::Zero()), Lc, sigma_star);
    MoveOptions options;
    options.min_sigma = sigma_star * (1.0 + 1e-4);
    const MoveValidation a = validate_move(plain, T_from, T_to, options);
    StewartGeometry g = offset.geometry();
    g.max_length += 100.0;
    const MoveValidation b = validate_move(StewartPlatform(g), T_from, T_to, options);
    if (a.reason != MoveLimit::SigmaMin) continue;
    ++compared;
    CHECK(b.reason == MoveLimit::SigmaMin);
    CHECK(std::abs(a.first_violation - b.first_violation) < 1e-8);
    CHECK(a.evaluations == b.evaluations);  // the same bounds: the same search
  }
  CHECK(compared > 0);
}

namespace {

/// The certificate itself, interval by interval: the largest min_sigma for which the search's
/// interval test accepts [a, b] (found by bisection) is a proved lower bound of sigma_min on [a, b];
/// it must lie below sigma_min sampled densely on [a, b] (with refinement around the smallest sample).
struct IntervalTally {
  int intervals = 0, interior = 0;
  double tightest = 0.0;
};

template <class Model>
void check_interval(const Model& model, const StraightMove& move, double a, double b, IntervalTally& tally) {
  const double Lc = model.characteristic_length();
  MoveOptions options;
  auto accepted = [&](double min_sigma) {
    options.min_sigma = min_sigma;
    const detail::Engine<Model> engine(model, move, options);
    detail::Sample sa, sb;
    engine.evaluate(a, sa);
    engine.evaluate(b, sb);
    return engine.violated(sa) < 0 && engine.violated(sb) < 0 && engine.clean(sa, sb, false);
  };
  if (!accepted(1e-9)) return;  // another constraint (slider range) or sigma ~ 0 on the interval
  double lo = 1e-9, hi = 10.0;
  while (hi - lo > 1e-12 * hi) ((accepted(0.5 * (lo + hi))) ? lo : hi) = 0.5 * (lo + hi);
  constexpr int kGrid = 400;
  const double width = b - a;
  int best = 0;
  double least = 1e300;
  for (int i = 0; i <= kGrid; ++i) {
    const double v = sigma_at(model, move.at(a + width * i / kGrid), Lc);
    if (v < least) least = v, best = i;
  }
  double x0 = a + width * std::max(0, best - 1) / kGrid, x1 = a + width * std::min(kGrid, best + 1) / kGrid;
  for (int it = 0; it < 80; ++it) {
    const double m1 = x0 + (x1 - x0) / 3.0, m2 = x1 - (x1 - x0) / 3.0;
    const double f1 = sigma_at(model, move.at(m1), Lc), f2 = sigma_at(model, move.at(m2), Lc);
    least = std::min({least, f1, f2});
    (f1 < f2 ? x1 : x0) = f1 < f2 ? m2 : m1;
  }
  CHECK(lo <= least + 1e-12);  // the proved bound holds
  ++tally.intervals;
  tally.tightest = std::max(tally.tightest, lo / least);
  tally.interior += least < std::min(sigma_at(model, move.at(a), Lc), sigma_at(model, move.at(b), Lc)) - 1e-12;
}

/// Intervals of random moves, and intervals around interior minima of sigma_min (where the bound
/// matters: elsewhere sigma_min is mostly concave along a move and smallest at an end).
template <class Model, class Make>
IntervalTally interval_bounds(Make make, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  IntervalTally tally;
  const int wanted = sample_count(8, 3);
  int minima = 0;
  for (int attempt = 0; attempt < 400 * std::max(wanted, 8) && (minima < wanted || tally.intervals < 8 * wanted);
       ++attempt) {
    const Model model = make(rng);
    const double Lc = model.characteristic_length();
    Pose T_from, T_to;
    if (minima < wanted && move_with_interior_minimum(model, rng, T_from, T_to)) {
      const StraightMove move = StraightMove::between(T_from, T_to, Vector3d::Zero());
      double sigma_star = 0.0;
      const double s_star = sigma_minimum(model, move, Lc, sigma_star);
      if (s_star < 0.05 || s_star > 0.95) continue;
      ++minima;
      for (int k = 0; k < 4; ++k) {
        const double width = std::pow(10.0, -0.5 - 2.5 * u(rng));
        const double a = std::clamp(s_star - width * (0.1 + 0.8 * u(rng)), 0.0, 1.0 - width);
        check_interval(model, move, a, a + width, tally);
      }
    } else if (tally.intervals < 8 * wanted) {
      const Pose home = model.home_pose();
      const double reach = 0.05 + 0.3 * u(rng);
      T_from = random_pose_near(rng, home, 0.1 * Lc, 0.1);
      T_to = random_pose_near(rng, home, reach * Lc, reach);
      const StraightMove move = StraightMove::between(T_from, T_to, Vector3d(Vector3d::Random() * 0.3 * Lc));
      const double width = std::pow(10.0, -3.0 * u(rng));
      const double a = (1.0 - width) * u(rng);
      check_interval(model, move, a, a + width, tally);
    }
  }
  CHECK(minima == wanted);
  return tally;
}

}  // namespace

TEST_CASE("sigma_min: the interval certificate is a lower bound of densely sampled sigma_min (both types)") {
  const IntervalTally stewart = interval_bounds<StewartPlatform>(loose_stewart, 1711);
  const IntervalTally guideway = interval_bounds<GuidewayHexapod>(loose_guideway, 1712);
  const int wanted = sample_count(8, 3);  // the minima interval_bounds() places, four intervals each
  for (const IntervalTally& t : {stewart, guideway}) {
    MESSAGE(t.intervals << " intervals (" << t.interior << " with sigma_min smallest inside); the best bound is "
                        << t.tightest << " of the sampled minimum");
    CHECK(t.intervals >= 8 * wanted);
    CHECK(t.interior >= 2 * wanted);
    CHECK(t.tightest > 0.5);  // the bounds are not vacuous
  }
}
