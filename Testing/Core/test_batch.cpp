// computePaths (batch_paths.h): on 1 and 2 threads every result is identical,
// to the last bit, to GeodesicSolver::computePath on the query alone, on
// generated meshes and on the shared real meshes (when present); a bad query
// gets its own error while the others succeed; progress comes from the
// calling thread only, and cancelling stops the batch; one thread allowed
// starts no thread, not even to build the search graph's landmarks.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "core_threads.h"
#include "geodesic/batch_paths.h"
#include "result_compare.h"
#include "shared_data.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::BuiltMesh;
using testing::expectIdentical;

// Each query on its own fresh solver, then the batch on 1 and 2 threads;
// returns how many queries have a path.
int expectBatchMatchesOneAtATime(const TriangleMesh& mesh, const std::vector<PathQuery>& queries) {
  std::vector<GeodesicResult> expected;
  int paths = 0;
  for (const PathQuery& query : queries) {
    GeodesicSolver solver(mesh);
    expected.push_back(solver.computePath(query.waypoints, query.options));
    paths += expected.back().status.ok() && !expected.back().points.empty();
  }
  for (int threads : {1, 2}) {
    BatchOptions options;
    options.threads = threads;
    const std::vector<GeodesicResult> results = computePaths(mesh, queries, options);
    EXPECT_EQ(results.size(), queries.size());
    for (std::size_t q = 0; q < queries.size() && q < results.size(); ++q) {
      expectIdentical(expected[q], results[q],
                      "query " + std::to_string(q) + ", " + std::to_string(threads) + " threads");
    }
  }
  return paths;
}

GeodesicOptions globalOptions(bool global) {
  GeodesicOptions options;
  options.global = global;
  return options;
}

// Pairs of random face points and vertices, chains of waypoints, closed
// loops, in the local and the global mode (a random vertex pair may be one
// point: that query fails, in the batch as alone).
std::vector<PathQuery> mixedQueries(const TriangleMesh& mesh, unsigned seed) {
  testing::Random random(seed);
  std::vector<PathQuery> queries;
  auto vertex = [&] {
    return SurfacePoint::atVertex(static_cast<int>(random.uniform() * mesh.numVertices()));
  };
  for (int i = 0; i < 12; ++i) {
    PathQuery query;
    query.options = globalOptions(i % 2 == 0);
    const int kind = i % 4;
    if (kind == 0) query.waypoints = {vertex(), vertex()};
    if (kind == 1) query.waypoints = {testing::randomFacePoint(mesh, random), vertex()};
    if (kind == 2) {
      for (int k = 0; k < 4; ++k) query.waypoints.push_back(testing::randomFacePoint(mesh, random));
    }
    if (kind == 3) {
      query.waypoints = {vertex(), testing::randomFacePoint(mesh, random), vertex()};
      query.options.closedLoop = true;
    }
    queries.push_back(query);
  }
  return queries;
}

TEST(Batch, GeneratedMeshesMatchOneAtATime) {
  const BuiltMesh sphere(testing::perturbed(testing::icosphere(3), 0.01, 3));
  EXPECT_GE(expectBatchMatchesOneAtATime(sphere.mesh, mixedQueries(sphere.mesh, 11)), 10);
  const BuiltMesh saddle(testing::saddle(16));
  EXPECT_GE(expectBatchMatchesOneAtATime(saddle.mesh, mixedQueries(saddle.mesh, 12)), 10);
  const BuiltMesh plane(testing::planeWithRandomInteriorVertices(14, 5));
  EXPECT_GE(expectBatchMatchesOneAtATime(plane.mesh, mixedQueries(plane.mesh, 13)), 10);
}

TEST(Batch, RealMeshesMatchOneAtATime) {
  const auto reference = testing::readReferencePairs();
  if (reference.empty()) GTEST_SKIP() << "no shared reference data at " << testing::sharedDataDir();
  for (const auto& [name, pairs] : reference) {
    TriangleMesh mesh;
    if (!testing::loadSharedMesh(name, mesh)) continue;
    std::vector<PathQuery> queries;
    PathQuery chain;  // every pair's source in turn: one path of many legs
    chain.options = globalOptions(false);
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      // The global mode on a third of the pairs keeps the test short.
      queries.push_back({{SurfacePoint::atVertex(pairs[i].source),
                          SurfacePoint::atVertex(pairs[i].target)},
                         globalOptions(i % 3 == 0)});
      chain.waypoints.push_back(SurfacePoint::atVertex(pairs[i].source));
    }
    queries.push_back(chain);
    SCOPED_TRACE(name);
    EXPECT_EQ(expectBatchMatchesOneAtATime(mesh, queries), static_cast<int>(queries.size()));
  }
}

