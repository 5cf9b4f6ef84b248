// Global mode (GeodesicOptions::global): exact distances on developable
// surfaces to 1e-12, the shorter way round where the local geodesic takes the
// longer one, saddles and boundaries on the path, waypoints and loops, the
// awkward meshes of the robustness tests, memory reuse, progress and
// cancellation.
#include <gtest/gtest.h>

#include <cmath>

#include "geodesic/geodesic_solver.h"
#include "shared_data.h"
#include "robustness_helpers.h"
#include "steiner_graph.h"

namespace geodesic {
namespace {

using testing::MeshArrays;
using testing::Random;
using testing::randomFacePoint;
using Built = testing::BuiltMesh;

GeodesicOptions globalMode() {
  GeodesicOptions options;
  options.global = true;
  return options;
}



void expectCertified(const TriangleMesh& mesh, const std::vector<SurfacePoint>& stops,
                     const GeodesicResult& r, bool closedLoop = false) {
  testing::expectValid(mesh, stops, r, closedLoop);
  EXPECT_TRUE(r.globallyShortest) << r.notGloballyShortestReason;
}

// Certified, or refused for a non-manifold edge within reach (the mesh cuts
// it, the input's surface does not): counts the refusals in `refused`.
void expectCertifiedOrCut(const TriangleMesh& mesh, const std::vector<SurfacePoint>& stops,
                          const GeodesicResult& r, int& refused) {
  testing::expectValid(mesh, stops, r, false);
  if (!r.globallyShortest) {
    EXPECT_TRUE(testing::leftOutSurfaceExplains(mesh, r)) << r.notGloballyShortestReason;
    ++refused;
  }
}

double aroundAngle(const Vec3& a, const Vec3& c) {
  return std::fabs(std::remainder(std::atan2(a.y, a.x) - std::atan2(c.y, c.x), 2 * M_PI));
}

// Random pairs of `count` face points on `mesh`: the global length equals
// `exact` to 1e-12, and is certified. Returns how many times the local mode
// was longer than exact (by more than 1e-9 relative).
template <class Exact>
int expectExactPairs(const TriangleMesh& mesh, unsigned seed, int count, Exact exact) {
  GeodesicSolver solver(mesh);
  Random random(seed);
  int localLonger = 0;
  for (int i = 0; i < count; ++i) {
    const SurfacePoint p = randomFacePoint(mesh, random), q = randomFacePoint(mesh, random);
    const double e = exact(positionOf(mesh, p), positionOf(mesh, q));
    if (!(e > 0)) continue;
    const GeodesicResult global = solver.computePath({p, q}, globalMode());
    SCOPED_TRACE(::testing::Message() << "pair " << i);
    expectCertified(mesh, {p, q}, global);
    EXPECT_NEAR(global.length, e, 1e-12 * e);
    const GeodesicResult local = solver.computePath({p, q});
    EXPECT_FALSE(local.globallyShortest);
    EXPECT_LE(global.length, local.length * (1 + 1e-12));
    localLonger += local.length > e * (1 + 1e-9);
  }
  return localLonger;
}

TEST(Global, PlaneGivesTheStraightSegment) {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    Built b(testing::planeWithRandomInteriorVertices(16, seed));
    expectExactPairs(b.mesh, seed, 20,
                     [](const Vec3& a, const Vec3& c) { return distance(a, c); });
  }
}

TEST(Global, CylinderTakesTheShorterWayRound) {
  const double radius = 1.0, height = 3.0;
  const int nAround = 40;
  Built b(testing::cylinder(radius, height, nAround, 24, true));
  // Any pair but the nearly antipodal ones (two ways of almost equal length).
  expectExactPairs(b.mesh, 11, 40, [&](const Vec3& a, const Vec3& c) {
    if (aroundAngle(a, c) > 0.98 * M_PI) return 0.0;
    return testing::cylinderDistance(radius, nAround, a, c);
  });
  // Steep pairs almost half way round: the shortest edge path prefers the
  // side where the grid's diagonals run along the helix, and the relaxation
  // from it (Eberly's start) keeps that side, the longer way for some pairs;
  // the global mode never does.
  GeodesicSolver solver(b.mesh);
  GeodesicOptions edgeStart;
  edgeStart.start = StartPath::Edges;
  int localLonger = 0, edgeStartLonger = 0;
  for (int k = -6; k <= 6; ++k) {
    if (k == 0) continue;
    const double theta = (k > 0 ? 1 : -1) * (0.9 + 0.012 * std::abs(k)) * M_PI;
    SurfacePoint p, q;
    ASSERT_TRUE(solver.projectToSurface({radius, 0.05, 0.2}, p).ok());
    ASSERT_TRUE(
        solver.projectToSurface({radius * std::cos(theta), radius * std::sin(theta), 2.8}, q).ok());
    const double exact =
        testing::cylinderDistance(radius, nAround, positionOf(b.mesh, p), positionOf(b.mesh, q));
    const GeodesicResult global = solver.computePath({p, q}, globalMode());
    SCOPED_TRACE(::testing::Message() << "k = " << k);
    expectCertified(b.mesh, {p, q}, global);
    EXPECT_NEAR(global.length, exact, 1e-12 * exact);
    localLonger += solver.computePath({p, q}).length > exact * (1 + 1e-9);
    edgeStartLonger += solver.computePath({p, q}, edgeStart).length > exact * (1 + 1e-9);
  }
  std::printf("[cylinder] the local geodesic went the longer way for %d of 12 pairs (%d from the "
              "edge path alone)\n", localLonger, edgeStartLonger);
  EXPECT_GE(edgeStartLonger, 1);
}

// Shortest path in the plane from a to c around the open rectangle
// [x0, x1] x [y0, y1]: Dijkstra over a, c and the corners, joined where the
// segment misses the rectangle's interior.
double aroundRectangle(const Vec3& a, const Vec3& c, double x0, double x1, double y0, double y1) {
  const Vec3 nodes[6] = {a, c, {x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
  auto blocked = [&](const Vec3& p, const Vec3& q) {
    // Liang-Barsky clipping of the segment against the open square.
    double t0 = 0, t1 = 1;
    const double d[2] = {q.x - p.x, q.y - p.y}, s[2] = {p.x, p.y};
    const double lo[2] = {x0, y0}, hi[2] = {x1, y1};
    for (int k = 0; k < 2; ++k) {
      if (d[k] == 0) {
        if (!(s[k] > lo[k] && s[k] < hi[k])) return false;
        continue;
      }
      double ta = (lo[k] - s[k]) / d[k], tb = (hi[k] - s[k]) / d[k];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
    return t1 - t0 > 1e-12;
  };
  double dist[6] = {0, 1e300, 1e300, 1e300, 1e300, 1e300};
  bool done[6] = {};
  for (int round = 0; round < 6; ++round) {
    int u = -1;
    for (int i = 0; i < 6; ++i) {
      if (!done[i] && (u < 0 || dist[i] < dist[u])) u = i;
    }
    done[u] = true;
    for (int v = 0; v < 6; ++v) {
      if (!blocked(nodes[u], nodes[v])) {
        dist[v] = std::min(dist[v], dist[u] + distance(nodes[u], nodes[v]));
      }
    }
  }
  return dist[1];
}

// A long flat strip, 50 x 1 in 1000 x 20 cells with random diagonals, with a
// rectangular hole across the straight line: the path crosses about 1,000
// cells and turns at two corners of the hole. Windows split at every vertex
// they pass and merge again behind it (the vertices are flat), so their
// number stays proportional to the faces.
TEST(Global, LongPathAroundAHoleInAFlatStrip) {
  const int nx = 1000, ny = 20;
  const double h = 1.0 / ny;
  MeshArrays m;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) testing::addPoint(m, i * h, j * h, 0);
  }
  Random random(8);
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const bool diagonal = random.uniform() < 0.5;
      if (i >= 490 && i < 510 && j >= 6 && j < 15) continue;  // the hole
      const std::int64_t v00 = j * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + nx + 1, v11 = v01 + 1;
      testing::addGridCell(m, v00, v10, v01, v11, diagonal);
    }
  }
  Built b(m);
  GeodesicSolver solver(b.mesh);
  const Vec3 p(0.02, 0.52, 0), q(nx * h - 0.02, 0.5, 0);
  SurfacePoint a, c;
  ASSERT_TRUE(solver.projectToSurface(p, a).ok());
  ASSERT_TRUE(solver.projectToSurface(q, c).ok());
  const GeodesicResult r = solver.computePath({a, c}, globalMode());
  expectCertified(b.mesh, {a, c}, r);
  const double exact = aroundRectangle(p, q, 490 * h, 510 * h, 6 * h, 15 * h);
  // Unfolding a strip of a thousand triangles accumulates rounding.
  EXPECT_NEAR(r.length, exact, 1e-11 * exact);
  std::printf("[strip] %d faces, %lld windows\n", b.mesh.numFaces(),
              static_cast<long long>(r.globalWindows));
  EXPECT_LT(r.globalWindows, b.mesh.numFaces());
}

