// Bad and awkward input at the core level: each case either gives a correct
// path (asserted against geometry and the invariants of path_invariants.h) or
// a clear error naming what is wrong, with an empty result. Nothing crashes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geodesic/geodesic_solver.h"
#include "obj_reader.h"
#include "path_invariants.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

void addPoint(MeshArrays& m, double x, double y, double z) {
  m.points.insert(m.points.end(), {x, y, z});
}

void addTriangle(MeshArrays& m, std::int64_t a, std::int64_t b, std::int64_t c) {
  m.triangles.insert(m.triangles.end(), {a, b, c});
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The refusal of a query: asserts the code, an empty result, and returns the message.
std::string refusal(GeodesicSolver& solver, const std::vector<SurfacePoint>& stops,
                    StatusCode code, const GeodesicOptions& options = {}) {
  const GeodesicResult r = solver.computePath(stops, options);
  EXPECT_EQ(r.status.code, code) << r.status.message;
  EXPECT_TRUE(r.points.empty());
  EXPECT_EQ(r.length, 0);
  EXPECT_FALSE(r.status.message.empty());
  return r.status.message;
}

void expectValid(const TriangleMesh& mesh, const std::vector<SurfacePoint>& stops,
                 const GeodesicResult& r, bool closedLoop = false) {
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_EQ(testing::checkResult(mesh, stops, closedLoop, r), "");
  EXPECT_TRUE(r.locallyShortest) << r.notShortestReason;
  EXPECT_EQ(testing::checkLocallyShortest(mesh, r), "");
}

// The n x n grid of [0, size]^2 at z = 0 without the cells for which `skip`
// is true; diagonals from (i, j) to (i+1, j+1).
template <class Skip>
MeshArrays grid(int n, double size, Skip skip) {
  MeshArrays m;
  const double h = size / n;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) addPoint(m, i * h, j * h, 0);
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      if (skip(i, j)) continue;
      const std::int64_t v00 = j * (n + 1) + i, v10 = v00 + 1, v01 = v00 + n + 1, v11 = v01 + 1;
      addTriangle(m, v00, v10, v11);
      addTriangle(m, v00, v11, v01);
    }
  }
  return m;
}

MeshArrays unitSquare(int n) {
  return grid(n, 1.0, [](int, int) { return false; });
}

TEST(BadInput, EmptyMeshAndNoTriangles) {
  TriangleMesh mesh;
  Status s = TriangleMesh::build({}, {}, mesh);
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_TRUE(contains(s.message, "no triangles")) << s.message;
  s = TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, 1, 0}, {}, mesh);
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_TRUE(contains(s.message, "no triangles")) << s.message;
  s = TriangleMesh::build({0, 0, 0, 1, 0}, {0, 1, 2}, mesh);
  EXPECT_TRUE(contains(s.message, "3 values")) << s.message;
  s = TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1}, mesh);
  EXPECT_TRUE(contains(s.message, "3 values")) << s.message;
}

// A mesh whose build failed (at any stage) is left empty: a solver over it
// refuses every query instead of reading half-built arrays.
TEST(BadInput, SolverOverAFailedBuildRefusesEveryQuery) {
  const std::vector<std::vector<double>> pointSets = {
      {}, {0, 0, 0, 1, kNaN, 0, 0, 1, 0, 1, 1, 0}, {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}};
  const std::vector<std::vector<std::int64_t>> triangleSets = {
      {}, {0, 1, 3, 0, 3, 2}, {0, 1, 3, 0, 3, 9}};
  for (std::size_t k = 0; k < pointSets.size(); ++k) {
    TriangleMesh mesh;
    ASSERT_FALSE(TriangleMesh::build(pointSets[k], triangleSets[k], mesh).ok());
    EXPECT_EQ(mesh.numFaces(), 0);
    EXPECT_EQ(mesh.numVertices(), 0);
    GeodesicSolver solver(mesh);
    const std::string message = refusal(
        solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(1)}, StatusCode::InvalidEndpoint);
    EXPECT_TRUE(contains(message, "no triangles")) << message;
    refusal(solver, {SurfacePoint::inFace(0, 1, 0, 0), SurfacePoint::onEdge(0, 0.5)},
            StatusCode::InvalidEndpoint);
    SurfacePoint p;
    EXPECT_FALSE(solver.projectToSurface({0, 0, 0}, p).ok());
  }
}

