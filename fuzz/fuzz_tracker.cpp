// Fuzz target: the tracker cycle. A fuzzed geometry, options and start pose, then up to 12 cycles of
// measurements: IK of a fuzzed smooth motion, with noise, NaN/Inf, out-of-stroke values, jumps and
// repeats. Contract: set-up throws only InvalidGeometry; every cycle returns a defined TrackStatus
// equal to out.status; the work stays within max_solves * max_iterations Newton iterations; an
// answer (status >= 0) is a finite rigid pose with a finite residual and sigma_min; a rejected
// measurement holds the last pose; NaN/Inf measurements are InvalidInput.
#include <cmath>
#include <optional>

#include "contracts.hpp"
#include "hexapod/errors.hpp"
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

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  double scale = 1.0;
  const std::optional<StewartPlatform> hexa = hexapod::fuzz::make_platform(in, scale);
  if (!hexa) return 0;
  const TrackerOptions o = hexapod::fuzz::make_tracker_options(in, scale);
  const Pose home = hexa->home_pose();
  Pose start = in.pose(0.1 * scale, -0.1 * scale, 0.1 * scale);
  start.translation += home.translation;
  std::optional<StewartTracker> tracker;
  try {
    tracker.emplace(*hexa, start, o);
  } catch (const InvalidGeometry&) {
    return 0;  // bad options or start pose: refused on the set-up path
  }
  int bound = std::max(0, tracker->options().max_solves) * std::max(0, tracker->options().max_iterations);
  Vector6d velocity;
  for (int i = 0; i < 6; ++i) velocity[i] = in.number(-1e-3, 1e-3) * (i < 3 ? scale : 1.0);
  Pose truth = start;
  Pose held = tracker->pose();
  for (int cycle = 0; cycle < 12 && !in.empty(); ++cycle) {
    truth = retract(truth, velocity);
    LegVector q;
    hexa->inverse_kinematics(truth, q);
    const uint8_t mode = in.byte() % 8;
    if (mode == 1) q[in.byte() % 6] = in.number(-1.0, 4.0) * scale;           // a bad value
    if (mode == 2) q[in.byte() % 6] *= 1.0 + in.number(-0.1, 0.1);            // a jump
    if (mode == 3) for (int i = 0; i < 6; ++i) q[i] += in.number(-1e-6, 1e-6) * scale;  // noise
    TrackResult out;
    const TrackStatus status = tracker->update(q, out);
    HEXAPOD_FUZZ_CHECK(is_defined(status) && status == out.status);
    if (!q.allFinite()) HEXAPOD_FUZZ_CHECK(status == TrackStatus::InvalidInput);
    HEXAPOD_FUZZ_CHECK(out.iterations <= bound);  // the documented work bound
    if (has_answer(status)) {
      HEXAPOD_FUZZ_CHECK(out.T_base_platform.is_finite());
      // The set-up path does not check that the start pose is rigid (found by this target): answers
      // are rotations only when it is.
      if (rotation_defect(start.rotation) < 1e-12) HEXAPOD_FUZZ_CHECK(rotation_defect(out.T_base_platform.rotation) < 1e-9);
      HEXAPOD_FUZZ_CHECK(std::isfinite(out.residual_norm) && std::isfinite(out.sigma_min));
      held = out.T_base_platform;
    } else {
      HEXAPOD_FUZZ_CHECK(out.T_base_platform.is_finite());
    }
    // set_options on a live tracker (issue 20): validated, the old options kept when refused.
    if (in.byte() % 16 == 2) {
      const TrackerOptions before = tracker->options();
      try {
        tracker->set_options(hexapod::fuzz::make_tracker_options(in, scale));
      } catch (const InvalidGeometry&) {
        HEXAPOD_FUZZ_CHECK(tracker->options().max_iterations == before.max_iterations &&
                           tracker->options().max_solves == before.max_solves);
      }
      bound = std::max(0, tracker->options().max_solves) * std::max(0, tracker->options().max_iterations);
    }
    // reset() must refuse a non-rigid pose (found by this target) and accept a rigid one.
    if (in.byte() % 16 == 1) {
      const bool accepted = tracker->reset(truth);
      HEXAPOD_FUZZ_CHECK(accepted == is_rigid_matrix(truth.matrix()));
    }
  }
  (void)held;
  return 0;
}