// [0, 4]^2 without [1.5, 2.5]^2 in cells of 1/4, split along (i, j)-(i+1, j+1)
// in the lowest `risingRows` rows and along (i+1, j)-(i, j+1) above.
MeshArrays squareWithAHole(int risingRows) {
  MeshArrays m;
  const int n = 16;
  const double h = 4.0 / n;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) testing::addPoint(m, i * h, j * h, 0);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (i >= 6 && i < 10 && j >= 6 && j < 10) continue;  // the hole
      const std::int64_t v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + n + 1, v11 = v01 + 1;
      testing::addGridCell(m, v00, v10, v01, v11, j < risingRows);
    }
  }
  return m;
}

// [0, 4]^2 without [1.5, 2.5]^2, its cells split along (i, j)-(i+1, j+1)
// below y = 2 and along the other diagonal above: edge paths heading up and
// to the right are shorter below the hole. For end points where the way over
// the top is a little shorter, the relaxation from the shortest edge path
// (Eberly's start) stays below; the global mode takes the shorter way.
TEST(Global, AroundAHoleTheShorterSide) {
  Built b(squareWithAHole(8));
  GeodesicSolver solver(b.mesh);
  GeodesicOptions edgeStart;
  edgeStart.start = StartPath::Edges;
  int localLonger = 0, edgeStartLonger = 0;
  for (int k = 0; k <= 20; ++k) {
    const Vec3 a{0.3, 1.2 + 0.04 * k, 0}, c{3.7, 2.9 + 0.02 * k, 0};
    const double exact = aroundRectangle(a, c, 1.5, 2.5, 1.5, 2.5);
    SurfacePoint p, q;
    ASSERT_TRUE(solver.projectToSurface(a, p).ok());
    ASSERT_TRUE(solver.projectToSurface(c, q).ok());
    SCOPED_TRACE(::testing::Message() << "k = " << k);
    const GeodesicResult r = solver.computePath({p, q}, globalMode());
    expectCertified(b.mesh, {p, q}, r);
    EXPECT_NEAR(r.length, exact, 1e-12 * exact);
    localLonger += solver.computePath({p, q}).length > exact * (1 + 1e-9);
    edgeStartLonger += solver.computePath({p, q}, edgeStart).length > exact * (1 + 1e-9);
  }
  std::printf("[hole] the local geodesic went the longer way for %d of 21 pairs (%d from the "
              "edge path alone)\n", localLonger, edgeStartLonger);
  EXPECT_GE(edgeStartLonger, 1);
}

