// The two starts of a best-of-both leg (GeodesicOptions::start), each searched
// and relaxed on its own thread at the same time (issue 13: the latency of one
// path, as in a ParaView handle drag, on a machine whose other cores are idle).
//
// The starts do not depend on each other: each has its own search and
// relaxation scratch memory and reads only the shared, immutable mesh and
// search graph, so each gives the bits it gives on one thread, and the caller
// picks the shorter exactly as it does after computing them in turn.
//
// The calling thread runs the first start and alone calls the progress
// callback: a GUI's callback never runs elsewhere. While it waits for the
// second it keeps asking `keepGoing`, so that cancelling still works; a
// cancel stops both starts at their next relaxation pass.
//
// When the first start ends before the worker has begun the second (the
// worker was asleep on a core slow to wake, or the scheduler put both threads
// on one core), the calling thread takes the second back and runs it itself,
// as on one thread. (Once the worker has begun it, the caller waits for it.)
//
// The second thread is kept from one leg to the next (a solver's
// StartWorker): starting a thread costs tens of microseconds, about what a
// short path on a small mesh takes to relax.
#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <thread>

namespace geodesic {

// One start's work. It polls `cancel` (at each relaxation pass) and stops when
// it is set; it may set it itself (its caller cancelled, or it failed).
// `onCallingThread`: it runs on the thread that called runBothAtOnce (which
// may report progress), not on the worker.
using StartJob = std::function<void(std::atomic<bool>& cancel, bool onCallingThread)>;

// What runBothAtOnce did.
enum class StartsRun {
  NoThread,  // no thread could be started: nothing done, the caller runs both in turn
  AtOnce,    // the second start ran on the worker while the first ran
  TakenBack  // the worker had not begun the second when the first ended: both ran on the caller
};

// A thread that runs one job at a time for its owner, started on first use
// and stopped with the owner.
class StartWorker {
 public:
  StartWorker();
  StartWorker(const StartWorker&) = delete;
  StartWorker& operator=(const StartWorker&) = delete;
  ~StartWorker();

  // Runs `first` on the calling thread and `second` on the worker (or, taken
  // back, after `first` on the calling thread), and returns when both have
  // finished. An exception of either job (std::bad_alloc) is rethrown here
  // once both have stopped.
  StartsRun runBothAtOnce(const StartJob& first, const StartJob& second,
                          const std::function<bool()>& keepGoing);

  // For the thread tests only, process-wide, and to be set only while no
  // solver is computing: whether the calling thread takes an unbegun second
  // start back. `Never` makes a long leg always run on two threads (what
  // those tests assert), `Always` has the worker leave every job to the
  // caller.
  enum class TakeBack { WhenUnbegun, Never, Always };
  static void setTakeBackForTesting(TakeBack mode);

 private:
  // What the worker and its owner share. Kept apart so that the child of a
  // fork(), where a mutex or condition variable may be caught mid-use by the
  // worker that stayed in the parent, gets fresh ones (the old ones are
  // abandoned: neither can be destroyed safely).
  struct Shared;
  static void loop(Shared& shared);
  // False in the child of a fork(): the worker stayed in the parent (a
  // Python multiprocessing child that inherited the solver must not wait
  // for it).
  bool ownsThread() const;

  std::unique_ptr<Shared> shared_;
  std::unique_ptr<std::thread> thread_;
  long owner_ = 0;  // process that started the thread
};

}  // namespace geodesic
