// The sigma_min lane kernel (fk/sigma_lanes.hpp, used by ForwardKinematics::solve_batch): every lane
// it answers is detail::normalised_sigma_min bit for bit, with every kernel this CPU runs; the lanes
// the scalar code sends elsewhere (a split tridiagonal, the SVD fallback near a singularity, a
// rescaled or non-finite J) are left to the caller, mixed in one set of eight with ordinary lanes.
// The end-to-end check (solve_batch against solve, sigma_min included) is test_fk_lanes.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "fk/sigma_lanes.hpp"
#include "fk/solve_batch.hpp"
#include "fk_test_util.hpp"
#include "smallest_singular_value.hpp"

using namespace hexapod;
using detail::fk_lanes::kLanes;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

std::vector<const detail::fk_lanes::LaneKernels*> kernels_here() {
  std::vector<const detail::fk_lanes::LaneKernels*> out;
  for (const char* name : {"baseline", "avx2", "avx512"})
    if (const auto* k = detail::fk_lanes::fk_lane_kernels_named(name)) out.push_back(k);
  return out;
}

/// J_q_x of `platform` at T.
Matrix6d jacobian_at(const StewartPlatform& platform, const Pose& T) {
  Matrix6d J;
  REQUIRE(platform.jacobian(T, J) == Status::Ok);
  return J;
}

struct Tally {
  int answered = 0, left = 0, mismatches = 0;
};

/// Runs every kernel on `set` (up to eight J's; the rest of the lanes repeat the first); checks the
/// answered lanes' bits; `expect_answered[k]` < 0: either way, else whether lane k must be answered.
void run_set(const std::vector<Matrix6d>& set, double length, const std::vector<int>& expect_answered, Tally& tally) {
  REQUIRE(set.size() <= static_cast<std::size_t>(kLanes));
  detail::fk_lanes::Lanes J[6][6];
  for (int l = 0; l < kLanes; ++l)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) J[i][j].v[l] = set[l < static_cast<int>(set.size()) ? l : 0](i, j);
  for (const auto* newton : kernels_here()) {
    const auto& kernel = detail::fk_lanes::sigma_lane_kernel(*newton);
    detail::fk_lanes::Lanes sigma;
    bool answered[kLanes];
    kernel.sigma_min(J, 1.0 / length, sigma, answered);
    for (std::size_t k = 0; k < set.size(); ++k) {
      CAPTURE(std::string(newton->name));
      CAPTURE(k);
      if (expect_answered[k] >= 0) CHECK(answered[k] == (expect_answered[k] != 0));
      if (!answered[k]) {
        ++tally.left;
        continue;
      }
      ++tally.answered;
      const double expected = detail::normalised_sigma_min(set[k], length);
      if (!same_bits(sigma.v[k], expected)) {
        ++tally.mismatches;
        MESSAGE(newton->name << " lane " << k << ": " << sigma.v[k] << " vs " << expected);
      }
    }
  }
}

}  // namespace

TEST_CASE("sigma_min lanes: random hexapod poses and geometries, bit for bit the scalar normalised_sigma_min") {
  std::mt19937_64 rng(1512);
  const StewartPlatform industrial = fk_test::industrial_hexapod();
  Tally tally;
  const int sets = fk_test::samples(40);
  for (int n = 0; n < sets; ++n) {
    std::vector<Matrix6d> set;
    for (int l = 0; l < kLanes; ++l)
      set.push_back(jacobian_at(industrial, fk_test::random_pose(rng, fk_test::industrial_home(), 0.1, fk_test::deg(15))));
    run_set(set, industrial.characteristic_length(), std::vector<int>(kLanes, -1), tally);
  }
  // Nearly all of the industrial hexapod's Jacobians take the vector path (the rest, e.g. a Laguerre
  // iterate that lands within rounding of lambda, the scalar code: a few in a thousand).
  const int lanes_run = sets * kLanes * static_cast<int>(kernels_here().size());
  CHECK(tally.answered >= 0.97 * lanes_run);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 0; n < fk_test::samples(40); ++n) {  // random matrices of every conditioning
    std::vector<Matrix6d> set;
    for (int l = 0; l < kLanes; ++l) {
      Matrix6d A;
      for (int k = 0; k < 36; ++k) A.data()[k] = u(rng) + (k % 7 == 0 ? 2.0 * (l % 3) : 0.0);
      set.push_back(A);
    }
    run_set(set, 0.3 + 0.1 * (n % 5), std::vector<int>(kLanes, -1), tally);
  }
  CHECK(tally.mismatches == 0);
  CHECK(tally.left > 0);  // random matrices: left where the scalar code does something else
}

