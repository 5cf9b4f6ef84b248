// Welding of exactly coincident points (triangle soups) and the default
// endpoints on the largest connected piece.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geodesic/default_endpoints.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/point_welding.h"
#include "geodesic/triangle_mesh.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

// Every triangle of `mesh` with its own three points, as a reader of a
// UV-mapped OBJ file produces.
MeshArrays toSoup(const MeshArrays& mesh) {
  MeshArrays soup;
  for (std::size_t t = 0; t < mesh.triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t v = mesh.triangles[t + k];
      testing::addPoint(soup, mesh.points[3 * v], mesh.points[3 * v + 1], mesh.points[3 * v + 2]);
    }
    const std::int64_t first = static_cast<std::int64_t>(t);
    testing::addTriangle(soup, first, first + 1, first + 2);
  }
  return soup;
}

TEST(PointWelding, SoupOfACubeWeldsBackToItsEightCorners) {
  const MeshArrays cube = testing::unitCube(1);
  const MeshArrays soup = toSoup(cube);
  ASSERT_EQ(soup.points.size() / 3, 36u);
  const PointWelding welding = weldCoincidentPoints(soup.points);
  EXPECT_EQ(welding.weldedPoints, 36 - 8);
  for (std::size_t i = 0; i < welding.representative.size(); ++i) {
    const std::int64_t r = welding.representative[i];
    EXPECT_LE(r, static_cast<std::int64_t>(i));
    EXPECT_EQ(welding.representative[r], r) << "a representative is its own";
    for (int c = 0; c < 3; ++c) EXPECT_EQ(soup.points[3 * r + c], soup.points[3 * i + c]);
  }

  TriangleMesh unwelded;
  ASSERT_TRUE(TriangleMesh::build(soup.points, soup.triangles, unwelded).ok());
  EXPECT_EQ(unwelded.numComponents(), 12);
  std::vector<std::int64_t> triangles = soup.triangles;
  applyWelding(welding, triangles);
  TriangleMesh welded;
  ASSERT_TRUE(TriangleMesh::build(soup.points, triangles, welded).ok());
  // 8 used corners form one closed surface; the 28 unused twins are isolated.
  EXPECT_EQ(welded.numComponents(), 1 + 28);
  EXPECT_EQ(welded.boundaryEdges(), 0);
  EXPECT_EQ(welded.numEdges(), 18);

  // Corner (0,0,0) to the opposite corner (1,1,1): sqrt(5) over two faces.
  GeodesicSolver solver(welded);
  int a = -1, b = -1;
  for (int v = 0; v < welded.numVertices(); ++v) {
    if (welded.vertexFace(v) == TriangleMesh::kNone) continue;
    const Vec3& x = welded.position(v);
    if (x.x == 0.0 && x.y == 0.0 && x.z == 0.0) a = v;
    if (x.x == 1.0 && x.y == 1.0 && x.z == 1.0) b = v;
  }
  ASSERT_GE(a, 0);
  ASSERT_GE(b, 0);
  const GeodesicResult result =
      solver.computePath({SurfacePoint::atVertex(a), SurfacePoint::atVertex(b)}, GeodesicOptions());
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  EXPECT_NEAR(result.length, std::sqrt(5.0), 1e-14);
}

TEST(PointWelding, OnlyExactCoincidenceWelds) {
  const double next = std::nextafter(1.0, 2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> points = {
      1.0, 2.0, 3.0,   // 0
      1.0, 2.0, next,  // 1: one ulp away, not welded
      0.0, 0.0, 0.0,   // 2
      -0.0, 0.0, 0.0,  // 3: -0 == 0, welded to 2
      nan, 0.0, 0.0,   // 4: never welded
      nan, 0.0, 0.0,   // 5
      1.0, 2.0, 3.0,   // 6: welded to 0
  };
  const PointWelding welding = weldCoincidentPoints(points);
  EXPECT_EQ(welding.representative, (std::vector<std::int64_t>{0, 1, 2, 2, 4, 5, 0}));
  EXPECT_EQ(welding.weldedPoints, 2);
  std::vector<std::int64_t> triangles = {6, 3, 1, 7, -1, 5};
  applyWelding(welding, triangles);
  EXPECT_EQ(triangles, (std::vector<std::int64_t>{0, 2, 1, 7, -1, 5})) << "out of range kept";
}

TEST(DefaultEndpoints, LargestPieceAndItsFarEnds) {
  // A 1x1 square (two triangles) and, apart from it, a 3x1 strip: the strip
  // is the largest piece, its far ends the corners (10,0,0)-(13,1,0).
  MeshArrays m;
  testing::addPoint(m, 0, 0, 0);
  testing::addPoint(m, 1, 0, 0);
  testing::addPoint(m, 0, 1, 0);
  testing::addPoint(m, 1, 1, 0);
  testing::addGridCell(m, 0, 1, 2, 3, true);
  for (int i = 0; i <= 3; ++i) {
    testing::addPoint(m, 10 + i, 0, 0);
    testing::addPoint(m, 10 + i, 1, 0);
  }
  for (int i = 0; i < 3; ++i) {
    testing::addGridCell(m, 4 + 2 * i, 6 + 2 * i, 5 + 2 * i, 7 + 2 * i, true);
  }
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  ASSERT_EQ(mesh.numComponents(), 2);
  const DefaultEndpoints ends = findDefaultEndpoints(mesh);
  EXPECT_EQ(ends.component, mesh.component(4));
  EXPECT_DOUBLE_EQ(ends.componentArea, 3.0);
  EXPECT_NEAR(distance(mesh.position(ends.start), mesh.position(ends.end)), std::sqrt(10.0),
              1e-15);
}

TEST(DefaultEndpoints, NoFacesGivesNone) {
  const TriangleMesh mesh;  // never built: no faces
  const DefaultEndpoints ends = findDefaultEndpoints(mesh);
  EXPECT_EQ(ends.start, TriangleMesh::kNone);
  EXPECT_EQ(ends.end, TriangleMesh::kNone);
}

}  // namespace
}  // namespace geodesic
