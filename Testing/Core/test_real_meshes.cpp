// Real scanned meshes from ../shared/data (skipped when absent). The local
// mode: every path is locally shortest, never longer than its edge path,
// never shorter than the exact (MMP) geodesic, and at least as accurate as
// FlipOut per mesh. The global mode: exact and certified.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>

#include "geodesic/geodesic_solver.h"
#include "shared_data.h"

namespace geodesic {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

class RealMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(RealMesh, AtLeastAsAccurateAsFlipOut) {
  const std::string name = GetParam();
  const auto reference = testing::readReferencePairs();
  if (reference.count(name) == 0) GTEST_SKIP() << "no shared reference data at " << testing::sharedDataDir();
  TriangleMesh mesh;
  ASSERT_TRUE(testing::loadSharedMesh(name, mesh));
  GeodesicSolver solver(mesh);
  std::vector<double> ours, flipout;
  int oursExact = 0, flipoutExact = 0;
  for (const testing::ReferencePair& pair : reference.at(name)) {
    const GeodesicResult r = solver.computePath(
        {SurfacePoint::atVertex(pair.source), SurfacePoint::atVertex(pair.target)});
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(r.locallyShortest) << name << " " << pair.source << "-" << pair.target;
    EXPECT_LE(r.length, r.initialLength * (1 + 1e-12));
    // No surface path is shorter than the exact geodesic.
    EXPECT_GE(r.length, pair.exact * (1 - 1e-9)) << pair.source << "-" << pair.target;
    ours.push_back(r.length / pair.exact - 1);
    flipout.push_back(pair.flipout / pair.exact - 1);
    oursExact += ours.back() <= 1e-6;
    flipoutExact += flipout.back() <= 1e-6;
  }
  const double n = static_cast<double>(ours.size());
  std::printf("[%s] within 1e-6 of exact: ours %.0f%%, FlipOut %.0f%%; median excess ours %.3g, "
              "FlipOut %.3g; worst ours %.3g, FlipOut %.3g\n",
              name.c_str(), 100 * oursExact / n, 100 * flipoutExact / n, median(ours),
              median(flipout), *std::max_element(ours.begin(), ours.end()),
              *std::max_element(flipout.begin(), flipout.end()));
  EXPECT_GE(oursExact, flipoutExact);
  EXPECT_LE(median(ours), median(flipout) + 1e-12);
}

// The global mode: every path certified and within 1e-9 relative of the
// exact (MMP) length.
TEST_P(RealMesh, GlobalModeIsExactAndCertified) {
  const std::string name = GetParam();
  const auto reference = testing::readReferencePairs();
  if (reference.count(name) == 0) {
    GTEST_SKIP() << "no shared reference data at " << testing::sharedDataDir();
  }
  TriangleMesh mesh;
  ASSERT_TRUE(testing::loadSharedMesh(name, mesh));
  GeodesicSolver solver(mesh);
  GeodesicOptions options;
  options.global = true;
  double worst = 0, seconds = 0;
  std::int64_t windows = 0;
  for (const testing::ReferencePair& pair : reference.at(name)) {
    const auto start = std::chrono::steady_clock::now();
    const GeodesicResult r = solver.computePath(
        {SurfacePoint::atVertex(pair.source), SurfacePoint::atVertex(pair.target)}, options);
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_TRUE(r.globallyShortest) << name << " " << pair.source << "-" << pair.target << ": "
                                    << r.notGloballyShortestReason;
    EXPECT_TRUE(r.locallyShortest) << pair.source << "-" << pair.target;
    EXPECT_NEAR(r.length / pair.exact, 1.0, 1e-9) << pair.source << "-" << pair.target;
    worst = std::max(worst, std::fabs(r.length / pair.exact - 1));
    windows += r.globalWindows;
  }
  const double n = static_cast<double>(reference.at(name).size());
  std::printf("[%s] global: worst relative error %.3g, mean %.1f ms and %.0f windows per pair\n",
              name.c_str(), worst, 1000 * seconds / n, windows / n);
}

INSTANTIATE_TEST_SUITE_P(SharedData, RealMesh,
                         ::testing::Values("spot.obj", "stanford-bunny.obj", "nefertiti.obj"),
                         [](const auto& info) {
                           std::string s = info.param;
                           return s.substr(0, s.find_first_of(".-"));
                         });

}  // namespace
}  // namespace geodesic
