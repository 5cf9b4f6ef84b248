// The solver's behaviour on small constructed cases: straight segments,
// waypoints and loops, saddle and boundary vertices that must stay, and the
// errors for bad end points.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <thread>
#include <utility>
#include <vector>

#include "geodesic/geodesic_solver.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

// Centre vertex 0 with eight spokes of length 1 whose tips alternate between
// z = +h and z = -h: a saddle (angle sum above 2 pi) for h != 0 with
// alternate = true, a convex cone point (angle sum below 2 pi) otherwise.
MeshArrays eightSpokes(double h, bool alternate) {
  MeshArrays m;
  m.points = {0, 0, 0};
  for (int k = 0; k < 8; ++k) {
    const double angle = k * M_PI / 4;
    const double z = alternate ? (k % 2 ? -h : h) : -h;
    m.points.insert(m.points.end(), {std::cos(angle), std::sin(angle), z});
  }
  for (int k = 0; k < 8; ++k) m.triangles.insert(m.triangles.end(), {0, 1 + k, 1 + (k + 1) % 8});
  return m;
}

bool passesThrough(const GeodesicResult& r, int vertex) {
  for (const PathPoint& p : r.points) {
    if (p.where.kind == SurfacePoint::Kind::Vertex && p.where.id == vertex) return true;
  }
  return false;
}

TEST(Solver, SaddleVertexStays) {
  const MeshArrays arrays = eightSpokes(0.5, true);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const GeodesicResult r = solver.computePath({SurfacePoint::atVertex(1), SurfacePoint::atVertex(5)});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_TRUE(passesThrough(r, 0));
  EXPECT_TRUE(r.locallyShortest);
  EXPECT_NEAR(r.length, 2 * std::sqrt(1.25), 1e-12);
}

TEST(Solver, ConvexVertexIsBypassed) {
  const MeshArrays arrays = eightSpokes(0.5, false);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const GeodesicResult r = solver.computePath({SurfacePoint::atVertex(1), SurfacePoint::atVertex(5)});
  ASSERT_TRUE(r.status.ok()) << r.status.message;
  EXPECT_FALSE(passesThrough(r, 0));
  EXPECT_TRUE(r.locallyShortest);
  // The fan on either side unfolds to a wedge of angle 4 alpha < pi, where
  // alpha is the angle between neighbouring spokes: law of cosines.
  const Vec3 s0(1, 0, -0.5), s1(std::cos(M_PI / 4), std::sin(M_PI / 4), -0.5);
  const double alpha = std::acos(dot(s0, s1) / (norm(s0) * norm(s1)));
  const double slant = norm(s0);
  EXPECT_NEAR(r.length, 2 * slant * std::sin(2 * alpha), 1e-9);
  EXPECT_LT(r.length, r.initialLength);
}

TEST(Solver, SameFaceIsTheStraightSegment) {
  const MeshArrays arrays = testing::planeWithRandomInteriorVertices(6, 3);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const SurfacePoint p = SurfacePoint::inFace(7, 0.2, 0.3, 0.5);
  const SurfacePoint q = SurfacePoint::inFace(7, 0.6, 0.1, 0.3);
  const GeodesicResult r = solver.computePath({p, q});
  ASSERT_TRUE(r.status.ok());
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_DOUBLE_EQ(r.length, distance(positionOf(mesh, p), positionOf(mesh, q)));
  EXPECT_TRUE(r.locallyShortest);
}

TEST(Solver, WaypointsAndClosedLoop) {
  const MeshArrays arrays = testing::planeWithRandomInteriorVertices(16, 4);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  const Vec3 corners[3] = {{0.1, 0.15, 0}, {0.85, 0.3, 0}, {0.4, 0.9, 0}};
  std::vector<SurfacePoint> stops(3);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(solver.projectToSurface(corners[i], stops[i]).ok());
  const double ab = distance(corners[0], corners[1]), bc = distance(corners[1], corners[2]),
               ca = distance(corners[2], corners[0]);
  GeodesicResult open = solver.computePath(stops);
  ASSERT_TRUE(open.status.ok());
  EXPECT_NEAR(open.length, ab + bc, 1e-12);
  ASSERT_EQ(open.legStarts.size(), 2u);
  EXPECT_EQ(open.legStarts[0], 0);
  GeodesicOptions loop;
  loop.closedLoop = true;
  GeodesicResult closed = solver.computePath(stops, loop);
  ASSERT_TRUE(closed.status.ok());
  EXPECT_NEAR(closed.length, ab + bc + ca, 1e-12);
  EXPECT_EQ(closed.legStarts.size(), 3u);
  EXPECT_NEAR(distance(closed.points.front().position, closed.points.back().position), 0, 1e-15);
  // Each leg starts at its waypoint.
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(distance(closed.points[closed.legStarts[i]].position, corners[i]), 0, 1e-12);
  }
}

