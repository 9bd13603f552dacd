// The path tracker's eight-lane kernels (every instruction set this CPU runs) against the scalar
// Study system, and track_paths against track_path: a path's result must not depend on the lane it
// ran in or on the paths beside it.

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "hexapod/all_solutions/homotopy.hpp"
#include "../../cpp/src/all_solutions_internal.hpp"

using namespace hexapod::all_solutions;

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

// A real target: the start anchors' real parts, the platform shrunk, lengths of order one.
StudyParameters real_target(const StudyParameters& start) {
  StudyParameters target;
  for (int i = 0; i < 6; ++i) {
    target.base[i] = start.base[i].real().cast<Complex>();
    target.platform[i] = (0.5 * start.platform[i].real()).cast<Complex>();
    target.length_sq[i] = 1.0 + 0.1 * i;
  }
  return target;
}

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
  CHECK(detail::lane_kernels_named(path_tracker_kernels()) == &detail::lane_kernels());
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
