// Tracking: trajectories, predictors, the tracker on movements A and B, bad input, guideways.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdlib>
#include <random>

#include <hexapod/hexapod.hpp>

using namespace hexapod;

namespace {
int samples(int fallback) {
  const char* env = std::getenv("HEXAPOD_TEST_SAMPLES");
  return env ? std::max(1, std::atoi(env)) : fallback;
}
LegVector lengths_of(const StewartPlatform& s, const Pose& T) {
  LegVector q;
  s.inverse_kinematics(T, q);
  return q;
}
}  // namespace

TEST_CASE("trajectories A and B follow eqs. 20-21 in degrees") {
  const Vector6d a0 = paper_trajectory_xyz_rpy_deg(PaperTrajectory::A, 0.0);
  CHECK(a0[0] == doctest::Approx(0.0));
  CHECK(a0[1] == doctest::Approx(2.2));
  CHECK(a0[2] == doctest::Approx(7.0));
  CHECK(a0[3] == doctest::Approx(0.0));
  CHECK(a0[4] == doctest::Approx(5.0));
  CHECK(a0[5] == doctest::Approx(15.0 * std::atan(-4.0)));
  const Vector6d b1 = paper_trajectory_xyz_rpy_deg(PaperTrajectory::B, 1.0);
  CHECK(b1[2] == doctest::Approx(8.0 + 3.0 * std::sin(2.0)));
  CHECK(b1[3] == doctest::Approx(55.0 * std::sin(1.8)));
  CHECK(b1[4] == doctest::Approx(30.0 * std::sin(0.5) + 5.0 * std::cos(4.0)));
  const Pose T = trajectory_b(1.0);
  const Vector6d back = xyz_rpy_from_pose(T);
  CHECK(back[3] == doctest::Approx(b1[3] * M_PI / 180.0));
  CHECK(sample_paper_trajectory(PaperTrajectory::A).size() == 4001);
  CHECK_THROWS_AS(sample_paper_trajectory(PaperTrajectory::A, 0.0), InvalidGeometry);
  CHECK(coordinate_error_deg(T, T).norm() == 0.0);
}

TEST_CASE("predictors: coefficients and exactness on SO(3)") {
  const Eigen::Vector3d c24 = predictor_coefficients(Predictor::Midpoint);
  CHECK(c24[0] == doctest::Approx(1.25));
  CHECK(c24[1] == doctest::Approx(0.5));
  CHECK(c24[2] == doctest::Approx(-0.75));
  CHECK(predictor_coefficients(Predictor::Quadratic)[1] == doctest::Approx(-3.0));
  // Constant twist: every predictor but Previous is exact; Quadratic also for constant acceleration.
  Vector6d v;
  v << 0.01, -0.02, 0.005, 0.003, -0.002, 0.004;
  PoseHistory h;
  Pose p = pose_from_xyz_rpy((Vector6d() << 1, 2, 7, 0.3, -0.2, 0.5).finished());
  h.reset(p);
  for (int k = 0; k < 3; ++k) h.push(p = retract(p, v));
  const Pose expected = retract(p, v);
  for (Predictor pr : {Predictor::Linear, Predictor::Skip, Predictor::Midpoint, Predictor::Quadratic})
    CHECK(pose_error(predict(pr, h), expected).norm() < 1e-12);
  const Pose previous = predict(Predictor::Previous, h);  // exactly the newest pose (R R^T of a
  CHECK(previous.rotation == p.rotation);                  // product is not exactly symmetric, so
  CHECK(previous.translation == p.translation);            // pose_error(p, p) may be ~1e-17)
  CHECK(pose_error(predict(Predictor::Linear, h, 3), retract(p, 3.0 * v)).norm() < 1e-12);
  // Constant acceleration along x: quadratic exact, linear off by a * T^2.
  PoseHistory g;
  auto at = [](double t) { Pose q; q.translation.x() = 0.5 * 4.0 * t * t; return q; };
  g.reset(at(0));
  g.push(at(1));
  g.push(at(2));
  CHECK(std::abs(predict(Predictor::Quadratic, g).translation.x() - at(3).translation.x()) < 1e-12);
  CHECK(std::abs(predict(Predictor::Linear, g).translation.x() - at(3).translation.x()) == doctest::Approx(4.0));
}

