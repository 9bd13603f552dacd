// Fuzz target: guideway forward kinematics (GuidewayForwardKinematics, every formulation x
// algorithm plus out-of-range values, fuzzed options) and the guideway tracker (GuidewayTracker:
// fuzzed options, up to 12 cycles of a fuzzed motion with NaN/Inf, out-of-range sliders, jumps,
// noise, and reset()). Sliders are the IK of a pose (reachable), perturbed, arbitrary in
// [-0.2, 1.2], or hostile.
// Contract (FK): set-up throws only InvalidGeometry, and only for bad options; a defined status
// equal to out.status; bad options, non-finite sliders or guess => InvalidInput; sliders outside
// [0, 1] with check_stroke => Unreachable; evaluations <= max_evaluations (+2), Newton-type
// iterations <= max_iterations; an answer (Ok/NearSingular) is a finite rigid pose with a finite
// residual within the tolerances, and every strut from the slider points B_i(s_i) to the answer's
// platform joints has length l to within that residual (eq. 5 holds for the input sliders).
// Contract (tracker): as fuzz_tracker, plus: an answer reproduces the measured sliders (every
// strut of length l) within its residual, which is within accept_residual * max(1, l).
#include <cmath>
#include <optional>

#include "contracts.hpp"
#include "hexapod/errors.hpp"
#include "hexapod/fk/guideway_fk.hpp"
#include "hexapod/tracking/tracker.hpp"
#include "make_geometry.hpp"
#include "make_options.hpp"

using namespace hexapod;
using hexapod::fuzz::FuzzInput;

