#include "parallel_starts.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

namespace geodesic {

bool runBothStartsAtOnce(const StartJob& first, const StartJob& second,
                         const std::function<bool()>& keepGoing) {
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  std::condition_variable finishedChanged;
  bool secondFinished = false;
  std::exception_ptr secondFailure;
  std::thread worker;
  try {
    worker = std::thread([&] {
      try {
        second(cancel);
      } catch (...) {
        secondFailure = std::current_exception();
        cancel = true;
      }
      std::lock_guard<std::mutex> lock(mutex);
      secondFinished = true;
      finishedChanged.notify_one();
    });
  } catch (const std::system_error&) {
    return false;  // no thread to be had
  }
  std::exception_ptr firstFailure;
  try {
    first(cancel);
  } catch (...) {
    firstFailure = std::current_exception();
    cancel = true;
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    while (!secondFinished) {
      finishedChanged.wait_for(lock, std::chrono::milliseconds(20));
      if (secondFinished || cancel.load()) continue;
      lock.unlock();
      try {
        if (keepGoing && !keepGoing()) cancel = true;
      } catch (...) {
        if (!firstFailure) firstFailure = std::current_exception();
        cancel = true;
      }
      lock.lock();
    }
  }
  worker.join();
  if (firstFailure) std::rethrow_exception(firstFailure);
  if (secondFailure) std::rethrow_exception(secondFailure);
  return true;
}

}  // namespace geodesic
