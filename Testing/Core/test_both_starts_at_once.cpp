// GeodesicOptions::legThreads (parallel_starts.h): a leg that searches and
// relaxes its two starts at once, on two threads, gives the bits it gives on one thread; the
// batch uses it when it has threads to spare; progress stays on the calling
// thread; cancelling and exceptions end it cleanly; a second start the worker
// has not begun is taken back by the calling thread, with the same bits. Run
// under ThreadSanitizer by Tools/run-sanitizers.sh.
//
// The tests that assert a leg ran on two threads keep the calling thread
// from taking the second start back (StartWorker::setTakeBackForTesting):
// whether the worker begins it first depends on the scheduler.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdio>
#include <stdexcept>
#include <thread>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/wait.h>
#include <unistd.h>
#endif

#include "geodesic/batch_paths.h"
#include "parallel_starts.h"
#include "result_compare.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::BuiltMesh;
using testing::expectIdentical;

// Sets the take-back mode for one test and restores the default after it.
class TakeBackMode {
 public:
  explicit TakeBackMode(StartWorker::TakeBack mode) { StartWorker::setTakeBackForTesting(mode); }
  ~TakeBackMode() { StartWorker::setTakeBackForTesting(StartWorker::TakeBack::WhenUnbegun); }
};

// The tests below that count legs run on two threads.
class BothStartsAtOnce : public ::testing::Test {
  TakeBackMode mode_{StartWorker::TakeBack::Never};
};

const testing::MeshArrays kBumpySphere = testing::perturbed(testing::icosphere(5), 0.01, 4);

GeodesicOptions withLegThreads(int threads, bool global = false) {
  GeodesicOptions options;
  options.legThreads = threads;
  options.global = global;
  return options;
}

// Face points at least `apart` apart: long enough initial paths for the
// second thread (6 typical edge lengths apart).
std::vector<std::vector<SurfacePoint>> farPairs(const TriangleMesh& mesh, int count, unsigned seed,
                                                double apart) {
  testing::Random random(seed);
  std::vector<std::vector<SurfacePoint>> pairs;
  while (static_cast<int>(pairs.size()) < count) {
    const SurfacePoint a = testing::randomFacePoint(mesh, random);
    const SurfacePoint b = testing::randomFacePoint(mesh, random);
    if (distance(positionOf(mesh, a), positionOf(mesh, b)) > apart) pairs.push_back({a, b});
  }
  return pairs;
}

// Each pair on one thread and on two; returns how many used two.
int expectSameBitsOnTwoThreads(const TriangleMesh& mesh, double apart, unsigned seed,
                               bool global) {
  int atOnce = 0;
  GeodesicSolver one(mesh), two(mesh);
  for (const auto& pair : farPairs(mesh, 8, seed, apart)) {
    const GeodesicResult expected = one.computePath(pair, withLegThreads(1, global));
    const GeodesicResult actual = two.computePath(pair, withLegThreads(2, global));
    EXPECT_TRUE(expected.status.ok()) << expected.status.message;
    EXPECT_EQ(expected.relaxationThreads, 1);
    expectIdentical(expected, actual, "seed " + std::to_string(seed));
    atOnce += actual.relaxationThreads == 2;
  }
  return atOnce;
}

TEST_F(BothStartsAtOnce, SameBitsAsOneThread) {
  const BuiltMesh plane(testing::planeWithRandomInteriorVertices(48, 3));
  EXPECT_GE(expectSameBitsOnTwoThreads(plane.mesh, 1.1, 1, false), 6);
  const BuiltMesh saddle(testing::saddle(64));
  EXPECT_GE(expectSameBitsOnTwoThreads(saddle.mesh, 2.2, 2, false), 6);
  // The unit sphere, bumpy: local geodesics from the two starts often differ.
  const BuiltMesh sphere(kBumpySphere);
  EXPECT_GE(expectSameBitsOnTwoThreads(sphere.mesh, 1.7, 3, false), 6);
  EXPECT_GE(expectSameBitsOnTwoThreads(sphere.mesh, 1.7, 4, true), 6);
}