TEST(BadInput, NaNAndInfiniteCoordinates) {
  for (double bad : {kNaN, kInf, -kInf}) {
    TriangleMesh mesh;
    const Status s = TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, bad, 0}, {0, 1, 2}, mesh);
    EXPECT_EQ(s.code, StatusCode::InvalidMesh);
    EXPECT_TRUE(contains(s.message, "point 2 (used by triangle 0)")) << s.message;
    EXPECT_TRUE(contains(s.message, "NaN or infinite")) << s.message;
  }
  // An unreferenced NaN point is harmless: not on the surface, never projected to.
  TriangleMesh mesh;
  ASSERT_TRUE(
      TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, 1, 0, kNaN, kInf, 0}, {0, 1, 2}, mesh).ok());
  GeodesicSolver solver(mesh);
  const std::string message = refusal(
      solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(3)}, StatusCode::InvalidEndpoint);
  EXPECT_TRUE(contains(message, "point 1: vertex 3 is not used by any")) << message;
  SurfacePoint p;
  double d = -1;
  ASSERT_TRUE(solver.projectToSurface({0.2, 0.2, 1}, p, &d).ok());
  EXPECT_EQ(p.kind, SurfacePoint::Kind::Face);
  EXPECT_NEAR(d, 1, 1e-15);
  for (const Vec3& x : {Vec3(kNaN, 0, 0), Vec3(0, kInf, 0), Vec3(0, 0, -kInf)}) {
    const Status s = solver.projectToSurface(x, p);
    EXPECT_EQ(s.code, StatusCode::InvalidEndpoint);
    EXPECT_TRUE(contains(s.message, "NaN or infinite")) << s.message;
  }
}

