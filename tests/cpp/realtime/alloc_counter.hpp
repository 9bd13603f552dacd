#pragma once
// Counts every heap allocation (operator new and malloc/calloc/realloc) made while a
// CountAllocations object is alive on this thread. Linked only into the test_realtime binary.

#include <cstddef>

namespace hexapod::test {

/// Number of allocations made on this thread since the counter was last reset.
std::size_t allocation_count() noexcept;

class CountAllocations {
 public:
  CountAllocations() noexcept;
  ~CountAllocations();
  std::size_t count() const noexcept { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace hexapod::test
