// Working-area evaluation: independent volume checks, invariances, determinism, bad options.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include <hexapod/hexapod.hpp>

#include "test_support.hpp"

using namespace hexapod;

namespace {

constexpr double kDeg = M_PI / 180.0;

Matrix3d rot_z(double angle) { return Eigen::AngleAxisd(angle, Vector3d::UnitZ()).toRotationMatrix(); }

StewartPlatform rotated(const StewartPlatform& hexapod, double angle) {
  StewartGeometry g = hexapod.geometry();
  const Matrix3d R = rot_z(angle);
  g.base_anchors = R * g.base_anchors;
  g.platform_anchors = R * g.platform_anchors;
  g.joint_limits.base_axes = R * g.joint_limits.base_axes;
  g.joint_limits.platform_axes = R * g.joint_limits.platform_axes;
  return StewartPlatform(g);
}

GuidewayHexapod rotated(const GuidewayHexapod& hexapod, double angle) {
  GuidewayGeometry g = hexapod.geometry();
  const Matrix3d R = rot_z(angle);
  g.guide_start = R * g.guide_start;
  g.guide_end = R * g.guide_end;
  g.platform_anchors = R * g.platform_anchors;
  g.joint_limits.base_axes = R * g.joint_limits.base_axes;
  g.joint_limits.platform_axes = R * g.joint_limits.platform_axes;
  return GuidewayHexapod(g);
}

/// Independent count of the upright working area of a Stewart platform: every strut length
/// |t + p_i - b_i| inside the stroke, on the grid lower + step * (i, j, k) with z >= 0.
std::size_t upright_count(const StewartPlatform& hexapod, double step, double extent) {
  std::size_t count = 0;
  const int n = static_cast<int>(std::lround(extent / step));
  for (int ix = -n; ix <= n; ++ix)
    for (int iy = -n; iy <= n; ++iy)
      for (int iz = 0; iz <= n; ++iz) {
        const Vector3d t = step * Vector3d(ix, iy, iz);
        bool inside = true;
        for (int i = 0; i < kNumLegs && inside; ++i) {
          const double q = (t + hexapod.platform_anchors().col(i) - hexapod.base_anchors().col(i)).norm();
          inside = q >= hexapod.min_length() && q <= hexapod.max_length();
        }
        count += inside;
      }
  return count;
}

WorkspaceOptions vertical_only(double step) {
  WorkspaceOptions o;
  o.step = step;
  o.tilt_levels = 0;
  o.spin_search = false;
  return o;
}

WorkspaceOptions coarse(double step = 3.0) {
  WorkspaceOptions o;
  o.step = step;
  o.tilt_levels = 2;
  o.azimuths = 8;
  return o;
}

template <class A, class B>
void check_same_summary(const A& a, const B& b, double tolerance) {
  CHECK(a.condition_number_summary.mean == doctest::Approx(b.condition_number_summary.mean).epsilon(tolerance));
  CHECK(a.sigma_min_summary.mean == doctest::Approx(b.sigma_min_summary.mean).epsilon(tolerance));
  CHECK(a.manipulability_summary.mean == doctest::Approx(b.manipulability_summary.mean).epsilon(tolerance));
}

}  // namespace

TEST_CASE("orientation samples: count, tilt and no spin about the tool axis") {
  WorkspaceOptions o;
  o.cone_half_angle = 30.0 * kDeg;
  o.tilt_levels = 3;
  o.azimuths = 5;
  const std::vector<Matrix3d> samples = orientation_samples(o);
  REQUIRE(samples.size() == 16);
  CHECK(samples[0].isApprox(Matrix3d::Identity()));
  for (std::size_t k = 1; k < samples.size(); ++k) {
    const int ring = 1 + static_cast<int>(k - 1) / 5;
    const Vector3d axis = samples[k].col(2);
    CHECK(std::acos(axis.z()) == doctest::Approx(o.cone_half_angle * ring / 3));
    // Smallest rotation from +z: its rotation vector is horizontal (zero twist about the tool axis).
    CHECK(std::abs(so3_log(samples[k]).z()) < 1e-12);
  }
}

TEST_CASE("upright volume converges as the step shrinks") {
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  const double reference = upright_count(type1, 0.5, 140.0) * 0.125;  // independent, fine grid
  double previous_error = 1e300;
  for (double step : {4.0, 2.0, 1.0}) {
    WorkspaceOptions o = vertical_only(step);
    o.max_condition_number = INFINITY;
    const WorkspaceResult r = evaluate_workspace(type1, o);
    const double error = std::abs(r.volume - reference);
    MESSAGE("step " << step << ": volume " << r.volume << " (step 0.5 reference " << reference << ")");
    CHECK(error < previous_error);
    CHECK(error < 0.05 * step * reference);  // first-order convergence (the z = 0 layer, the surface)
    previous_error = error;
  }
}

