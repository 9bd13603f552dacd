// Proven-outside skipping of the working-area evaluation (WorkspaceOptions::prune_outside,
// cpp/src/workspace_pruning.hpp): the pruned scan equals the full scan bit for bit, and every
// point the bound claims is outside is outside with the claimed limit.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>

#include <hexapod/hexapod.hpp>

#include "workspace_pruning.hpp"

using namespace hexapod;

namespace {

constexpr double kDeg = M_PI / 180.0;

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

/// Evaluates with and without pruning; every per-point array and every summary must be identical.
template <class Hexapod>
std::size_t check_pruning_changes_nothing(const Hexapod& hexapod, WorkspaceOptions o) {
  o.prune_outside = false;
  const WorkspaceResult full = evaluate_workspace(hexapod, o);
  o.prune_outside = true;
  const WorkspaceResult pruned = evaluate_workspace(hexapod, o);
  CHECK(pruned.limit == full.limit);
  CHECK(same_bits(pruned.condition_number, full.condition_number));
  CHECK(same_bits(pruned.sigma_min, full.sigma_min));
  CHECK(same_bits(pruned.manipulability, full.manipulability));
  CHECK(pruned.spun_orientations == full.spun_orientations);
  CHECK(pruned.inside_count == full.inside_count);
  // NaN summaries (empty working area) compare by their bits too.
  CHECK(std::memcmp(&pruned.condition_number_summary, &full.condition_number_summary, sizeof(MetricSummary)) == 0);
  CHECK(std::memcmp(&pruned.sigma_min_summary, &full.sigma_min_summary, sizeof(MetricSummary)) == 0);
  CHECK(std::memcmp(&pruned.manipulability_summary, &full.manipulability_summary, sizeof(MetricSummary)) == 0);
  return full.inside_count;
}

WorkspaceOptions random_options(std::mt19937_64& rng, double step) {
  WorkspaceOptions o;
  o.step = step;
  o.cone_half_angle = uniform(rng, 5.0, 60.0) * kDeg;
  o.tilt_levels = static_cast<int>(rng() % 3);
  o.azimuths = 1 + static_cast<int>(rng() % 7);
  o.spin_search = rng() % 4 != 0;
  o.spin_range = uniform(rng, 0.0, 90.0) * kDeg;
  o.spin_step = uniform(rng, 4.0, 20.0) * kDeg;
  o.max_condition_number = rng() % 2 ? 1000.0 : 50.0;
  o.threads = 2;
  return o;
}

JointLimits random_limits(std::mt19937_64& rng) {
  JointLimits limits;
  if (rng() % 2) limits.base_half_angle = uniform(rng, 50.0, 90.0) * kDeg;
  if (rng() % 2) limits.platform_half_angle = uniform(rng, 50.0, 90.0) * kDeg;
  if (rng() % 2) limits.strut_diameter = uniform(rng, 0.5, 4.0);
  return limits;
}

/// An irregular 6-6 platform: anchors scattered around the nominal circles, offsets, joint limits.
StewartPlatform random_stewart(std::mt19937_64& rng) {
  StewartGeometry g;
  for (int i = 0; i < kNumLegs; ++i) {
    const double a = (60.0 * i + uniform(rng, -20.0, 20.0)) * kDeg, c = (60.0 * i + uniform(rng, -30.0, 30.0)) * kDeg;
    const double rb = uniform(rng, 35.0, 60.0), rp = uniform(rng, 12.0, 30.0);
    g.base_anchors.col(i) = Vector3d(rb * std::cos(a), rb * std::sin(a), uniform(rng, -4.0, 4.0));
    g.platform_anchors.col(i) = Vector3d(rp * std::cos(c), rp * std::sin(c), uniform(rng, -3.0, 3.0));
    g.length_offsets[i] = rng() % 2 ? uniform(rng, -4.0, 4.0) : 0.0;
  }
  g.min_length = uniform(rng, 30.0, 50.0);
  g.max_length = g.min_length + uniform(rng, 20.0, 45.0);
  g.tool_offset = Vector3d(0.0, 0.0, rng() % 2 ? uniform(rng, 0.0, 10.0) : 0.0);
  g.joint_limits = random_limits(rng);
  return StewartPlatform(g);
}

GuidewayHexapod random_guideway(std::mt19937_64& rng) {
  GuidewayParameters p;
  p.strut_length = uniform(rng, 55.0, 80.0);
  p.outer_radius = uniform(rng, 60.0, 85.0);
  p.inner_radius = uniform(rng, 5.0, 20.0);
  p.height = uniform(rng, 5.0, 35.0);
  p.platform_radius = uniform(rng, 20.0, 35.0);
  p.beta = uniform(rng, 0.0, 40.0) * kDeg;
  GuidewayGeometry g = GuidewayHexapod::from_parameters(p).geometry();
  g.branch = rng() % 3 == 0 ? SliderBranch::NearEnd : SliderBranch::NearStart;
  g.joint_limits = random_limits(rng);
  for (int i = 0; i < kNumLegs; ++i) g.length_offsets[i] = rng() % 2 ? uniform(rng, -3.0, 3.0) : 0.0;
  return GuidewayHexapod(g);
}

/// Every point that the bound claims within its radius of a random grid point has, evaluated on
/// its own without pruning, the claimed limit (a direct test of the Lipschitz argument, in any
/// direction, not only along the grid lines the evaluation skips).
template <class Hexapod>
int check_claims(const Hexapod& hexapod, std::mt19937_64& rng, int samples) {
  WorkspaceOptions o;
  o.tilt_levels = 2;
  o.azimuths = 6;
  o.auto_bounds = false;
  o.prune_outside = false;
  o.threads = 1;
  const std::vector<Matrix3d> axes = orientation_samples(o);
  // The first axis the evaluation tries (the last one sampled) at each spin of its sequence.
  std::vector<Matrix3d> first_axis;
  first_axis.push_back(axes.back());
  for (int k = 1; k * o.spin_step <= o.spin_range * (1.0 + 1e-12); ++k)  // workspace.cpp's spin_sequence()
    for (double sign : {1.0, -1.0})
      first_axis.push_back(axes.back() * Eigen::AngleAxisd(sign * k * o.spin_step, Vector3d::UnitZ()).toRotationMatrix());
  const detail::OutsideBound bound(hexapod, first_axis);
  const auto box = default_bounds(hexapod);
  int claimed = 0;
  for (int n = 0; n < samples; ++n) {
    Vector3d t;
    for (int k = 0; k < 3; ++k) t[k] = uniform(rng, box[0][k] - 20.0, box[1][k] + 20.0);
    const double radius = bound.proven_outside_radius(t, rng() % 2 ? 0.0 : 1e300);
    if (radius < 0.0) continue;
    ++claimed;
    // t itself, a point on the sphere of the radius and one inside it.
    Vector3d direction(uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0), uniform(rng, -1.0, 1.0));
    direction.normalize();
    for (double fraction : {0.0, 1.0, uniform(rng, 0.0, 1.0)}) {
      o.lower = o.upper = t + fraction * radius * direction;
      const WorkspaceResult r = evaluate_workspace(hexapod, o);
      REQUIRE(r.size() == 1);
      CHECK(static_cast<PointLimit>(r.limit[0]) == bound.limit());
    }
  }
  return claimed;
}

}  // namespace

