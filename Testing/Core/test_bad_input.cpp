// Bad input at the core level: each case either gives a correct path
// (asserted against geometry and the invariants of path_invariants.h) or a
// clear error naming what is wrong, with an empty result. Nothing crashes.
// Awkward meshes are in test_bad_meshes.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "geodesic/batch_paths.h"
#include "geodesic/geodesic_solver.h"
#include "robustness_helpers.h"

namespace geodesic {
namespace {

using testing::addPoint;
using testing::contains;
using testing::expectValid;
using testing::kInf;
using testing::kNaN;
using testing::MeshArrays;
using testing::refusal;
using testing::unitSquare;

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
    const std::string message =
        refusal(solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(1)},
                StatusCode::InvalidEndpoint);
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
    const Status s =
        TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, {0, 1, 3, 0, 3, bad}, mesh);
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
      {SurfacePoint::inFace(nf, 0.2, 0.3, 0.5),
       "face id " + std::to_string(nf) + " is out of range"},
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
    EXPECT_TRUE(
        contains(refusal(solver, {good, SurfacePoint::onEdge(2, t)}, StatusCode::InvalidEndpoint),
                 "must lie in [0, 1]"));
  }
  // Rounding-level violations are accepted (and the weights cleaned up).
  const SurfacePoint nearly = SurfacePoint::inFace(3, 1 - 1e-13 + 2e-13, 0.5e-13, -1e-13);
  const GeodesicResult r = solver.computePath({SurfacePoint::atVertex(8), nearly});
  expectValid(mesh, {SurfacePoint::atVertex(8), nearly}, r);
}

// start == end (PyVista's loops over all pairs of a point set reach the
// diagonal): the path is that one point, of length 0, certified; a waypoint
// repeated right after itself adds no leg.
TEST(BadInput, StartEqualsEndIsOnePoint) {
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
  auto expectOnePoint = [&](const std::vector<SurfacePoint>& waypoints, const Vec3& where,
                            const GeodesicOptions& options) {
    const GeodesicResult r = solver.computePath(waypoints, options);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    ASSERT_EQ(r.points.size(), 1u);
    EXPECT_EQ(distance(r.points[0].position, where), 0.0);
    EXPECT_EQ(r.legStarts, std::vector<int>{0});
    EXPECT_EQ(r.length, 0.0);
    EXPECT_EQ(r.initialLength, 0.0);
    EXPECT_EQ(r.iterations, 0);
    EXPECT_EQ(r.locallyShortest, options.relax) << r.notShortestReason;
    EXPECT_EQ(r.globallyShortest, options.global && options.relax) << r.notGloballyShortestReason;
    // The batch (the filters' path) gives the same.
    const GeodesicResult batch = computePaths(mesh, {{waypoints, options}}).front();
    ASSERT_TRUE(batch.status.ok()) << batch.status.message;
    ASSERT_EQ(batch.points.size(), 1u);
    EXPECT_EQ(distance(batch.points[0].position, where), 0.0);
    EXPECT_EQ(batch.globallyShortest, r.globallyShortest);
  };
  GeodesicOptions global, local, edges;
  global.global = true;  // the filters' default
  local.global = false;
  edges.relax = false;
  for (const GeodesicOptions& options : {global, local, edges}) {
    for (const auto& pair : std::vector<std::pair<SurfacePoint, SurfacePoint>>{
             {asVertex, asVertex}, {asVertex, asFace}, {asFace, asEdge}, {asEdge, asVertex}}) {
      expectOnePoint({pair.first, pair.second}, mesh.position(v), options);
    }
    expectOnePoint({asVertex, asFace, asEdge, asVertex}, mesh.position(v), options);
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
  const Vec3 middle = positionOf(mesh, SurfacePoint::onEdge(interior, 0.5));
  expectOnePoint({sides[0], sides[1]}, middle, global);
  expectOnePoint({sides[0], SurfacePoint::onEdge(interior, 0.5)}, middle, global);
  // Waypoints: a repeated waypoint is skipped, the path is that of the others.
  const SurfacePoint other = SurfacePoint::atVertex(8);
  const GeodesicResult once = solver.computePath({asVertex, other}, global);
  for (const std::vector<SurfacePoint>& repeated :
       {std::vector<SurfacePoint>{asVertex, other, other},
        std::vector<SurfacePoint>{asVertex, asFace, other, SurfacePoint::atVertex(8)}}) {
    const GeodesicResult r = solver.computePath(repeated, global);
    expectValid(mesh, {asVertex, other}, r);
    EXPECT_EQ(r.legStarts, std::vector<int>{0});
    ASSERT_EQ(r.points.size(), once.points.size());
    EXPECT_EQ(r.length, once.length);
    EXPECT_EQ(r.globallyShortest, once.globallyShortest);
    EXPECT_EQ(r.notGloballyShortestReason, once.notGloballyShortestReason);
  }
  EXPECT_TRUE(once.globallyShortest) << once.notGloballyShortestReason;
  // A loop through a single point is refused; a loop through two distinct
  // points goes there and back, whether or not the first is repeated last.
  GeodesicOptions loop;
  loop.closedLoop = true;
  const std::string message = refusal(solver, {asVertex, asFace}, StatusCode::InvalidEndpoint, loop);
  EXPECT_TRUE(contains(message, "a closed loop needs at least two distinct points; all 2 "
                                "waypoints are the same surface point")) << message;
  refusal(solver, {asVertex}, StatusCode::InvalidEndpoint, loop);
  for (const std::vector<SurfacePoint>& waypoints :
       {std::vector<SurfacePoint>{asVertex, other}, std::vector<SurfacePoint>{asVertex, other, asFace},
        std::vector<SurfacePoint>{asVertex, asVertex, other, other}}) {
    const GeodesicResult r = solver.computePath(waypoints, loop);
    expectValid(mesh, {asVertex, other}, r, true);
    EXPECT_EQ(r.legStarts.size(), 2u);
    EXPECT_NEAR(r.length, 2 * std::sqrt(0.5), 1e-15);
  }
}

TEST(BadInput, EndPointsOnDifferentComponents) {
  MeshArrays m = unitSquare(2);
  const MeshArrays far = testing::icosphere(1);
  const std::int64_t offset = m.numVertices();
  for (std::size_t i = 0; i < far.points.size(); ++i)
    m.points.push_back(far.points[i] + (i % 3 == 0 ? 5 : 0));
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
  const std::string message =
      refusal(solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(8), onSphere},
              StatusCode::Disconnected);
  EXPECT_TRUE(contains(message, "leg 1: ")) << message;
}