TEST(Batch, BadQueriesGetTheirOwnErrors) {
  // Two separate squares: a path from one to the other is disconnected.
  testing::MeshArrays arrays = testing::planeWithRandomInteriorVertices(6, 1);
  const int first = arrays.numVertices();
  testing::addPoint(arrays, 5, 0, 0);
  testing::addPoint(arrays, 6, 0, 0);
  testing::addPoint(arrays, 5, 1, 0);
  testing::addTriangle(arrays, first, first + 1, first + 2);
  const BuiltMesh built(arrays);
  const TriangleMesh& mesh = built.mesh;
  const SurfacePoint a = SurfacePoint::atVertex(0), b = SurfacePoint::atVertex(40);
  std::vector<PathQuery> queries = {
      {{a, b}, {}},
      {{a, SurfacePoint::atVertex(100000)}, {}},             // out of range
      {{a}, {}},                                             // one point
      {{b, b}, {}},                                          // the same point twice: that point
      {{a, SurfacePoint::atVertex(first)}, {}},              // other component
      {{b, a, SurfacePoint::atVertex(first), b}, {}},        // a bad middle leg
      {{SurfacePoint::inFace(0, 0.5, 0.5, 0.5), a}, {}},     // weights do not sum to 1
      {{b, a}, globalOptions(true)},
  };
  EXPECT_EQ(expectBatchMatchesOneAtATime(mesh, queries), 3);
  const std::vector<GeodesicResult> results = computePaths(mesh, queries, {});
  EXPECT_TRUE(results[0].status.ok());
  EXPECT_TRUE(results[7].status.ok());
  ASSERT_TRUE(results[3].status.ok()) << results[3].status.message;
  EXPECT_EQ(results[3].points.size(), 1u);
  EXPECT_TRUE(results[3].locallyShortest);
  EXPECT_EQ(results[3].length, 0.0);
  for (int q : {1, 2, 4, 5, 6}) EXPECT_FALSE(results[q].status.ok()) << "query " << q;
  EXPECT_EQ(results[4].status.code, StatusCode::Disconnected);
  EXPECT_NE(results[5].status.message.find("leg 1"), std::string::npos) << results[5].status.message;
}

std::vector<PathQuery> manyPairs(const TriangleMesh& mesh, int count, bool global) {
  testing::Random random(7);
  std::vector<PathQuery> queries;
  for (int i = 0; i < count; ++i) {
    queries.push_back({{testing::randomFacePoint(mesh, random), testing::randomFacePoint(mesh, random)},
                       globalOptions(global)});
  }
  return queries;
}

TEST(Batch, ProgressOnTheCallingThreadOnlyAndNeverDecreasing) {
  const BuiltMesh sphere(testing::icosphere(4));
  const std::vector<PathQuery> queries = manyPairs(sphere.mesh, 16, true);
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<double> fractions;
  bool otherThread = false;
  BatchOptions options;
  options.threads = 2;
  options.progress = [&](double fraction) {
    otherThread = otherThread || std::this_thread::get_id() != caller;
    fractions.push_back(fraction);
    return true;
  };
  const std::vector<GeodesicResult> results = computePaths(sphere.mesh, queries, options);
  EXPECT_FALSE(otherThread);
  ASSERT_FALSE(fractions.empty());
  for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]);
  EXPECT_GE(fractions.front(), 0.0);
  EXPECT_LE(fractions.back(), 1.0);
  for (const GeodesicResult& r : results) EXPECT_TRUE(r.status.ok()) << r.status.message;
}

TEST(Batch, CancellingStopsEveryThread) {
  const BuiltMesh sphere(testing::icosphere(4));
  const std::vector<PathQuery> queries = manyPairs(sphere.mesh, 40, true);
  const double total = static_cast<double>(queries.size());
  GeodesicSolver solver(sphere.mesh);
  for (int threads : {1, 2}) {
    SCOPED_TRACE(std::to_string(threads) + " threads");
    // What finished after a cancel: at most what the callback was told was
    // done, plus a leg per thread in flight and one each thread may have
    // taken before it saw the cancel. (How far the other thread got before
    // the calling thread's first report depends on the scheduler: on a loaded
    // machine it may finish everything first, and then nothing is left to
    // cancel.)
    auto check = [&](const std::vector<GeodesicResult>& results, double cancelledAt) -> int {
      if (cancelledAt < 0) {
        // Every leg finished before the callback cancelled (it is not
        // called after the last one): then there was nothing to cancel.
        for (const GeodesicResult& r : results) EXPECT_TRUE(r.status.ok());
        std::printf("%d threads: all finished before the callback cancelled\n", threads);
        return static_cast<int>(results.size());
      }
      int finished = 0, cancelled = 0;
      for (std::size_t q = 0; q < queries.size(); ++q) {
        if (results[q].status.ok()) {
          ++finished;
          expectIdentical(solver.computePath(queries[q].waypoints, queries[q].options),
                          results[q], "query " + std::to_string(q));
        } else {
          ++cancelled;
          EXPECT_EQ(results[q].status.code, StatusCode::NotConverged);
          EXPECT_EQ(results[q].status.message, "cancelled by the caller");
          EXPECT_TRUE(results[q].points.empty());
        }
      }
      EXPECT_LE(finished, cancelledAt * total + 2 * threads);
      if (cancelledAt * total + 2 * threads < total) EXPECT_GT(cancelled, 0);
      std::printf("%d threads, cancelled at %.3f: %d finished, %d cancelled\n", threads,
                  cancelledAt, finished, cancelled);
      return finished;
    };
    BatchOptions options;
    options.threads = threads;
    // Cancelled at the first report.
    double cancelledAt = -1;
    options.progress = [&](double fraction) {
      if (cancelledAt < 0) cancelledAt = fraction;
      return false;
    };
    std::vector<GeodesicResult> results = computePaths(sphere.mesh, queries, options);
    check(results, cancelledAt);
    // Cancelled halfway: what finished is what computePath gives, the rest is cancelled.
    cancelledAt = -1;
    options.progress = [&](double fraction) {
      if (fraction < 0.5) return true;
      if (cancelledAt < 0) cancelledAt = fraction;
      return false;
    };
    results = computePaths(sphere.mesh, queries, options);
    EXPECT_GT(check(results, cancelledAt), 0);
  }
}

