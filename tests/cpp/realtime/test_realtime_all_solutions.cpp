// The path tracker of all_solutions allocates nothing (solve_all as a whole may: it returns vectors).
#include <doctest/doctest.h>

#include <algorithm>
#include <array>

#include <hexapod/all_solutions/homotopy.hpp>

#include "all_solutions/reference_solutions.hpp"
#include "alloc_counter.hpp"

using namespace hexapod::all_solutions;

TEST_CASE("track_path does not allocate") {
  const StartSystem& start = stored_start_system();  // built once, outside the count
  const StudyParameters target = hexapod::test::real_target(start.parameters);
  int finite = 0;
  hexapod::test::CountAllocations counter;
  for (const StudyVector& x0 : start.solutions) {
    const PathResult r = track_path(start.parameters, target, start.chart, std::polar(1.0, 2.0), x0);
    finite += r.end == PathEnd::Finite;
  }
  CHECK(counter.count() == 0);
  CHECK(finite > 0);
}

TEST_CASE("track_paths does not allocate") {
  const StartSystem& start = stored_start_system();
  const StudyParameters target = hexapod::test::real_target(start.parameters);
  std::array<PathResult, kGenericSolutionCount> results;
  hexapod::test::CountAllocations counter;
  track_paths(start.parameters, target, start.chart, std::polar(1.0, 2.0), start.solutions.data(), results.data(),
              results.size());
  CHECK(counter.count() == 0);
  CHECK(std::count_if(results.begin(), results.end(), [](const PathResult& r) { return r.end == PathEnd::Finite; }) > 0);
}