// [0, 4]^2 without [1.5, 2.5]^2 again, the targets inside edges of the grid
// line x = 2.5 above the hole: from below, the shortest path turns round the
// corner (2.5, 1.5), runs up the hole's side and on along the line, through
// flat vertices, into the target's edge. No window carries that last ray (it
// runs along edges): the target is reached from the vertex before it. The
// cells are split along (i+1, j)-(i, j+1), so that edge paths heading up and
// to the left are short: from the shortest edge path the relaxation goes
// round the left of the hole for some pairs, and the global mode started
// there must find the way on the right.
TEST(Global, AlongAGridLineIntoTheTargetsEdge) {
  Built b(squareWithAHole(0));
  GeodesicSolver solver(b.mesh);
  GeodesicOptions edgeStart;
  edgeStart.start = StartPath::Edges;
  GeodesicOptions globalEdgeStart = edgeStart;
  globalEdgeStart.global = true;
  int edgeStartLonger = 0;
  for (int k = 0; k <= 20; ++k) {
    const Vec3 a{1.0 + 0.05 * k, 0.3, 0}, c{2.5, 3.1 + 0.03 * k, 0};
    const double exact = aroundRectangle(a, c, 1.5, 2.5, 1.5, 2.5);
    SurfacePoint p, q;
    ASSERT_TRUE(solver.projectToSurface(a, p).ok());
    ASSERT_TRUE(solver.projectToSurface(c, q).ok());
    SCOPED_TRACE(::testing::Message() << "k = " << k);
    const GeodesicResult r = solver.computePath({p, q}, globalEdgeStart);
    expectCertified(b.mesh, {p, q}, r);
    EXPECT_NEAR(r.length, exact, 1e-12 * exact);
    edgeStartLonger += solver.computePath({p, q}, edgeStart).length > exact * (1 + 1e-9);
  }
  std::printf("[grid line] from the edge path the local geodesic went the longer way for %d of "
              "21 pairs\n", edgeStartLonger);
  EXPECT_GE(edgeStartLonger, 3);
}