TEST_CASE("upright working area of the paper's type 1 equals a brute-force shell count") {
  const StewartPlatform hexapod = StewartPlatform::paper_type1();
  WorkspaceOptions o = vertical_only(2.0);
  o.max_condition_number = INFINITY;
  const WorkspaceResult r = evaluate_workspace(hexapod, o);
  std::size_t count = 0, mismatches = 0;
  for (int ix = 0; ix < r.shape[0]; ++ix)
    for (int iy = 0; iy < r.shape[1]; ++iy)
      for (int iz = 0; iz < r.shape[2]; ++iz) {
        const Vector3d t = r.point(ix, iy, iz);
        bool inside = true;  // every strut length in the stroke, platform upright
        for (int i = 0; i < kNumLegs; ++i) {
          const double q = (t + hexapod.platform_anchors().col(i) - hexapod.base_anchors().col(i)).norm();
          inside = inside && q >= 45.0 && q <= 85.0;
        }
        count += inside;
        const std::size_t index = (static_cast<std::size_t>(ix) * r.shape[1] + iy) * r.shape[2] + iz;
        mismatches += inside != (r.limit[index] == 0);
      }
  CHECK(count > 1000);
  CHECK(mismatches == 0);
  CHECK(r.inside_count == count);
  CHECK(r.volume == doctest::Approx(count * 8.0));
}

/// Inside test written out directly: every axis has a spin in the sequence 0, +d, -d, ... with no
/// violated constraint and a usable Jacobian (the evaluation adds fast necessary-condition filters).
template <class Hexapod>
bool inside_by_direct_search(const Hexapod& hexapod, const WorkspaceOptions& o, const Vector3d& t) {
  for (const Matrix3d& axis : orientation_samples(o)) {
    bool found = false;
    for (int k = 0; !found && k * o.spin_step <= o.spin_range + 1e-12; ++k) {
      for (double sign : {1.0, -1.0}) {
        if (k == 0 && sign < 0) continue;
        Pose T;
        T.translation = t;
        T.rotation = axis * rot_z(sign * k * o.spin_step);
        Matrix6d J;
        if (hexapod.check_constraints(T) != Constraint::None || hexapod.jacobian(T, J) != Status::Ok) continue;
        if (kinematic_metrics(J, hexapod.characteristic_length()).condition_number <= o.max_condition_number) {
          found = true;
          break;
        }
      }
    }
    if (!found) return false;
  }
  return true;
}

TEST_CASE("per-point averages equal kinematic_metrics() averaged by hand") {
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  WorkspaceOptions o = coarse(4.0);
  o.spin_search = false;  // every axis at spin 0: the poses are known
  const WorkspaceResult r = evaluate_workspace(type1, o);
  const std::vector<Matrix3d> axes = orientation_samples(o);
  int checked = 0;
  for (std::size_t i = 0; i < r.size() && checked < 20; ++i) {
    if (r.limit[i] != 0) continue;
    const int ix = static_cast<int>(i / (r.shape[1] * r.shape[2])), iy = static_cast<int>(i / r.shape[2] % r.shape[1]);
    Pose T;
    T.translation = r.point(ix, iy, static_cast<int>(i % r.shape[2]));
    double kappa = 0.0, sigma = 0.0, det = 0.0;
    for (const Matrix3d& R : axes) {
      T.rotation = R;
      Matrix6d J;
      REQUIRE(type1.jacobian(T, J) == Status::Ok);
      const KinematicMetrics m = kinematic_metrics(J, type1.characteristic_length());
      kappa += m.condition_number / axes.size();
      sigma += m.sigma_min / axes.size();
      det += m.manipulability / axes.size();
    }
    CHECK(r.condition_number[i] == doctest::Approx(kappa).epsilon(1e-9));
    CHECK(r.sigma_min[i] == doctest::Approx(sigma).epsilon(1e-9));
    CHECK(r.manipulability[i] == doctest::Approx(det).epsilon(1e-9));
    ++checked;
  }
  CHECK(checked == 20);
}

