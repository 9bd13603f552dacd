// The path tracker's eight-lane kernels (every instruction set this CPU runs) against the scalar
// Study system, and track_paths against track_path: a path's result must not depend on the lane it
// ran in or on the paths beside it.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <iterator>
#include <vector>

#include "hexapod/all_solutions/homotopy.hpp"
#include "all_solutions/path_tracker_internal.hpp"
#include "all_solutions/reference_solutions.hpp"

using namespace hexapod::all_solutions;
using hexapod::test::real_target;

namespace {

StudyParameters along(const StudyParameters& start, const StudyParameters& target, Complex tau) {
  StudyParameters P;
  for (int i = 0; i < 6; ++i) {
    P.base[i] = start.base[i] + tau * (target.base[i] - start.base[i]);
    P.platform[i] = start.platform[i] + tau * (target.platform[i] - start.platform[i]);
    P.length_sq[i] = start.length_sq[i] + tau * (target.length_sq[i] - start.length_sq[i]);
  }
  return P;
}

Complex tau(double s, Complex gamma) { return s / (s + gamma * (1.0 - s)); }

// The kernels of every instruction set built in that this CPU runs.
std::vector<const detail::LaneKernels*> runnable_kernels() {
  std::vector<const detail::LaneKernels*> kernels;
  for (const char* name : {"baseline", "avx2", "avx512"})
    if (const detail::LaneKernels* k = detail::lane_kernels_named(name)) kernels.push_back(k);
  return kernels;
}

StudyVector lane(const detail::StudyLanes& x, int l) {
  StudyVector y;
  for (int k = 0; k < 8; ++k) y[k] = Complex(x[k].re[l], x[k].im[l]);
  return y;
}

}  // namespace

TEST_CASE("lane kernel: Newton step and tangent of every lane agree with the scalar system") {
  // The scalar reference: evaluate_with_jacobian, solve_linear, dF/ds by central differences.
  const StartSystem& S = stored_start_system();
  const StudyParameters target = real_target(S.parameters);
  const Complex gamma = std::polar(1.0, 2.0);
  const detail::LaneHomotopy H = detail::lane_homotopy(S.parameters, target, S.chart, gamma);
  std::mt19937 rng(11);
  std::normal_distribution<double> n;
  detail::StudyLanes x;
  detail::Lanes s;
  for (int l = 0; l < detail::kLanes; ++l) {
    s[l] = l / 7.0;  // both ends of the homotopy included
    for (int k = 0; k < 8; ++k) {
      x[k].re[l] = n(rng);
      x[k].im[l] = n(rng);
    }
  }
  {
    // Lane 3: the kernel's first pivot candidate vanishes. It eliminates the chart row first (pivot
    // a_q, the largest chart entry), then takes leg 1's row as the first pivot row and g0 as the first
    // unknown: that entry, J(leg 1, g0) - J(leg 1, x_q) a_g0 / a_q, is affine in g0; make it zero.
    const int l = 3;
    const StudyParameters P = along(S.parameters, target, tau(s[l], gamma));
    int q = 0;
    for (int k = 1; k < 8; ++k)
      if (std::abs(S.chart[k]) > std::abs(S.chart[q])) q = k;
    REQUIRE(q != 4);
    StudyVector xl = lane(x, l);
    auto first_pivot = [&](Complex g0) {
      xl[4] = g0;
      StudyVector F;
      StudyMatrix J;
      evaluate_with_jacobian(P, S.chart, xl, F, J);
      return J(1, 4) - J(1, q) * S.chart[4] / S.chart[q];
    };
    const Complex at0 = first_pivot(0.0), at1 = first_pivot(1.0);
    const Complex g0 = -at0 / (at1 - at0);
    CHECK(std::abs(first_pivot(g0)) < 1e-12);
    x[4].re[l] = g0.real();
    x[4].im[l] = g0.imag();
  }
  const auto kernels = runnable_kernels();
  REQUIRE(!kernels.empty());
  CHECK(kernels.front()->name == std::string("baseline"));
  CHECK(std::string(path_tracker_kernels()) == detail::lane_kernels().instructions);
  CHECK(detail::lane_kernels_named("sse9") == nullptr);
  for (const detail::LaneKernels* kernel : kernels) {
    CAPTURE(kernel->name);
    detail::LaneStep out;
    kernel->step(H, x, s, out);
    for (int l = 0; l < detail::kLanes; ++l) {
      CAPTURE(l);
      const StudyVector xl = lane(x, l);
      const StudyParameters P = along(S.parameters, target, tau(s[l], gamma));
      StudyVector F;
      StudyMatrix J;
      evaluate_with_jacobian(P, S.chart, xl, F, J);
      StudyMatrix J2 = J;
      StudyVector dx = -F;
      REQUIRE(solve_linear(J2, dx));
      const StudyVector x_next = lane(out.x_next, l);
      CHECK((x_next - (xl + dx)).norm() <= 1e-11 * dx.norm());
      CHECK(out.relative[l] == doctest::Approx(dx.norm() / (1.0 + x_next.norm())).epsilon(1e-10));
      // dF/ds by central differences in s (tau is analytic in s on [0, 1]).
      const double h = 1e-6;
      const double s_minus = s[l] - h, s_plus = s[l] + h;
      const StudyVector F_s = (evaluate(along(S.parameters, target, tau(s_plus, gamma)), S.chart, xl) -
                               evaluate(along(S.parameters, target, tau(s_minus, gamma)), S.chart, xl)) /
                              (s_plus - s_minus);
      StudyVector v = -F_s;
      J2 = J;
      REQUIRE(solve_linear(J2, v));
      CHECK((lane(out.v, l) - v).norm() <= 1e-7 * (1.0 + v.norm()));
    }
  }
}

