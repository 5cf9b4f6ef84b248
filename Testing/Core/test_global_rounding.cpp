// The global mode where rounding lost shortest paths, minimized from a
// stress run of the whole solver: each certified a path longer than another
// certified one between the same points.
#include <gtest/gtest.h>

#include <vector>

#include "geodesic/geodesic_solver.h"
#include "window_overlap.h"

namespace geodesic {
namespace {

GeodesicResult globalPath(const TriangleMesh& mesh, const SurfacePoint& from, const SurfacePoint& to,
                          StartPath start) {
  GeodesicSolver solver(mesh);
  GeodesicOptions options;
  options.global = true;
  options.start = start;
  return solver.computePath({from, to}, options);
}

// Two windows with the same sigma: their distances cross where a linear
// equation says. Squared twice it is a perfect square, whose discriminant
// rounding made negative (-1.7e-18): the crossing was dropped and A, the
// winner at the overlap's middle, took the whole overlap, B's shorter part
// [0.206, 0.286] included.
TEST(GlobalRounding, WindowsOfEqualSigmaSplitWhereTheyCross) {
  const EdgeDistance a{0.18441095877805802, -1.2376634236274804, 0};
  const EdgeDistance b{-0.03658410222783065, -1.1992535010066963, 0};
  double a0 = 0.20596671214655668, a1 = 0.54653305782534345;
  double b0 = 0, b1 = 0.36984812800799688;
  const double x = (a.sx * a.sx + a.sy * a.sy - b.sx * b.sx - b.sy * b.sy) / (2 * (a.sx - b.sx));
  ASSERT_GT(x, a0);
  ASSERT_LT(x, b1);
  resolveOverlap(a, a0, a1, b, b0, b1);
  EXPECT_EQ(b0, 0);
  EXPECT_NEAR(b1, x, 1e-12);
  EXPECT_NEAR(a0, x, 1e-12);
  EXPECT_EQ(a1, 0.54653305782534345);
  // On either side of the crossing the kept window is the shorter one.
  EXPECT_LT(b.at(0.25), a.at(0.25));
  EXPECT_LT(a.at(0.4), b.at(0.4));
}

// The same loss on 13 triangles of an icosphere: the start across faces
// certified 2.3451336, the edge start 2.3423864.
TEST(GlobalRounding, BothStartsCertifyTheSameLengthOnAnIcospherePatch) {
  const std::vector<double> points = {
      -0.85065080835203999, 0, 0.52573111211913359,
      -0.50000000000000011, 0.30901699437494745, 0.80901699437494745,
      -0.80901699437494745, 0.50000000000000011, 0.30901699437494745,
      0, 0.52573111211913359, 0.85065080835203999,
      -0.3090169943749474, 0.80901699437494734, 0.5,
      -0.85065080835203999, 0, -0.52573111211913359,
      -1, 0, 0,
      -0.80901699437494745, 0.50000000000000011, -0.30901699437494745,
      0, 0, 1,
      -0.50000000000000011, -0.30901699437494745, 0.80901699437494745,
      -0.80901699437494745, -0.50000000000000011, -0.30901699437494745,
      -0.50000000000000011, 0.30901699437494745, -0.80901699437494745,
      -0.50000000000000011, -0.30901699437494745, -0.80901699437494745,
      0.50000000000000011, 0.30901699437494745, 0.80901699437494745};
  const std::vector<std::int64_t> triangles = {
      0, 1, 2,
      3, 4, 1,
      2, 1, 4,
      5, 6, 7,
      0, 2, 6,
      7, 6, 2,
      3, 1, 8,
      0, 9, 1,
      1, 9, 8,
      5, 10, 6,
      5, 11, 12,
      3, 8, 13,
      5, 12, 10};
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
  const SurfacePoint from = simplify(mesh, SurfacePoint::inFace(11, 0.1510184286759628, 0.4419220317109267,
                                                                  0.40705953961311053));
  const SurfacePoint to = simplify(mesh, SurfacePoint::inFace(10, 0.79456459706660454, 0, 0.20543540293339546));
  const GeodesicResult edges = globalPath(mesh, from, to, StartPath::Edges);
  const GeodesicResult across = globalPath(mesh, from, to, StartPath::AcrossFaces);
  const GeodesicResult reversed = globalPath(mesh, to, from, StartPath::AcrossFaces);
  ASSERT_TRUE(edges.globallyShortest && across.globallyShortest && reversed.globallyShortest);
  EXPECT_NEAR(across.length, 2.342386445323994, 1e-12);
  EXPECT_NEAR(edges.length, 2.342386445323994, 1e-12);
  EXPECT_NEAR(reversed.length, 2.342386445323994, 1e-12);
}

// A source on an edge 1e-17 from its end vertex (below the coordinates'
// rounding, on a piece of surface 1e-8 across at (1, 1, 1)) lies on the line
// of the other edges at that vertex: no window went beyond them, and a local
// geodesic 4.7% too long was certified. The reversed query finds the
// shortest path.
TEST(GlobalRounding, ASourceRoundedOntoAVertexStillEmitsBeyondIt) {
  const std::vector<double> points = {
      1.0000000024039799, 1.0000000136336475, 1,
      0.99999999307801579, 1.0000000119892283, 1,
      0.99999999500000003, 1.0000000086602541, 1.0000000038439685,
      1.0000000017364818, 1.0000000098480775, 0.99999999615603152,
      0.99999999500000003, 1.0000000086602541, 0.99999999615603152,
      0.99999998699092496, 1.000000004734916, 1,
      0.99999999060307376, 1.0000000034202015, 1.0000000038439685,
      0.99999999060307376, 1.0000000034202015, 0.99999999615603152,
      0.99999999421522257, 0.99999999789451322, 1,
      0.99999999421522257, 1.0000000021054869, 1,
      0.99999999060307376, 0.99999999657979854, 0.99999999615603152,
      0.99999999500000003, 0.99999999133974593, 0.99999999615603152,
      0.99999999692198427, 0.99999999466872025, 1,
      1.0000000017364818, 0.99999999015192242, 0.99999999615603152,
      1.000000010605095, 0.99999999110126858, 1,
      1.0000000024039799, 0.99999998636635257, 1};
  const std::vector<std::int64_t> triangles = {
      0, 1, 2,
      3, 4, 1,
      3, 1, 0,
      1, 5, 6,
      1, 6, 2,
      4, 7, 5,
      4, 5, 1,
      6, 8, 9,
      9, 10, 7,
      8, 11, 10,
      12, 13, 11,
      13, 14, 15};
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
  const SurfacePoint onEdge = simplify(mesh, SurfacePoint::inFace(0, 1e-9, 1 - 1e-9, 0));
  ASSERT_EQ(onEdge.kind, SurfacePoint::Kind::Edge);
  const SurfacePoint inFace = simplify(
      mesh, SurfacePoint::inFace(11, 0.34165650226383276, 0.23800693920895954, 0.42033655852720769));
  const GeodesicResult forward = globalPath(mesh, onEdge, inFace, StartPath::Edges);
  const GeodesicResult reversed = globalPath(mesh, inFace, onEdge, StartPath::Edges);
  ASSERT_TRUE(forward.globallyShortest && reversed.globallyShortest);
  EXPECT_NEAR(forward.length, reversed.length, 1e-12 * reversed.length);
  EXPECT_LT(forward.length, 3.4e-8);
}

}  // namespace
}  // namespace geodesic
