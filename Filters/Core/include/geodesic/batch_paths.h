// Many geodesic paths on one mesh at once, on all cores (issue 13): a batch of
// queries, each a path through waypoints with its own options, computed by
// several threads. The unit of work is one leg of one query, so the legs of a
// single path through many waypoints run in parallel too; one source to many
// targets is a batch of pairs.
//
// Each thread owns a GeodesicSolver (its scratch memory); all share the
// read-only TriangleMesh, which has no lazy or mutable state, and the first
// solver's read-only search graph (GeodesicSolver::searchGraph), and the core
// has no static caches. A leg depends only on its
// two stops and the options, and the legs are joined by the code that
// computePath uses, so every result is identical, to the last bit, to
// GeodesicSolver::computePath on that query alone, whatever the thread count.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "geodesic/geodesic_solver.h"

namespace geodesic {

struct PathQuery {
  std::vector<SurfacePoint> waypoints;  // in order; two for a pair
  // options.progress is not used (BatchOptions has it); options.legThreads
  // is set by the batch: 2 when it has at least two threads per leg, else 1.
  GeodesicOptions options;
};

struct BatchOptions {
  // Threads computing the legs (std::thread): 0 or less, all cores
  // (std::thread::hardware_concurrency); 1, the calling thread alone, no
  // thread started. Never more threads than legs.
  int threads = 0;
  // Called on the calling thread only (never concurrently), with the fraction
  // of the legs done, never decreasing. Return false to cancel: every thread
  // stops at its next check, and the queries not finished by then fail with
  // StatusCode::NotConverged, "cancelled by the caller".
  std::function<bool(double)> progress;
};

class PathBatch {
 public:
  // The mesh must outlive the batch. The solvers are kept from one call to
  // the next, so that repeated batches reuse their scratch memory (one
  // solver's is up to a few hundred bytes per triangle in the global mode:
  // count it once per thread).
  explicit PathBatch(const TriangleMesh& mesh);
  ~PathBatch();
  PathBatch(const PathBatch&) = delete;
  PathBatch& operator=(const PathBatch&) = delete;

  // results[i] is the path of queries[i]; a bad query gets its own error
  // result (as computePath gives it) and does not affect the others. An
  // exception in any thread (std::bad_alloc, or one thrown by the progress
  // callback) stops every thread and is rethrown here, as computePath would.
  std::vector<GeodesicResult> computePaths(const std::vector<PathQuery>& queries,
                                           const BatchOptions& options = {});

  // The calling thread's solver, which computePaths uses too: for projecting
  // points and single paths with the same scratch memory.
  GeodesicSolver& solver() { return *solvers_.front(); }

 private:
  const TriangleMesh& mesh_;
  std::vector<std::unique_ptr<GeodesicSolver>> solvers_;  // [0]: the calling thread's
};

// A one-off batch (the solvers are built for this call only).
std::vector<GeodesicResult> computePaths(const TriangleMesh& mesh,
                                         const std::vector<PathQuery>& queries,
                                         const BatchOptions& options = {});

}  // namespace geodesic
