#include "parallel_starts.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

namespace geodesic {

bool relaxBothStartsAtOnce(PathRelaxer& firstRelaxer, std::vector<SurfacePoint>& first,
                           PathRelaxer& secondRelaxer, std::vector<SurfacePoint>& second,
                           int maxPasses, double lengthTolerance, const FanOptions& fan,
                           const std::function<bool(int)>& onFirstPass,
                           const std::function<bool()>& keepGoing, BothStartsReport& report) {
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  std::condition_variable finishedChanged;
  bool secondFinished = false;
  std::exception_ptr secondFailure;
  std::thread worker;
  try {
    worker = std::thread([&] {
      try {
        // The second relaxation only learns of a cancel: progress is the first's to report.
        report.second = secondRelaxer.relax(second, maxPasses, lengthTolerance, fan,
                                            [&](int) { return !cancel.load(); });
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
    report.first = firstRelaxer.relax(first, maxPasses, lengthTolerance, fan, [&](int pass) {
      if (cancel.load()) return false;  // the second failed: stop too
      if (onFirstPass && !onFirstPass(pass)) cancel = true;
      return !cancel.load();
    });
    if (report.first.cancelled) cancel = true;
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
