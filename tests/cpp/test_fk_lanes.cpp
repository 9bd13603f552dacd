// ForwardKinematics::solve_batch on SIMD lanes (fk/solve_batch.cpp, fk/newton_lanes.hpp): every row
// the same answer as the scalar solve, bit for bit, with every kernel this CPU runs, on random
// geometries and rows of every kind (reachable, unreachable, NaN, singular and far-off guesses,
// diverging and stalling solves, tight bounds).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fk/solve_batch.hpp"
#include "fk_test_util.hpp"

using namespace hexapod;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Empty when equal bit for bit, else what differs.
std::string difference(const FkResult& a, const FkResult& b) {
  std::string out;
  if (a.status != b.status) out += " status " + std::string(to_string(a.status)) + " vs " + to_string(b.status);
  if (a.iterations != b.iterations) out += " iterations " + std::to_string(a.iterations) + " vs " + std::to_string(b.iterations);
  if (a.evaluations != b.evaluations) out += " evaluations";
  if (!same_bits(a.residual_norm, b.residual_norm)) out += " residual_norm";
  if (!same_bits(a.sigma_min, b.sigma_min)) out += " sigma_min";
  for (int i = 0; i < 3; ++i) {
    if (!same_bits(a.T_base_platform.translation[i], b.T_base_platform.translation[i])) out += " translation";
    for (int j = 0; j < 3; ++j)
      if (!same_bits(a.T_base_platform.rotation(i, j), b.T_base_platform.rotation(i, j))) out += " rotation";
  }
  return out;
}

/// A random 6-6: base joints near radius 1 (z within +-0.15 unless planar), platform joints near
/// radius 0.6, random sensor offsets; home about 1 above the base.
StewartPlatform random_platform(std::mt19937_64& rng, bool planar) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  StewartGeometry g;
  for (int i = 0; i < kNumLegs; ++i) {
    const double a = (i / 2) * 2.0943951023931953 + (i % 2 ? 0.35 : -0.35) + 0.15 * u(rng);
    const double c = (i / 2) * 2.0943951023931953 + (i % 2 ? 1.35 : -1.35) + 0.15 * u(rng);
    const double rb = 1.0 + 0.2 * u(rng), rp = 0.6 + 0.15 * u(rng);
    g.base_anchors.col(i) << rb * std::cos(a), rb * std::sin(a), planar ? 0.0 : 0.15 * u(rng);
    g.platform_anchors.col(i) << rp * std::cos(c), rp * std::sin(c), planar ? 0.0 : 0.1 * u(rng);
    g.length_offsets[i] = planar ? 0.0 : 0.01 * u(rng);
  }
  g.min_length = 0.5;
  g.max_length = 2.2;
  return StewartPlatform(g);
}

Pose home_of(const StewartPlatform&) {
  Pose T;
  T.translation << 0.0, 0.0, 1.1;
  return T;
}

/// Rows of every kind, chosen by k % 10; `guesses` gets one guess per row.
void make_rows(const StewartPlatform& platform, std::mt19937_64& rng, int count, std::vector<LegVector>& lengths,
               std::vector<Pose>& guesses) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Pose home = home_of(platform);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < count; ++k) {
    LegVector q = LegVector::Constant(1.2);
    Pose guess = home;
    const Pose near = fk_test::random_pose(rng, home, 0.25, fk_test::deg(20));
    const Pose far = fk_test::random_pose(rng, home, 0.6, fk_test::deg(80));
    (void)platform.inverse_kinematics(near, q);  // out of stroke: q is still written
    switch (k % 10) {
      case 0: case 1: case 2: break;                               // reachable, cold from home
      case 3: guess = far; break;                                   // a far-off guess
      case 4: (void)platform.inverse_kinematics(far, q); break;     // far from home, maybe out of stroke
      case 5: q[k % 6] = nan; break;                                 // NaN row
      case 6: q *= 1.6; break;                                       // beyond the stroke / no real solution
      case 7: guess.translation.z() = 0.0; break;                    // struts (nearly) horizontal: singular
      case 8:                                                        // random lengths: often no solution
        for (int i = 0; i < kNumLegs; ++i) q[i] = 0.5 + 1.7 * u(rng);
        break;
      default: guess = fk_test::random_pose(rng, near, 0.01, 0.01); break;  // a warm guess
    }
    lengths.push_back(q);
    guesses.push_back(guess);
  }
}

std::vector<FkOptions> option_sets() {
  std::vector<FkOptions> sets(8);
  sets[1].compute_sigma_min = false;
  sets[2].max_iterations = 3;
  sets[3].check_stroke = false;
  sets[4].residual_tolerance = 0.0;  // never converged by the residual: every solve ends on a stall
  sets[5].step_tolerance = 1e-4;      // stalls early, accepted or not
  sets[5].accept_tolerance = 1e-6;
  sets[6].near_singular_sigma = 0.3;  // NearSingular answers
  sets[7].max_evaluations = 7;
  sets[7].check_stroke = false;
  return sets;
}

