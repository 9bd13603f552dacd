// The C++ side of the Python-call benchmarks (bench/bench_python_calls.py): the same calls as the
// Python loop, on the same inputs and objects, timed in C++ in the same process (thread CPU time, as
// the Python side). Not API (the names
// start with an underscore and are not in hexapod.__all__); no algorithm: a steady-clock loop.
#include <pybind11/pybind11.h>

#include <time.h>

#include "convert.hpp"
#include "hexapod/fk/forward_kinematics.hpp"
#include "hexapod/tracking/tracker.hpp"

namespace hexapod::bindings {
namespace {

Array timing_lengths_rows(const ArrayLike& object) {
  Array a = as_array(object, "lengths");
  if (a.ndim() != 2 || a.shape(1) != kNumLegs)
    throw InvalidArgument("lengths: expected shape (N, 6); got " + shape_string(a));
  return a;
}

double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

/// Thread CPU nanoseconds per call of `call(k)` for k = 0..n-1 (the whole loop timed, divided by n):
/// the CPU time a call costs, whatever else the shared machine runs (wall time counts preemption).
template <class Call>
double timing_ns_per_call(py::ssize_t n, Call call) {
  const double t0 = thread_cpu_ns();
  for (py::ssize_t k = 0; k < n; ++k) call(k);
  const double t1 = thread_cpu_ns();
  return n > 0 ? (t1 - t0) / static_cast<double>(n) : 0.0;
}

/// Keeps the compiler from dropping a result it sees unused.
template <class T>
void timing_keep(const T& value) {
  asm volatile("" : : "g"(&value) : "memory");
}

}  // namespace

void bind_timing(py::module_& m) {
  m.def(
      "_time_fk_solves",
      [](const ForwardKinematics& fk, const ArrayLike& lengths, const ArrayLike& initial_guess) {
        const Array q = timing_lengths_rows(lengths);
        const Pose guess = pose_from_object(initial_guess, "initial_guess");
        return timing_ns_per_call(q.shape(0), [&](py::ssize_t k) {
          FkResult r;
          fk.solve(Eigen::Map<const LegVector>(q.data() + k * kNumLegs), guess, r);
          timing_keep(r);
        });
      },
      py::arg("fk"), py::arg("lengths"), py::arg("initial_guess"),
      "Benchmark helper: thread CPU ns per ForwardKinematics::solve over the rows of lengths (N, 6), in C++.");
  m.def(
      "_time_tracker_updates",
      [](StewartTracker tracker, const ArrayLike& lengths) {  // a copy: the caller's tracker is not moved on
        const Array q = timing_lengths_rows(lengths);
        return timing_ns_per_call(q.shape(0), [&](py::ssize_t k) {
          TrackResult r;
          tracker.update(Eigen::Map<const LegVector>(q.data() + k * kNumLegs), r);
          timing_keep(r);
        });
      },
      py::arg("tracker"), py::arg("lengths"),
      "Benchmark helper: thread CPU ns per StewartTracker::update over the rows of lengths (N, 6), on a copy of tracker.");
}

}  // namespace hexapod::bindings