TEST_CASE("sigma_min lanes: split, near-singular, rescaled and non-finite lanes are left to the scalar code") {
  const StewartPlatform industrial = fk_test::industrial_hexapod();
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  const double length = type1.characteristic_length();
  std::mt19937_64 rng(3);
  const Pose ordinary = fk_test::random_pose(rng, type1.home_pose(), 0.05, fk_test::deg(5));
  Pose near_singular = type1.home_pose();  // rotated about z towards the singularity: kappa > 200
  double angle = 0.0;
  for (double a = 0.5; a < 3.2; a += 0.001) {
    near_singular.rotation = Eigen::AngleAxisd(a, Vector3d::UnitZ()).toRotationMatrix();
    Matrix6d J;
    if (type1.jacobian(near_singular, J) != Status::Ok) continue;
    Matrix6d scaled = J;
    scaled.rightCols<3>() /= length;
    const Vector6d s = Eigen::JacobiSVD<Matrix6d>(scaled).singularValues();
    if (s[0] / s[5] > 200.0 && s[0] / s[5] < 1e7) {
      angle = a;
      break;
    }
  }
  REQUIRE(angle > 0.0);
  Vector6d d;
  d << 0.9, 0.7, 0.5, 0.3, 0.8, 0.6;
  const Matrix6d diagonal = d.asDiagonal();  // J^T J diagonal: every off-diagonal splits
  Matrix6d not_finite = jacobian_at(type1, ordinary);
  not_finite(2, 4) = std::numeric_limits<double>::quiet_NaN();
  const Matrix6d good = jacobian_at(type1, ordinary);
  // Lane by lane: ordinary, split, near-singular (SVD), large (rescaled), symmetric home (exact pairs:
  // split), tiny, NaN, ordinary.
  const std::vector<Matrix6d> set = {good,        diagonal,   jacobian_at(type1, near_singular), good * 0x1p22,
                                     jacobian_at(type1, type1.home_pose()), good * 0x1p-24, not_finite,
                                     good * 0.75};
  Tally tally;
  run_set(set, length, {1, 0, 0, 0, 0, 0, 0, 1}, tally);
  CHECK(tally.mismatches == 0);
  // What the scalar code answers there (the caller's values for those lanes) is still right.
  CHECK(detail::normalised_sigma_min(diagonal, length) == doctest::Approx(std::min(0.5, 0.3 / length)).epsilon(1e-14));
  CHECK(std::isnan(detail::normalised_sigma_min(not_finite, length)));
}

TEST_CASE("solve_batch: symmetric hexapod at symmetric poses (split tridiagonals), as the scalar solve") {
  // The paper's type 1 at home and rotated about z: exact pairs of singular values, the lanes'
  // sigma_min from the scalar code; with random poses in between (the lanes' own).
  const StewartPlatform type1 = StewartPlatform::paper_type1();
  const ForwardKinematics fk(type1);
  std::mt19937_64 rng(9);
  std::vector<LegVector> q;
  std::vector<Pose> guesses;
  for (int k = 0; k < 40; ++k) {
    Pose T = type1.home_pose();
    if (k % 2) T = fk_test::random_pose(rng, T, 0.05, fk_test::deg(5));
    else T.rotation = Eigen::AngleAxisd(0.02 * k, Vector3d::UnitZ()).toRotationMatrix();
    LegVector lengths;
    REQUIRE(type1.inverse_kinematics(T, lengths) == Status::Ok);
    q.push_back(lengths);
    guesses.push_back(fk_test::random_pose(rng, T, 1e-3, 1e-3));
  }
  for (const auto* k : kernels_here()) {
    std::vector<FkResult> got(q.size());
    detail::solve_batch(fk.model(), q.data(), q.size(), guesses.data(), BatchGuesses::PerRow, fk.options(), got.data(), k);
    for (std::size_t r = 0; r < q.size(); ++r) {
      CAPTURE(std::string(k->name));
      CAPTURE(r);
      FkResult expected;
      fk.solve(q[r], guesses[r], expected);
      CHECK(got[r].status == expected.status);
      CHECK(same_bits(got[r].sigma_min, expected.sigma_min));
      CHECK(same_bits(got[r].residual_norm, expected.residual_norm));
    }
  }
}
