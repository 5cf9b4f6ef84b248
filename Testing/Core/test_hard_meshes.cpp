// Hard but valid input: paths through several saddle vertices, a path that
// hugs a hole's boundary, very long paths on fine meshes, fans of 64 and more
// triangles, nearly flat vertices where both sides tie, needle triangles and
// lattice-aligned paths. Lengths are asserted where geometry gives them, and
// every result passes the invariants and the independent local-optimality
// check of path_invariants.h. The last tests reproduce bugs found by fuzzing.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "geodesic/geodesic_solver.h"
#include "robustness_helpers.h"

namespace geodesic {
namespace {

using testing::addPoint;
using testing::addTriangle;
using testing::expectValid;
using testing::MeshArrays;
using testing::unitSquare;

// z = a sin x sin y over [0, 3 pi] x [-pi, pi], perPi cells per pi. The
// diagonals mirror across y = 0, so (x, y, z) -> (x, -y, -z) maps the mesh to
// itself: the row y = 0 (where z = 0) is a straight line on the mesh, and its
// vertices, the saddles (k pi, 0) among them, have equal angles on both sides.
MeshArrays eggCrate(double a, int perPi) {
  MeshArrays m;
  const int nx = 3 * perPi, ny = 2 * perPi;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = M_PI * i / perPi, y = -M_PI + M_PI * j / perPi;
      addPoint(m, x, y, a * std::sin(x) * std::sin(y));
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const std::int64_t v00 = j * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + nx + 1, v11 = v01 + 1;
      // Cells mirrored across y = 0 get mirrored diagonals.
      const bool upper = j >= ny / 2;
      const int mirrored = upper ? j : ny - 1 - j;
      addGridCell(m, v00, v10, v01, v11, ((i + mirrored) % 2 == 0) == upper);
    }
  }
  return m;
}

TEST(HardMeshes, EggCratePathThroughSaddleVertices) {
  const int perPi = 4, nx = 3 * perPi;
  const MeshArrays arrays = eggCrate(0.5, perPi);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  auto row = [&](int i) { return perPi * (nx + 1) + i; };  // vertex (i pi / perPi, 0)
  for (StartPath start : {StartPath::Edges, StartPath::AcrossFaces}) {
    GeodesicOptions options;
    options.start = start;
    const std::vector<SurfacePoint> stops = {SurfacePoint::atVertex(row(0)),
                                             SurfacePoint::atVertex(row(nx))};
    const GeodesicResult r = solver.computePath(stops, options);
    expectValid(mesh, stops, r);
    EXPECT_NEAR(r.length, 3 * M_PI, 1e-12);
    for (int k = 1; k <= 2; ++k) EXPECT_TRUE(testing::passesThrough(r, row(k * perPi)));
    // The saddles have more than pi on each side (the checkerboard's valence-4
    // vertices between them exactly pi: a tie that must not move the path).
    ASSERT_EQ(r.points.size(), static_cast<std::size_t>(nx + 1));
    for (int i = 1; i < nx; ++i) {
      const auto sides =
          testing::sideAngles(mesh, r.points[i - 1].where, row(i), r.points[i + 1].where);
      ASSERT_EQ(sides.size(), 2u);
      EXPECT_NEAR(sides[0], sides[1], 1e-12);
      EXPECT_GE(sides[0], M_PI - 1e-12);
      if (i % perPi == 0) {
        EXPECT_GT(sides[0], M_PI + 0.05);
      }
    }
  }
  // From edge points of the row: the same line, minus a quarter cell at each end.
  const int e0 = mesh.findEdge(row(0), row(1)), e1 = mesh.findEdge(row(nx - 1), row(nx));
  const SurfacePoint a = SurfacePoint::onEdge(e0, 0.5), b = SurfacePoint::onEdge(e1, 0.5);
  const GeodesicResult r = solver.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  EXPECT_NEAR(r.length, 3 * M_PI - M_PI / perPi, 1e-12);
}

