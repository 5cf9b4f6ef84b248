// Topology construction: counts, boundaries, cuts at non-manifold edges, and
// the errors that name the offending element.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "geodesic/geodesic_solver.h"
#include "geodesic/triangle_mesh.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

TEST(TriangleMesh, ClosedCubeHasNoBoundary) {
  const MeshArrays cube = testing::unitCube(3);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(cube.points, cube.triangles, mesh).ok());
  EXPECT_EQ(mesh.numFaces(), 12 * 9);
  EXPECT_EQ(mesh.numEdges(), 3 * mesh.numFaces() / 2);
  EXPECT_EQ(mesh.boundaryEdges(), 0);
  EXPECT_EQ(mesh.nonManifoldEdges(), 0);
  EXPECT_EQ(mesh.numComponents(), 1);
  for (int f = 0; f < mesh.numFaces(); ++f) {
    for (int k = 0; k < 3; ++k) EXPECT_NE(mesh.faceAcross(f, k), TriangleMesh::kNone);
  }
  // Euler characteristic of a sphere.
  EXPECT_EQ(mesh.numVertices() - mesh.numEdges() + mesh.numFaces(), 2);
}

TEST(TriangleMesh, PlaneBoundaryAndAdjacency) {
  const MeshArrays plane = testing::planeWithRandomInteriorVertices(5, 1);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(plane.points, plane.triangles, mesh).ok());
  EXPECT_EQ(mesh.boundaryEdges(), 20);
  for (int e = 0; e < mesh.numEdges(); ++e) {
    const auto& ev = mesh.edgeVertices(e);
    EXPECT_EQ(mesh.findEdge(ev[0], ev[1]), e);
    EXPECT_EQ(mesh.findEdge(ev[1], ev[0]), e);
  }
}

TEST(TriangleMesh, NonManifoldEdgeIsACut) {
  // Three triangles on the edge (0, 1).
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -1, 0, 0.5, 0, 1};
  const std::vector<std::int64_t> triangles = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
  EXPECT_EQ(mesh.nonManifoldEdges(), 1);
  const int e = mesh.findEdge(0, 1);
  ASSERT_NE(e, TriangleMesh::kNone);
  EXPECT_TRUE(mesh.isCutEdge(e));
  for (int f = 0; f < 3; ++f) EXPECT_EQ(mesh.faceAcross(f, 0), TriangleMesh::kNone);
}

TEST(TriangleMesh, DegenerateFacesAreDroppedAndUnreferencedPointsKept) {
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 5, 5, 5};
  // Face 1 is collinear (zero area), face 2 repeats a vertex; point 4 is unused.
  const std::vector<std::int64_t> triangles = {0, 1, 2, 0, 1, 3, 1, 1, 2};
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
  EXPECT_EQ(mesh.numFaces(), 1);
  EXPECT_EQ(mesh.droppedFaces(), 2);
  EXPECT_EQ(mesh.inputTriangle(0), 0);
  EXPECT_EQ(mesh.numVertices(), 5);
  EXPECT_EQ(mesh.vertexFace(4), TriangleMesh::kNone);
  EXPECT_NE(mesh.component(4), mesh.component(0));
}

// A triangle is dropped when twice its area over its squared longest edge is
// below 1e-12, at any scale: the build decides most triangles by a quick test
// (squared lengths, no square roots) and the rest, near the threshold or with
// coordinates near overflow or underflow, by the exact one.
TEST(TriangleMesh, TheDegeneracyThresholdIsTheSameAtEveryScale) {
  const double heights[] = {0, 0.5e-12, 0.99e-12, 1.01e-12, 1.5e-12, 2.5e-12, 1e-6, 0.5};
  // Down to kSmallestExtent and up to kLargestCoordinate (beyond, build
  // refuses the mesh: ScalesTheArithmeticCannotTakeAreRefused).
  for (double scale : {1.0, 1e-29, 1e-12, 1e12, 1e29}) {
    std::vector<double> points;
    std::vector<std::int64_t> triangles;
    for (double h : heights) {  // a needle (0,0,0), (1,0,0), (0.5,h,0), scaled
      const std::int64_t v = static_cast<std::int64_t>(points.size() / 3);
      points.insert(points.end(), {0, 0, 0, scale, 0, 0, 0.5 * scale, h * scale, 0});
      triangles.insert(triangles.end(), {v, v + 1, v + 2});
    }
    TriangleMesh mesh;
    ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok()) << scale;
    EXPECT_EQ(mesh.droppedFaces(), 3) << scale;
    ASSERT_EQ(mesh.numFaces(), 5) << scale;
    EXPECT_EQ(mesh.inputTriangle(0), 3) << scale;  // height 1.01e-12, the lowest kept
  }
}

