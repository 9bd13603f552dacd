// Fuzz target: StewartPlatform set-up, inverse kinematics, Jacobian, constraints and metrics.
// Contract: the constructor either succeeds or throws InvalidGeometry; every real-time call returns
// a defined status; Ok answers are finite and consistent (lengths in stroke, unit strut directions,
// Jacobian rows built from them), the metrics of an Ok Jacobian satisfy check_metrics().
#include <cmath>
#include <optional>

#include "contracts.hpp"
#include "make_geometry.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/metrics.hpp"
#include "hexapod/stewart.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;
using hexapod::fuzz::make_platform;

namespace {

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