// Upper convex hull from p to q (Andrew's monotone chain), x strictly increasing.
std::vector<Vec3> upperHull(std::vector<Vec3> pts) {
  std::sort(pts.begin(), pts.end(), [](const Vec3& u, const Vec3& v) { return u.x < v.x; });
  std::vector<Vec3> hull;
  for (const Vec3& p : pts) {
    while (hull.size() >= 2) {
      const Vec3& o = hull[hull.size() - 2];
      const Vec3& a = hull.back();
      if ((a.x - o.x) * (p.y - o.y) - (a.y - o.y) * (p.x - o.x) >= 0) {
        hull.pop_back();  // not a right turn: a is below the chain
      } else {
        break;
      }
    }
    hull.push_back(p);
  }
  return hull;
}

// A planar ring between the regular 24-gon of radius 1 (the hole) and the one
// of radius 3. Between two points on either side of the hole the path wraps
// around it: the taut string is the upper convex hull of the two points and
// the hole's corners, which the path must follow corner by corner.
TEST(HardMeshes, PathHugsAHoleBoundary) {
  const int around = 24, rings = 10;
  MeshArrays m;
  for (int i = 0; i <= rings; ++i) {
    const double r = 1 + 2.0 * i / rings;
    for (int k = 0; k < around; ++k) {
      addPoint(m, r * std::cos(2 * M_PI * k / around), r * std::sin(2 * M_PI * k / around), 0);
    }
  }
  auto id = [&](int i, int k) -> std::int64_t { return i * around + k % around; };
  for (int i = 0; i < rings; ++i) {
    for (int k = 0; k < around; ++k) {
      addTriangle(m, id(i, k), id(i, k + 1), id(i + 1, k + 1));
      addTriangle(m, id(i, k), id(i + 1, k + 1), id(i + 1, k));
    }
  }
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const Vec3 p(-2.5, 0.3, 0), q(2.4, 0.5, 0);
  SurfacePoint a, b;
  ASSERT_TRUE(solver.projectToSurface(p, a).ok());
  ASSERT_TRUE(solver.projectToSurface(q, b).ok());
  std::vector<Vec3> pts = {p, q};
  for (int k = 0; k < around; ++k) pts.push_back(m.point(int(id(0, k))));
  const std::vector<Vec3> hull = upperHull(pts);
  double expected = 0;
  for (std::size_t i = 1; i < hull.size(); ++i) expected += distance(hull[i - 1], hull[i]);
  ASSERT_GE(hull.size(), 5u);  // the string touches several corners
  const GeodesicResult r = solver.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  EXPECT_NEAR(r.length, expected, 1e-12 * expected);
  for (std::size_t i = 1; i + 1 < hull.size(); ++i) {
    int corner = -1;
    for (int k = 0; k < around; ++k) {
      if (distance(m.point(int(id(0, k))), hull[i]) == 0) corner = int(id(0, k));
    }
    EXPECT_TRUE(testing::passesThrough(r, corner)) << "hole corner " << corner;
  }
}

// Wall-clock limits hold for optimized builds only (not Debug, not sanitized).
bool timed() {
#if !defined(NDEBUG) || defined(__SANITIZE_ADDRESS__)
  return false;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  return false;
#endif
#endif
  return true;
}

double secondsSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(HardMeshes, VeryLongPathOnAFineStrip) {
  const int nx = 2000, ny = 30;
  const MeshArrays arrays = testing::planeStrip(nx, ny, 5);
  const auto t0 = std::chrono::steady_clock::now();
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  ASSERT_GE(mesh.numFaces(), 100000);
  GeodesicSolver solver(mesh);
  const Vec3 p(0.02, 0.03, 0), q(double(nx) / ny - 0.02, 0.97, 0);
  SurfacePoint a, b;
  ASSERT_TRUE(solver.projectToSurface(p, a).ok());
  ASSERT_TRUE(solver.projectToSurface(q, b).ok());
  const GeodesicResult r = solver.computePath({a, b});
  const double seconds = secondsSince(t0);
  expectValid(mesh, {a, b}, r);
  // Unfolding a strip of thousands of triangles accumulates rounding: 1e-11.
  EXPECT_NEAR(r.length, distance(p, q), 1e-11 * distance(p, q));
  EXPECT_GT(r.points.size(), 2000u);
  std::printf("[strip] %d faces, %zu path points, %d passes, %.3f s\n", mesh.numFaces(),
              r.points.size(), r.iterations, seconds);
  if (timed()) {
    EXPECT_LT(seconds, 3.0);
  }
}