TEST_CASE("lane kernel: a singular or non-finite lane is flagged and leaves the others alone") {
  const StartSystem& S = stored_start_system();
  const detail::LaneHomotopy H = detail::lane_homotopy(S.parameters, real_target(S.parameters), S.chart, 1.0);
  detail::StudyLanes x;
  detail::Lanes s{};
  for (int l = 0; l < detail::kLanes; ++l)
    for (int k = 0; k < 8; ++k) x[k].re[l] = x[k].im[l] = 0.0;
  for (int k = 0; k < 8; ++k) {  // lane 0: a start solution; lane 1: x = 0 (F_x = chart row only)
    x[k].re[0] = S.solutions[0][k].real();
    x[k].im[0] = S.solutions[0][k].imag();
  }
  x[3].re[2] = std::numeric_limits<double>::quiet_NaN();  // lane 2: NaN
  x[5].im[3] = std::numeric_limits<double>::infinity();   // lane 3: Inf
  for (const detail::LaneKernels* kernel : runnable_kernels()) {
    CAPTURE(kernel->name);
    detail::LaneStep out;
    kernel->step(H, x, s, out);
    CHECK(out.relative[0] < 1e-12);  // a solution of the start system: no correction
    for (int l = 1; l < 4; ++l) CHECK(out.relative[l] == std::numeric_limits<double>::infinity());
  }
}

TEST_CASE("Hermite predictor weights: exact for polynomials of degree 2m - 1 through m points") {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int count = 1; count <= detail::kHistory; ++count) {
    CAPTURE(count);
    for (int trial = 0; trial < 50; ++trial) {
      double nodes[detail::kHistory], alpha[detail::kHistory], beta[detail::kHistory], c[2 * detail::kHistory];
      for (int j = 0; j < count; ++j) nodes[j] = 0.3 * j + 0.1 * u(rng);  // distinct, as accepted s are
      for (int k = 0; k < 2 * count; ++k) c[k] = u(rng);
      auto p = [&](double t) {
        double y = 0.0;
        for (int k = 2 * count - 1; k >= 0; --k) y = y * t + c[k];
        return y;
      };
      auto dp = [&](double t) {
        double y = 0.0;
        for (int k = 2 * count - 1; k >= 1; --k) y = y * t + k * c[k];
        return y;
      };
      const double t = nodes[count - 1] + 0.2 * (1.0 + u(rng));  // ahead, as the predictor is used
      detail::hermite_weights(nodes, count, t, alpha, beta);
      double predicted = 0.0;
      for (int j = 0; j < count; ++j) predicted += alpha[j] * p(nodes[j]) + beta[j] * dp(nodes[j]);
      CHECK(predicted == doctest::Approx(p(t)).epsilon(1e-10).scale(1.0));
    }
  }
}

TEST_CASE("lane kernel: the predictor combines each lane's history with its own weights") {
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  detail::StudyLanes history_x[detail::kHistory], history_v[detail::kHistory], x;
  detail::Lanes alpha[detail::kHistory], beta[detail::kHistory], take;
  for (int l = 0; l < detail::kLanes; ++l) {
    take[l] = l % 3 == 0 ? 0.0 : 1.0;  // lanes 0, 3, 6 keep their point
    for (int m = 0; m < detail::kHistory; ++m) {
      alpha[m][l] = n(rng);
      beta[m][l] = n(rng);
      for (int k = 0; k < 8; ++k) {
        history_x[m][k].re[l] = n(rng);
        history_x[m][k].im[l] = n(rng);
        history_v[m][k].re[l] = n(rng);
        history_v[m][k].im[l] = n(rng);
      }
    }
    for (int k = 0; k < 8; ++k) x[k].re[l] = x[k].im[l] = 100.0 + l;
  }
  for (const detail::LaneKernels* kernel : runnable_kernels()) {
    CAPTURE(kernel->name);
    detail::StudyLanes y;
    for (int k = 0; k < 8; ++k) y[k] = x[k];
    kernel->predict(history_x, history_v, alpha, beta, take, y);
    for (int l = 0; l < detail::kLanes; ++l) {
      StudyVector expected = lane(x, l);
      if (take[l] != 0.0) {
        expected.setZero();
        for (int m = 0; m < detail::kHistory; ++m)
          expected += alpha[m][l] * lane(history_x[m], l) + beta[m][l] * lane(history_v[m], l);
      }
      CHECK((lane(y, l) - expected).norm() <= 1e-14 * (1.0 + expected.norm()));
    }
  }
}