// The saddle z = x^2 - y^2: the shortest path between points on the y axis
// (the valley) climbs over the saddle vertex at the origin.
TEST(Global, ThroughTheSaddleVertex) {
  Built b(testing::saddle(20));
  GeodesicSolver solver(b.mesh);
  const int centre = testing::saddleCentre(20);
  SurfacePoint p, q;
  ASSERT_TRUE(solver.projectToSurface({0, -0.8, -0.64}, p).ok());
  ASSERT_TRUE(solver.projectToSurface({0, 0.8, -0.64}, q).ok());
  const GeodesicResult local = solver.computePath({p, q});
  const GeodesicResult global = solver.computePath({p, q}, globalMode());
  expectCertified(b.mesh, {p, q}, global);
  EXPECT_LE(global.length, local.length * (1 + 1e-12));
  EXPECT_GE(global.length, distance(positionOf(b.mesh, p), positionOf(b.mesh, q)));
  EXPECT_LE(global.length, testing::steinerDistance(b.mesh, p, q, 4) + 1e-12);
  (void)centre;
}

TEST(Global, WaypointsAndClosedLoopsLegByLeg) {
  Built b(testing::cylinder(1.0, 3.0, 40, 24, true));
  GeodesicSolver solver(b.mesh);
  Random random(3);
  std::vector<SurfacePoint> stops;
  for (int i = 0; i < 4; ++i) stops.push_back(randomFacePoint(b.mesh, random));
  for (bool loop : {false, true}) {
    GeodesicOptions options = globalMode();
    options.closedLoop = loop;
    const GeodesicResult r = solver.computePath(stops, options);
    expectCertified(b.mesh, stops, r, loop);
    double sum = 0;
    const int legs = loop ? 4 : 3;
    for (int i = 0; i < legs; ++i) {
      const GeodesicResult leg =
          solver.computePath({stops[i], stops[(i + 1) % 4]}, globalMode());
      ASSERT_TRUE(leg.globallyShortest);
      sum += leg.length;
    }
    EXPECT_NEAR(r.length, sum, 1e-12 * sum);
    EXPECT_EQ(r.legStarts.size(), static_cast<std::size_t>(legs));
  }
}