TEST(BadInput, OutOfRangeAndNegativeIds) {
  TriangleMesh mesh;
  for (std::int64_t bad : {std::int64_t(-1), std::int64_t(4), std::int64_t(1) << 40}) {
    const Status s = TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {0, 1, 3, 0, 3, bad},
                                         mesh);
    EXPECT_EQ(s.code, StatusCode::InvalidMesh);
    EXPECT_TRUE(contains(s.message, "triangle 1 refers to point " + std::to_string(bad)))
        << s.message;
    EXPECT_TRUE(contains(s.message, "valid ids are 0..3")) << s.message;
  }
  const MeshArrays square = unitSquare(2);
  ASSERT_TRUE(TriangleMesh::build(square.points, square.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const SurfacePoint good = SurfacePoint::atVertex(0);
  const int nv = mesh.numVertices(), ne = mesh.numEdges(), nf = mesh.numFaces();
  struct Case {
    SurfacePoint point;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {SurfacePoint::atVertex(-1), "vertex id -1 is out of range"},
      {SurfacePoint::atVertex(nv), "vertex id " + std::to_string(nv) + " is out of range"},
      {SurfacePoint::atVertex(std::numeric_limits<int>::min()),
       "vertex id " + std::to_string(std::numeric_limits<int>::min()) + " is out of range"},
      {SurfacePoint::onEdge(-1, 0.5), "edge id -1 is out of range"},
      {SurfacePoint::onEdge(ne, 0.5), "edge id " + std::to_string(ne) + " is out of range"},
      {SurfacePoint::inFace(-1, 0.2, 0.3, 0.5), "face id -1 is out of range"},
      {SurfacePoint::inFace(nf, 0.2, 0.3, 0.5), "face id " + std::to_string(nf) + " is out of range"},
  };
  for (const Case& c : cases) {
    const std::string second = refusal(solver, {good, c.point}, StatusCode::InvalidEndpoint);
    EXPECT_TRUE(contains(second, "point 1: " + c.expected)) << second;
    const std::string first = refusal(solver, {c.point, good}, StatusCode::InvalidEndpoint);
    EXPECT_TRUE(contains(first, "point 0: " + c.expected)) << first;
  }
}

TEST(BadInput, BadBarycentricWeightsAndEdgeParameters) {
  const MeshArrays square = unitSquare(2);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(square.points, square.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const SurfacePoint good = SurfacePoint::atVertex(0);
  for (const SurfacePoint& bad :
       {SurfacePoint::inFace(3, 0.5, 0.5, 0.5), SurfacePoint::inFace(3, -0.5, 1, 0.5),
        SurfacePoint::inFace(3, kNaN, 0.5, 0.5), SurfacePoint::inFace(3, kInf, -kInf, 1),
        SurfacePoint::inFace(3, 0, 0, 0)}) {
    EXPECT_TRUE(contains(refusal(solver, {good, bad}, StatusCode::InvalidEndpoint),
                         "must be non-negative and sum to 1"));
  }
  for (double t : {1.5, -0.1, kNaN, kInf}) {
    EXPECT_TRUE(contains(refusal(solver, {good, SurfacePoint::onEdge(2, t)},
                                 StatusCode::InvalidEndpoint),
                         "must lie in [0, 1]"));
  }
  // Rounding-level violations are accepted (and the weights cleaned up).
  const SurfacePoint nearly = SurfacePoint::inFace(3, 1 - 1e-13 + 2e-13, 0.5e-13, -1e-13);
  const GeodesicResult r = solver.computePath({SurfacePoint::atVertex(8), nearly});
  expectValid(mesh, {SurfacePoint::atVertex(8), nearly}, r);
}

TEST(BadInput, StartEqualsEnd) {
  const MeshArrays square = unitSquare(2);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(square.points, square.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const int v = 4;  // the centre vertex
  const int f = mesh.vertexFace(v);
  const int corner = mesh.cornerOf(f, v);
  std::array<double, 3> w{{0, 0, 0}};
  w[corner] = 1;
  const int e = mesh.neighborEdge(mesh.neighborBegin(v));
  const double t = mesh.edgeVertices(e)[0] == v ? 0.0 : 1.0;
  const SurfacePoint asVertex = SurfacePoint::atVertex(v);
  const SurfacePoint asFace = SurfacePoint::inFace(f, w[0], w[1], w[2]);
  const SurfacePoint asEdge = SurfacePoint::onEdge(e, t);
  for (const auto& pair : std::vector<std::pair<SurfacePoint, SurfacePoint>>{
           {asVertex, asVertex}, {asVertex, asFace}, {asFace, asEdge}, {asEdge, asVertex}}) {
    const std::string message =
        refusal(solver, {pair.first, pair.second}, StatusCode::InvalidEndpoint);
    EXPECT_TRUE(contains(message, "points 0 and 1 are the same surface point")) << message;
  }
  // A point on an interior edge given from either face is one point.
  const int interior = mesh.findEdge(0, 4);
  ASSERT_NE(mesh.edgeFaces(interior)[1], TriangleMesh::kNone);
  SurfacePoint sides[2];
  for (int k = 0; k < 2; ++k) {
    const int g = mesh.edgeFaces(interior)[k];
    std::array<double, 3> b{{0, 0, 0}};
    b[mesh.cornerOf(g, 0)] = 0.5;
    b[mesh.cornerOf(g, 4)] = 0.5;
    sides[k] = SurfacePoint::inFace(g, b[0], b[1], b[2]);
  }
  refusal(solver, {sides[0], sides[1]}, StatusCode::InvalidEndpoint);
  refusal(solver, {sides[0], SurfacePoint::onEdge(interior, 0.5)}, StatusCode::InvalidEndpoint);
  // Waypoints: a repeated waypoint, and a loop through a single point.
  const SurfacePoint other = SurfacePoint::atVertex(8);
  EXPECT_TRUE(contains(refusal(solver, {asVertex, other, other}, StatusCode::InvalidEndpoint),
                       "points 1 and 2 are the same"));
  GeodesicOptions loop;
  loop.closedLoop = true;
  refusal(solver, {asVertex, asFace}, StatusCode::InvalidEndpoint, loop);
  // A loop through two distinct points goes there and back.
  const GeodesicResult r = solver.computePath({asVertex, other}, loop);
  expectValid(mesh, {asVertex, other}, r, true);
  EXPECT_NEAR(r.length, 2 * std::sqrt(0.5), 1e-15);
}

TEST(BadInput, EndPointsOnDifferentComponents) {
  MeshArrays m = unitSquare(2);
  const MeshArrays far = testing::icosphere(1);
  const std::int64_t offset = m.numVertices();
  for (std::size_t i = 0; i < far.points.size(); ++i) m.points.push_back(far.points[i] + (i % 3 == 0 ? 5 : 0));
  for (std::int64_t v : far.triangles) m.triangles.push_back(v + offset);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  EXPECT_EQ(mesh.numComponents(), 2);
  GeodesicSolver solver(mesh);
  SurfacePoint onSphere;
  ASSERT_TRUE(solver.projectToSurface({5, 0, 3}, onSphere).ok());
  const int sphereFace = mesh.numFaces() - 1;
  for (const SurfacePoint& p : {SurfacePoint::atVertex(int(offset)), onSphere,
                                SurfacePoint::inFace(sphereFace, 0.2, 0.3, 0.5)}) {
    for (const SurfacePoint& q : {SurfacePoint::atVertex(0), SurfacePoint::inFace(0, 0.2, 0.3, 0.5),
                                  SurfacePoint::onEdge(0, 0.25)}) {
      const std::string message = refusal(solver, {q, p}, StatusCode::Disconnected);
      EXPECT_TRUE(contains(message, "leg 0: ")) << message;
      EXPECT_TRUE(contains(message, "different connected components")) << message;
    }
  }
  // A later leg: the message names it.
  const std::string message = refusal(
      solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(8), onSphere}, StatusCode::Disconnected);
  EXPECT_TRUE(contains(message, "leg 1: ")) << message;
}

// `pages` unit squares sharing the spine edge [0, 1] x {0} (n edges long):
// every spine edge has `pages` faces. Page k leaves the spine in direction
// (0, cos phi_k, sin phi_k), phi_k = 2 pi k / pages.
MeshArrays book(int n, int pages) {
  MeshArrays m;
  for (int i = 0; i <= n; ++i) addPoint(m, double(i) / n, 0, 0);  // the spine
  for (int k = 0; k < pages; ++k) {
    const double phi = 2 * M_PI * k / pages;
    const std::int64_t base = m.numVertices();
    for (int j = 1; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        addPoint(m, double(i) / n, std::cos(phi) * j / n, std::sin(phi) * j / n);
      }
    }
    auto id = [&](int i, int j) -> std::int64_t { return j == 0 ? i : base + (j - 1) * (n + 1) + i; };
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        addTriangle(m, id(i, j), id(i + 1, j), id(i + 1, j + 1));
        addTriangle(m, id(i, j), id(i + 1, j + 1), id(i, j + 1));
      }
    }
  }
  return m;
}