TEST_CASE("working area equals a direct search over axes and spins (both types)") {
  const WorkspaceOptions o = coarse(4.0);
  auto check = [&](const auto& hexapod) {
    const WorkspaceResult r = evaluate_workspace(hexapod, o);
    std::size_t mismatches = 0, inside = 0;
    for (int ix = 0; ix < r.shape[0]; ++ix)
      for (int iy = 0; iy < r.shape[1]; ++iy)
        for (int iz = 0; iz < r.shape[2]; ++iz) {
          const std::size_t index = (static_cast<std::size_t>(ix) * r.shape[1] + iy) * r.shape[2] + iz;
          const bool direct = inside_by_direct_search(hexapod, o, r.point(ix, iy, iz));
          mismatches += direct != (r.limit[index] == 0);
          inside += direct;
        }
    CHECK(inside > 50);
    CHECK(mismatches == 0);
  };
  if (!test::kSanitized) {  // the offset cases below take the same paths (the sanitizer run is ~20x slower)
    check(StewartPlatform::paper_type1());
    check(GuidewayHexapod::paper_type2());
  }
  // Sensor offsets move the stroke of each leg on its own (the spin screens must follow them).
  LegVector offsets;
  offsets << 2.0, -3.0, 0.5, 4.0, -1.5, 0.0;
  check(StewartPlatform::paper_type1().with_length_offsets(offsets));
  check(GuidewayHexapod::paper_type2().with_length_offsets(0.2 * offsets));
}

TEST_CASE("averages are invariant under rotating the whole hexapod about z") {
  const WorkspaceOptions o = coarse(3.0);  // 8 azimuths: the sample set maps to itself under 90 deg
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  const WorkspaceResult a = evaluate_workspace(type1, o), b = evaluate_workspace(rotated(type1, M_PI / 2), o);
  REQUIRE(a.inside_count > 100);
  CHECK(static_cast<double>(b.inside_count) == doctest::Approx(a.inside_count).epsilon(0.01));
  check_same_summary(a, b, 1e-3);

  const GuidewayHexapod type2 = GuidewayHexapod::paper_type2();
  const WorkspaceResult c = evaluate_workspace(type2, o), d = evaluate_workspace(rotated(type2, M_PI / 2), o);
  REQUIRE(c.inside_count > 100);
  CHECK(static_cast<double>(d.inside_count) == doctest::Approx(c.inside_count).epsilon(0.01));
  check_same_summary(c, d, 1e-3);

  // A rotation that maps neither the grid nor the azimuths onto themselves: same numbers up to
  // the sampling error (a few per cent at this coarse step).
  const WorkspaceResult e = evaluate_workspace(rotated(type1, 37.0 * kDeg), o);
  CHECK(static_cast<double>(e.inside_count) == doctest::Approx(a.inside_count).epsilon(0.1));
  check_same_summary(a, e, 0.05);
}

TEST_CASE("results do not depend on the thread count") {
  WorkspaceOptions o = coarse(4.0);
  o.threads = 1;
  const GuidewayHexapod type2 = GuidewayHexapod::paper_type2();
  const WorkspaceResult one = evaluate_workspace(type2, o);
  for (int threads : {2, 3}) {
    o.threads = threads;
    const WorkspaceResult many = evaluate_workspace(type2, o);
    CHECK(many.limit == one.limit);
    CHECK(many.spun_orientations == one.spun_orientations);
    CHECK(many.condition_number_summary.mean == one.condition_number_summary.mean);
    CHECK(many.manipulability_summary.mean == one.manipulability_summary.mean);
    bool same = true;
    for (std::size_t i = 0; i < one.size(); ++i)
      same = same && (one.limit[i] != 0 || (many.sigma_min[i] == one.sigma_min[i] &&
                                            many.condition_number[i] == one.condition_number[i]));
    CHECK(same);
  }
}

TEST_CASE("more demands never enlarge the working area; the spin search never shrinks it") {
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  WorkspaceOptions o = coarse(4.0);
  const WorkspaceResult base = evaluate_workspace(type1, o);
  o.azimuths = 16;  // a superset of the 8 azimuths
  const WorkspaceResult more = evaluate_workspace(type1, o);
  CHECK(more.inside_count <= base.inside_count);
  o.azimuths = 8;
  o.spin_search = false;
  const WorkspaceResult no_spin = evaluate_workspace(type1, o);
  CHECK(no_spin.inside_count <= base.inside_count);
  CHECK(no_spin.spun_orientations == 0);
  CHECK(base.spun_orientations > 0);
  for (std::size_t i = 0; i < base.size(); ++i) {
    if (more.limit[i] == 0) REQUIRE(base.limit[i] == 0);
    if (no_spin.limit[i] == 0) REQUIRE(base.limit[i] == 0);
  }
}

