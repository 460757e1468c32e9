// Fanning independent tasks out to threads, for every library that has some (the voxeliser's rows,
// a sweep's builds). Not API.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace voxplan::detail {

/// Runs task(i, worker) once for every i in [0, count), on `threads` threads (at least one, at most
/// `count`); worker 0 is the calling thread, so only it may, say, report progress. Tasks are taken
/// in increasing order of i. If a task throws, no further task starts, and the first exception
/// thrown is rethrown here once every thread has stopped. Results that must not depend on the
/// number of threads are the tasks' to keep (each writing its own slot).
template <class Task>
void parallel_for(std::size_t count, std::size_t threads, Task&& task) {
  std::atomic<std::size_t> next{0};
  std::mutex failure_lock;
  std::exception_ptr failure;
  auto work = [&](std::size_t worker) {
    for (std::size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        task(i, worker);
      } catch (...) {
        const std::lock_guard lock(failure_lock);
        if (!failure) failure = std::current_exception();
        next = count;
        return;
      }
    }
  };
  const std::size_t workers = std::max<std::size_t>(1, std::min(threads, count));
  std::vector<std::thread> pool;
  for (std::size_t w = 1; w < workers; ++w) pool.emplace_back(work, w);
  work(0);
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace voxplan::detail