// The searches run on the two threads too: a leg they refuse gives the
// refusal of one thread, and the solver stays usable.
TEST_F(BothStartsAtOnce, ARefusalIsTheOneOfOneThread) {
  testing::MeshArrays m = testing::planeWithRandomInteriorVertices(48, 9);
  const testing::MeshArrays lower = m;
  const std::int64_t offset = m.numVertices();
  for (std::size_t i = 0; i < lower.points.size(); ++i) {
    m.points.push_back(lower.points[i] + (i % 3 == 2 ? 1.0 : 0.0));  // a plane 1 above
  }
  for (std::int64_t v : lower.triangles) m.triangles.push_back(v + offset);
  const BuiltMesh planes(m);
  ASSERT_EQ(planes.mesh.numComponents(), 2);
  const SurfacePoint below = SurfacePoint::inFace(0, 0.2, 0.3, 0.5);
  const SurfacePoint above = SurfacePoint::inFace(planes.mesh.numFaces() - 1, 0.2, 0.3, 0.5);
  GeodesicSolver one(planes.mesh), two(planes.mesh);
  const GeodesicResult expected = one.computePath({below, above}, withLegThreads(1));
  const GeodesicResult actual = two.computePath({below, above}, withLegThreads(2));
  EXPECT_EQ(expected.status.code, StatusCode::Disconnected);
  EXPECT_EQ(actual.status.code, expected.status.code);
  EXPECT_EQ(actual.status.message, expected.status.message);
  EXPECT_TRUE(actual.points.empty());
  const SurfacePoint farBelow = SurfacePoint::inFace(lower.numFaces() - 1, 0.2, 0.3, 0.5);
  const GeodesicResult next = two.computePath({below, farBelow}, withLegThreads(2));
  EXPECT_EQ(next.relaxationThreads, 2);
  expectIdentical(one.computePath({below, farBelow}, withLegThreads(1)), next, "after a refusal");
}

TEST_F(BothStartsAtOnce, BatchWithThreadsToSpare) {
  const BuiltMesh plane(testing::planeWithRandomInteriorVertices(48, 5));
  const auto pairs = farPairs(plane.mesh, 2, 6, 1.1);
  GeodesicSolver solver(plane.mesh);
  // One leg on two threads: both starts at once; two legs on two threads: one each.
  BatchOptions options;
  options.threads = 2;
  const std::vector<GeodesicResult> single = computePaths(plane.mesh, {{pairs[0], {}}}, options);
  ASSERT_EQ(single.size(), 1u);
  EXPECT_EQ(single[0].relaxationThreads, 2);
  expectIdentical(solver.computePath(pairs[0]), single[0], "one leg");
  const std::vector<GeodesicResult> two =
      computePaths(plane.mesh, {{pairs[0], {}}, {pairs[1], {}}}, options);
  ASSERT_EQ(two.size(), 2u);
  for (int q = 0; q < 2; ++q) {
    EXPECT_EQ(two[q].relaxationThreads, 1);
    expectIdentical(solver.computePath(pairs[q]), two[q], "two legs, query " + std::to_string(q));
  }
}

TEST_F(BothStartsAtOnce, ProgressOnTheCallingThreadAndCancelling) {
  const BuiltMesh sphere(kBumpySphere);
  const auto pairs = farPairs(sphere.mesh, 4, 7, 1.7);
  const std::thread::id caller = std::this_thread::get_id();
  GeodesicSolver solver(sphere.mesh);
  for (const auto& pair : pairs) {
    bool otherThread = false;
    int calls = 0;
    GeodesicOptions options = withLegThreads(2);
    options.progress = [&](double) {
      otherThread = otherThread || std::this_thread::get_id() != caller;
      ++calls;
      return false;  // cancel at the first report (the first pass)
    };
    const GeodesicResult cancelled = solver.computePath(pair, options);
    EXPECT_FALSE(otherThread);
    EXPECT_GE(calls, 1);
    EXPECT_EQ(cancelled.status.code, StatusCode::NotConverged);
    EXPECT_EQ(cancelled.status.message, "cancelled by the caller");
    EXPECT_TRUE(cancelled.points.empty());
    // The solver is unharmed: the next query is the one-thread result.
    const GeodesicResult next = solver.computePath(pair, withLegThreads(2));
    EXPECT_EQ(next.relaxationThreads, 2);
    expectIdentical(GeodesicSolver(sphere.mesh).computePath(pair, withLegThreads(1)), next,
                    "after cancelling");
  }
}