TEST(HardMeshes, VeryLongHelixOnAFineCylinder) {
  const double radius = 1, height = 60;
  const int around = 48, rings = 1200;
  const MeshArrays arrays = testing::cylinder(radius, height, around, rings);
  const auto t0 = std::chrono::steady_clock::now();
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  ASSERT_GE(mesh.numFaces(), 100000);
  GeodesicSolver solver(mesh);
  SurfacePoint a, b;
  ASSERT_TRUE(solver.projectToSurface({1, 0.01, 0.3}, a).ok());
  ASSERT_TRUE(solver.projectToSurface({std::cos(3.0), std::sin(3.0), height - 0.3}, b).ok());
  const GeodesicResult r = solver.computePath({a, b});
  const double seconds = secondsSince(t0);
  expectValid(mesh, {a, b}, r);
  const double exact =
      testing::cylinderDistance(radius, around, positionOf(mesh, a), positionOf(mesh, b));
  EXPECT_NEAR(r.length, exact, 1e-12 * exact);
  EXPECT_GT(r.points.size(), 2000u);
  std::printf("[cylinder] %d faces, %zu path points, %d passes, %.3f s\n", mesh.numFaces(),
              r.points.size(), r.iterations, seconds);
  if (timed()) {
    EXPECT_LT(seconds, 3.0);
  }
}

// A disc of n spokes of unit horizontal length around a centre at height
// `centre`; with `alternate`, the rim alternates between z = +rim and -rim.
MeshArrays disc(int n, double centre, double rim = 0, bool alternate = false) {
  MeshArrays m;
  addPoint(m, 0, 0, centre);
  for (int k = 0; k < n; ++k) {
    const double angle = 2 * M_PI * k / n;
    addPoint(m, std::cos(angle), std::sin(angle), alternate ? (k % 2 ? -rim : rim) : 0);
  }
  for (int k = 0; k < n; ++k) addTriangle(m, 0, 1 + k, 1 + (k + 1) % n);
  return m;
}

// Between opposite rim vertices of a raised disc (a cone), each side is a
// fan of n / 2 triangles whose unrolled angle n alpha / 2 is below pi: the
// path leaves the apex and is the chord 2 s sin(n alpha / 4) of the unrolled
// fan (s the slant, alpha the apex angle of one triangle). Both sides tie.
double coneChord(int n, double height) {
  const double s = std::sqrt(1 + height * height);
  const double alpha = 2 * std::asin(std::sin(M_PI / n) / s);
  return 2 * s * std::sin(n * alpha / 4);
}

// The path across a disc() between opposite rim vertices 1 and 1 + n/2.
struct DiscDiameter {
  TriangleMesh mesh;
  std::vector<SurfacePoint> stops;
  GeodesicResult result;
  DiscDiameter(const MeshArrays& arrays, int n)
      : stops{SurfacePoint::atVertex(1), SurfacePoint::atVertex(1 + n / 2)} {
    EXPECT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
    GeodesicSolver solver(mesh);
    result = solver.computePath(stops);
  }
};

TEST(HardMeshes, HighValenceConeVertexIsBypassed) {
  for (int n : {64, 100, 256}) {
    for (double height : {0.5, 0.05}) {
      const DiscDiameter d(disc(n, height), n);
      const GeodesicResult& r = d.result;
      SCOPED_TRACE(::testing::Message() << n << " spokes, height " << height);
      expectValid(d.mesh, d.stops, r);
      EXPECT_FALSE(testing::passesThrough(r, 0));
      EXPECT_NEAR(r.length, coneChord(n, height), 1e-12);
      EXPECT_EQ(r.points.size(), static_cast<std::size_t>(n / 2 + 1));  // one point per spoke
    }
  }
}