Vec3 onPage(int k, int pages, double x, double s) {
  const double phi = 2 * M_PI * k / pages;
  return {x, std::cos(phi) * s, std::sin(phi) * s};
}

// A non-manifold edge is a cut: the path may not cross it, only pass through
// its end vertices. Between two pages it must cross the spine at a vertex, so
// its length is the best of the two-segment paths through the spine vertices.
TEST(BadInput, NonManifoldEdgesArePassedOnlyAtTheirVertices) {
  const int n = 4, pages = 3;
  const MeshArrays arrays = book(n, pages);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  EXPECT_EQ(mesh.nonManifoldEdges(), n);
  GeodesicSolver solver(mesh);
  const double x0 = 0.2, x1 = 0.7, s0 = 0.5, s1 = 0.4;
  for (int page = 1; page < pages; ++page) {
    SurfacePoint a, b;
    ASSERT_TRUE(solver.projectToSurface(onPage(0, pages, x0, s0), a).ok());
    ASSERT_TRUE(solver.projectToSurface(onPage(page, pages, x1, s1), b).ok());
    const GeodesicResult r = solver.computePath({a, b});
    expectValid(mesh, {a, b}, r);
    double expected = 1e300;
    int best = -1;
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n;
      const double via = std::hypot(x - x0, s0) + std::hypot(x1 - x, s1);
      if (via < expected) {
        expected = via;
        best = i;
      }
    }
    EXPECT_NEAR(r.length, expected, 1e-12);
    EXPECT_TRUE(testing::passesThrough(r, best));
    for (const PathPoint& p : r.points) {
      if (p.where.kind == SurfacePoint::Kind::Edge) {
        EXPECT_FALSE(mesh.isCutEdge(p.where.id));
      }
    }
  }
  // A point on the spine (a vertex, or inside a spine edge) lies on every
  // page: to any page the path is the straight segment. (Fuzzing found that
  // only the first two faces of a non-manifold edge were taken, so the third
  // page was reached around a spine vertex, "locally shortest".)
  const int spine = mesh.findEdge(1, 2);
  ASSERT_TRUE(mesh.isCutEdge(spine));
  for (int page = 0; page < pages; ++page) {
    SurfacePoint b;
    ASSERT_TRUE(solver.projectToSurface(onPage(page, pages, 0.75, 0.1), b).ok());
    for (const SurfacePoint& a : {SurfacePoint::atVertex(1), SurfacePoint::onEdge(spine, 0.5)}) {
      const GeodesicResult r = solver.computePath({a, b});
      SCOPED_TRACE(::testing::Message() << "page " << page << ", from kind " << int(a.kind));
      expectValid(mesh, {a, b}, r);
      EXPECT_NEAR(r.length, distance(positionOf(mesh, a), positionOf(mesh, b)), 1e-14);
    }
  }
  // Within one page the spine is just a boundary: the straight segment.
  SurfacePoint a, b;
  ASSERT_TRUE(solver.projectToSurface(onPage(2, pages, 0.1, 0.05), a).ok());
  ASSERT_TRUE(solver.projectToSurface(onPage(2, pages, 0.9, 0.02), b).ok());
  const GeodesicResult r = solver.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  EXPECT_NEAR(r.length, std::hypot(0.8, 0.03), 1e-12);
}