TEST_CASE("pruning changes nothing on the paper presets (default axes, coarse grid)") {
  WorkspaceOptions o;  // 49 axes, spin search: the paper configuration, at step 4
  o.step = 4.0;
  CHECK(check_pruning_changes_nothing(StewartPlatform::paper_type1(), o) > 100);
  CHECK(check_pruning_changes_nothing(GuidewayHexapod::paper_type2(), o) > 100);
  StewartParameters p1;
  p1.strut_diameter = 1.0;  // as `hexapod evaluate` runs it (assumed_strut_diameter)
  GuidewayParameters p2;
  p2.strut_diameter = 1.0;
  o.step = 5.0;
  CHECK(check_pruning_changes_nothing(StewartPlatform::from_parameters(p1), o) > 50);
  CHECK(check_pruning_changes_nothing(GuidewayHexapod::from_parameters(p2), o) > 50);
}

TEST_CASE("pruning changes nothing on random geometries and sampling settings") {
  std::mt19937_64 rng(20261217);
  std::size_t inside = 0;
  for (int n = 0; n < 8; ++n) {
    CAPTURE(n);
    inside += check_pruning_changes_nothing(random_stewart(rng), random_options(rng, 6.0));
    inside += check_pruning_changes_nothing(random_guideway(rng), random_options(rng, 6.0));
  }
  CHECK(inside > 1000);  // the comparison saw working areas, not only empty grids
  // A box that also holds points below the base and far outside the reach.
  WorkspaceOptions o;
  o.auto_bounds = false;
  o.lower = Vector3d(-150.0, -150.0, -120.0);
  o.upper = Vector3d(150.0, 150.0, 160.0);
  o.step = 12.0;
  o.tilt_levels = 1;
  o.azimuths = 4;
  check_pruning_changes_nothing(StewartPlatform::paper_type1(), o);
  check_pruning_changes_nothing(GuidewayHexapod::paper_type2(), o);
}

TEST_CASE("pruning changes nothing at extreme scales") {
  // The paper presets scaled by tiny and huge factors (squares near under- and overflow).
  for (double scale : {1e-150, 1e-100, 1e-5, 1e90}) {
    CAPTURE(scale);
    StewartGeometry g = StewartPlatform::paper_type1().geometry();
    g.base_anchors *= scale, g.platform_anchors *= scale, g.min_length *= scale, g.max_length *= scale;
    GuidewayGeometry h = GuidewayHexapod::paper_type2().geometry();
    h.guide_start *= scale, h.guide_end *= scale, h.platform_anchors *= scale, h.strut_length *= scale;
    WorkspaceOptions o;
    o.step = 6.0 * scale;
    o.tilt_levels = 1;
    o.azimuths = 4;
    CHECK(check_pruning_changes_nothing(StewartPlatform(g), o) > 10);
    // (A guideway must be longer than 1e-9 of max(1, its coordinates): no tiny type 2.)
    if (scale >= 1e-5) CHECK(check_pruning_changes_nothing(GuidewayHexapod(h), o) > 10);
  }
}

TEST_CASE("every point within the proven radius is outside with the claimed limit") {
  std::mt19937_64 rng(7);
  CHECK(check_claims(StewartPlatform::paper_type1(), rng, 60) > 20);
  CHECK(check_claims(GuidewayHexapod::paper_type2(), rng, 60) > 20);
  for (int n = 0; n < 3; ++n) {
    check_claims(random_stewart(rng), rng, 25);
    check_claims(random_guideway(rng), rng, 25);
  }
}
