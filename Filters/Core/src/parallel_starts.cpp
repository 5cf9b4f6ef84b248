#include "parallel_starts.h"

#include "core_threads.h"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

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

// How long each side spins (yielding) on the other before it sleeps on the
// condition variable. Waking a sleeping thread costs tens of microseconds on
// a virtual machine, about what one start of a short path on a small mesh
// takes: the caller would pay it twice per leg (the worker waking for the
// second start, then the caller waking when it ends). The caller spins while
// the worker finishes, the worker while the next leg is on its way (legs in a
// loop come back to back); both sleep after that.
constexpr auto kCallerSpin = std::chrono::microseconds(1000);
constexpr auto kWorkerSpin = std::chrono::microseconds(250);

// Yields until `done()` or until `limit` has passed.
template <class Done>
void spinFor(std::chrono::microseconds limit, const Done& done) {
  const auto until = std::chrono::steady_clock::now() + limit;
  while (!done() && std::chrono::steady_clock::now() < until) std::this_thread::yield();
}

// Runs one start's job; an exception cancels the other start and is returned
// to be rethrown once both have stopped.
std::exception_ptr runCatching(const StartJob& job, std::atomic<bool>& cancel,
                               bool onCallingThread) {
  try {
    job(cancel, onCallingThread);
  } catch (...) {
    cancel = true;
    return std::current_exception();
  }
  return nullptr;
}

std::atomic<int> takeBackMode{0};  // a StartWorker::TakeBack

StartWorker::TakeBack takeBack() {
  return static_cast<StartWorker::TakeBack>(takeBackMode.load(std::memory_order_relaxed));
}
}  // namespace

void StartWorker::setTakeBackForTesting(TakeBack mode) {
  takeBackMode.store(static_cast<int>(mode), std::memory_order_relaxed);
}

struct StartWorker::Shared {
  std::mutex mutex;
  std::condition_variable changed;
  // Set: a job to run, or running; the worker clears it when done.
  const StartJob* job = nullptr;
  // The worker has begun the job (it can no longer be taken back).
  bool begun = false;
  // job != nullptr, readable without the mutex (for spinning only: each side
  // takes the mutex before it reads or writes what the job shares).
  std::atomic<bool> posted{false};
  std::atomic<bool>* cancel = nullptr;
  std::exception_ptr failure;
  bool quit = false;
};

StartWorker::StartWorker() = default;

bool StartWorker::ownsThread() const { return thread_ && owner_ == currentProcess(); }

StartWorker::~StartWorker() {
  if (!thread_) return;
  if (!ownsThread()) {  // a fork's child: no thread to join here
    (void)thread_.release();
    (void)shared_.release();
    return;
  }
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    shared_->quit = true;
  }
  shared_->changed.notify_all();
  thread_->join();
}

void StartWorker::loop(Shared& shared) {
  std::unique_lock<std::mutex> lock(shared.mutex);
  for (;;) {
    if (!shared.quit && shared.job == nullptr) {
      lock.unlock();
      spinFor(kWorkerSpin, [&] { return shared.posted.load(std::memory_order_acquire); });
      lock.lock();
    }
    if (!shared.quit && (shared.job == nullptr || takeBack() == TakeBack::Always)) {
      // Woken with nothing to do (also when the caller took the job back
      // before this thread got to it): spin again above, so that a short leg
      // that follows finds this thread awake rather than asleep again.
      shared.changed.wait(lock);
      continue;
    }
    if (shared.quit) return;
    const StartJob& job = *shared.job;
    std::atomic<bool>& cancel = *shared.cancel;
    shared.begun = true;
    lock.unlock();
    const std::exception_ptr failure = runCatching(job, cancel, false);
    lock.lock();
    shared.failure = failure;
    shared.job = nullptr;
    shared.posted.store(false, std::memory_order_release);
    shared.changed.notify_all();
  }
}

StartsRun StartWorker::runBothAtOnce(const StartJob& first, const StartJob& second,
                                     const std::function<bool()>& keepGoing) {
  if (thread_ && !ownsThread()) {  // a fork's child: start afresh
    (void)thread_.release();
    (void)shared_.release();
  }
  if (!thread_) {
    auto shared = std::make_unique<Shared>();
    try {
      Shared* s = shared.get();
      // Allocated first: a std::bad_alloc must not destroy a running thread.
      auto thread = std::make_unique<std::thread>();
      *thread = startThread([s] { loop(*s); });
      thread_ = std::move(thread);
    } catch (const std::system_error&) {
      return StartsRun::NoThread;  // no thread to be had
    }
    shared_ = std::move(shared);
    owner_ = currentProcess();
  }
  Shared& shared = *shared_;
  std::atomic<bool> cancel{false};
  {
    std::lock_guard<std::mutex> lock(shared.mutex);
    shared.job = &second;
    shared.cancel = &cancel;
    shared.failure = nullptr;
    shared.begun = false;
    shared.posted.store(true, std::memory_order_release);
  }
  shared.changed.notify_all();
  std::exception_ptr firstFailure = runCatching(first, cancel, true);
  if (takeBack() != TakeBack::Never) {
    bool taken = false;
    {
      std::lock_guard<std::mutex> lock(shared.mutex);
      if (shared.job && !shared.begun) {
        shared.job = nullptr;
        shared.cancel = nullptr;
        shared.posted.store(false, std::memory_order_release);
        taken = true;
      }
    }
    if (taken) {  // in turn, as on one thread
      if (firstFailure) std::rethrow_exception(firstFailure);
      if (!cancel) second(cancel, true);
      return StartsRun::TakenBack;
    }
  }
  std::exception_ptr secondFailure;
  spinFor(kCallerSpin, [&] { return !shared.posted.load(std::memory_order_acquire); });
  {
    std::unique_lock<std::mutex> lock(shared.mutex);
    while (shared.job) {
      shared.changed.wait_for(lock, std::chrono::milliseconds(20));
      if (!shared.job || cancel.load()) continue;
      lock.unlock();
      try {
        if (keepGoing && !keepGoing()) cancel = true;
      } catch (...) {
        if (!firstFailure) firstFailure = std::current_exception();
        cancel = true;
      }
      lock.lock();
    }
    secondFailure = shared.failure;
    shared.cancel = nullptr;
  }
  if (firstFailure) std::rethrow_exception(firstFailure);
  if (secondFailure) std::rethrow_exception(secondFailure);
  return StartsRun::AtOnce;
}

}  // namespace geodesic