TEST_F(BothStartsAtOnce, AnExceptionOfTheProgressCallbackReachesTheCaller) {
  const BuiltMesh sphere(kBumpySphere);
  const auto pairs = farPairs(sphere.mesh, 2, 8, 1.7);
  GeodesicSolver solver(sphere.mesh);
  GeodesicOptions options = withLegThreads(2);
  options.progress = [](double) -> bool { throw std::runtime_error("stop here"); };
  for (const auto& pair : pairs) EXPECT_THROW(solver.computePath(pair, options), std::runtime_error);
  expectIdentical(GeodesicSolver(sphere.mesh).computePath(pairs[0]),
                  solver.computePath(pairs[0], withLegThreads(2)), "after the exception");
}

// Taken back, the second start runs on the calling thread after the first,
// with the bits of one thread, progress reported there and cancelling
// working; the worker then takes the next leg again.
TEST(TakeBack, ASecondStartTakenBackGivesTheBitsOfOneThread) {
  const BuiltMesh sphere(kBumpySphere);
  const auto pairs = farPairs(sphere.mesh, 4, 10, 1.7);
  GeodesicSolver one(sphere.mesh), two(sphere.mesh);
  {
    const TakeBackMode always(StartWorker::TakeBack::Always);
    for (const auto& pair : pairs) {
      const GeodesicResult taken = two.computePath(pair, withLegThreads(2));
      EXPECT_EQ(taken.relaxationThreads, 1);
      expectIdentical(one.computePath(pair, withLegThreads(1)), taken, "taken back");
    }
    // Progress: the reports of one thread (both starts report, in turn), all
    // on the calling thread; cancelling at the last one (in the second start's
    // relaxation) cancels the leg.
    const std::thread::id caller = std::this_thread::get_id();
    auto reports = [&](GeodesicSolver& solver, int legThreads, int cancelAt, bool& elsewhere,
                       GeodesicResult& result) {
      int calls = 0;
      GeodesicOptions options = withLegThreads(legThreads);
      options.progress = [&](double) {
        elsewhere = elsewhere || std::this_thread::get_id() != caller;
        return ++calls != cancelAt;
      };
      result = solver.computePath(pairs[0], options);
      return calls;
    };
    bool elsewhere = false;
    GeodesicResult result;
    const int inTurn = reports(one, 1, -1, elsewhere, result);
    EXPECT_EQ(reports(two, 2, -1, elsewhere, result), inTurn);
    EXPECT_TRUE(result.status.ok());
    EXPECT_EQ(reports(two, 2, inTurn, elsewhere, result), inTurn);
    EXPECT_FALSE(elsewhere);
    EXPECT_EQ(result.status.code, StatusCode::NotConverged);
    EXPECT_EQ(result.status.message, "cancelled by the caller");
    EXPECT_TRUE(result.points.empty());
  }
  const TakeBackMode never(StartWorker::TakeBack::Never);
  const GeodesicResult atOnce = two.computePath(pairs[1], withLegThreads(2));
  EXPECT_EQ(atOnce.relaxationThreads, 2);
  expectIdentical(one.computePath(pairs[1], withLegThreads(1)), atOnce, "at once again");
}

// With the default mode, whichever thread runs the second start, the bits
// are those of one thread.
TEST(TakeBack, EitherWayTheBitsOfOneThread) {
  const BuiltMesh plane(testing::planeWithRandomInteriorVertices(48, 11));
  GeodesicSolver one(plane.mesh), two(plane.mesh);
  int atOnce = 0;
  // Short legs too (6 typical edge lengths and more use two threads).
  for (const auto& pair : farPairs(plane.mesh, 24, 12, 0.2)) {
    const GeodesicResult actual = two.computePath(pair, withLegThreads(2));
    expectIdentical(one.computePath(pair, withLegThreads(1)), actual, "default");
    atOnce += actual.relaxationThreads == 2;
  }
  std::printf("[TakeBack] %d of 24 legs ran on two threads\n", atOnce);
}