TEST_CASE("movement A: every predictor tracks to 1e-12 with status ok") {
  const StewartPlatform s = division_point_hexapod();
  const std::vector<Pose> truth = sample_paper_trajectory(PaperTrajectory::A);
  for (int p = 0; p < kNumPredictors; ++p) {
    TrackerOptions o;
    o.predictor = static_cast<Predictor>(p);
    const TrackingRun run = simulate_tracking(s, truth, kPaperPeriod, o);
    INFO("predictor " << to_string(o.predictor));
    if (o.predictor != Predictor::Previous) CHECK(run.max_error <= 1e-12);
    CHECK(run.max_error <= 1e-11);
    CHECK(run.flagged == 0);
  }
}

TEST_CASE("movement B: the naive start leaves the branch; predictors and the guard do not") {
  const StewartPlatform s = division_point_hexapod();
  const std::vector<Pose> truth = sample_paper_trajectory(PaperTrajectory::B);
  TrackerOptions naive;
  naive.predictor = Predictor::Previous;
  naive.guard_branch = false;
  naive.latch_branch_jump = false;
  const TrackingRun lost = simulate_tracking(s, truth, kPaperPeriod, naive);
  CHECK(lost.wrong > 100);        // it does leave the true branch (the reason for this work)
  CHECK(lost.silent_wrong > 100);  // and without the latch most of it is silent
  naive.latch_branch_jump = true;  // the latch turns every wrong cycle after the detection into a flag
  const TrackingRun latched = simulate_tracking(s, truth, kPaperPeriod, naive);
  CHECK(latched.silent_wrong <= 2);  // the cycles between leaving the branch and the detection
  CHECK(latched.wrong > 100);
  for (int guard = 0; guard < 2; ++guard)
    for (int p = 0; p < kNumPredictors; ++p) {
      TrackerOptions o;
      o.predictor = static_cast<Predictor>(p);
      o.guard_branch = guard != 0;
      if (o.predictor == Predictor::Previous && !o.guard_branch) continue;
      const TrackingRun run = simulate_tracking(s, truth, kPaperPeriod, o);
      INFO("predictor " << to_string(o.predictor) << " guard " << guard);
      CHECK(run.max_error < 1e-6);
      CHECK(run.silent_wrong == 0);
      CHECK(run.flagged > 0);   // the division points are flagged near-singular
      CHECK(run.flagged < 50);
      CHECK(run.max_iterations <= o.max_solves * o.max_iterations);
    }
}