// The centre of a fan has one bucket of twice its valence in half-edges:
// matched in time linear in them (a quadratic matching took minutes here).
TEST(TriangleMesh, AVertexOfHighValenceIsMatched) {
  constexpr int kSpokes = 100000;
  std::vector<double> points = {0, 0, 0};
  std::vector<std::int64_t> triangles;
  for (int i = 0; i < kSpokes; ++i) {
    const double angle = 2 * 3.14159265358979323846 * i / kSpokes;
    points.insert(points.end(), {std::cos(angle), std::sin(angle), 0});
    triangles.insert(triangles.end(), {0, 1 + i, 1 + (i + 1) % kSpokes});
  }
  for (auto order : {TriangleMesh::VertexOrder::AsGiven, TriangleMesh::VertexOrder::Spatial}) {
    TriangleMesh mesh;
    ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh, order).ok());
    ASSERT_EQ(mesh.numFaces(), kSpokes);
    EXPECT_EQ(mesh.numEdges(), 2 * kSpokes);  // the spokes and the rim
    EXPECT_EQ(mesh.boundaryEdges(), kSpokes);
    EXPECT_EQ(mesh.nonManifoldEdges(), 0);
    const int centre = mesh.meshVertex(0);
    EXPECT_EQ(mesh.neighborEnd(centre) - mesh.neighborBegin(centre), kSpokes);
    for (int f = 0; f < mesh.numFaces(); ++f) {
      const int c = mesh.cornerOf(f, centre);
      ASSERT_GE(c, 0);
      // The two spokes of each face have a face across; the rim edge has none.
      EXPECT_NE(mesh.faceAcross(f, c), TriangleMesh::kNone);
      EXPECT_NE(mesh.faceAcross(f, (c + 2) % 3), TriangleMesh::kNone);
      EXPECT_EQ(mesh.faceAcross(f, (c + 1) % 3), TriangleMesh::kNone);
    }
  }
}

TEST(TriangleMesh, ErrorsNameTheElement) {
  TriangleMesh mesh;
  Status s = TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 7}, mesh);
  EXPECT_EQ(s.code, StatusCode::InvalidMesh);
  EXPECT_NE(s.message.find("triangle 0 refers to point 7"), std::string::npos) << s.message;
  s = TriangleMesh::build({0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, -1}, mesh);
  EXPECT_NE(s.message.find("point -1"), std::string::npos) << s.message;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s = TriangleMesh::build({0, 0, 0, 1, nan, 0, 0, 1, 0}, {0, 1, 2}, mesh);
  EXPECT_NE(s.message.find("point 1"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("NaN"), std::string::npos) << s.message;
  s = TriangleMesh::build({0, 0, 0}, {}, mesh);
  EXPECT_NE(s.message.find("no triangles"), std::string::npos) << s.message;
  s = TriangleMesh::build({0, 0, 0, 1, 0, 0, 2, 0, 0}, {0, 1, 2}, mesh);
  EXPECT_NE(s.message.find("degenerate"), std::string::npos) << s.message;
}

// Outside the scales the arithmetic takes, an error that says so (a 5 x 5
// terrain scaled by 1e-80 was certified globally shortest with a longer path,
// by 1e40 it had "no edge path"); within them, the same path scaled.
TEST(TriangleMesh, ScalesTheArithmeticCannotTakeAreRefused) {
  const MeshArrays unit = testing::perturbed(testing::planeStrip(5, 5, 3), 0.2, 7);
  auto scaled = [&](double s, double shift) {
    MeshArrays m = unit;
    for (double& c : m.points) c = c * s + shift;
    return m;
  };
  TriangleMesh mesh;
  // (At 1e-160 and 1e160 every triangle's area underflows or overflows, so
  // all are degenerate; the scale is what the error names.)
  for (double s : {1e-160, 1e-80, 1e-31}) {
    const MeshArrays m = scaled(s, 0);
    const Status status = TriangleMesh::build(m.points, m.triangles, mesh);
    EXPECT_EQ(status.code, StatusCode::InvalidMesh);
    EXPECT_NE(status.message.find("across: below 1e-30 the path's arithmetic would underflow"),
              std::string::npos) << status.message;
    EXPECT_EQ(mesh.numFaces(), 0);
  }
  for (auto [s, shift] : {std::pair{1e160, 0.0}, std::pair{1e40, 0.0}, std::pair{1.0, 2e30}}) {
    const MeshArrays m = scaled(s, shift);
    const Status status = TriangleMesh::build(m.points, m.triangles, mesh);
    EXPECT_EQ(status.code, StatusCode::InvalidMesh);
    EXPECT_NE(status.message.find("beyond 1e+30 the path's arithmetic would overflow"),
              std::string::npos) << status.message;
  }
  ASSERT_TRUE(TriangleMesh::build(unit.points, unit.triangles, mesh).ok());
  GeodesicSolver unitSolver(mesh);
  GeodesicOptions options;
  options.global = true;
  const int last = mesh.numVertices() - 1;
  const GeodesicResult reference =
      unitSolver.computePath({SurfacePoint::atVertex(0), SurfacePoint::atVertex(last)}, options);
  ASSERT_TRUE(reference.status.ok() && reference.globallyShortest);
  for (double s : {1e-25, 1e25}) {
    const MeshArrays m = scaled(s, 0);
    TriangleMesh big;
    ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, big).ok()) << s;
    GeodesicSolver solver(big);
    const GeodesicResult r =
        solver.computePath({SurfacePoint::atVertex(0), SurfacePoint::atVertex(last)}, options);
    ASSERT_TRUE(r.status.ok()) << s << ": " << r.status.message;
    EXPECT_TRUE(r.globallyShortest) << s;
    EXPECT_NEAR(r.length / s, reference.length, 1e-12 * reference.length) << s;
  }
}

TEST(TriangleMesh, MemoryPerTriangleIsBounded) {
  const MeshArrays sphere = testing::icosphere(5);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(sphere.points, sphere.triangles, mesh).ok());
  const double perTriangle = double(mesh.memoryBytes()) / mesh.numFaces();
  EXPECT_LT(perTriangle, 300.0);
}

}  // namespace
}  // namespace geodesic