// Two pyramids touching at their apex (a non-manifold hourglass vertex):
// between them every path passes through the apex, and since each face holds
// the apex, each half is the straight segment to it.
TEST(BadInput, HourglassVertexJoinsTwoCones) {
  const int around = 12;
  MeshArrays m;
  addPoint(m, 0, 0, 0);
  for (double z : {1.0, -1.0}) {
    for (int k = 0; k < around; ++k) {
      addPoint(m, std::cos(2 * M_PI * k / around), std::sin(2 * M_PI * k / around), z);
    }
  }
  for (int k = 0; k < around; ++k) {
    addTriangle(m, 0, 1 + k, 1 + (k + 1) % around);
    addTriangle(m, 0, 1 + around + (k + 1) % around, 1 + around + k);
  }
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  EXPECT_EQ(mesh.numComponents(), 1);
  EXPECT_EQ(mesh.nonManifoldEdges(), 0);
  GeodesicSolver solver(mesh);
  const std::vector<SurfacePoint> vertices = {SurfacePoint::atVertex(1),
                                              SurfacePoint::atVertex(1 + around + 5)};
  GeodesicResult r = solver.computePath(vertices);
  expectValid(mesh, vertices, r);
  EXPECT_TRUE(testing::passesThrough(r, 0));
  EXPECT_NEAR(r.length, 2 * std::sqrt(2.0), 1e-14);
  const SurfacePoint a = SurfacePoint::inFace(3, 0.2, 0.5, 0.3);   // upper cone
  const SurfacePoint b = SurfacePoint::inFace(10, 0.1, 0.1, 0.8);  // lower cone
  const double through = norm(positionOf(mesh, a)) + norm(positionOf(mesh, b));
  r = solver.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  EXPECT_TRUE(testing::passesThrough(r, 0));
  EXPECT_NEAR(r.length, through, 1e-14);
  GeodesicOptions loop;
  loop.closedLoop = true;
  r = solver.computePath({a, b}, loop);
  expectValid(mesh, {a, b}, r, true);
  EXPECT_NEAR(r.length, 2 * through, 1e-14);
  // Across one cone the apex is convex and is bypassed; the other cone is no shortcut.
  const std::vector<SurfacePoint> rim = {SurfacePoint::atVertex(1),
                                         SurfacePoint::atVertex(1 + around / 2)};
  r = solver.computePath(rim);
  expectValid(mesh, rim, r);
  EXPECT_FALSE(testing::passesThrough(r, 0));
  const double alpha = 2 * std::asin(std::sin(M_PI / around) / std::sqrt(2.0));
  EXPECT_NEAR(r.length, 2 * std::sqrt(2.0) * std::sin(around * alpha / 4), 1e-12);
}

TEST(BadInput, ZeroAreaFacesAreDroppedNeedlesKept) {
  MeshArrays m = unitSquare(4);
  addTriangle(m, 0, 0, 6);  // repeated vertex
  addTriangle(m, 0, 1, 2);  // collinear (the bottom row)
  addTriangle(m, 6, 7, 7);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  EXPECT_EQ(mesh.droppedFaces(), 3);
  EXPECT_EQ(mesh.numFaces(), 32);
  GeodesicSolver solver(mesh);
  SurfacePoint a, b;
  ASSERT_TRUE(solver.projectToSurface({0.05, 0.02, 0}, a).ok());
  ASSERT_TRUE(solver.projectToSurface({0.97, 0.9, 0}, b).ok());
  GeodesicResult r = solver.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  EXPECT_NEAR(r.length, std::hypot(0.92, 0.88), 1e-14);

  // A T-junction filled by a zero-area face: dropping it leaves a crack along
  // the diagonal AC, which the path must go around (through A or C).
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 0};
  ASSERT_TRUE(TriangleMesh::build(points, {0, 1, 4, 1, 2, 4, 0, 4, 2, 0, 2, 3}, mesh).ok());
  EXPECT_EQ(mesh.droppedFaces(), 1);
  GeodesicSolver crack(mesh);
  ASSERT_TRUE(crack.projectToSurface({0.9, 0.1, 0}, a).ok());
  ASSERT_TRUE(crack.projectToSurface({0.1, 0.9, 0}, b).ok());
  r = crack.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  EXPECT_TRUE(testing::passesThrough(r, 0) || testing::passesThrough(r, 2));
  EXPECT_NEAR(r.length, 2 * std::hypot(0.9, 0.1), 1e-14);

  // Needles (kept down to a relative height of 1e-12) around one vertex.
  for (double height : {1e-6, 1e-11}) {
    MeshArrays needles = unitSquare(4);
    const int v = 12;  // (0.5, 0.75): pressed onto the row below, 1e-6 .. 1e-11 above it
    needles.points[3 * v + 1] = 0.5 + height;
    ASSERT_TRUE(TriangleMesh::build(needles.points, needles.triangles, mesh).ok());
    EXPECT_EQ(mesh.droppedFaces(), 0);
    GeodesicSolver solver2(mesh);
    ASSERT_TRUE(solver2.projectToSurface({0.1, 0.45, 0}, a).ok());
    ASSERT_TRUE(solver2.projectToSurface({0.9, 0.55, 0}, b).ok());
    r = solver2.computePath({a, b});
    expectValid(mesh, {a, b}, r);
    EXPECT_NEAR(r.length, std::hypot(0.8, 0.1), 1e-12) << height;
  }
}

