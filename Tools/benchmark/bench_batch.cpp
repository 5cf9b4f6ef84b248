// bench_geodesic --threads N (bench_batch.h). Each round times the whole
// batch, solvers included (a PathBatch keeps them between rounds, so after
// the first round only the paths count): pairs/s is pairs / wall-clock
// seconds. The best round of each thread count is the figure least disturbed
// by other work on the machine; the load average says how busy it was, and
// the cores the run kept busy (process CPU time / wall-clock time) whether
// the threads got the cores: on a loaded machine (Linux gives each session a
// fair share, whatever its thread count) 2 threads may get little more than
// one core.
#include "bench_batch.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "geodesic/batch_paths.h"

namespace geodesic {
namespace bench {

namespace {

std::string loadAverage() {
  std::ifstream in("/proc/loadavg");
  std::string line;
  std::getline(in, line);
  return line.empty() ? "unknown" : line;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Same status, points and length, bit for bit.
bool sameResults(const std::vector<GeodesicResult>& a, const std::vector<GeodesicResult>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].status.code != b[i].status.code || !sameBits(a[i].length, b[i].length) ||
        a[i].points.size() != b[i].points.size()) {
      return false;
    }
    for (std::size_t k = 0; k < a[i].points.size(); ++k) {
      const Vec3& p = a[i].points[k].position;
      const Vec3& q = b[i].points[k].position;
      if (!sameBits(p.x, q.x) || !sameBits(p.y, q.y) || !sameBits(p.z, q.z)) return false;
    }
  }
  return true;
}

}  // namespace

int runBatchBenchmark(const TriangleMesh& mesh, const std::vector<VertexPair>& pairs,
                      const GeodesicOptions& options, int threads, int rounds) {
  std::vector<PathQuery> queries;
  for (const VertexPair& pair : pairs) {
    queries.push_back(
        {{SurfacePoint::atVertex(pair.source), SurfacePoint::atVertex(pair.target)}, options});
  }
  std::printf("batch: %zu pairs, %s mode, 1 thread against %d, %d rounds; load before: %s\n",
              queries.size(), options.global ? "global" : "local", threads, rounds,
              loadAverage().c_str());
  PathBatch batch(mesh);
  double best[2] = {0, 0};
  bool identical = true;
  std::vector<GeodesicResult> results[2];
  for (int round = 1; round <= rounds; ++round) {
    double rate[2] = {0, 0}, cores[2] = {0, 0};
    for (int run = 0; run < 2; ++run) {
      BatchOptions batchOptions;
      batchOptions.threads = run == 0 ? 1 : threads;
      const auto t0 = std::chrono::steady_clock::now();
      const std::clock_t cpu0 = std::clock();
      results[run] = batch.computePaths(queries, batchOptions);
      const double cpuSeconds = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
      const double seconds = std::max(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 1e-9);
      rate[run] = queries.size() / seconds;
      cores[run] = cpuSeconds / seconds;
      best[run] = std::max(best[run], rate[run]);
    }
    identical = identical && sameResults(results[0], results[1]);
    std::printf("round %d: 1 thread %.3f pairs/s (%.2f cores busy), %d threads %.3f pairs/s "
                "(%.2f cores busy), ratio %.3f\n",
                round, rate[0], cores[0], threads, rate[1], cores[1], rate[1] / rate[0]);
  }
  int failed = 0;
  for (const GeodesicResult& r : results[0]) failed += !r.status.ok();
  std::printf("pairs/s (best round): 1 thread %.3f, %d threads %.3f, ratio %.3f; "
              "results identical: %s; failed pairs: %d; load after: %s\n",
              best[0], threads, best[1], best[1] / best[0], identical ? "yes" : "NO", failed,
              loadAverage().c_str());
  return identical ? 0 : 1;
}

}  // namespace bench
}  // namespace geodesic