TEST_CASE("bad input: NaN, out of stroke, jump, stalled sensor; recovery") {
  const StewartPlatform s = division_point_hexapod();
  const std::vector<Pose> truth = sample_paper_trajectory(PaperTrajectory::A, kPaperPeriod, 0.5);
  StewartTracker tracker(s, truth[0]);
  TrackResult r;
  std::size_t k = 1;
  for (; k < 100; ++k) REQUIRE(tracker.update(lengths_of(s, truth[k]), r) == TrackStatus::Ok);
  const Pose held = r.T_base_platform;
  LegVector bad = lengths_of(s, truth[k]);
  bad[2] = std::nan("");
  CHECK(tracker.update(bad, r) == TrackStatus::InvalidInput);
  // Held bit for bit (pose_error(T, T) is only zero to rounding: R R^T is not exactly symmetric).
  CHECK((r.T_base_platform.matrix() - held.matrix()).norm() == 0.0);
  ++k;
  bad = lengths_of(s, truth[k]);
  bad[0] = s.max_length() + 1.0;
  CHECK(tracker.update(bad, r) == TrackStatus::OutOfStroke);
  ++k;
  bad = lengths_of(s, truth[k]);
  bad[4] += 3.0;  // far more than 5% of the stroke per cycle, even after two missed cycles
  CHECK(tracker.update(bad, r) == TrackStatus::LengthJump);
  CHECK(!has_answer(r.status));
  ++k;
  // Good lengths return (three cycles missed): the tracker extrapolates across the gap.
  CHECK(tracker.update(lengths_of(s, truth[k]), r) == TrackStatus::Ok);
  CHECK(coordinate_error_deg(r.T_base_platform, truth[k]).cwiseAbs().maxCoeff() < 1e-10);
  // Stalled sensor: the same lengths again while moving.
  const LegVector frozen = lengths_of(s, truth[k]);
  for (int j = 0; j < 5; ++j) CHECK(tracker.update(frozen, r) == TrackStatus::Stalled);
  k += 6;
  CHECK(tracker.update(lengths_of(s, truth[k]), r) == TrackStatus::Ok);
  CHECK(coordinate_error_deg(r.T_base_platform, truth[k]).cwiseAbs().maxCoeff() < 1e-10);
  for (++k; k < truth.size(); ++k) REQUIRE(tracker.update(lengths_of(s, truth[k]), r) == TrackStatus::Ok);
  // At rest, repeated lengths are fine.
  StewartTracker rest(s, truth[0]);
  for (int j = 0; j < 10; ++j) CHECK(rest.update(lengths_of(s, truth[0]), r) == TrackStatus::Ok);
  // Options are validated on the set-up path.
  TrackerOptions o;
  o.max_iterations = 0;
  CHECK_THROWS_WITH_AS(StewartTracker(s, truth[0], o), doctest::Contains("max_iterations"), InvalidGeometry);
  o = TrackerOptions{};
  o.monitor_predictor = Predictor::Previous;
  CHECK_THROWS_AS(StewartTracker(s, truth[0], o), InvalidGeometry);
}

TEST_CASE("latched branch jump stays until reset") {
  const StewartPlatform s = division_point_hexapod();
  const std::vector<Pose> truth = sample_paper_trajectory(PaperTrajectory::A, kPaperPeriod, 0.2);
  StewartTracker tracker(s, truth[0]);
  TrackResult r;
  for (std::size_t k = 1; k < 50; ++k) tracker.update(lengths_of(s, truth[k]), r);
  // Lengths of a pose 3 mm off the motion (within the jump limit): the answer disagrees with it.
  Vector6d off = Vector6d::Zero();
  off[2] = 3e-3;
  CHECK(tracker.update(lengths_of(s, retract(truth[50], off)), r) == TrackStatus::BranchJump);
  CHECK(tracker.update(lengths_of(s, truth[51]), r) == TrackStatus::BranchJump);
  tracker.reset(truth[51]);
  for (std::size_t k = 52; k < 60; ++k) CHECK(tracker.update(lengths_of(s, truth[k]), r) == TrackStatus::Ok);
}

TEST_CASE("guideway tracker follows a motion of the paper's type-2 hexapod") {
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  const Pose home = g.home_pose();
  const int n = samples(1000);
  auto motion = [&](double t) {
    Vector6d v;
    v << 3.0 * std::sin(2.0 * t), 2.0 * std::cos(1.5 * t) - 2.0, 2.0 * std::sin(t), 0.05 * std::sin(1.3 * t),
        0.04 * std::sin(0.7 * t), 0.1 * std::sin(t);
    return retract(home, v);
  };
  GuidewayTracker tracker(g, motion(0.0));
  TrackResult r;
  double worst = 0.0;
  for (int k = 1; k <= n; ++k) {
    const Pose T = motion(1e-3 * k);
    LegVector sl;
    REQUIRE(g.inverse_kinematics(T, sl) == Status::Ok);
    CHECK(tracker.update(sl, r) == TrackStatus::Ok);
    worst = std::max(worst, pose_error(r.T_base_platform, T).norm());
  }
  CHECK(worst < 1e-10);
  LegVector bad = LegVector::Constant(0.5);
  bad[1] = 1.5;
  CHECK(tracker.update(bad, r) == TrackStatus::OutOfStroke);
}