// Holes, a non-manifold book spine, an hourglass vertex, unwelded copies and
// needles: certified paths that respect the invariants, and the same refusals
// as the local mode.
// A unit square split along its diagonal, with one more vertex `height`
// above the diagonal's middle, in planes of random orientation: the face
// between the diagonal and that vertex is a needle, and every straight path
// from below the diagonal to beside the vertex is unfolded across it. Its
// corner's height over the diagonal, from the three side lengths, came out
// wrong by about 1e-16 / height (cancellation), and so did the distances and
// bounds unfolded across it: up to 3e-8 of the length at these heights; when
// too short, the global mode refused to certify the path it traced (more
// often when no relaxation pass shortened the bound first).
TEST(Global, StraightAcrossANeedle) {
  GeodesicOptions noPasses = globalMode();
  noPasses.maxIterations = 0;
  Random random(41);
  for (const double height : {1e-8, 1e-9}) {
    for (int plane = 0; plane < 10; ++plane) {
      const Vec3 origin(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
      Vec3 e1(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
      Vec3 e2(random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1));
      e1 = e1 / norm(e1);
      e2 = e2 - e1 * dot(e1, e2);
      e2 = e2 / norm(e2);
      auto at = [&](double s, double t) { return origin + e1 * s + e2 * t; };
      MeshArrays m;
      const double lift = height / std::sqrt(2.0);
      for (const Vec3& p : {at(0, 0), at(1, 0), at(1, 1), at(0, 1), at(0.5 - lift, 0.5 + lift)}) {
        testing::addPoint(m, p.x, p.y, p.z);
      }
      for (const std::int64_t t : {0, 1, 2, 0, 2, 4, 2, 3, 4, 3, 0, 4}) m.triangles.push_back(t);
      Built b(m);
      GeodesicSolver solver(b.mesh);
      for (int trial = 0; trial < 20; ++trial) {
        const double u = random.uniform(0.05, 0.45), v = random.uniform(0.55, 0.95);
        const Vec3 a = at(v, u * random.uniform(0.1, 0.9));
        const Vec3 c = at(u * random.uniform(0.1, 0.9), v);
        SurfacePoint p, q;
        ASSERT_TRUE(solver.projectToSurface(a, p).ok());
        ASSERT_TRUE(solver.projectToSurface(c, q).ok());
        SCOPED_TRACE(::testing::Message() << "height " << height << " plane " << plane
                                          << " trial " << trial);
        const double straight = distance(positionOf(b.mesh, p), positionOf(b.mesh, q));
        const GeodesicResult r = solver.computePath({p, q}, globalMode());
        expectCertified(b.mesh, {p, q}, r);
        EXPECT_NEAR(r.length, straight, 1e-12 * straight);
        // Without a relaxation pass the exact search starts from the edge
        // path: the path is the one it traced, and must be as short.
        const GeodesicResult traced = solver.computePath({p, q}, noPasses);
        EXPECT_EQ(testing::checkResult(b.mesh, {p, q}, false, traced), "");
        EXPECT_TRUE(traced.globallyShortest) << traced.notGloballyShortestReason;
        EXPECT_NEAR(traced.length, straight, 1e-12 * straight);
      }
    }
  }
}

TEST(Global, AwkwardMeshesAsInTheLocalMode) {
  Random random(29);
  for (int variant = 0; variant < 4; ++variant) {
    MeshArrays m = testing::planeWithRandomInteriorVertices(10, 7 + variant);
    // Holes (faces removed), then one unwelded vertex and a flap on an edge.
    for (int i = 0; i < 6; ++i) {
      const int f = int(random.uniform() * m.numFaces());
      m.triangles.erase(m.triangles.begin() + 3 * f, m.triangles.begin() + 3 * f + 3);
    }
    if (variant >= 1) {
      const std::int64_t a = m.triangles[30], copy = m.numVertices();
      testing::addPoint(m, m.points[3 * a], m.points[3 * a + 1], m.points[3 * a + 2]);
      for (std::size_t k = 0; k < m.triangles.size(); k += 2) {
        if (m.triangles[k] == a) m.triangles[k] = copy;
      }
    }
    if (variant >= 2) {
      const std::int64_t a = m.triangles[60], c = m.triangles[61];
      const std::int64_t tip = m.numVertices();
      testing::addPoint(m, m.points[3 * a], m.points[3 * a + 1], 0.3);
      testing::addTriangle(m, a, c, tip);
    }
    if (variant >= 3) {  // a needle: a corner moved almost onto its opposite edge
      const std::int64_t a = m.triangles[90], bb = m.triangles[91], c = m.triangles[92];
      for (int k = 0; k < 3; ++k) {
        const double foot = 0.5 * (m.points[3 * a + k] + m.points[3 * bb + k]);
        m.points[3 * c + k] = foot + 1e-9 * (m.points[3 * c + k] - foot);
      }
    }
    Built b(m);
    GeodesicSolver solver(b.mesh);
    for (int trial = 0; trial < 15; ++trial) {
      const std::vector<SurfacePoint> stops = {randomFacePoint(b.mesh, random),
                                               randomFacePoint(b.mesh, random)};
      const GeodesicResult local = solver.computePath(stops);
      const GeodesicResult global = solver.computePath(stops, globalMode());
      SCOPED_TRACE(::testing::Message() << "variant " << variant << " trial " << trial);
      ASSERT_EQ(local.status.code, global.status.code) << global.status.message;
      if (!global.status.ok()) {
        EXPECT_EQ(local.status.message, global.status.message);
        EXPECT_TRUE(global.points.empty());
        continue;
      }
      // The flap (variant 2 on) makes a non-manifold edge: a path that could
      // cross it is not certified, the others are.
      int refused = 0;
      expectCertifiedOrCut(b.mesh, stops, global, refused);
      if (variant < 2) EXPECT_EQ(refused, 0);
      EXPECT_LE(global.length, local.length * (1 + 1e-12));
      EXPECT_LE(global.length, testing::steinerDistance(b.mesh, stops[0], stops[1], 3) + 1e-12);
    }
  }
}

// The shared meshes with non-manifold edges (beetle) and unwelded patches
// (teapot), where present: random face points, certified paths no longer than
// the local mode's and within the Steiner-graph bound.
TEST(Global, SharedMeshesWithCutsAndBoundaries) {
  for (const char* name : {"beetle.obj", "teapot.obj"}) {
    TriangleMesh mesh;
    if (!testing::loadSharedMesh(name, mesh)) {
      std::printf("[shared] %s absent or unusable, skipped\n", name);
      continue;
    }
    GeodesicSolver solver(mesh);
    Random random(23);
    int ok = 0, refused = 0;
    for (int i = 0; i < 200 && ok < 12; ++i) {
      const std::vector<SurfacePoint> stops = {randomFacePoint(mesh, random),
                                               randomFacePoint(mesh, random)};
      const GeodesicResult local = solver.computePath(stops);
      if (!local.status.ok()) continue;  // different pieces
      SCOPED_TRACE(::testing::Message() << name << " pair " << i);
      const GeodesicResult global = solver.computePath(stops, globalMode());
      // Refused only near the beetle's non-manifold edges.
      expectCertifiedOrCut(mesh, stops, global, refused);
      EXPECT_LE(global.length, local.length * (1 + 1e-12));
      EXPECT_LE(global.length, testing::steinerDistance(mesh, stops[0], stops[1], 2) + 1e-12);
      ++ok;
    }
    EXPECT_EQ(ok, 12);
    std::printf("[shared] %s: %d of %d pairs not certified for a non-manifold edge within reach\n",
                name, refused, ok);
    if (mesh.nonManifoldEdges() == 0) EXPECT_EQ(refused, 0);
  }
}

TEST(Global, RefusalsAreThoseOfTheLocalMode) {
  const MeshArrays two = [] {
    MeshArrays m = testing::unitSquare(2);
    const std::int64_t base = m.numVertices();
    testing::addPoint(m, 3, 0, 0);
    testing::addPoint(m, 4, 0, 0);
    testing::addPoint(m, 3, 1, 0);
    testing::addTriangle(m, base, base + 1, base + 2);
    return m;
  }();
  Built b(two);
  GeodesicSolver solver(b.mesh);
  const SurfacePoint inSquare = SurfacePoint::atVertex(0), apart = SurfacePoint::atVertex(9);
  EXPECT_TRUE(testing::contains(
      testing::refusal(solver, {inSquare, apart}, StatusCode::Disconnected, globalMode()),
      "different connected components"));
  GeodesicOptions loop = globalMode();
  loop.closedLoop = true;
  testing::refusal(solver, {inSquare, inSquare}, StatusCode::InvalidEndpoint, loop);
  // Not a refusal: a point to itself is that point, certified.
  const GeodesicResult same = solver.computePath({inSquare, inSquare}, globalMode());
  ASSERT_TRUE(same.status.ok()) << same.status.message;
  EXPECT_EQ(same.points.size(), 1u);
  EXPECT_TRUE(same.globallyShortest);
  testing::refusal(solver, {inSquare, SurfacePoint::atVertex(99)}, StatusCode::InvalidEndpoint,
                   globalMode());
}

// Buffers are reused: the same queries again do not grow the solver's memory.
TEST(Global, RepeatedQueriesDoNotGrowMemory) {
  Built b(testing::cylinder(1.0, 3.0, 64, 40, false));
  GeodesicSolver solver(b.mesh);
  Random random(5);
  std::vector<std::vector<SurfacePoint>> queries;
  for (int i = 0; i < 8; ++i) {
    queries.push_back({randomFacePoint(b.mesh, random), randomFacePoint(b.mesh, random)});
  }
  for (const auto& q : queries) ASSERT_TRUE(solver.computePath(q, globalMode()).status.ok());
  const std::size_t after = solver.memoryBytes();
  for (int round = 0; round < 3; ++round) {
    for (const auto& q : queries) ASSERT_TRUE(solver.computePath(q, globalMode()).globallyShortest);
  }
  EXPECT_EQ(solver.memoryBytes(), after);
  std::printf("[memory] %.1f bytes per triangle after %zu global queries, 3 rounds\n",
              double(after) / b.mesh.numFaces(), queries.size() * 4);
}

// A long query reports progress through the callback and stops, with an
// empty result, when the callback says so.
TEST(Global, ProgressAndCancellation) {
  Built b(testing::perturbed(testing::unitSquare(160), 0.002, 3));
  GeodesicSolver solver(b.mesh);
  const std::vector<SurfacePoint> stops = {SurfacePoint::atVertex(0),
                                           SurfacePoint::atVertex(161 * 161 - 1)};
  std::vector<double> fractions;
  GeodesicOptions options = globalMode();
  options.progress = [&](double f) {
    fractions.push_back(f);
    return true;
  };
  const GeodesicResult done = solver.computePath(stops, options);
  ASSERT_TRUE(done.status.ok()) << done.status.message;
  EXPECT_TRUE(done.globallyShortest);
  // Several reports from the exact search (after the relaxation's fifth).
  int searchReports = 0;
  for (std::size_t i = 0; i < fractions.size(); ++i) {
    EXPECT_GE(fractions[i], i ? fractions[i - 1] : 0.0);
    EXPECT_LE(fractions[i], 1.0);
    searchReports += fractions[i] > 0.2 && fractions[i] < 1;
  }
  EXPECT_GE(searchReports, 3);
  EXPECT_EQ(fractions.back(), 1.0);
  // Cancelled from inside the exact search.
  double last = 0;
  options.progress = [&](double f) {
    last = f;
    return f <= 0.3;
  };
  const GeodesicResult cancelled = solver.computePath(stops, options);
  EXPECT_EQ(cancelled.status.code, StatusCode::NotConverged);
  EXPECT_TRUE(testing::contains(cancelled.status.message, "cancelled"));
  EXPECT_TRUE(cancelled.points.empty());
  EXPECT_GT(last, 0.3);
  EXPECT_LT(last, 1.0);
}

}  // namespace
}  // namespace geodesic