// Unwelded copies of points split the mesh there: a whole column of copies
// cuts it in two; copies along part of a column make a slit to go around.
TEST(BadInput, DuplicatedPointsSplitTheMesh) {
  const int nx = 8, ny = 4;  // [0, 2] x [0, 1], cells of 0.25
  auto build = [&](auto duplicated, TriangleMesh& mesh) {
    // grid() makes the square [0, 2]^2: keep the cells of rows 0..ny-1 (the
    // points above stay as unreferenced points, harmless).
    MeshArrays m = grid(nx, 2.0, [](int, int j) { return j >= ny; });
    std::vector<std::int64_t> copyOf(m.numVertices(), -1);
    for (int j = 0; j <= ny; ++j) {
      const int v = j * (nx + 1) + nx / 2;  // the column x = 1
      if (duplicated(j)) copyOf[v] = m.numVertices(), addPoint(m, 1.0, j * 0.25, 0);
    }
    // Faces right of x = 1 use the copies.
    for (int f = 0; f < m.numFaces(); ++f) {
      double cx = 0;
      for (int k = 0; k < 3; ++k) cx += m.points[3 * m.triangles[3 * f + k]] / 3;
      if (cx < 1) continue;
      for (int k = 0; k < 3; ++k) {
        std::int64_t& v = m.triangles[3 * f + k];
        if (copyOf[v] >= 0) v = copyOf[v];
      }
    }
    ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  };
  TriangleMesh cut;
  build([](int) { return true; }, cut);
  EXPECT_NE(cut.component(0), cut.component(nx));  // (0, 0) and (2, 0)
  GeodesicSolver split(cut);
  SurfacePoint a, b;
  ASSERT_TRUE(split.projectToSurface({0.5, 0.5, 0}, a).ok());
  ASSERT_TRUE(split.projectToSurface({1.5, 0.5, 0}, b).ok());
  EXPECT_TRUE(contains(refusal(split, {a, b}, StatusCode::Disconnected), "different connected"));

  TriangleMesh slit;  // only (1, 0.5) is duplicated: a slit from (1, 0.25) to (1, 0.75)
  build([](int j) { return j == 2; }, slit);
  EXPECT_EQ(slit.component(0), slit.component(nx));
  GeodesicSolver around(slit);
  ASSERT_TRUE(around.projectToSurface({0.5, 0.5, 0}, a).ok());
  ASSERT_TRUE(around.projectToSurface({1.5, 0.5, 0}, b).ok());
  GeodesicResult r = around.computePath({a, b});
  expectValid(slit, {a, b}, r);
  EXPECT_NEAR(r.length, 2 * std::hypot(0.5, 0.25), 1e-14);
  // The two copies of (1, 0.5): the same position, but not the same surface
  // point; the path between them goes around an end of the slit.
  const int original = 2 * (nx + 1) + nx / 2, copy = slit.numVertices() - 1;
  const std::vector<SurfacePoint> copies = {SurfacePoint::atVertex(original),
                                            SurfacePoint::atVertex(copy)};
  r = around.computePath(copies);
  expectValid(slit, copies, r);
  EXPECT_NEAR(r.length, 0.5, 1e-14);
}

TEST(BadInput, UnreferencedPointsAreNotOnTheSurface) {
  MeshArrays m = unitSquare(2);
  addPoint(m, 0.5, 0.5, 0.3);  // 9: hovering above the centre
  addPoint(m, 7, 7, 7);        // 10: far away
  m.triangles.insert(m.triangles.end(), {9, 9, 10});  // only in a dropped face
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  for (int v : {9, 10}) {
    const std::string message =
        refusal(solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(v)}, StatusCode::InvalidEndpoint);
    EXPECT_TRUE(contains(message, "point 1: vertex " + std::to_string(v) + " is not used by any"))
        << message;
  }
  // Projecting the stray point's position finds the surface below it.
  SurfacePoint p;
  double d = 0;
  ASSERT_TRUE(solver.projectToSurface(m.point(9), p, &d).ok());
  EXPECT_EQ(p.kind, SurfacePoint::Kind::Vertex);
  EXPECT_EQ(p.id, 4);
  EXPECT_NEAR(d, 0.3, 1e-15);
}

