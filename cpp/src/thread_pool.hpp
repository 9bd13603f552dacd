#pragma once
// Set-up path helper: a short-lived pool of worker threads that is joined on every path.
//
// A thread that cannot be started (std::system_error: thread limit, no address space for its stack)
// is not an error: the workers that did start, at least the calling thread, share the work, so a
// worker must take its items from a shared counter (never a fixed share by id). An exception in any
// worker sets `stop` (which the workers poll to finish early) and is rethrown once every thread has
// been joined: never std::terminate.

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace hexapod::detail {

/// Worker threads to use for `requested` (0 = hardware concurrency) and `items` independent items:
/// at least 1, at most `items` and `cap`.
inline unsigned thread_count(long long requested, std::size_t items, unsigned cap = 1024) noexcept {
  unsigned n = requested > 0 ? static_cast<unsigned>(std::min<long long>(requested, cap))
                             : std::max(1u, std::thread::hardware_concurrency());
  if (items < n) n = static_cast<unsigned>(items);
  return std::max(1u, std::min(n, cap));
}

/// Runs worker(0) on the calling thread and worker(1) ... worker(threads - 1) on new threads (as
/// many as can be started). Returns the number of workers that ran (>= 1).
template <class Worker>
unsigned run_threads(unsigned threads, std::atomic<bool>& stop, Worker&& worker) {
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto guarded = [&](unsigned id) {
    try {
      worker(id);
    } catch (...) {
      stop = true;
      const std::lock_guard<std::mutex> lock(failure_mutex);
      if (!failure) failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  try {
    pool.reserve(threads > 0 ? threads - 1 : 0);
    for (unsigned id = 1; id < threads; ++id) pool.emplace_back(guarded, id);
  } catch (const std::system_error&) {  // fewer threads than asked: the started ones do the work
  } catch (const std::bad_alloc&) {
  }
  guarded(0);
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  return static_cast<unsigned>(pool.size()) + 1;
}

}  // namespace hexapod::detail