// StartWorker itself: a first start that waits for the second to begin makes
// the worker run it (never taken back); a job's exception reaches the caller
// either way.
TEST(TakeBack, TheWorkerRunsWhatItHasBegun) {
  StartWorker worker;
  std::atomic<bool> begun{false};
  std::thread::id ranOn;
  const StartJob first = [&](std::atomic<bool>&, bool onCaller) {
    EXPECT_TRUE(onCaller);
    while (!begun.load()) std::this_thread::yield();
  };
  const StartJob second = [&](std::atomic<bool>&, bool onCaller) {
    EXPECT_FALSE(onCaller);
    ranOn = std::this_thread::get_id();
    begun = true;
  };
  EXPECT_EQ(worker.runBothAtOnce(first, second, {}), StartsRun::AtOnce);
  EXPECT_NE(ranOn, std::this_thread::get_id());
  {
    const TakeBackMode always(StartWorker::TakeBack::Always);
    bool secondOnCaller = false;
    EXPECT_EQ(worker.runBothAtOnce([](std::atomic<bool>&, bool) {},
                                   [&](std::atomic<bool>&, bool onCaller) {
                                     secondOnCaller = onCaller;
                                   },
                                   {}),
              StartsRun::TakenBack);
    EXPECT_TRUE(secondOnCaller);
    EXPECT_THROW(worker.runBothAtOnce([](std::atomic<bool>&, bool) {},
                                      [](std::atomic<bool>&, bool) {
                                        throw std::runtime_error("second");
                                      },
                                      {}),
                 std::runtime_error);
    // A failed first start (it sets cancel) leaves the taken-back second undone.
    bool secondRan = false;
    EXPECT_EQ(worker.runBothAtOnce([](std::atomic<bool>& cancel, bool) { cancel = true; },
                                   [&](std::atomic<bool>&, bool) { secondRan = true; }, {}),
              StartsRun::TakenBack);
    EXPECT_FALSE(secondRan);
  }
  begun = false;
  EXPECT_EQ(worker.runBothAtOnce(first, second, {}), StartsRun::AtOnce);
}

#if defined(__unix__) || defined(__APPLE__)
// The second thread is kept by the solver; the child of a fork() (a Python
// multiprocessing worker that inherited a mesh) has no such thread and must
// start its own rather than wait forever. Not in the ThreadSanitizer run
// (threads across a fork are outside what it models).
TEST(StartWorkerFork, AForkedChildStartsItsOwnThread) {
  const TakeBackMode never(StartWorker::TakeBack::Never);
  const BuiltMesh sphere(kBumpySphere);
  const auto pairs = farPairs(sphere.mesh, 2, 9, 1.7);
  GeodesicSolver solver(sphere.mesh);
  const GeodesicResult before = solver.computePath(pairs[0], withLegThreads(2));
  ASSERT_EQ(before.relaxationThreads, 2);
  const GeodesicResult expected = GeodesicSolver(sphere.mesh).computePath(pairs[1]);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    alarm(60);  // a hang ends the child with SIGALRM
    const GeodesicResult r = solver.computePath(pairs[1], withLegThreads(2));
    _exit(r.status.ok() && r.relaxationThreads == 2 && r.length == expected.length &&
                  r.points.size() == expected.points.size()
              ? 0
              : 1);
  }
  int status = 0;
  ASSERT_EQ(waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status)) << "the child did not exit (signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0) << ")";
  EXPECT_EQ(WIFEXITED(status) ? WEXITSTATUS(status) : -1, 0);
  // The parent's worker is unharmed.
  expectIdentical(expected, solver.computePath(pairs[1], withLegThreads(2)), "after the fork");
}
#endif

}  // namespace
}  // namespace geodesic
