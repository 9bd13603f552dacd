// The counter itself must see allocations, or every zero below would prove nothing.
#include <doctest/doctest.h>

#include <Eigen/Core>
#include <cstdlib>
#include <memory>
#include <vector>

#include "alloc_counter.hpp"

TEST_CASE("the allocation counter sees operator new, malloc and Eigen") {
  hexapod::test::CountAllocations counter;
  { auto p = std::make_unique<int>(3); CHECK(*p == 3); }
  CHECK(counter.count() == 1);
  void* volatile raw = std::malloc(64);  // volatile: keeps the pair from being elided
  std::free(raw);
  CHECK(counter.count() == 2);
  Eigen::MatrixXd dynamic = Eigen::MatrixXd::Identity(7, 7);
  CHECK(dynamic.trace() == 7.0);
  CHECK(counter.count() >= 3);
  std::vector<double> v(100, 1.0);
  CHECK(counter.count() >= 4);
}
