// The threads of a batch (batch_paths.h): the queries are validated and cut
// into legs on the calling thread; the legs are handed out by an atomic
// counter to the threads, each with its own solver, longest first (by the
// straight distance between its ends: a long leg left for the end would keep
// one thread busy while the others idle; the order does not change results).
// The calling thread, one of them, alone calls the progress callback (so
// that a GUI's callback never runs elsewhere) and keeps calling it while the
// others finish; the legs are joined per query once all threads are done.
#include "geodesic/batch_paths.h"

#include "core_threads.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>

namespace geodesic {

namespace {

Status cancelledStatus() {
  return Status::error(StatusCode::NotConverged, "cancelled by the caller");
}

int threadCount(int requested) {
  if (requested > 0) return requested;
  const unsigned cores = std::thread::hardware_concurrency();
  return cores > 0 ? static_cast<int>(cores) : 1;
}

struct LegUnit {
  std::size_t query;
  int leg;
  double span;  // straight distance between the leg's ends: its expected cost
};

// What the threads of one computePaths call share.
class BatchRun {
 public:
  BatchRun(const std::vector<PathQuery>& queries, const BatchOptions& options,
           const std::vector<std::vector<SurfacePoint>>& stops,
           std::vector<std::vector<PathLeg>>& legs, const std::vector<LegUnit>& units,
           int threads, int legThreads)
      : queries_(queries), options_(options), stops_(stops), legs_(legs), units_(units),
        within_(new std::atomic<double>[threads]), threads_(threads), legThreads_(legThreads) {
    for (int t = 0; t < threads; ++t) within_[t] = 0;
  }

  // The loop of thread `t` (0: the calling thread) on its own solver.
  void work(int t, GeodesicSolver& solver) {
    while (!stop_) {
      const std::size_t u = next_.fetch_add(1);
      if (u >= units_.size()) break;
      const LegUnit& unit = units_[u];
      auto progress = [&](double fraction) {
        within_[t] = std::min(1.0, fraction);
        return t == 0 ? report() : !stop_;
      };
      try {
        GeodesicOptions legOptions = queries_[unit.query].options;
        legOptions.legThreads = legThreads_;
        legs_[unit.query][unit.leg] =
            solver.computeLeg(stops_[unit.query], unit.leg, legOptions, progress);
        within_[t] = 0;  // before counting the leg done: the sum never overshoots
        ++done_;
        if (t == 0) report();
      } catch (...) {
        fail(std::current_exception());
      }
    }
    if (t != 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++finished_;
      finishedChanged_.notify_one();
    }
  }

  // On the calling thread, after its own loop: waits for the `others`
  // threads, reporting progress meanwhile so that cancelling still works.
  void waitForOthers(int others) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (finished_ < others) {
      finishedChanged_.wait_for(lock, std::chrono::milliseconds(20));
      lock.unlock();
      try {
        report();
      } catch (...) {
        fail(std::current_exception());
      }
      lock.lock();
    }
  }

  // After every thread is done: what computePath would have thrown (out of
  // memory, or the progress callback's own exception), on the caller.
  void rethrow() {
    if (failure_) std::rethrow_exception(failure_);
  }

 private:
  // The first exception of any thread stops them all.
  void fail(std::exception_ptr failure) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!failure_) failure_ = failure;
    stop_ = true;
  }

  // Calling thread only. False once cancelled.
  bool report() {
    if (options_.progress && !stop_) {
      double sum = static_cast<double>(done_);
      for (int t = 0; t < threads_; ++t) sum += within_[t];
      reported_ = std::max(reported_, std::min(1.0, sum / static_cast<double>(units_.size())));
      if (!options_.progress(reported_)) stop_ = true;
    }
    return !stop_;
  }

  const std::vector<PathQuery>& queries_;
  const BatchOptions& options_;
  const std::vector<std::vector<SurfacePoint>>& stops_;
  std::vector<std::vector<PathLeg>>& legs_;
  const std::vector<LegUnit>& units_;
  std::unique_ptr<std::atomic<double>[]> within_;  // fraction of each thread's current leg
  const int threads_;
  const int legThreads_;  // GeodesicOptions::legThreads of every leg
  std::atomic<std::size_t> next_{0};  // the next unit to hand out
  std::atomic<std::size_t> done_{0};
  std::atomic<bool> stop_{false};
  double reported_ = 0;
  std::mutex mutex_;
  std::condition_variable finishedChanged_;
  int finished_ = 0;  // threads other than the calling one that have left work()
  std::exception_ptr failure_;
};

}  // namespace