// The L-shaped domain [0,2]^2 minus (1,2]^2: the path between the arms
// must bend at the reflex boundary corner (1, 1).
TEST(Solver, PathHugsTheReflexBoundaryCorner) {
  MeshArrays m;
  const int n = 8;
  const double h = 2.0 / n;
  auto id = [&](int i, int j) { return i * (n + 1) + j; };
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) m.points.insert(m.points.end(), {j * h, i * h, 0});
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (i >= n / 2 && j >= n / 2) continue;  // the notch
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j + 1), id(i + 1, j)});
    }
  }
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(m.points, m.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  SurfacePoint p, q;
  ASSERT_TRUE(solver.projectToSurface({1.8, 0.4, 0}, p).ok());
  ASSERT_TRUE(solver.projectToSurface({0.4, 1.8, 0}, q).ok());
  const GeodesicResult r = solver.computePath({p, q});
  ASSERT_TRUE(r.status.ok());
  EXPECT_TRUE(passesThrough(r, id(n / 2, n / 2)));
  EXPECT_NEAR(r.length, 2.0, 1e-12);
  EXPECT_TRUE(r.locallyShortest);
}

TEST(Solver, OrientationDoesNotMatter) {
  MeshArrays arrays = testing::planeWithRandomInteriorVertices(12, 9);
  for (std::size_t f = 0; f < arrays.triangles.size() / 3; f += 2) {
    std::swap(arrays.triangles[3 * f + 1], arrays.triangles[3 * f + 2]);
  }
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver solver(mesh);
  SurfacePoint p, q;
  ASSERT_TRUE(solver.projectToSurface({0.05, 0.1, 0}, p).ok());
  ASSERT_TRUE(solver.projectToSurface({0.93, 0.81, 0}, q).ok());
  const GeodesicResult r = solver.computePath({p, q});
  ASSERT_TRUE(r.status.ok());
  EXPECT_NEAR(r.length, distance(Vec3(0.05, 0.1, 0), Vec3(0.93, 0.81, 0)), 1e-12);
}

TEST(Solver, SolversSharingTheSearchGraphGiveTheSamePaths) {
  // One solver per thread on one mesh, the read-only search graph built once
  // by the first and shared by the others.
  const MeshArrays arrays = testing::icosphere(3);
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  GeodesicSolver first(mesh);
  const std::shared_ptr<const SearchGraph> graph = first.searchGraph();
  ASSERT_NE(graph, nullptr);
  const std::vector<std::pair<int, int>> pairs = {{0, 100}, {5, 300}, {17, 641}, {42, 7}};
  std::vector<double> expected;
  for (const auto& [s, t] : pairs) {
    const GeodesicResult r = first.computePath({SurfacePoint::atVertex(s), SurfacePoint::atVertex(t)});
    ASSERT_TRUE(r.status.ok());
    expected.push_back(r.length);
  }
  std::vector<std::vector<double>> lengths(2);
  std::vector<std::shared_ptr<const SearchGraph>> used(2);
  std::vector<std::thread> threads;
  for (int k = 0; k < 2; ++k) {
    threads.emplace_back([&, k] {
      GeodesicSolver solver(mesh, graph);
      for (const auto& [s, t] : pairs) {
        lengths[k].push_back(
            solver.computePath({SurfacePoint::atVertex(s), SurfacePoint::atVertex(t)}).length);
      }
      used[k] = solver.searchGraph();
    });
  }
  for (std::thread& t : threads) t.join();
  for (int k = 0; k < 2; ++k) {
    EXPECT_EQ(used[k], graph);  // shared, not rebuilt
    EXPECT_EQ(lengths[k], expected);
  }
}

TEST(Solver, BadEndPointsAreRefusedWithAReason) {
  // Two separate triangles.
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 0, 0, 6, 0, 0, 5, 1, 0};
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, {0, 1, 2, 3, 4, 5}, mesh).ok());
  GeodesicSolver solver(mesh);
  auto messageOf = [&](std::vector<SurfacePoint> stops) {
    const GeodesicResult r = solver.computePath(stops);
    EXPECT_FALSE(r.status.ok());
    EXPECT_TRUE(r.points.empty());
    return r.status.message;
  };
  EXPECT_NE(messageOf({SurfacePoint::atVertex(0), SurfacePoint::atVertex(4)})
                .find("different connected components"),
            std::string::npos);
  EXPECT_NE(messageOf({SurfacePoint::atVertex(0), SurfacePoint::atVertex(9)}).find("out of range"),
            std::string::npos);
  EXPECT_NE(messageOf({SurfacePoint::atVertex(-1), SurfacePoint::atVertex(1)}).find("out of range"),
            std::string::npos);
  EXPECT_NE(messageOf({SurfacePoint::atVertex(1)}).find("at least two"), std::string::npos);
  SurfacePoint p;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(solver.projectToSurface({nan, 0, 0}, p).ok());
}

}  // namespace
}  // namespace geodesic