TEST(HardMeshes, HighValenceSaddleVertexStays) {
  const int n = 64;
  const DiscDiameter d(disc(n, 0, 0.3, true), n);
  const GeodesicResult& r = d.result;
  expectValid(d.mesh, d.stops, r);
  EXPECT_TRUE(testing::passesThrough(r, 0));
  EXPECT_NEAR(r.length, 2 * std::sqrt(1 + 0.09), 1e-12);
}

// Exactly flat: the angle is pi on both sides and the vertex stays (or is
// passed straight through); nearly flat: a cone of tiny height, both sides tie
// at just under pi and the chord is shorter than the diameter by O(height^2).
TEST(HardMeshes, NearlyFlatFansTieOnBothSides) {
  const int n = 64;
  for (double height : {0.0, 1e-9, -1e-9, 1e-6, -1e-4}) {
    const DiscDiameter d(disc(n, height), n);
    const GeodesicResult& r = d.result;
    SCOPED_TRACE(::testing::Message() << "height " << height);
    expectValid(d.mesh, d.stops, r);
    EXPECT_NEAR(r.length, coneChord(n, height), 1e-14);
    EXPECT_LE(r.iterations, 10);
    const TriangleMesh& mesh = d.mesh;
    GeodesicSolver solver(mesh);
    // Off-centre, across the nearly flat vertex: still the straight chord.
    SurfacePoint a, b;
    ASSERT_TRUE(solver.projectToSurface({-0.7, 0.01, 0}, a).ok());
    ASSERT_TRUE(solver.projectToSurface({0.7, -0.01, 0}, b).ok());
    const GeodesicResult off = solver.computePath({a, b});
    expectValid(mesh, {a, b}, off);
    EXPECT_NEAR(off.length,
                testing::coneDistance(1, height, n, positionOf(mesh, a), positionOf(mesh, b)),
                1e-12);
  }
}

// Fuzzing found: unfolding a strip placed each new corner at
// sqrt(|W - U|^2 - along^2) from the portal, which cancels on a needle and
// rotated the rest of the strip; paths across needles were off by 0.5% and
// still called locally shortest. A needle of relative height 1e-3 .. 1e-11
// in a planar grid: the path must stay the straight segment.
TEST(HardMeshes, NeedleTrianglesKeepThePathStraight) {
  const int n = 8;
  for (double scale : {1e-3, 1e-6, 1e-9, 1e-11}) {
    MeshArrays m = unitSquare(n);
    // Vertex (4, 4) moves to within scale * distance of its link edge x = 5/8.
    const int v = 4 * (n + 1) + 4;
    const Vec3 foot(5.0 / n, 4.5 / n, 0), q = foot + (m.point(v) - foot) * scale;
    m.points[3 * v] = q.x;
    m.points[3 * v + 1] = q.y;
    TriangleMesh mesh;
    ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
    ASSERT_EQ(mesh.droppedFaces(), 0);  // needles are kept
    GeodesicSolver solver(mesh);
    const Vec3 p0(0.05, 0.53, 0), p1(0.95, 0.6, 0);
    SurfacePoint a, b;
    ASSERT_TRUE(solver.projectToSurface(p0, a).ok());
    ASSERT_TRUE(solver.projectToSurface(p1, b).ok());
    SCOPED_TRACE(::testing::Message() << "needle height " << scale);
    const GeodesicResult r = solver.computePath({a, b});
    expectValid(mesh, {a, b}, r);
    EXPECT_NEAR(r.length, distance(p0, p1), 1e-12);
  }
}

// Fuzzing found: a straight path through a lattice vertex crossed the edges
// at that vertex a few ulps away from it, leaving the vertex between two edge
// points 1e-16 away, where its fan test could not see its real neighbours.
TEST(HardMeshes, PathThroughALatticeVertexHasNoNearDuplicatePoints) {
  const int n = 16;
  const MeshArrays arrays = unitSquare(n);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  // (0, 0) to (2/16, 1) passes through the lattice vertex (1/16, 1/2).
  const int from = 0, to = n * (n + 1) + 2, through = (n / 2) * (n + 1) + 1;
  const std::vector<SurfacePoint> stops = {SurfacePoint::atVertex(from),
                                           SurfacePoint::atVertex(to)};
  const GeodesicResult r = solver.computePath(stops);
  expectValid(mesh, stops, r);
  EXPECT_NEAR(r.length, std::sqrt(1 + 1.0 / 64), 1e-14);
  EXPECT_TRUE(testing::passesThrough(r, through));
  for (std::size_t i = 1; i < r.points.size(); ++i) {
    EXPECT_GT(distance(r.points[i - 1].position, r.points[i].position), 1e-9 / n) << i;
  }
}

