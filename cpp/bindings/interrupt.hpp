#pragma once
// Ctrl-C for long calls that run with the GIL released: either the loop polls (InterruptPoll) or the
// work runs on a helper thread with a cancel flag while the calling thread waits for a signal
// (run_interruptible). Either way a pending KeyboardInterrupt is raised once the work has stopped,
// and nothing half-written is returned.

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>

namespace hexapod::bindings {

namespace py = pybind11;

/// How often a long call looks for a pending signal.
inline constexpr std::chrono::milliseconds kInterruptInterval{20};

/// For a loop running with the GIL released: call poll() once per item. Every `stride` items it
/// reads the clock, and every kInterruptInterval it re-acquires the GIL and runs the signal handlers;
/// a pending exception (KeyboardInterrupt) is thrown as py::error_already_set.
class InterruptPoll {
 public:
  explicit InterruptPoll(unsigned stride = 1) : stride_(stride == 0 ? 1 : stride), countdown_(stride_) {}
  void poll() {
    if (--countdown_ != 0) return;  // a decrement per item: cheap enough for the IK loop (20 ns/pose)
    countdown_ = stride_;
    const auto now = std::chrono::steady_clock::now();
    if (now < next_) return;
    next_ = now + kInterruptInterval;
    const py::gil_scoped_acquire acquire;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }

 private:
  unsigned stride_;
  unsigned countdown_;
  std::chrono::steady_clock::time_point next_ = std::chrono::steady_clock::now() + kInterruptInterval;
};

/// Runs work(cancel) on a helper thread with the GIL released; the calling thread checks for
/// signals every kInterruptInterval. On a signal it sets `cancel`, waits for the work to stop and
/// raises the signal's exception (KeyboardInterrupt); an exception of the work is rethrown. When no
/// helper thread can be started, the work runs on the calling thread (not interruptible then).
/// Call with the GIL held.
template <class Result, class Work>
Result run_interruptible(Work&& work) {
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  std::condition_variable done;
  bool finished = false, interrupted = false;
  Result result{};
  std::exception_ptr failure;
  {
    const py::gil_scoped_release release;
    auto body = [&] {
      try {
        result = work(static_cast<const std::atomic<bool>&>(cancel));
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      finished = true;
      done.notify_one();
    };
    std::thread runner;
    try {
      runner = std::thread(body);
    } catch (const std::system_error&) {
      body();
    }
    std::unique_lock<std::mutex> lock(mutex);
    // A short call returns as soon as it is done; a long one is looked at every interval.
    while (!done.wait_for(lock, kInterruptInterval, [&] { return finished; })) {
      if (interrupted) continue;
      lock.unlock();
      {
        const py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) interrupted = true;  // the exception stays set until raised below
      }
      if (interrupted) cancel = true;
      lock.lock();
    }
    lock.unlock();
    if (runner.joinable()) runner.join();
  }
  if (interrupted) throw py::error_already_set();
  if (failure) std::rethrow_exception(failure);
  return result;
}

}  // namespace hexapod::bindings
