// The tracker's cycle (both hexapod types) and the predictors: zero allocations after construction.
#include <utility>
#include <doctest/doctest.h>

#include <cmath>
#include <hexapod/hexapod.hpp>
#include <vector>

#include "alloc_counter.hpp"

using namespace hexapod;

// The noexcept of these entry points is checked at compile time in tests/cpp/test_realtime_signatures.cpp.

TEST_CASE("tracker cycles do not allocate (movement B, bad input, guard)") {
  const StewartPlatform s = division_point_hexapod();
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  // Lengths precomputed for B (4 s) and replayed: 100,000 Stewart cycles including both division points.
  std::vector<LegVector> lengths(4001);
  for (int k = 0; k <= 4000; ++k) s.inverse_kinematics(paper_trajectory_pose(PaperTrajectory::B, 1e-3 * k), lengths[k]);
  TrackerOptions guarded;  // defaults: quadratic, guard on
  StewartTracker tracker(s, paper_trajectory_pose(PaperTrajectory::B, 0.0), guarded);
  const Pose guide_home = g.home_pose();
  GuidewayTracker guide(g, guide_home);
  TrackResult r;
  LegVector nan_lengths = LegVector::Constant(std::nan(""));
  const LegVector long_lengths = LegVector::Constant(s.max_length() + 1.0);
  LegVector sliders;
  int answers = 0, cycles = 0, injected = 0;
  constexpr int kCycles = 100000;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCycles; ++k) {
    const int i = 1 + k % 4000;
    if (i == 1) tracker.reset(paper_trajectory_pose(PaperTrajectory::B, 0.0));
    const LegVector& q = (k % 997 == 500) ? nan_lengths : (k % 1013 == 200) ? long_lengths : lengths[i];
    injected += (k % 997 == 500) || (k % 1013 == 200);
    answers += has_answer(tracker.update(q, r));
    if (k % 1009 == 300) tracker.update(q, r);  // a stalled sensor: the same lengths again
    ++cycles;
    if (k % 10 == 0) {
      Vector6d v;
      v << 1e-3 * std::sin(1e-3 * k), 0, 0, 0, 0, 1e-4 * std::sin(2e-3 * k);
      g.inverse_kinematics(retract(guide_home, v), sliders);
      answers += has_answer(guide.update(sliders, r));
      ++cycles;
    }
  }
  CHECK(counter.count() == 0);
  CHECK(answers == cycles - injected);  // every good measurement answered, every bad one rejected
}