// Faces flipped at random: the same paths as on the consistently oriented
// cube, and the unfolding distance across two faces.
TEST(BadInput, InconsistentOrientationDoesNotMatter) {
  const MeshArrays cube = testing::unitCube(4);
  MeshArrays flipped = cube;
  testing::Random rng(3);
  for (int f = 0; f < flipped.numFaces(); ++f) {
    if (rng.uniform() < 0.5) std::swap(flipped.triangles[3 * f + 1], flipped.triangles[3 * f + 2]);
  }
  TriangleMesh a, b;
  ASSERT_TRUE(TriangleMesh::build(cube.points, cube.triangles, a).ok());
  ASSERT_TRUE(TriangleMesh::build(flipped.points, flipped.triangles, b).ok());
  EXPECT_EQ(b.boundaryEdges(), 0);
  GeodesicSolver sa(a), sb(b);
  // Bottom face to the x = 1 face: unfolded about their common edge.
  const Vec3 p(0.3, 0.2, 0), q(1, 0.7, 0.6);
  SurfacePoint pa, qa, pb, qb;
  ASSERT_TRUE(sa.projectToSurface(p, pa).ok());
  ASSERT_TRUE(sa.projectToSurface(q, qa).ok());
  ASSERT_TRUE(sb.projectToSurface(p, pb).ok());
  ASSERT_TRUE(sb.projectToSurface(q, qb).ok());
  const GeodesicResult ra = sa.computePath({pa, qa}), rb = sb.computePath({pb, qb});
  expectValid(a, {pa, qa}, ra);
  expectValid(b, {pb, qb}, rb);
  EXPECT_NEAR(rb.length, std::hypot(1.3, 0.5), 1e-12);
  EXPECT_NEAR(rb.length, ra.length, 1e-14);
  // And between vertices all around the cube.
  for (int v = 0; v < a.numVertices(); v += 11) {
    const std::vector<SurfacePoint> stops = {SurfacePoint::atVertex(v),
                                             SurfacePoint::atVertex(a.numVertices() - 1 - v)};
    const GeodesicResult x = sa.computePath(stops), y = sb.computePath(stops);
    if (!x.status.ok()) continue;  // v paired with itself
    expectValid(b, stops, y);
    EXPECT_NEAR(x.length, y.length, 1e-12) << v;
  }
}

// [0, 4]^2 without the square [1.5, 2.5]^2: the path between the two sides
// runs along the top of the hole, corner to corner.
TEST(BadInput, PathGoesAroundAHole) {
  const MeshArrays m = grid(8, 4.0, [](int i, int j) { return i >= 3 && i <= 4 && j >= 3 && j <= 4; });
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  EXPECT_EQ(mesh.boundaryEdges(), 32 + 8);
  GeodesicSolver solver(mesh);
  SurfacePoint a, b;
  ASSERT_TRUE(solver.projectToSurface({0.5, 2.25, 0}, a).ok());
  ASSERT_TRUE(solver.projectToSurface({3.5, 2.1, 0}, b).ok());
  const GeodesicResult r = solver.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  // (0.5, 2.25) -> (1.5, 2.5) -> (2.5, 2.5) -> (3.5, 2.1); below would be 3.416.
  EXPECT_NEAR(r.length, std::sqrt(1.0625) + 1 + std::sqrt(1.16), 1e-14);
  EXPECT_TRUE(testing::passesThrough(r, 5 * 9 + 3));  // (1.5, 2.5)
  EXPECT_TRUE(testing::passesThrough(r, 5 * 9 + 5));  // (2.5, 2.5)
}

