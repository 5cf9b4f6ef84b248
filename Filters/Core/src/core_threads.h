// Every thread the core starts is started here (the batch's workers, a
// solver's second-start worker, the landmarks' second builder), so that one
// counter says how many it started: the tests check that a thread count of 1
// (BatchOptions::threads, the filters' NumberOfThreads) starts none.
#pragma once

#include <atomic>
#include <thread>
#include <utility>

namespace geodesic {

inline std::atomic<long>& threadsStartedCounter() {
  static std::atomic<long> count{0};
  return count;
}

// Threads the core has started in this process so far.
inline long threadsStarted() { return threadsStartedCounter().load(); }

// std::thread(f, args...), counted; throws std::system_error as it does.
template <class F, class... Args>
std::thread startThread(F&& f, Args&&... args) {
  std::thread thread(std::forward<F>(f), std::forward<Args>(args)...);
  threadsStartedCounter().fetch_add(1);
  return thread;
}

}  // namespace geodesic
