// Global mode on real scanned meshes from ../shared/data (skipped when
// absent): every path is certified and within 1e-9 relative of the exact
// (MMP) length of the reference pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "geodesic/geodesic_solver.h"
#include "obj_reader.h"
#include "reference_pairs.h"

namespace geodesic {
namespace {

class GlobalRealMesh : public ::testing::TestWithParam<std::string> {};

TEST_P(GlobalRealMesh, CertifiedAndExactOnReferencePairs) {
  const std::string name = GetParam();
  const auto reference = testing::readReferencePairs();
  if (reference.count(name) == 0) {
    GTEST_SKIP() << "no shared reference data at " << testing::sharedDataDir();
  }
  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  ASSERT_TRUE(testing::readObj(testing::sharedDataDir() + "/meshes/" + name, points, triangles));
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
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

INSTANTIATE_TEST_SUITE_P(SharedData, GlobalRealMesh,
                         ::testing::Values("spot.obj", "stanford-bunny.obj", "nefertiti.obj"),
                         [](const auto& info) {
                           std::string s = info.param;
                           return s.substr(0, s.find_first_of(".-"));
                         });

}  // namespace
}  // namespace geodesic
