// ForwardKinematics::solve_batch allocates nothing: the lanes (every kernel this CPU runs), the
// scalar loop of the other options and the warm start.
#include <doctest/doctest.h>

#include <cmath>

#include <hexapod/hexapod.hpp>

#include "alloc_counter.hpp"
#include "fk/solve_batch.hpp"

using namespace hexapod;

TEST_CASE("solve_batch does not allocate (lanes, scalar loop, warm start)") {
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const Pose home = stewart.home_pose();
  const ForwardKinematics fk(stewart);
  constexpr int kRows = 40;
  LegVector q[kRows];
  Pose guesses[kRows];
  FkResult results[kRows];
  for (int k = 0; k < kRows; ++k) {
    Vector6d twist;
    twist << 0.5 * (k % 7), -0.4 * (k % 5), 0.3 * (k % 3), 1e-2 * (k % 5), 1e-2 * (k % 3), -1e-2 * (k % 4);
    guesses[k] = retract(home, twist);
    stewart.inverse_kinematics(guesses[k], q[k]);
  }
  q[3][1] = std::nan("");  // a NaN row and an unreachable one
  q[8] *= 3.0;
  FkOptions rpy;
  rpy.formulation = Formulation::SquaredRpy;
  double checksum = 0.0;
  hexapod::test::CountAllocations counter;
  for (int pass = 0; pass < 200; ++pass) {
    fk.solve_batch(q, kRows, &home, BatchGuesses::One, results);
    checksum += results[pass % kRows].iterations;
    fk.solve_batch(q, kRows, guesses, BatchGuesses::PerRow, results);
    fk.solve_batch(q, kRows, &home, BatchGuesses::WarmStart, results);
    fk.solve_batch(q, kRows, &home, BatchGuesses::One, rpy, results);
    for (const char* name : {"baseline", "avx2", "avx512"})
      if (const auto* kernels = detail::fk_lanes::fk_lane_kernels_named(name))
        detail::solve_batch(fk.model(), q, kRows, &home, BatchGuesses::One, fk.options(), results, kernels);
    checksum += results[pass % 3].residual_norm;
  }
  CHECK(counter.count() == 0);
  CHECK(std::isfinite(checksum));
  CHECK(results[0].status == Status::Ok);
  CHECK(results[3].status == Status::InvalidInput);
}