namespace {

bool is_defined(TrackStatus s) {
  const int v = static_cast<int>(s);
  return v >= -4 && v <= 3;
}

/// Largest | |t + R p_i - B_i(s_i)| - l | over the struts, and the size of the numbers involved.
double strut_error(const GuidewayHexapod& hexa, const LegVector& s, const Pose& T, double& size) {
  const Anchors joints = hexa.slider_points(s);
  const Anchors upper = (T.rotation * hexa.platform_anchors()).colwise() + T.translation;
  size = std::max({1.0, hexa.strut_length(), upper.cwiseAbs().maxCoeff(), joints.cwiseAbs().maxCoeff()});
  double error = 0.0;
  for (int i = 0; i < kNumLegs; ++i)
    error = std::max(error, std::abs((upper.col(i) - joints.col(i)).norm() - hexa.strut_length()));
  return error;
}

/// A pose near the middle of the guideways (home_pose() scans 4000 heights: too slow per input).
Pose near_home(const GuidewayHexapod& hexa) {
  Pose home;
  const Anchors mid = 0.5 * (hexa.geometry().guide_start + hexa.geometry().guide_end);
  home.translation = mid.rowwise().mean() + Vector3d(0.0, 0.0, 0.7 * hexa.strut_length());
  return home;
}

LegVector make_sliders(FuzzInput& in, const GuidewayHexapod& hexa, const Pose& T) {
  LegVector s;
  hexa.inverse_kinematics(T, s);  // NaN where a sphere misses its guideway
  const uint8_t mode = in.byte() % 4;
  if (mode == 1) {
    for (int i = 0; i < kNumLegs; ++i) s[i] += in.number(-0.05, 0.05);
  } else if (mode >= 2) {
    for (int i = 0; i < kNumLegs; ++i) s[i] = in.number(-0.2, 1.2);
  }
  return s;
}

void fuzz_fk(FuzzInput& in, const GuidewayHexapod& hexa, double scale, const Pose& home) {
  const FkOptions options = hexapod::fuzz::make_fk_options(in);
  const bool options_ok = check_fk_options(options) == Status::Ok;
  std::optional<GuidewayForwardKinematics> fk;
  try {
    fk.emplace(hexa, options);
  } catch (const InvalidGeometry&) {
    HEXAPOD_FUZZ_CHECK(!options_ok);  // only bad options may be refused here
    fk.emplace(hexa);
  }
  Pose target = in.pose(0.3 * scale, -0.3 * scale, 0.3 * scale);
  target.translation += home.translation;
  const LegVector s = make_sliders(in, hexa, target);
  Pose guess = home;
  if (in.byte() & 1) guess = in.pose(scale, -scale, 3.0 * scale);

  FkResult out;
  const Status status = fk->solve(s, guess, options, out);
  hexapod::fuzz::check_fk_result(options, options_ok, status, out, std::max(1.0, hexa.strut_length()));
  if (!s.allFinite() || !guess.is_finite()) HEXAPOD_FUZZ_CHECK(status == Status::InvalidInput);
  if (s.allFinite() && options.check_stroke && ((s.array() < 0.0).any() || (s.array() > 1.0).any()))
    HEXAPOD_FUZZ_CHECK(status == Status::Unreachable || status == Status::InvalidInput);
  if (status == Status::Ok || status == Status::NearSingular) {
    double size = 1.0;
    const double error = strut_error(hexa, s, out.T_base_platform, size);
    HEXAPOD_FUZZ_CHECK(error <= out.residual_norm + 1e-12 * size);
  }
}

void fuzz_tracker(FuzzInput& in, const GuidewayHexapod& hexa, double scale, const Pose& home) {
  const TrackerOptions o = hexapod::fuzz::make_tracker_options(in, 1.0);
  Pose start = in.pose(0.1 * scale, -0.1 * scale, 0.1 * scale);
  start.translation += home.translation;
  std::optional<GuidewayTracker> tracker;
  try {
    tracker.emplace(hexa, start, o);
  } catch (const InvalidGeometry&) {
    return;  // bad options or a non-rigid start pose: refused on the set-up path
  }
  const TrackerOptions& used = tracker->options();
  const int bound = std::max(0, used.max_solves) * std::max(0, used.max_iterations);
  Vector6d velocity;
  for (int i = 0; i < 6; ++i) velocity[i] = in.number(-1e-3, 1e-3) * (i < 3 ? scale : 1.0);
  Pose truth = start;
  for (int cycle = 0; cycle < 12 && !in.empty(); ++cycle) {
    truth = retract(truth, velocity);
    LegVector s;
    hexa.inverse_kinematics(truth, s);
    const uint8_t mode = in.byte() % 8;
    if (mode == 1) s[in.byte() % 6] = in.number(-0.5, 1.5);                      // a bad value
    if (mode == 2) s[in.byte() % 6] += in.number(-0.1, 0.1);                     // a jump
    if (mode == 3) for (int i = 0; i < 6; ++i) s[i] += in.number(-1e-6, 1e-6);  // noise
    TrackResult out;
    const TrackStatus status = tracker->update(s, out);
    HEXAPOD_FUZZ_CHECK(is_defined(status) && status == out.status);
    if (!s.allFinite()) HEXAPOD_FUZZ_CHECK(status == TrackStatus::InvalidInput);
    if (s.allFinite() && ((s.array() < 0.0).any() || (s.array() > 1.0).any()))
      HEXAPOD_FUZZ_CHECK(status == TrackStatus::OutOfStroke);
    HEXAPOD_FUZZ_CHECK(out.iterations <= bound);  // the documented work bound
    HEXAPOD_FUZZ_CHECK(out.T_base_platform.is_finite());
    if (has_answer(status)) {
      HEXAPOD_FUZZ_CHECK(rotation_defect(out.T_base_platform.rotation) < 1e-9);
      HEXAPOD_FUZZ_CHECK(std::isfinite(out.residual_norm) && std::isfinite(out.sigma_min));
      if (status != TrackStatus::Stalled) {  // a stalled cycle holds the pose of an earlier measurement
        HEXAPOD_FUZZ_CHECK(out.residual_norm <= used.accept_residual * std::max(1.0, hexa.strut_length()));
        double size = 1.0;
        const double error = strut_error(hexa, s, out.T_base_platform, size);
        HEXAPOD_FUZZ_CHECK(error <= out.residual_norm + 1e-12 * size);
      }
    }
    if (in.byte() % 16 == 1) {  // reset() refuses a non-rigid pose and accepts a rigid one
      const Pose to = in.byte() & 1 ? truth : in.pose(scale, -scale, 3.0 * scale);
      HEXAPOD_FUZZ_CHECK(tracker->reset(to) == is_rigid_matrix(to.matrix()));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  double scale = 1.0;
  const std::optional<GuidewayHexapod> hexa = hexapod::fuzz::make_guideway(in, scale);
  if (!hexa) return 0;
  const Pose home = near_home(*hexa);
  fuzz_fk(in, *hexa, scale, home);
  fuzz_tracker(in, *hexa, scale, home);
  return 0;
}
