// Real scanned meshes from ../shared/data (skipped when absent): every path is
// locally shortest, never longer than its edge path, never shorter than the
// exact (MMP) geodesic, and at least as accurate as FlipOut per mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "geodesic/geodesic_solver.h"
#include "obj_reader.h"
#include "reference_pairs.h"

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
  std::vector<double> points;
  std::vector<std::int64_t> triangles;
  ASSERT_TRUE(testing::readObj(testing::sharedDataDir() + "/meshes/" + name, points, triangles));
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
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

INSTANTIATE_TEST_SUITE_P(SharedData, RealMesh,
                         ::testing::Values("spot.obj", "stanford-bunny.obj", "nefertiti.obj"),
                         [](const auto& info) {
                           std::string s = info.param;
                           return s.substr(0, s.find_first_of(".-"));
                         });

}  // namespace
}  // namespace geodesic