TEST_CASE("a plane grid equals the matching slice of the box grid") {
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  const WorkspaceOptions box = coarse(4.0);
  const WorkspaceResult r = evaluate_workspace(type1, box);
  const int iz = static_cast<int>(std::lround((48.0 - r.origin.z()) / r.step));
  WorkspaceOptions plane = box;
  plane.auto_bounds = false;
  plane.lower = r.origin;
  plane.upper = r.point(r.shape[0] - 1, r.shape[1] - 1, 0);
  plane.lower.z() = plane.upper.z() = r.point(0, 0, iz).z();
  const WorkspaceResult p = evaluate_workspace(type1, plane);
  REQUIRE(p.shape[0] == r.shape[0]);
  REQUIRE(p.shape[1] == r.shape[1]);
  REQUIRE(p.shape[2] == 1);
  std::size_t inside = 0;
  for (int ix = 0; ix < r.shape[0]; ++ix)
    for (int iy = 0; iy < r.shape[1]; ++iy) {
      const std::size_t i = (static_cast<std::size_t>(ix) * r.shape[1] + iy) * r.shape[2] + iz;
      const std::size_t j = static_cast<std::size_t>(ix) * r.shape[1] + iy;
      CHECK(p.limit[j] == r.limit[i]);
      if (r.limit[i] == 0) CHECK(p.condition_number[j] == doctest::Approx(r.condition_number[i]));
      inside += r.limit[i] == 0;
    }
  CHECK(inside > 10);
}

TEST_CASE("joint cones and strut collisions shrink the working area") {
  WorkspaceOptions o = coarse(4.0);
  StewartParameters p;
  const WorkspaceResult free = evaluate_workspace(StewartPlatform::from_parameters(p), o);
  p.joint_half_angle = 40.0 * kDeg;
  const WorkspaceResult cones = evaluate_workspace(StewartPlatform::from_parameters(p), o);
  CHECK(cones.inside_count < free.inside_count);
  std::size_t joint_limited = 0;
  for (std::uint8_t limit : cones.limit)
    joint_limited += limit == static_cast<std::uint8_t>(PointLimit::BaseJoint) ||
                     limit == static_cast<std::uint8_t>(PointLimit::PlatformJoint);
  CHECK(joint_limited > 0);
  GuidewayParameters g;
  g.strut_diameter = 6.0;
  const WorkspaceResult thick = evaluate_workspace(GuidewayHexapod::from_parameters(g), o);
  const WorkspaceResult thin = evaluate_workspace(GuidewayHexapod::paper_type2(), o);
  CHECK(thick.inside_count <= thin.inside_count);
}

TEST_CASE("progress reaches the total; a cancelled run says so") {
  WorkspaceProgress progress;
  const WorkspaceResult r = evaluate_workspace(StewartPlatform::paper_type1(), coarse(5.0), &progress);
  CHECK(progress.total.load() == static_cast<std::size_t>(r.shape[0]) * r.shape[1]);
  CHECK(progress.done.load() == progress.total.load());
  CHECK_FALSE(r.cancelled);
  WorkspaceProgress stop;
  stop.cancel = true;
  CHECK(evaluate_workspace(StewartPlatform::paper_type1(), coarse(5.0), &stop).cancelled);
}

TEST_CASE("bad options throw InvalidOptions naming the field") {
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  auto message = [&](const WorkspaceOptions& o) {
    try {
      evaluate_workspace(type1, o);
    } catch (const InvalidOptions& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  WorkspaceOptions o;
  o.step = -1.0;
  CHECK(message(o).find("step must be finite and > 0 (got -1)") != std::string::npos);
  o = WorkspaceOptions{};
  o.step = NAN;
  CHECK(message(o).find("step") == 0);
  o = WorkspaceOptions{};
  o.cone_half_angle = 0.0;
  CHECK(message(o).find("cone_half_angle must lie in (0, pi/2)") == 0);
  o.cone_half_angle = M_PI / 2;
  CHECK(message(o).find("cone_half_angle") == 0);
  o = WorkspaceOptions{};
  o.auto_bounds = false;
  o.lower = Vector3d(0, 0, 10);
  o.upper = Vector3d(10, 10, 5);
  CHECK(message(o).find("empty grid: upper.z = 5 is below lower.z = 10") == 0);
  o = WorkspaceOptions{};
  o.spin_step = 0.0;
  CHECK(message(o).find("spin_step") == 0);
  o = WorkspaceOptions{};
  o.azimuths = 0;
  CHECK(message(o).find("azimuths") == 0);
  o = WorkspaceOptions{};
  o.max_condition_number = 0.5;
  CHECK(message(o).find("max_condition_number") == 0);
  o = WorkspaceOptions{};
  o.step = 1e-3;  // auto bounds: far too many points
  CHECK(message(o).find("50 million") != std::string::npos);
  o = WorkspaceOptions{};
  o.threads = -2;
  CHECK(message(o).find("threads") == 0);
}
