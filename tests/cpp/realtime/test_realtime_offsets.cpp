// With non-zero sensor offsets (length_offsets) IK, FK and the trackers stay allocation-free.
#include <doctest/doctest.h>

#include <hexapod/hexapod.hpp>

#include "alloc_counter.hpp"

using namespace hexapod;

TEST_CASE("IK, FK and tracker cycles with sensor offsets do not allocate") {
  const LegVector offsets = (LegVector() << 0.7, -0.4, 1.1, 0.0, -1.3, 0.25).finished();
  const StewartPlatform s = StewartPlatform::paper_type1().with_length_offsets(offsets);
  const GuidewayHexapod g = GuidewayHexapod::paper_type2().with_length_offsets(offsets);
  const ForwardKinematics fk(s);
  const GuidewayForwardKinematics gfk(g);
  const Pose home = s.home_pose(), guide_home = g.home_pose();
  StewartTracker tracker(s, home);
  GuidewayTracker guide(g, guide_home);
  LegVector q, sliders;
  FkResult fk_result;
  TrackResult track_result;
  int answers = 0;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < 5000; ++k) {
    Vector6d v;
    v << 0.5 * std::sin(1e-3 * k), 0, 0.3 * std::cos(1e-3 * k), 0, 0.01 * std::sin(2e-3 * k), 0;
    s.inverse_kinematics(retract(home, v), q);
    answers += has_answer(fk.solve(q, home, fk_result));
    answers += has_answer(tracker.update(q, track_result));
    g.inverse_kinematics(retract(guide_home, 0.02 * v), sliders);
    answers += has_answer(gfk.solve(sliders, guide_home, fk_result));
    answers += has_answer(guide.update(sliders, track_result));
  }
  CHECK(counter.count() == 0);
  CHECK(answers == 4 * 5000);
}