TEST_CASE("sigma_min estimate: an upper bound close to the SVD value along A and B") {
  const StewartPlatform s = division_point_hexapod();
  for (PaperTrajectory which : {PaperTrajectory::A, PaperTrajectory::B}) {
    const std::vector<Pose> truth = sample_paper_trajectory(which);
    StewartTracker tracker(s, truth[0]);
    TrackResult r;
    double worst_ratio = 1.0, lowest_ratio = 1.0;
    for (std::size_t k = 1; k < truth.size(); ++k) {
      tracker.update(lengths_of(s, truth[k]), r);
      Matrix6d J;
      s.jacobian(r.T_base_platform, J);
      const double exact = kinematic_metrics(J, s.characteristic_length()).sigma_min;
      if (k > 20) worst_ratio = std::max(worst_ratio, r.sigma_min / exact);
      lowest_ratio = std::min(lowest_ratio, r.sigma_min / exact);
    }
    // J is that of the last Newton iterate, one step (about 1e-9) from the answer: at most a hair below.
    CHECK(lowest_ratio > 1.0 - 1e-4);
    INFO("worst ratio " << worst_ratio);
    CHECK(worst_ratio < 1.15);         // warm start keeps it within 15% (measured: 5%)
  }
}

TEST_CASE("a tracker refuses a non-rigid start or reset pose") {
  const StewartPlatform platform = industrial_hexapod();
  Pose bad = industrial_home();
  bad.rotation(0, 0) = 2.0;
  CHECK_THROWS_WITH_AS(StewartTracker(platform, bad), doctest::Contains("initial_pose is not a rigid pose"),
                       InvalidGeometry);
  StewartTracker tracker(platform, industrial_home());
  CHECK_FALSE(tracker.reset(bad));
  Pose nan_pose = industrial_home();
  nan_pose.translation.x() = std::nan("");
  CHECK_FALSE(tracker.reset(nan_pose));
  CHECK(tracker.reset(industrial_home()));
  LegVector q;
  platform.inverse_kinematics(industrial_home(), q);
  TrackResult out;
  CHECK(tracker.update(q, out) == TrackStatus::Ok);  // the refused resets left a usable state
  CHECK(pose_error(out.T_base_platform, industrial_home()).norm() < 1e-12);
}

TEST_CASE("simulate_tracking runs the guideway tracker: the same answers as the tracker by hand") {
  const GuidewayHexapod g = GuidewayHexapod::paper_type2();
  const Pose home = g.home_pose();
  std::vector<Pose> truth;
  for (int k = 0; k <= 300; ++k) {
    Vector6d v;
    const double t = 1e-3 * k;
    v << 3.0 * std::sin(2.0 * t), 2.0 * std::cos(1.5 * t) - 2.0, 2.0 * std::sin(t), 0.05 * std::sin(1.3 * t),
        0.04 * std::sin(0.7 * t), 0.5 * t;
    truth.push_back(retract(home, v));
  }
  const TrackingRun run = simulate_tracking(g, truth, 1e-3);
  REQUIRE(run.time.size() == truth.size() - 1);
  CHECK(run.max_error < 1e-9);
  CHECK(run.flagged == 0);
  CHECK(run.wrong == 0);
  GuidewayTracker tracker(g, truth[0]);
  TrackResult r;
  for (std::size_t k = 1; k < truth.size(); ++k) {
    LegVector s;
    REQUIRE(g.inverse_kinematics(truth[k], s) == Status::Ok);
    tracker.update(s, r);
    CHECK(pose_error(r.T_base_platform, run.estimate[k - 1]).norm() < 1e-15);  // same loop (log map rounding)
  }
  std::vector<Pose> off = {home, home};
  off[1].translation.z() += 100.0;  // every slider beyond its guideway
  CHECK_THROWS_AS(simulate_tracking(g, off, 1e-3), InvalidGeometry);
  CHECK_THROWS_AS(simulate_tracking(g, std::vector<Pose>{home}, 1e-3), InvalidGeometry);
}