// Fuzzing found: a fan replacement ending at a vertex of the next crossed
// edge left a point on that edge between the vertex and the next one (the
// path entered a face and left it through the same edge); the strip could not
// be unfolded, so the path stayed 9% too long and was called locally shortest.
TEST(HardMeshes, AcrossFaceStartOnAConeReachesTheStraightLine) {
  const double radius = 1.1068131961609831, height = 1.1472966540995737;
  const MeshArrays arrays = testing::cone(radius, height, 5, 9);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const SurfacePoint a =
      SurfacePoint::inFace(40, 0.27623072486161171, 0.32016353980216, 0.40360573533622829);
  const SurfacePoint b = SurfacePoint::onEdge(85, 0.89840902858068805);
  const double exact =
      testing::coneDistance(radius, height, 5, positionOf(mesh, a), positionOf(mesh, b));
  for (StartPath start : {StartPath::Edges, StartPath::AcrossFaces, StartPath::BestOfBoth}) {
    GeodesicOptions options;
    options.start = start;
    const GeodesicResult r = solver.computePath({a, b}, options);
    SCOPED_TRACE(::testing::Message() << "start " << int(start));
    expectValid(mesh, {a, b}, r);
    EXPECT_NEAR(r.length, exact, 1e-12);
  }
}

// Fuzzing found: with no coordinate sweeps (the relaxation's setting), a fan
// whose descent ray reaches a spoke end (t = 1) re-solved the sub-fans from
// the apex and could end longer than the path through the apex; the fan was
// then reported as not shortening, and a vertex with 2.91 rad on one side
// stayed on a "locally shortest" path.
TEST(HardMeshes, FanClampedAtASpokeEndNeverEndsLongerThanItsRay) {
  FanProblem fan;
  fan.apex = {1.0459853634698004, -0.013440706825264402, 0.09701959513361838};
  fan.p0 = {0.93758668806657863, 0.43359589470003218, 0.022347907330176341};
  fan.p1 = {0.84559543317939923, -0.5690961814676524, 0.09330555826350187};
  fan.spokes = {{0.72722547005800697, 0.82201207768718576, 0.073714636257951285},
                {0.72929546718820837, 0.6869556924728456, 0.16949111581880164},
                {1.0178157354292399, -0.015323842461661661, 0.075082097887122667}};
  const double throughApex = fanLength(fan, {0, 0, 0});
  std::vector<double> u;
  ASSERT_LT(largestInitialDecrease(fan, &u), 0);
  const double reach = 1 / *std::max_element(u.begin(), u.end());
  std::vector<double> rayEnd;
  for (double ui : u) rayEnd.push_back(std::min(1.0, reach * ui));
  // Independent minimum: the best of a fine random search of the box.
  testing::Random rng(11);
  double sampled = throughApex;
  for (int i = 0; i < 200000; ++i) {
    sampled = std::min(sampled, fanLength(fan, {rng.uniform(), rng.uniform(), rng.uniform()}));
  }
  for (int sweeps : {0, 1, 2, 2000}) {
    FanOptions options;
    options.maxCoordinateSweeps = sweeps;
    const FanSolution sol = minimizeFan(fan, options);
    SCOPED_TRACE(::testing::Message() << sweeps << " sweeps");
    EXPECT_TRUE(sol.shortened);
    EXPECT_LE(sol.length, fanLength(fan, rayEnd) + 1e-15);
    EXPECT_NEAR(sol.length, fanLength(fan, sol.t), 1e-15);
    if (sweeps == 2000) {
      EXPECT_LE(sol.length, sampled + 1e-12);
    }
  }
}

}  // namespace
}  // namespace geodesic