TEST(Batch, AnExceptionOfTheProgressCallbackReachesTheCaller) {
  const BuiltMesh sphere(testing::icosphere(4));
  const std::vector<PathQuery> queries = manyPairs(sphere.mesh, 12, true);
  for (int threads : {1, 2}) {
    BatchOptions options;
    options.threads = threads;
    options.progress = [](double) -> bool { throw std::runtime_error("stop here"); };
    EXPECT_THROW(computePaths(sphere.mesh, queries, options), std::runtime_error)
        << threads << " threads";
  }
}

TEST(Batch, ReusedBatchAndMoreThreadsThanLegs) {
  const BuiltMesh plane(testing::planeWithRandomInteriorVertices(10, 2));
  const std::vector<PathQuery> queries = manyPairs(plane.mesh, 3, false);
  PathBatch batch(plane.mesh);
  BatchOptions options;
  options.threads = 8;
  const std::vector<GeodesicResult> first = batch.computePaths(queries, options);
  options.threads = 0;  // all cores
  const std::vector<GeodesicResult> second = batch.computePaths(queries, options);
  for (std::size_t q = 0; q < queries.size(); ++q) {
    expectIdentical(batch.solver().computePath(queries[q].waypoints, queries[q].options), first[q],
                    "first batch, query " + std::to_string(q));
    expectIdentical(first[q], second[q], "second batch, query " + std::to_string(q));
  }
  EXPECT_TRUE(batch.computePaths({}, options).empty());
}

// BatchOptions::threads = 1 (the filters' NumberOfThreads = 1): every leg on
// the calling thread and the search graph built there too (its landmarks,
// on a mesh of 1,000 vertices or more, otherwise take a second thread).
TEST(Batch, OneThreadStartsNoThread) {
  const BuiltMesh sphere(testing::icosphere(4));  // 2,562 vertices
  ASSERT_GE(sphere.mesh.numVertices(), 1000);
  const std::vector<PathQuery> single = manyPairs(sphere.mesh, 1, false);
  const std::vector<PathQuery> several = manyPairs(sphere.mesh, 4, false);
  BatchOptions options;
  options.threads = 1;
  const long before = threadsStarted();
  PathBatch batch(sphere.mesh);
  const std::vector<GeodesicResult> one = batch.computePaths(single, options);
  const std::vector<GeodesicResult> four = batch.computePaths(several, options);
  EXPECT_EQ(threadsStarted(), before);
  ASSERT_TRUE(one[0].status.ok()) << one[0].status.message;
  EXPECT_EQ(one[0].relaxationThreads, 1);
  // Two allowed, one leg, on a fresh batch: the landmarks' second builder
  // starts (on a machine of two cores or more; the leg's second-start worker
  // may start too).
  options.threads = 2;
  PathBatch two(sphere.mesh);
  const long beforeTwo = threadsStarted();
  const std::vector<GeodesicResult> again = two.computePaths(single, options);
  if (std::thread::hardware_concurrency() > 1) EXPECT_GE(threadsStarted() - beforeTwo, 1);
  expectIdentical(one[0], again[0], "one leg on two threads");
  // And several legs: one per thread (each leg's starts in turn).
  const std::vector<GeodesicResult> legs = two.computePaths(several, options);
  for (std::size_t q = 0; q < several.size(); ++q) {
    expectIdentical(four[q], legs[q], "query " + std::to_string(q));
  }
}

}  // namespace
}  // namespace geodesic