TEST(BadInput, UnreferencedPointsAreNotOnTheSurface) {
  MeshArrays m = unitSquare(2);
  addPoint(m, 0.5, 0.5, 0.3);                         // 9: hovering above the centre
  addPoint(m, 7, 7, 7);                               // 10: far away
  m.triangles.insert(m.triangles.end(), {9, 9, 10});  // only in a dropped face
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  for (int v : {9, 10}) {
    const std::string message =
        refusal(solver, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(v)},
                StatusCode::InvalidEndpoint);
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

// A loop whose last waypoint is its first again closes there once: the
// closing leg would be from that point to itself.
TEST(BadInput, ClosedLoopThatRepeatsItsFirstPointClosesOnce) {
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
  const GeodesicResult repeated = solver.computePath(
      {SurfacePoint::atVertex(0), SurfacePoint::atVertex(8), SurfacePoint::inFace(f, w[0], w[1], w[2])},
      loop);
  expectValid(mesh, {SurfacePoint::atVertex(0), SurfacePoint::atVertex(8)}, repeated, true);
  const GeodesicResult once =
      solver.computePath({SurfacePoint::atVertex(0), SurfacePoint::atVertex(8)}, loop);
  EXPECT_EQ(repeated.legStarts, once.legStarts);
  EXPECT_EQ(repeated.length, once.length);
  EXPECT_NEAR(repeated.length, 2 * std::sqrt(2.0), 1e-15);
}

// Options out of their range: no relaxation pass (the edge path, straightened
// once, reported as not locally shortest), a NaN tolerance (ignored), and a
// caller that cancels (an error, no path).
TEST(BadInput, OptionsOutOfRange) {
  const MeshArrays arrays = testing::icosphere(2);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const std::vector<SurfacePoint> stops = {SurfacePoint::atVertex(0), SurfacePoint::atVertex(3)};
  const GeodesicResult full = solver.computePath(stops);
  expectValid(mesh, stops, full);
  for (int cap : {0, -1, std::numeric_limits<int>::min()}) {
    GeodesicOptions options;
    options.maxIterations = cap;
    const GeodesicResult r = solver.computePath(stops, options);
    ASSERT_TRUE(r.status.ok()) << r.status.message;
    EXPECT_EQ(testing::checkResult(mesh, stops, false, r), "");
    EXPECT_EQ(r.iterations, 0);
    EXPECT_FALSE(r.locallyShortest);
    EXPECT_TRUE(contains(r.notShortestReason, "iteration cap")) << r.notShortestReason;
  }
  GeodesicOptions nanTolerance;
  nanTolerance.lengthTolerance = kNaN;
  const GeodesicResult r = solver.computePath(stops, nanTolerance);
  expectValid(mesh, stops, r);
  EXPECT_EQ(r.length, full.length);
  GeodesicOptions cancel;
  cancel.progress = [](double) { return false; };
  EXPECT_TRUE(contains(refusal(solver, stops, StatusCode::NotConverged, cancel), "cancelled"));
}

}  // namespace
}  // namespace geodesic
