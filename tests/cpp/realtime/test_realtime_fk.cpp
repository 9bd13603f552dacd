// Forward kinematics: every formulation x algorithm, and the guideway FK, allocate nothing per solve.
#include <doctest/doctest.h>

#include <hexapod/hexapod.hpp>

#include "alloc_counter.hpp"

using namespace hexapod;

TEST_CASE("forward kinematics solves do not allocate") {
  const StewartPlatform stewart = StewartPlatform::paper_type1();
  const Pose home = stewart.home_pose();
  const ForwardKinematics fk(stewart);
  FkOptions options[kNumFormulations * kNumAlgorithms];
  for (int f = 0; f < kNumFormulations; ++f)
    for (int a = 0; a < kNumAlgorithms; ++a) {
      FkOptions& o = options[f * kNumAlgorithms + a];
      o.formulation = static_cast<Formulation>(f);
      o.algorithm = static_cast<Algorithm>(a);
      o.max_evaluations = 3000;
    }
  FkResult result;
  double checksum = 0.0;
  int answered = 0;
  constexpr int kCalls = 5000;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCalls; ++k) {
    Vector6d twist;
    twist << 1e-2 * (k % 17), -1e-2 * (k % 13), 1e-2 * (k % 7), 1e-3 * (k % 5), 1e-3 * (k % 3), -1e-3 * (k % 11);
    const Pose truth = retract(home, twist);
    LegVector q;
    stewart.inverse_kinematics(truth, q);
    answered += has_answer(fk.solve(q, home, result));
    checksum += result.residual_norm;
    // Every other combination on a subset (the slow minimisers dominate the run time).
    if (k % 50 == 0)
      for (const FkOptions& o : options) {
        fk.solve(q, home, o, result);
        checksum += result.iterations;
      }
    // Bad input paths too.
    LegVector bad = q;
    bad[k % 6] = -1.0;
    answered += has_answer(fk.solve(bad, home, result));
  }
  CHECK(counter.count() == 0);
  CHECK(answered == kCalls);
  CHECK(std::isfinite(checksum));
}

TEST_CASE("guideway forward kinematics does not allocate") {
  const GuidewayHexapod hexapod = GuidewayHexapod::paper_type2();
  const GuidewayForwardKinematics fk(hexapod);
  const Pose home = hexapod.home_pose();
  FkOptions canonical;
  canonical.formulation = Formulation::Canonical;
  FkResult result;
  int ok = 0;
  constexpr int kCalls = 5000;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCalls; ++k) {
    Vector6d twist;
    twist << 1e-2 * (k % 17), -1e-2 * (k % 13), 1e-2 * (k % 7), 1e-3 * (k % 5), 1e-3 * (k % 3), -1e-3 * (k % 11);
    LegVector s;
    hexapod.inverse_kinematics(retract(home, twist), s);
    ok += fk.solve(s, home, result) == Status::Ok;
    fk.solve(s, home, canonical, result);  // Unsupported or Ok, never allocating
  }
  CHECK(counter.count() == 0);
  CHECK(ok == kCalls);
}
