// The 6x6 singular values (cpp/src/singular_values.hpp) on both of their paths, plain and refined
// (kappa > 1e3), and kinematic_metrics of a near-singular J: zero allocations.
#include <doctest/doctest.h>

#include <cmath>
#include <hexapod/hexapod.hpp>

#include "alloc_counter.hpp"
#include "singular_values.hpp"
#include "smallest_singular_value.hpp"

using namespace hexapod;

static_assert(noexcept(detail::singular_values(std::declval<const Matrix6d&>())));
static_assert(noexcept(kinematic_metrics(std::declval<const Matrix6d&>(), 1.0)));

TEST_CASE("singular values do not allocate, on the plain and the refined path") {
  Matrix6d well = Matrix6d::Identity(), near_singular = Matrix6d::Identity();
  well(0, 1) = 0.3;
  well(4, 2) = -0.2;
  near_singular(5, 5) = 1e-7;  // kappa 1e7: refined
  near_singular(0, 5) = 0.5;
  double checksum = 0.0;
  constexpr int kCalls = 5000;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCalls; ++k) {
    well(2, 3) = 1e-3 * (k % 7);
    near_singular(1, 4) = 1e-3 * (k % 5);
    checksum += detail::singular_values(well).sum() + detail::singular_values(near_singular)[5] +
                kinematic_metrics(near_singular).condition_number;
  }
  CHECK(counter.count() == 0);
  CHECK(std::isfinite(checksum));
}

// The FK's sigma_min (cpp/src/smallest_singular_value.hpp): the fast path and the SVD fallback.
static_assert(noexcept(detail::smallest_singular_value(std::declval<const Matrix6d&>())));
static_assert(noexcept(detail::normalised_sigma_min(std::declval<const Matrix6d&>(), 1.0)));

TEST_CASE("smallest_singular_value does not allocate, on the fast path and the fallback") {
  Matrix6d well = Matrix6d::Identity(), near_singular = Matrix6d::Identity();
  well(0, 1) = 0.3;
  near_singular(5, 5) = 1e-7;  // beyond the fast path: the full SVD
  near_singular(0, 5) = 0.5;
  double checksum = 0.0;
  constexpr int kCalls = 5000;
  hexapod::test::CountAllocations counter;
  for (int k = 0; k < kCalls; ++k) {
    well(2, 3) = 1e-3 * (k % 7);
    near_singular(1, 4) = 1e-3 * (k % 5);
    checksum += detail::smallest_singular_value(well) + detail::normalised_sigma_min(near_singular, 0.3);
  }
  CHECK(counter.count() == 0);
  CHECK(std::isfinite(checksum));
}