TEST_CASE("track_paths: each result is the one track_path gives for that path alone") {
  const StartSystem& S = stored_start_system();
  const StudyParameters target = real_target(S.parameters);
  const Complex gamma = std::polar(1.0, 2.0);
  const std::size_t count = S.solutions.size();
  std::vector<PathResult> together(count);
  track_paths(S.parameters, target, S.chart, gamma, S.solutions.data(), together.data(), count);
  int finite = 0;
  for (std::size_t k = 0; k < count; ++k) {
    CAPTURE(k);
    const PathResult alone = track_path(S.parameters, target, S.chart, gamma, S.solutions[k]);
    CHECK(together[k].end == alone.end);
    CHECK(together[k].steps == alone.steps);
    CHECK(together[k].x == alone.x);  // the lanes do the same arithmetic: equal to the last bit
    finite += alone.end == PathEnd::Finite;
  }
  CHECK(finite > 0);
  // Fewer paths than lanes, in other lanes; none at all.
  std::vector<PathResult> three(3);
  track_paths(S.parameters, target, S.chart, gamma, S.solutions.data() + 5, three.data(), 3);
  for (std::size_t k = 0; k < 3; ++k) CHECK(three[k].x == together[5 + k].x);
  track_paths(S.parameters, target, S.chart, gamma, S.solutions.data(), three.data(), 0);
  CHECK(three[0].x == together[5].x);  // untouched
}

TEST_CASE("track_paths: lanes refilled after stalled, failed and unusable paths") {
  const StartSystem& S = stored_start_system();
  const StudyParameters target = real_target(S.parameters);
  const Complex gamma = std::polar(1.0, 2.0);
  // Start points that cannot be tracked (F_x singular at 0, NaN), mixed with real ones, and a step
  // limit that stops most paths before s = 1: paths end in predict() and in the corrector.
  std::vector<StudyVector> starts(S.solutions.begin(), S.solutions.begin() + 20);
  starts[2] = StudyVector::Zero();
  starts[9] = StudyVector::Constant(Complex(std::numeric_limits<double>::quiet_NaN(), 0.0));
  for (const int max_steps : {1, 12, 40}) {
    CAPTURE(max_steps);
    PathTrackerOptions options;
    options.max_steps = max_steps;
    std::vector<PathResult> together(starts.size());
    track_paths(S.parameters, target, S.chart, gamma, starts.data(), together.data(), starts.size(), options);
    int failed = 0;
    for (std::size_t k = 0; k < starts.size(); ++k) {
      CAPTURE(k);
      const PathResult alone = track_path(S.parameters, target, S.chart, gamma, starts[k], options);
      CHECK(together[k].end == alone.end);
      CHECK(together[k].steps == alone.steps);
      CHECK(together[k].steps <= max_steps);
      const bool same = together[k].x == alone.x || (together[k].x.hasNaN() && alone.x.hasNaN());
      CHECK(same);
      failed += together[k].end == PathEnd::Failed;
    }
    CHECK(together[2].end == PathEnd::Failed);
    CHECK(together[2].steps == 0);
    CHECK(together[9].end == PathEnd::Failed);
    if (max_steps == 1) CHECK(failed == static_cast<int>(starts.size()));
  }
}

TEST_CASE("solve_all's path order (long paths first) is a permutation of the stored start system's paths") {
  const StartSystem& S = stored_start_system();
  const std::size_t n = std::size(detail::kLongPathsFirst);
  REQUIRE(n == S.solutions.size());  // else solve_all falls back to the natural order: regenerate it
  std::vector<int> seen(n, 0);
  for (const int k : detail::kLongPathsFirst) {
    REQUIRE(k >= 0);
    REQUIRE(static_cast<std::size_t>(k) < n);
    ++seen[static_cast<std::size_t>(k)];
  }
  for (std::size_t k = 0; k < n; ++k) CHECK(seen[k] == 1);
}

TEST_CASE("LuFactor::inverse_norm_sq is the squared Frobenius norm of the inverse") {
  std::mt19937 rng(23);
  std::normal_distribution<double> n;
  for (int trial = 0; trial < 20; ++trial) {
    StudyMatrix A;
    for (int r = 0; r < 8; ++r)
      for (int k = 0; k < 8; ++k) A(r, k) = Complex(n(rng), n(rng));
    if (trial % 4 == 0) A.row(2) = A.row(5) + 1e-6 * A.row(1);  // ill-conditioned: pivoting matters
    detail::LuFactor lu;
    REQUIRE(lu.factor(A));
    double expected = 0.0;  // the eight solves for the unit vectors
    for (int k = 0; k < 8; ++k) {
      StudyVector column = StudyVector::Unit(k);
      lu.solve(column);
      expected += column.squaredNorm();
    }
    CHECK(lu.inverse_norm_sq() == doctest::Approx(expected).epsilon(1e-12));
  }
}