TEST(BadInput, FarProjectedCoordinatesFindTheClosestPoint) {
  const MeshArrays square = unitSquare(4);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(square.points, square.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  struct Case {
    Vec3 x, closest;
    double distance;
    SurfacePoint::Kind kind;
  };
  const std::vector<Case> cases = {
      {{0.3, 0.4, 1e6}, {0.3, 0.4, 0}, 1e6, SurfacePoint::Kind::Face},
      {{0.6, 0.45, -1e4}, {0.6, 0.45, 0}, 1e4, SurfacePoint::Kind::Face},
      {{5, 0.6, 3}, {1, 0.6, 0}, 5, SurfacePoint::Kind::Edge},
      {{-10, -10, -10}, {0, 0, 0}, std::sqrt(300.0), SurfacePoint::Kind::Vertex},
      {{1e3, 2e3, 0}, {1, 1, 0}, std::hypot(1e3 - 1, 2e3 - 1), SurfacePoint::Kind::Vertex},
  };
  std::vector<SurfacePoint> stops;
  for (const Case& c : cases) {
    SurfacePoint p;
    double d = -1;
    ASSERT_TRUE(solver.projectToSurface(c.x, p, &d).ok());
    EXPECT_EQ(p.kind, c.kind);
    EXPECT_NEAR(distance(positionOf(mesh, p), c.closest), 0, 1e-12);
    EXPECT_NEAR(d, c.distance, 1e-12 * c.distance);
    stops.push_back(p);
  }
  const GeodesicResult r = solver.computePath(stops);
  expectValid(mesh, stops, r);
  double expected = 0;
  for (std::size_t i = 1; i < cases.size(); ++i) {
    expected += distance(cases[i - 1].closest, cases[i].closest);
  }
  EXPECT_NEAR(r.length, expected, 1e-12);
  // Absurdly far (the squared distances of all faces then agree to rounding,
  // so the foot is resolved only to ~1e-8 of the distance): still a valid
  // point on the surface, the right distance, and a valid path.
  for (const Vec3& x : {Vec3(0.3, 0.4, -1e12), Vec3(1e150, 2e150, 0), Vec3(-1e300, 0, 1e300)}) {
    SurfacePoint p;
    double d = -1;
    ASSERT_TRUE(solver.projectToSurface(x, p, &d).ok());
    EXPECT_EQ(testing::checkPoint(mesh, p), "");
    EXPECT_TRUE(std::isfinite(d) || !std::isfinite(norm(x)));
    if (std::isfinite(norm(x))) {
      EXPECT_NEAR(d, norm(x), 1e-12 * norm(x));
    }
    const std::vector<SurfacePoint> leg = {SurfacePoint::atVertex(12), p};
    const GeodesicResult far = solver.computePath(leg);
    if (far.status.ok()) expectValid(mesh, leg, far);
  }
}

TEST(BadInput, ClosedLoopNamesTheClosingLeg) {
  const MeshArrays square = unitSquare(2);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(square.points, square.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  GeodesicOptions loop;
  loop.closedLoop = true;
  // The third waypoint is the first one again (given as a face point).
  const int f = mesh.vertexFace(0);
  std::array<double, 3> w{{0, 0, 0}};
  w[mesh.cornerOf(f, 0)] = 1;
  const std::string message = refusal(
      solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(8), SurfacePoint::inFace(f, w[0], w[1], w[2])},
      StatusCode::InvalidEndpoint, loop);
  EXPECT_TRUE(contains(message, "points 2 and 0 are the same")) << message;
}

// Real meshes with non-manifold edges (beetle) and boundaries (teapot), where
// present: random end points of every kind, every result valid.
TEST(BadInput, SharedMeshesWithCutsAndBoundaries) {
  for (const char* name : {"beetle.obj", "teapot.obj"}) {
    std::vector<double> points;
    std::vector<std::int64_t> triangles;
    const std::string path = std::string(GEODESIC_SHARED_DATA_DIR) + "/meshes/" + name;
    if (!testing::readObj(path, points, triangles)) {
      std::printf("[shared] %s absent, skipped\n", path.c_str());
      continue;
    }
    TriangleMesh mesh;
    ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
    GeodesicSolver solver(mesh);
    testing::Random rng(17);
    int ok = 0, apart = 0;
    for (int i = 0; i < 400 && ok < 40; ++i) {
      std::vector<SurfacePoint> stops;
      for (int k = 0; k < 2; ++k) {
        const int f = std::min(mesh.numFaces() - 1, int(rng.uniform() * mesh.numFaces()));
        const double u = rng.uniform(), v = rng.uniform() * (1 - u);
        stops.push_back(k == 0 ? SurfacePoint::atVertex(mesh.faceVertices(f)[0])
                               : SurfacePoint::inFace(f, u, v, 1 - u - v));
      }
      const GeodesicResult r = solver.computePath(stops);
      if (r.status.code == StatusCode::Disconnected) {
        ++apart;
        EXPECT_NE(mesh.component(stops[0].id), mesh.component(mesh.faceVertices(stops[1].id)[0]));
        continue;
      }
      SCOPED_TRACE(::testing::Message() << name << " pair " << i);
      expectValid(mesh, stops, r);
      ++ok;
    }
    std::printf("[shared] %s: %d paths, %d pairs on different components\n", name, ok, apart);
    EXPECT_EQ(ok, 40);
  }
}

}  // namespace
}  // namespace geodesic