/// The scalar reference, row by row.
std::vector<FkResult> scalar(const ForwardKinematics& fk, const std::vector<LegVector>& q, const std::vector<Pose>& g,
                             bool per_row, const FkOptions& o) {
  std::vector<FkResult> out(q.size());
  for (std::size_t k = 0; k < q.size(); ++k) fk.solve(q[k], per_row ? g[k] : g[0], o, out[k]);
  return out;
}

std::vector<const detail::fk_lanes::LaneKernels*> kernels_here() {
  std::vector<const detail::fk_lanes::LaneKernels*> out;
  for (const char* name : {"baseline", "avx2", "avx512"})
    if (const auto* k = detail::fk_lanes::fk_lane_kernels_named(name)) out.push_back(k);
  return out;
}

}  // namespace

TEST_CASE("solve_batch on lanes: every row bit for bit the scalar solve, every kernel, random geometries") {
  // x86-64 without HEXAPOD_NATIVE: the lanes are built in; elsewhere solve_batch is the scalar loop.
  if (!detail::lanes_support(FkOptions{})) MESSAGE("this build has no FK lanes: the scalar loop is compared with itself");
  const auto kernels = kernels_here();
  MESSAGE("kernels on this CPU: " << kernels.size() << ", chosen: " << std::string(detail::fk_lanes::fk_lane_kernels().name));
  std::mt19937_64 rng(15);
  const int geometries = fk_test::samples(10), rows = 70;
  const std::vector<FkOptions> sets = option_sets();
  int compared = 0, mismatches = 0, statuses[8] = {};
  for (int n = 0; n < geometries; ++n) {
    const StewartPlatform platform = random_platform(rng, n % 3 == 0);
    const ForwardKinematics fk(platform);
    std::vector<LegVector> q;
    std::vector<Pose> g;
    make_rows(platform, rng, rows, q, g);
    for (const FkOptions& o : sets)
      for (const bool per_row : {false, true}) {
        const std::vector<FkResult> expected = scalar(fk, q, g, per_row, o);
        for (const auto* k : kernels) {
          std::vector<FkResult> got(q.size());
          detail::solve_batch(fk.model(), q.data(), q.size(), g.data(),
                              per_row ? BatchGuesses::PerRow : BatchGuesses::One, o, got.data(), k);
          for (std::size_t r = 0; r < q.size(); ++r) {
            const std::string d = difference(got[r], expected[r]);
            ++compared;
            if (!d.empty() && ++mismatches <= 10)
              MESSAGE(std::string(k->name) << ", geometry " << n << ", row " << r << ":" << d);
          }
        }
        for (const FkResult& r : expected) ++statuses[static_cast<int>(r.status) + 3];
      }
  }
  CHECK(mismatches == 0);
  // Every outcome the rows are built to reach is reached.
  for (const Status s : {Status::Ok, Status::MaxIterations, Status::NearSingular, Status::InvalidInput,
                         Status::Unreachable, Status::SingularJacobian}) {
    CAPTURE(to_string(s));
    CHECK(statuses[static_cast<int>(s) + 3] > 0);
  }
  MESSAGE(compared << " rows compared");
}

TEST_CASE("solve_batch: warm start, other formulations and the public entry point match the scalar loop") {
  const StewartPlatform platform = StewartPlatform::paper_type1();
  std::mt19937_64 rng(7);
  std::vector<LegVector> q;
  std::vector<Pose> trajectory;
  Pose T = platform.home_pose();
  for (int k = 0; k < 40; ++k) {  // a trajectory with a NaN reading in it
    T = fk_test::random_pose(rng, T, 0.5, 0.01);
    LegVector lengths;
    (void)platform.inverse_kinematics(T, lengths);
    if (k == 17) lengths[2] = std::numeric_limits<double>::quiet_NaN();
    q.push_back(lengths);
    trajectory.push_back(T);
  }
  for (const Formulation f : {Formulation::LengthSO3, Formulation::SquaredRpy}) {
    FkOptions o;
    o.formulation = f;
    const ForwardKinematics fk(platform, o);
    std::vector<FkResult> warm(q.size()), cold(q.size()), per_row(q.size());
    const Pose home = platform.home_pose();
    fk.solve_batch(q.data(), q.size(), &home, BatchGuesses::WarmStart, warm.data());
    fk.solve_batch(q.data(), q.size(), &home, BatchGuesses::One, cold.data());
    fk.solve_batch(q.data(), q.size(), trajectory.data(), BatchGuesses::PerRow, per_row.data());
    Pose previous = home;
    for (std::size_t k = 0; k < q.size(); ++k) {
      CAPTURE(k);
      FkResult r;
      fk.solve(q[k], previous, r);
      CHECK(difference(warm[k], r).empty());
      previous = has_answer(r.status) ? r.T_base_platform : previous;
      fk.solve(q[k], home, r);
      CHECK(difference(cold[k], r).empty());
      fk.solve(q[k], trajectory[k], r);
      CHECK(difference(per_row[k], r).empty());
    }
    CHECK(warm[17].status == Status::InvalidInput);
  }
  const ForwardKinematics fk(platform);
  fk.solve_batch(nullptr, 0, nullptr, BatchGuesses::One, nullptr);  // an empty batch reads nothing
}
