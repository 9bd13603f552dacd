// Fuzz target: StewartPlatform set-up, inverse kinematics, Jacobian, constraints and metrics.
// Contract: the constructor either succeeds or throws InvalidGeometry; every real-time call returns
// a defined status; Ok answers are finite and consistent (lengths in stroke, unit strut directions,
// Jacobian rows built from them), the metrics of an Ok Jacobian satisfy check_metrics().
#include <cmath>
#include <optional>

#include "contracts.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/metrics.hpp"
#include "hexapod/stewart.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

std::optional<StewartPlatform> make_platform(FuzzInput& in, double& scale) {
  const uint8_t mode = in.byte() % 3;
  scale = in.log_number(1e-3, 1e3);
  try {
    if (mode == 0) {  // the paper's parametrisation
      StewartParameters p;
      p.base_radius = scale * in.number(0.1, 3.0);
      p.platform_radius = scale * in.number(0.1, 3.0);
      p.alpha = in.number(0.0, 2.2);
      p.beta = in.number(0.0, 2.2);
      p.min_length = scale * in.number(0.0, 3.0);
      p.max_length = p.min_length + scale * in.number(0.0, 3.0);
      p.joint_half_angle = in.number(0.0, 4.0);
      p.tool_length = scale * in.number(-1.0, 1.0);
      p.strut_diameter = scale * in.number(0.0, 0.2);
      return StewartPlatform::from_parameters(p);
    }
    StewartGeometry g;
    for (int i = 0; i < kNumLegs; ++i)
      for (int r = 0; r < 3; ++r) {
        g.base_anchors(r, i) = scale * in.number(-2.0, 2.0);
        g.platform_anchors(r, i) = scale * in.number(-2.0, 2.0);
      }
    if (mode == 2) {  // near-coincident anchors: pull some onto their neighbour
      const double eps = in.log_number(1e-16, 1e-2);
      for (int i = 1; i < kNumLegs; ++i)
        if (in.byte() & 1) g.base_anchors.col(i) = g.base_anchors.col(i - 1) + Vector3d::Constant(eps * scale);
    }
    g.min_length = scale * in.number(0.0, 3.0);
    g.max_length = g.min_length + scale * in.number(0.0, 5.0);
    g.tool_offset = scale * Vector3d(in.number(-1, 1), in.number(-1, 1), in.number(-1, 1));
    g.joint_limits.base_half_angle = in.number(0.0, 4.0);
    g.joint_limits.platform_half_angle = in.number(0.0, 4.0);
    g.joint_limits.strut_diameter = scale * in.number(0.0, 0.2);
    return StewartPlatform(g);
  } catch (const InvalidGeometry&) {
    return std::nullopt;  // the only exception the set-up path may throw
  }
}

void check_pose(const StewartPlatform& hexa, const Pose& T) {
  const bool finite_pose = T.is_finite();
  LegVector q;
  Anchors w;
  const Status s1 = hexa.inverse_kinematics(T, q);
  HEXAPOD_FUZZ_CHECK(s1 == Status::Ok || s1 == Status::Unreachable || s1 == Status::InvalidInput);
  HEXAPOD_FUZZ_CHECK((s1 == Status::InvalidInput) == !finite_pose);
  if (s1 == Status::Ok) {
    HEXAPOD_FUZZ_CHECK(q.allFinite());
    HEXAPOD_FUZZ_CHECK((q.array() >= hexa.min_length()).all() && (q.array() <= hexa.max_length()).all());
  }
  LegVector q2;
  const Status s2 = hexa.inverse_kinematics(T, q2, w);
  HEXAPOD_FUZZ_CHECK(s2 == s1);
  if (s2 == Status::Ok) {
    HEXAPOD_FUZZ_CHECK(q2 == q);
    HEXAPOD_FUZZ_CHECK(w.allFinite());
    for (int i = 0; i < kNumLegs; ++i)
      HEXAPOD_FUZZ_CHECK(q[i] == 0.0 ? w.col(i).norm() == 0.0 : std::abs(w.col(i).norm() - 1.0) < 1e-9);
  }

  Matrix6d J;
  const Status sj = hexa.jacobian(T, J);
  HEXAPOD_FUZZ_CHECK(sj == Status::Ok || sj == Status::InvalidInput || sj == Status::SingularJacobian);
  // InvalidInput: a non-finite pose, or a finite one out of the double-precision domain.
  HEXAPOD_FUZZ_CHECK(finite_pose || sj == Status::InvalidInput);
  if (sj == Status::InvalidInput && finite_pose) HEXAPOD_FUZZ_CHECK(hexapod::fuzz::is_huge(T));
  if (sj == Status::Ok) {
    HEXAPOD_FUZZ_CHECK(J.allFinite());
    for (int i = 0; i < kNumLegs; ++i) HEXAPOD_FUZZ_CHECK(std::abs(J.row(i).head<3>().norm() - 1.0) < 1e-9);
    const KinematicMetrics m = kinematic_metrics(J, hexa.characteristic_length());
    hexapod::fuzz::check_metrics(J, hexa.characteristic_length(), m);
  }

  const Constraint c = hexa.check_constraints(T);
  HEXAPOD_FUZZ_CHECK(hexapod::fuzz::is_defined(c));
  HEXAPOD_FUZZ_CHECK((c == Constraint::InvalidPose) == !finite_pose);
  HEXAPOD_FUZZ_CHECK((c == Constraint::Stroke) == (s1 == Status::Unreachable));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  double scale = 1.0;
  const std::optional<StewartPlatform> hexa = make_platform(in, scale);
  if (!hexa) return 0;
  HEXAPOD_FUZZ_CHECK(std::isfinite(hexa->characteristic_length()) && hexa->characteristic_length() > 0.0);
  const Pose home = hexa->home_pose();
  HEXAPOD_FUZZ_CHECK(home.is_finite());
  check_pose(*hexa, home);
  for (int k = 0; k < 4 && !in.empty(); ++k) {
    Pose T = in.pose(2.0 * scale, -scale, 3.0 * scale);
    if (in.byte() & 1) T.translation += home.translation;  // near the working range
    check_pose(*hexa, T);
  }
  return 0;
}
