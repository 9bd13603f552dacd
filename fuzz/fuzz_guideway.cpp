// Fuzz target: GuidewayHexapod set-up, slider inverse kinematics, Jacobian, constraints, metrics
// and the equivalent Stewart platform.
// Contract: the constructor either succeeds or throws InvalidGeometry; statuses are defined; Ok
// slider parameters are finite, in [0, 1], and put every strut at length l (to rounding); an Ok
// Jacobian is finite.
#include <cmath>
#include <optional>

#include "contracts.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/guideway.hpp"
#include "hexapod/metrics.hpp"
#include "make_geometry.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

void check_pose(const GuidewayHexapod& hexa, const Pose& T, double scale) {
  const bool finite_pose = T.is_finite();
  LegVector s;
  const Status si = hexa.inverse_kinematics(T, s);
  HEXAPOD_FUZZ_CHECK(si == Status::Ok || si == Status::Unreachable || si == Status::InvalidInput);
  HEXAPOD_FUZZ_CHECK((si == Status::InvalidInput) == !finite_pose);
  if (si == Status::Ok) {
    HEXAPOD_FUZZ_CHECK(s.allFinite() && (s.array() >= 0.0).all() && (s.array() <= 1.0).all());
    // The answer solves eq. 5: every strut has length l, to rounding of the coordinates involved.
    const Anchors joints = hexa.slider_points(s);
    const Anchors upper = (T.rotation * hexa.platform_anchors()).colwise() + T.translation;
    const double size = std::max({hexa.strut_length(), upper.cwiseAbs().maxCoeff(), joints.cwiseAbs().maxCoeff(),
                                  hexa.platform_anchors().cwiseAbs().maxCoeff()});
    for (int i = 0; i < kNumLegs; ++i) {
      const double error = std::abs((upper.col(i) - joints.col(i)).norm() - hexa.strut_length());
      HEXAPOD_FUZZ_CHECK(error <= 1e-6 * size + 1e-12 * scale);
    }
    try {  // set-up path: either a platform or InvalidGeometry
      const StewartPlatform eq = hexa.equivalent_stewart(s);
      LegVector q;
      HEXAPOD_FUZZ_CHECK(eq.inverse_kinematics(T, q) != Status::InvalidInput);
    } catch (const InvalidGeometry&) {
    }
  }
  Matrix6d J;
  const Status sj = hexa.jacobian(T, J);
  HEXAPOD_FUZZ_CHECK(sj == Status::Ok || sj == Status::InvalidInput || sj == Status::SingularJacobian ||
                     sj == Status::Unreachable);
  // InvalidInput: a non-finite pose, or a finite one out of the double-precision domain (off the
  // guideways, so far that the slider root cancels); never for a reachable pose of a sane rotation.
  HEXAPOD_FUZZ_CHECK(finite_pose || sj == Status::InvalidInput);
  if (sj == Status::InvalidInput && finite_pose)
    HEXAPOD_FUZZ_CHECK(si != Status::Ok || hexapod::fuzz::is_huge(T, scale));
  if (sj == Status::Ok) {
    HEXAPOD_FUZZ_CHECK(J.allFinite());
    const KinematicMetrics m = kinematic_metrics(J, hexa.characteristic_length());
    hexapod::fuzz::check_metrics(J, hexa.characteristic_length(), m);
  }
  const Constraint c = hexa.check_constraints(T);
  HEXAPOD_FUZZ_CHECK(hexapod::fuzz::is_defined(c));
  HEXAPOD_FUZZ_CHECK((c == Constraint::InvalidPose) == !finite_pose);
  HEXAPOD_FUZZ_CHECK((c == Constraint::Slider) == (si == Status::Unreachable));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  double scale = 1.0;
  const std::optional<GuidewayHexapod> hexa = hexapod::fuzz::make_guideway(in, scale);
  if (!hexa) return 0;
  HEXAPOD_FUZZ_CHECK(std::isfinite(hexa->characteristic_length()) && hexa->characteristic_length() > 0.0);
  HEXAPOD_FUZZ_CHECK(hexa->guide_lengths().allFinite() && (hexa->guide_lengths().array() > 0.0).all());
  // home_pose() scans 4000 heights: fuzz it one time in sixteen, else start near the guideway centres.
  Pose home;
  if (in.byte() % 16 == 1) {  // not 0: exhausted inputs read zeros
    home = hexa->home_pose();
    HEXAPOD_FUZZ_CHECK(home.is_finite());
  } else {
    const Anchors mid = 0.5 * (hexa->geometry().guide_start + hexa->geometry().guide_end);
    home.translation = mid.rowwise().mean() + Vector3d(0.0, 0.0, 0.7 * hexa->strut_length());
  }
  check_pose(*hexa, home, scale);
  for (int k = 0; k < 4 && !in.empty(); ++k) {
    Pose T = in.pose(scale, -scale, 2.0 * scale);
    if (in.byte() & 1) T.translation += home.translation;
    check_pose(*hexa, T, scale);
  }
  return 0;
}
