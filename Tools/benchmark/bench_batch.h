// The batch mode of bench_geodesic (--threads N): pairs per second of
// geodesic::computePaths (batch_paths.h) on 1 thread and on N threads.
#pragma once

#include <vector>

#include "bench_stats.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {
namespace bench {

// Runs all `pairs` as one batch on 1 thread, then on `threads` threads,
// `rounds` times alternately (the first round also warms the solvers up);
// prints each round's pairs/s, the best of each thread count and their
// ratio, whether the two gave the same results to the last bit, and the
// machine's load (/proc/loadavg) before and after. Returns the exit status.
int runBatchBenchmark(const TriangleMesh& mesh, const std::vector<VertexPair>& pairs,
                      const GeodesicOptions& options, int threads, int rounds);

}  // namespace bench
}  // namespace geodesic
