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

// Equal sigmas again, on 70 triangles of a bumpy grid with random diagonals:
// every start certified 0.94755376 between vertices 22 and 26, where
// pygeodesic's exact MMP gives 0.94731811888896167.
TEST(GlobalRounding, EveryStartCertifiesTheExactLengthOnABumpyGrid) {
  const std::vector<double> points = {
      0, 0, 0.022407097425727399,
      0.20000000000000001, 0, 0.13941882587503154,
      0.40000000000000002, 0, 0.13916245795403223,
      0.60000000000000009, 0, 0.021853630094017008,
      0.80000000000000004, 0, -0.11383674404442731,
      1, 0, -0.15377664698718641,
      1.2000000000000002, 0, -0.064371789312326053,
      1.4000000000000001, 0, 0.079177529451118236,
      0, 0.20000000000000001, 0.010196900644794161,
      0.20189052748306685, 0.17953922396664257, 0.077319110775788472,
      0.40057057246251193, 0.21844886335238214, 0.050399924724268005,
      0.57191834140753184, 0.20554267188477168, 0.018120014160683443,
      0.82776551186228575, 0.18006901960277749, -0.069830715399451238,
      0.96693241193486823, 0.2399712582804594, -0.039198561985099419,
      1.2135837231662125, 0.23745786073365335, -0.01449663560368619,
      1.4000000000000001, 0.20000000000000001, 0.036031681648615262,
      0, 0.40000000000000002, -0.013126396692001892,
      0.18966208721781772, 0.38246581223107567, -0.068565068987442662,
      0.39616639253811087, 0.41148557330543017, -0.089292950505559063,
      0.58817795083560021, 0.43021674979958507, -0.02174442454059371,
      0.77542477805430321, 0.39559363785460783, 0.056870671847734741,
      1.035269367958874, 0.42486597890416583, 0.10121117155740073,
      1.2198230105177217, 0.41889508772227446, 0.033736638867602489,
      1.4000000000000001, 0.40000000000000002, -0.046383324038869869,
      0, 0.60000000000000009, -0.022143879796035382,
      0.17764472703846285, 0.60861309575793665, -0.12838476297425577,
      0.36925955930052312, 0.62930112652656844, -0.14093558255746116,
      0.63598154725490685, 0.59328636238439469, 0.0049074879329862398,
      0.78762188930426924, 0.59526730586418108, 0.10641909507459213,
      1.0160776155304498, 0.59710902681929767, 0.14957761151072144,
      1.1940570065684264, 0.6251773292344639, 0.06550250269648418,
      1.4000000000000001, 0.60000000000000009, -0.078247425866926915,
      0, 0.80000000000000004, -0.0070278372884492856,
      0.23790217553956261, 0.83051276727660572, -0.022634608170239965,
      0.41886004138681632, 0.7786406887831272, -0.055839796928659487,
      0.58884881136375478, 0.8099888785549535, -0.0078500103281298247,
      0.78652744170441868, 0.82715467750408922, 0.018040103127330582,
      0.98843805503218329, 0.83529696036924916, 0.01938009654077319,
      1.1786706533282054, 0.78080961661309634, 0.032340215139443768,
      1.4000000000000001, 0.80000000000000004, -0.024833506246327054,
      0, 1, 0.015747499469164861,
      0.20000000000000001, 1, 0.097982252888221891,
      0.40000000000000002, 1, 0.09780207990003234,
      0.60000000000000009, 1, 0.015358527781011169,
      0.80000000000000004, 1, -0.080003403937218387,
      1, 1, -0.10807279589993832,
      1.2000000000000002, 1, -0.045239894251592895,
      1.4000000000000001, 1, 0.055645230585272626};
  const std::vector<std::int64_t> triangles = {
      0, 1, 9,
      0, 9, 8,
      1, 2, 10,
      1, 10, 9,
      2, 3, 10,
      3, 11, 10,
      3, 4, 12,
      3, 12, 11,
      4, 5, 12,
      5, 13, 12,
      5, 6, 13,
      6, 14, 13,
      6, 7, 14,
      7, 15, 14,
      8, 9, 17,
      8, 17, 16,
      9, 10, 18,
      9, 18, 17,
      10, 11, 19,
      10, 19, 18,
      11, 12, 20,
      11, 20, 19,
      12, 13, 21,
      12, 21, 20,
      13, 14, 22,
      13, 22, 21,
      14, 15, 22,
      15, 23, 22,
      16, 17, 24,
      17, 25, 24,
      17, 18, 25,
      18, 26, 25,
      18, 19, 26,
      19, 27, 26,
      19, 20, 27,
      20, 28, 27,
      20, 21, 28,
      21, 29, 28,
      21, 22, 30,
      21, 30, 29,
      22, 23, 31,
      22, 31, 30,
      24, 25, 33,
      24, 33, 32,
      25, 26, 33,
      26, 34, 33,
      26, 27, 34,
      27, 35, 34,
      27, 28, 35,
      28, 36, 35,
      28, 29, 36,
      29, 37, 36,
      29, 30, 37,
      30, 38, 37,
      30, 31, 38,
      31, 39, 38,
      32, 33, 41,
      32, 41, 40,
      33, 34, 41,
      34, 42, 41,
      34, 35, 42,
      35, 43, 42,
      35, 36, 44,
      35, 44, 43,
      36, 37, 44,
      37, 45, 44,
      37, 38, 45,
      38, 46, 45,
      38, 39, 47,
      38, 47, 46};
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
  for (StartPath start : {StartPath::Edges, StartPath::AcrossFaces, StartPath::BestOfBoth}) {
    const GeodesicResult r = globalPath(mesh, SurfacePoint::atVertex(22), SurfacePoint::atVertex(26), start);
    ASSERT_TRUE(r.status.ok());
    EXPECT_TRUE(r.globallyShortest);
    EXPECT_NEAR(r.length, 0.94731811888896167, 1e-12);
  }
}

}  // namespace
}  // namespace geodesic
