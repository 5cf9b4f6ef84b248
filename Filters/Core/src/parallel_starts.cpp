#include "parallel_starts.h"

#include <chrono>
#include <system_error>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace geodesic {
namespace {
long currentProcess() {
#if defined(__unix__) || defined(__APPLE__)
  return static_cast<long>(getpid());
#else
  return 0;  // no fork()
#endif
}
}  // namespace

bool StartWorker::ownsThread() const { return thread_ && owner_ == currentProcess(); }

StartWorker::~StartWorker() {
  if (!thread_) return;
  if (!ownsThread()) {
    (void)thread_.release();  // a fork's child: no thread to join here
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    quit_ = true;
  }
  changed_.notify_all();
  thread_->join();
}

void StartWorker::loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return quit_ || job_ != nullptr; });
    if (quit_) return;
    const StartJob& job = *job_;
    std::atomic<bool>& cancel = *cancel_;
    lock.unlock();
    std::exception_ptr failure;
    try {
      job(cancel);
    } catch (...) {
      failure = std::current_exception();
      cancel = true;
    }
    lock.lock();
    failure_ = failure;
    job_ = nullptr;
    busy_ = false;
    changed_.notify_all();
  }
}

bool StartWorker::runBothAtOnce(const StartJob& first, const StartJob& second,
                                const std::function<bool()>& keepGoing) {
  if (thread_ && !ownsThread()) {
    (void)thread_.release();  // a fork's child: start one of its own
    job_ = nullptr;
    busy_ = false;
  }
  if (!thread_) {
    try {
      thread_ = std::make_unique<std::thread>([this] { loop(); });
      owner_ = currentProcess();
    } catch (const std::system_error&) {
      return false;  // no thread to be had
    }
  }
  std::atomic<bool> cancel{false};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &second;
    cancel_ = &cancel;
    failure_ = nullptr;
    busy_ = true;
  }
  changed_.notify_all();
  std::exception_ptr firstFailure;
  try {
    first(cancel);
  } catch (...) {
    firstFailure = std::current_exception();
    cancel = true;
  }
  std::exception_ptr secondFailure;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    while (busy_) {
      changed_.wait_for(lock, std::chrono::milliseconds(20));
      if (!busy_ || cancel.load()) continue;
      lock.unlock();
      try {
        if (keepGoing && !keepGoing()) cancel = true;
      } catch (...) {
        if (!firstFailure) firstFailure = std::current_exception();
        cancel = true;
      }
      lock.lock();
    }
    secondFailure = failure_;
    cancel_ = nullptr;
  }
  if (firstFailure) std::rethrow_exception(firstFailure);
  if (secondFailure) std::rethrow_exception(secondFailure);
  return true;
}

}  // namespace geodesic