PathBatch::PathBatch(const TriangleMesh& mesh) : mesh_(mesh) {
  solvers_.push_back(std::make_unique<GeodesicSolver>(mesh_));
}

PathBatch::~PathBatch() = default;

std::vector<GeodesicResult> PathBatch::computePaths(const std::vector<PathQuery>& queries,
                                                    const BatchOptions& options) {
  std::vector<GeodesicResult> results(queries.size());
  std::vector<std::vector<SurfacePoint>> stops(queries.size());
  std::vector<std::vector<PathLeg>> legs(queries.size());
  std::vector<LegUnit> units;
  PathLeg notRun;  // what a leg stays when the batch is cancelled before it
  notRun.status = cancelledStatus();
  for (std::size_t q = 0; q < queries.size(); ++q) {
    const Status valid = solver().pathStops(queries[q].waypoints, queries[q].options, stops[q]);
    if (!valid.ok()) {
      results[q].status = valid;
      continue;
    }
    const int numLegs = static_cast<int>(stops[q].size()) - 1;
    legs[q].assign(numLegs, notRun);
    for (int leg = 0; leg < numLegs; ++leg) {
      units.push_back({q, leg,
                       distance(positionOf(mesh_, stops[q][leg]), positionOf(mesh_, stops[q][leg + 1]))});
    }
  }
  std::stable_sort(units.begin(), units.end(),
                   [](const LegUnit& a, const LegUnit& b) { return a.span > b.span; });
  if (!units.empty()) {
    const int allowed = threadCount(options.threads);
    const int threads = static_cast<int>(
        std::min<std::size_t>(static_cast<std::size_t>(allowed), units.size()));
    // The workers share the calling thread's read-only search graph (built
    // here, before any thread starts: building is not thread-safe, reading
    // is), so a thread adds its scratch memory only. Its build keeps to the
    // threads allowed (one: no second thread for the landmarks).
    const std::shared_ptr<const SearchGraph> graph = solvers_.front()->searchGraph(allowed);
    if (static_cast<int>(solvers_.size()) < threads) {
      while (static_cast<int>(solvers_.size()) < threads) {
        solvers_.push_back(std::make_unique<GeodesicSolver>(mesh_, graph));
      }
    }
    // Threads to spare (at least two per leg, as for a single path): each leg
    // relaxes its two starts at once.
    const int legThreads = static_cast<std::size_t>(allowed) >= 2 * units.size() ? 2 : 1;
    BatchRun run(queries, options, stops, legs, units, threads, legThreads);
    std::vector<std::thread> pool;
    pool.reserve(threads - 1);  // no allocation once a thread runs (a std::bad_alloc would end it)
    for (int t = 1; t < threads; ++t) {
      try {
        pool.push_back(startThread(&BatchRun::work, &run, t, std::ref(*solvers_[t])));
      } catch (const std::system_error&) {
        break;  // no more threads to be had: the started ones do the work
      }
    }
    run.work(0, *solvers_[0]);
    run.waitForOthers(static_cast<int>(pool.size()));
    for (std::thread& thread : pool) thread.join();
    run.rethrow();
  }
  for (std::size_t q = 0; q < queries.size(); ++q) {
    if (!legs[q].empty()) results[q] = solver().joinLegs(legs[q], queries[q].options);
  }
  return results;
}

std::vector<GeodesicResult> computePaths(const TriangleMesh& mesh,
                                         const std::vector<PathQuery>& queries,
                                         const BatchOptions& options) {
  PathBatch batch(mesh);
  return batch.computePaths(queries, options);
}

}  // namespace geodesic
