#pragma once
// Solver options from fuzz bytes: formulation and algorithm (one value of each out of range) and,
// one time in two, fuzzed bounds and tolerances (also negative or hostile).
#include "fuzz_input.hpp"
#include "hexapod/fk/options.hpp"
#include "hexapod/tracking/tracker.hpp"

namespace hexapod::fuzz {

/// FK options for ForwardKinematics and GuidewayForwardKinematics.
inline FkOptions make_fk_options(FuzzInput& in) {
  FkOptions o;
  o.formulation = static_cast<Formulation>(in.byte() % (kNumFormulations + 1));  // one out of range
  o.algorithm = static_cast<Algorithm>(in.byte() % (kNumAlgorithms + 1));
  if (in.byte() & 1) {  // non-default bounds and tolerances, sometimes hostile
    o.max_iterations = static_cast<int>(in.byte()) - 8;
    o.max_evaluations = static_cast<int>(in.u16() % 20000) - 8;
    o.residual_tolerance = in.log_number(1e-16, 1e-3);
    o.step_tolerance = in.log_number(1e-18, 1e-6);
    o.accept_tolerance = in.log_number(1e-12, 1e-3);
    o.near_singular_sigma = in.log_number(1e-12, 1e-1);
    o.check_stroke = in.byte() & 1;
    o.compute_sigma_min = in.byte() & 1;
  }
  return o;
}

/// Tracker options for StewartTracker and GuidewayTracker, one time in two fuzzed (also out of
/// range); `measurement_unit` scales max_measurement_step (lengths vs slider parameters).
inline TrackerOptions make_tracker_options(FuzzInput& in, double measurement_unit) {
  TrackerOptions o;
  if (in.byte() & 1) {
    o.predictor = static_cast<Predictor>(in.byte() % 6);  // 5: out of range
    o.monitor_predictor = static_cast<Predictor>(in.byte() % 6);
    o.guard_branch = in.byte() & 1;
    o.latch_branch_jump = in.byte() & 1;
    o.max_iterations = static_cast<int>(in.byte() % 20) - 2;
    o.max_solves = static_cast<int>(in.byte() % 8) - 1;
    o.near_singular_sigma = in.log_number(1e-9, 1e-1);
    o.agreement_ratio = in.number(-0.1, 2.0);
    o.agreement_floor = in.log_number(1e-9, 1e-2);
    o.max_measurement_step = in.byte() & 1 ? in.number(0.0, 1.0) * measurement_unit : o.max_measurement_step;
    o.max_gap = static_cast<int>(in.byte() % 20) - 2;
    o.sigma_iterations = static_cast<int>(in.byte() % 5) - 1;
  }
  return o;
}

}  // namespace hexapod::fuzz
