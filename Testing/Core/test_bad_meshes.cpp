// Awkward meshes: non-manifold edges and vertices, zero-area and needle
// faces, duplicated and unreferenced points, inconsistent orientation, holes,
// and the shared real meshes with cuts and boundaries. Each gives a correct
// path (asserted against geometry and the invariants of path_invariants.h)
// or a clear error, never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "geodesic/geodesic_solver.h"
#include "shared_data.h"
#include "robustness_helpers.h"

namespace geodesic {
namespace {

using testing::addPoint;
using testing::addTriangle;
using testing::contains;
using testing::expectValid;
using testing::grid;
using testing::MeshArrays;
using testing::refusal;
using testing::unitSquare;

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
    auto id = [&](int i, int j) -> std::int64_t {
      return j == 0 ? i : base + (j - 1) * (n + 1) + i;
    };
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
TEST(BadMeshes, NonManifoldEdgesArePassedOnlyAtTheirVertices) {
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
TEST(BadMeshes, HourglassVertexJoinsTwoCones) {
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

TEST(BadMeshes, ZeroAreaFacesAreDroppedNeedlesKept) {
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

  // A T-junction filled by a zero-area face (0, 4, 2), 4 the middle of the
  // diagonal 0-2: the flat face joins the two halves along the diagonal, so
  // it is replaced by its edges (the face across the diagonal is split at
  // 4) and the path crosses straight, as on the input's surface; dropping
  // it would leave a crack the path had to go around (through 0 or 2).
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 0};
  ASSERT_TRUE(TriangleMesh::build(points, {0, 1, 4, 1, 2, 4, 0, 4, 2, 0, 2, 3}, mesh).ok());
  EXPECT_EQ(mesh.droppedFaces(), 1);
  EXPECT_EQ(mesh.flatFacesJoined(), 1);
  EXPECT_TRUE(mesh.lostFaces().empty());
  EXPECT_EQ(mesh.numFaces(), 4);
  EXPECT_EQ(mesh.boundaryEdges(), 4);
  GeodesicSolver crack(mesh);
  ASSERT_TRUE(crack.projectToSurface({0.9, 0.1, 0}, a).ok());
  ASSERT_TRUE(crack.projectToSurface({0.1, 0.9, 0}, b).ok());
  r = crack.computePath({a, b});
  expectValid(mesh, {a, b}, r);
  EXPECT_NEAR(r.length, std::hypot(0.8, 0.8), 1e-14);
  GeodesicOptions global;
  global.global = true;
  r = crack.computePath({a, b}, global);
  EXPECT_TRUE(r.globallyShortest) << r.notGloballyShortestReason;
  EXPECT_NEAR(r.length, std::hypot(0.8, 0.8), 1e-14);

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

// A segment (a triangle with a repeated corner) along the diagonal that the
// flat face (0, 4, 2) lies on: the repair splits the diagonal at 4, and the
// pieces 0-4 and 4-2 join the segment's ends as the diagonal did, so nothing
// is left out and the path across is certified. (Split too, the segment had
// given a flat piece, and its edge 0-2 was gone: both were counted as lost,
// and the certificate withheld.)
TEST(BadMeshes, ASegmentAlongAFlatFacesEdgeIsJoinedByItsPieces) {
  const std::vector<double> points = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 0.5, 0.5, 0};
  TriangleMesh mesh;
  ASSERT_TRUE(
      TriangleMesh::build(points, {0, 1, 4, 1, 2, 4, 0, 4, 2, 0, 2, 3, 0, 0, 2}, mesh).ok());
  EXPECT_EQ(mesh.droppedFaces(), 2);
  EXPECT_EQ(mesh.flatFacesJoined(), 1);
  EXPECT_TRUE(mesh.lostFaces().empty());
  EXPECT_EQ(mesh.numFaces(), 4);
  GeodesicSolver solver(mesh);
  SurfacePoint a, b;
  ASSERT_TRUE(solver.projectToSurface({0.9, 0.1, 0}, a).ok());
  ASSERT_TRUE(solver.projectToSurface({0.1, 0.9, 0}, b).ok());
  GeodesicOptions global;
  global.global = true;
  const GeodesicResult r = solver.computePath({a, b}, global);
  expectValid(mesh, {a, b}, r);
  EXPECT_TRUE(r.globallyShortest) << r.notGloballyShortestReason;
  EXPECT_NEAR(r.length, std::hypot(0.8, 0.8), 1e-14);
}

// Unwelded copies of points split the mesh there: a whole column of copies
// cuts it in two; copies along part of a column make a slit to go around.
TEST(BadMeshes, DuplicatedPointsSplitTheMesh) {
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

// Faces flipped at random: the same paths as on the consistently oriented
// cube, and the unfolding distance across two faces.
TEST(BadMeshes, InconsistentOrientationDoesNotMatter) {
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
TEST(BadMeshes, PathGoesAroundAHole) {
  const MeshArrays m =
      grid(8, 4.0, [](int i, int j) { return i >= 3 && i <= 4 && j >= 3 && j <= 4; });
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

// Real meshes with non-manifold edges (beetle) and boundaries (teapot), where
// present: random end points of every kind, every result valid.
TEST(BadMeshes, SharedMeshesWithCutsAndBoundaries) {
  for (const char* name : {"beetle.obj", "teapot.obj"}) {
    TriangleMesh mesh;
    if (!testing::loadSharedMesh(name, mesh)) {
      std::printf("[shared] %s absent or unusable, skipped\n", name);
      continue;
    }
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
