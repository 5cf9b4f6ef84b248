// The starts' shortening by flips (flip_out.h on intrinsic_triangulation.h),
// whose scratch grows by a quarter (scratch_room.h):
// - on developable meshes (a plane, an open cylinder), from the shortest edge
//   path or the path with links across edges and in either joint order, it
//   ends at the exact geodesic, the straight line of the unrolled surface,
//   and the points it traces lie on that line, on mesh edges, consecutive
//   ones sharing a face;
// - the input faces' orientation does not change the result;
// - a joint whose vertex is first prepared when it is measured finds its
//   edges' path counts;
// - on slivers, where the flips' lengths lose digits, the result is never
//   longer than the start;
// - faces that cannot be oriented (a Moebius strip) are refused;
// - after random flips on a plane every intrinsic edge is traced to its
//   straight segment, also from vertices the flips left with no mesh edge;
// - in the solver, from either start on a bumpy terrain (where the
//   relaxation alone crawls for dozens to hundreds of passes), the flips
//   reach the geodesic the relaxation reaches, which then takes a few
//   passes; they report progress and stop when cancelled.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "edge_path.h"
#include "flip_out.h"
#include "geodesic/geodesic_solver.h"
#include "intrinsic_triangulation.h"
#include "path_invariants.h"
#include "path_relaxer.h"
#include "scratch_room.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

TriangleMesh built(const MeshArrays& arrays) {
  TriangleMesh mesh;
  EXPECT_TRUE(TriangleMesh::build(arrays.points, arrays.triangles, mesh).ok());
  return mesh;
}

// The shortest edge path, or (acrossFaces) the search's path with links
// across edges (vertex, edge point, vertex).
std::vector<SurfacePoint> edgePath(const TriangleMesh& mesh, int a, int b,
                                   bool acrossFaces = false) {
  EdgePathSearch search(mesh);
  std::vector<SurfacePoint> path;
  double length = 0;
  EXPECT_TRUE(search.shortestPath(SurfacePoint::atVertex(a), SurfacePoint::atVertex(b), path,
                                  length, acrossFaces)
                  .ok());
  return path;
}

constexpr JointOrder kOrders[] = {JointOrder::AlongThePath, JointOrder::SmallestAngleFirst};

// Every point on an element of the mesh, consecutive points in one face.
void expectOnSurface(const TriangleMesh& mesh, const std::vector<SurfacePoint>& path) {
  for (std::size_t i = 0; i < path.size(); ++i) {
    EXPECT_EQ(testing::checkPoint(mesh, path[i]), "") << "point " << i;
    if (i > 0) EXPECT_TRUE(shareFace(mesh, path[i - 1], path[i])) << "points " << i - 1 << ", " << i;
  }
}

// Distance from x to the segment a-b.
double offSegment(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double t = std::max(0.0, std::min(1.0, dot(x - a, d) / dot(d, d)));
  return distance(x, a + d * t);
}

// The vertex of the grid mesh nearest to (x, y).
int nearestVertex(const MeshArrays& arrays, double x, double y) {
  int best = 0;
  double bestDistance = 1e300;
  for (int v = 0; v < arrays.numVertices(); ++v) {
    const Vec3 p = arrays.point(v);
    const double d = (p.x - x) * (p.x - x) + (p.y - y) * (p.y - y);
    if (d < bestDistance) {
      bestDistance = d;
      best = v;
    }
  }
  return best;
}

TEST(ScratchRoom, GrowsByAQuarter) {
  // The flips' kept scratch holds at most a quarter more than it used (and
  // a few elements), where doubling left up to half of it empty.
  std::vector<int> v;
  std::size_t reallocations = 0;
  for (int i = 0; i < 200000; ++i) {
    const std::size_t before = v.capacity();
    reserveRoom(v, v.size() + 1);
    reallocations += v.capacity() != before;
    v.push_back(i);
    ASSERT_LE(v.capacity(), v.size() + v.size() / 4 + 16) << "at " << i;
  }
  EXPECT_LT(reallocations, 60u);  // geometric: about log(200000 / 16) / log(1.25)
}

TEST(FlipOut, OnAPlaneTheStraightSegment) {
  // Fine enough that flips sweep across vertices until none of their mesh
  // edges is left (their signposts then come from the edges made by flips).
  const MeshArrays arrays = testing::planeWithRandomInteriorVertices(60, 11);
  const TriangleMesh mesh = built(arrays);
  FlipOutShortener flipOut(mesh);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> inside(0.15, 0.85);
  int acrossLinks = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const int a = nearestVertex(arrays, inside(random), inside(random));
    const int b = nearestVertex(arrays, inside(random), inside(random));
    if (a == b) continue;
    // Either start, either order.
    const bool acrossFaces = trial % 2 == 1;
    const JointOrder order = kOrders[(trial / 2) % 2];
    std::vector<SurfacePoint> path = edgePath(mesh, a, b, acrossFaces);
    for (const SurfacePoint& p : path) acrossLinks += p.kind == SurfacePoint::Kind::Edge;
    const double edgeLength = PathRelaxer::length(mesh, path);
    const FlipOutReport report = flipOut.shorten(path, 1000000, order, {});
    const Vec3 pa = mesh.position(a), pb = mesh.position(b);
    const double exact = distance(pa, pb);
    if (path.size() > 2 && edgeLength > exact * (1 + 1e-9)) {
      ASSERT_TRUE(report.shortened) << "trial " << trial;
    }
    EXPECT_NEAR(PathRelaxer::length(mesh, path), exact, 1e-12 * exact) << "trial " << trial;
    // On the segment up to the rounding that a chain of flips passes on to
    // the signposts it traces from (a few 1e-12 here).
    for (const SurfacePoint& p : path) {
      EXPECT_LT(offSegment(positionOf(mesh, p), pa, pb), 1e-10) << "trial " << trial;
    }
    EXPECT_EQ(path.front().id, a);
    EXPECT_EQ(path.back().id, b);
    expectOnSurface(mesh, path);
  }
  EXPECT_GT(acrossLinks, 20);  // the starts across faces had links to flip
}

TEST(FlipOut, AJointWhoseVertexIsPreparedWhenMeasured) {
  // The path 1 -> 0 -> 2 on a small flat mesh, whose straight line from 1 to
  // 2 is 4 long. Flipping out the joint at 0 makes 3 and 4 path vertices;
  // measuring their joints copies their faces in before any flip does, and
  // the path counts of those faces' edges must exist when the next flip-out
  // reads them (they were read past their end: the sanitizer build's
  // container assertions stop there).
  const std::vector<double> points = {0, 0,   0, -2, 1, 0, 2, 1, 0, -0.5, 0.8, 0, 0.5, 0.8, 0,
                                      0, -1,  0, -1, 2, 0, 0, 2, 0, 1,    2,   0};
  const std::vector<std::int64_t> triangles = {0, 2, 4, 0, 4, 3, 0, 3, 1, 0, 1, 5, 0, 5, 2,
                                               3, 4, 7, 3, 7, 6, 3, 6, 1, 4, 2, 8, 4, 8, 7};
  TriangleMesh mesh;
  ASSERT_TRUE(TriangleMesh::build(points, triangles, mesh).ok());
  for (JointOrder order : kOrders) {
    FlipOutShortener flipOut(mesh);
    std::vector<SurfacePoint> path = {SurfacePoint::atVertex(1), SurfacePoint::atVertex(0),
                                      SurfacePoint::atVertex(2)};
    const FlipOutReport report = flipOut.shorten(path, 1000, order, {});
    ASSERT_TRUE(report.shortened);
    EXPECT_NEAR(PathRelaxer::length(mesh, path), 4.0, 1e-12);
    EXPECT_EQ(path.front().id, 1);
    EXPECT_EQ(path.back().id, 2);
    expectOnSurface(mesh, path);
  }
}

TEST(FlipOut, NeverLongerOnSlivers) {
  // Meshes of slivers found by a stress run (minimized): the flips' lengths
  // lose digits there (the new edge of a needle quadrilateral, corners
  // between a tiny and two long edges), and the traced path came out 3.4%
  // (three faces) and 5.5e-7 (eight faces) longer than the start; such a
  // result is refused, the start kept.
  struct Case {
    std::vector<double> points;
    std::vector<std::int64_t> triangles;
    int a, b;
    long maxFlipOuts;
  };
  const Case cases[] = {
      {{0.49490412209677442, 2.0218662210059115, 0, 0.68944805798342967, 3.477796805172364, 0,
        0.68944805798342967, 3.4777968327846795, 0, 0.68944805344753379, 3.4777968327846795, 0,
        0.68944805344753379, 3.4777968387682106, 0},
       {0, 1, 2, 0, 2, 3, 3, 2, 4},
       1,
       4,
       1},
      {{0, 3.0879353472907818, -0.13398441732180044, 0.00015988814508119197, 3.0879353472907818,
        -0.13396613505657157, 0, 3.088080659354123, -0.13403410106194727, 0.67108657721309772,
        3.0879353472907818, -0.04465642901454888, 0.67108657721309772, 3.088080659354123,
        -0.044672988391074843, 0.00015988814508119197, 3.088080659354123, -0.13401581201733812,
        0.67108658190728421, 3.0879353472907818, -0.044656428326425461, 0.67108658190728421,
        3.088080659354123, -0.04467298770269626, 1.9008214517989444, 3.0879353472907818,
        0.12924231281570753, 1.9008214517989444, 3.088080659354123, 0.1292902381014554,
        0.079225564627496803, 3.0880807165664539, -0.12475540492974423, 1.9008214517989444,
        3.0880807821672795, 0.12929027860599993},
       {0, 1, 2, 3, 4, 5, 3, 6, 7, 3, 7, 4, 6, 8, 7, 8, 9, 7, 2, 5, 10, 7, 9, 11},
       11,
       0,
       1000000},
  };
  for (const Case& c : cases) {
    TriangleMesh mesh;
    ASSERT_TRUE(TriangleMesh::build(c.points, c.triangles, mesh).ok());
    std::vector<SurfacePoint> path = edgePath(mesh, c.a, c.b, true);
    const double before = PathRelaxer::length(mesh, path);
    FlipOutShortener flipOut(mesh);
    const FlipOutReport report = flipOut.shorten(path, c.maxFlipOuts, JointOrder::AlongThePath, {});
    EXPECT_LE(PathRelaxer::length(mesh, path), before) << "shortened " << report.shortened;
    EXPECT_EQ(path.front().id, c.a);
    EXPECT_EQ(path.back().id, c.b);
    expectOnSurface(mesh, path);
  }
}

// Each triangle split in four at its edges' midpoints (a flat subdivision:
// the surface stays the same, the new vertices are flat).
MeshArrays subdivided(const MeshArrays& in) {
  MeshArrays out = in;
  out.triangles.clear();
  std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> middle;
  auto midpoint = [&](std::int64_t a, std::int64_t b) {
    const auto key = std::make_pair(std::min(a, b), std::max(a, b));
    const auto found = middle.find(key);
    if (found != middle.end()) return found->second;
    const Vec3 p = (in.point(static_cast<int>(a)) + in.point(static_cast<int>(b))) * 0.5;
    testing::addPoint(out, p.x, p.y, p.z);
    return middle[key] = out.numVertices() - 1;
  };
  for (int f = 0; f < in.numFaces(); ++f) {
    const std::int64_t a = in.triangles[3 * f], b = in.triangles[3 * f + 1], c = in.triangles[3 * f + 2];
    const std::int64_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    testing::addTriangle(out, a, ab, ca);
    testing::addTriangle(out, ab, b, bc);
    testing::addTriangle(out, ca, bc, c);
    testing::addTriangle(out, ab, bc, ca);
  }
  return out;
}

TEST(FlipOut, ACurvedMeshSubdividedFlatIsTracedWhole) {
  // A curved surface whose subdivision adds flat vertices by the hundred:
  // the flips sweep across them, every trace must arrive, and what they
  // reach is a geodesic by the relaxation's own test.
  const MeshArrays arrays = subdivided(subdivided(testing::icosphere(3)));
  const TriangleMesh mesh = built(arrays);
  FlipOutShortener flipOut(mesh);
  PathRelaxer relaxer(mesh);
  std::mt19937 random(3);
  std::uniform_int_distribution<int> vertex(0, mesh.numVertices() - 1);
  for (int trial = 0; trial < 30; ++trial) {
    const int a = vertex(random), b = vertex(random);
    std::vector<SurfacePoint> path = edgePath(mesh, a, b);
    if (path.size() < 4) continue;
    const double edgeLength = PathRelaxer::length(mesh, path);
    ASSERT_TRUE(flipOut.shorten(path, 1000000, kOrders[trial % 2], {}).shortened)
        << "trial " << trial;
    const double shortened = PathRelaxer::length(mesh, path);
    EXPECT_LE(shortened, edgeLength) << "trial " << trial;
    expectOnSurface(mesh, path);
    // Already a geodesic: the relaxation's test passes at once, without
    // moving it more than rounding.
    const RelaxationReport report = relaxer.relax(path, 100, 0, FanOptions(), {});
    EXPECT_TRUE(report.converged) << "trial " << trial;
    EXPECT_LE(report.passes, 2) << "trial " << trial;
    EXPECT_NEAR(PathRelaxer::length(mesh, path), shortened, 1e-9 * shortened) << "trial " << trial;
  }
}

TEST(FlipOut, TheInputOrientationDoesNotMatter) {
  const MeshArrays arrays = testing::planeWithRandomInteriorVertices(24, 3);
  MeshArrays shuffled = arrays;
  std::mt19937 random(8);
  for (int f = 0; f < shuffled.numFaces(); ++f) {
    if (random() % 2) std::swap(shuffled.triangles[3 * f + 1], shuffled.triangles[3 * f + 2]);
  }
  const TriangleMesh mesh = built(arrays), other = built(shuffled);
  FlipOutShortener flipOut(mesh), otherFlipOut(other);
  const int a = nearestVertex(arrays, 0.2, 0.3), b = nearestVertex(arrays, 0.8, 0.7);
  std::vector<SurfacePoint> path = edgePath(mesh, a, b), otherPath = edgePath(other, a, b);
  ASSERT_TRUE(flipOut.shorten(path, 1000000, JointOrder::AlongThePath, {}).shortened);
  ASSERT_TRUE(otherFlipOut.shorten(otherPath, 1000000, JointOrder::AlongThePath, {}).shortened);
  const double exact = distance(mesh.position(a), mesh.position(b));
  EXPECT_NEAR(PathRelaxer::length(mesh, path), exact, 1e-12 * exact);
  EXPECT_NEAR(PathRelaxer::length(other, otherPath), exact, 1e-12 * exact);
  expectOnSurface(other, otherPath);
}

TEST(FlipOut, OnAnOpenCylinderTheUnrolledLine) {
  const double radius = 1, height = 3;
  const int around = 32, rings = 24;
  const MeshArrays arrays = testing::cylinder(radius, height, around, rings);
  const TriangleMesh mesh = built(arrays);
  FlipOutShortener flipOut(mesh);
  // Interior rings, up to nearly half way around (the shorter way, which the
  // edge path takes): the geodesic winds.
  for (int k = 0; k < 6; ++k) {
    const int a = 3 * around + k, b = (rings - 3) * around + (3 * k + 5) % around;
    std::vector<SurfacePoint> path = edgePath(mesh, a, b, k >= 3);
    ASSERT_TRUE(flipOut.shorten(path, 1000000, kOrders[k % 2], {}).shortened) << k;
    const double exact =
        testing::cylinderDistance(radius, around, mesh.position(a), mesh.position(b));
    EXPECT_NEAR(PathRelaxer::length(mesh, path), exact, 1e-12 * exact) << k;
    expectOnSurface(mesh, path);
  }
}

// A Moebius strip: a ring of quads whose last column is glued to the first
// upside down.
MeshArrays moebius(int columns) {
  MeshArrays m;
  const double pi = 3.14159265358979323846;
  for (int u = 0; u < columns; ++u) {
    const double t = 2 * pi * u / columns;
    for (int v = -1; v <= 1; ++v) {
      const double r = 2 + 0.5 * v * std::cos(t / 2);
      testing::addPoint(m, r * std::cos(t), r * std::sin(t), 0.5 * v * std::sin(t / 2));
    }
  }
  auto id = [&](int u, int v) { return static_cast<std::int64_t>(3 * u + v + 1); };
  for (int u = 0; u < columns; ++u) {
    const int w = (u + 1) % columns;
    for (int v = -1; v < 1; ++v) {
      // The glued column runs the other way up.
      const std::int64_t a = id(u, v), b = id(u, v + 1);
      const std::int64_t c = w == 0 ? id(w, -v) : id(w, v), d = w == 0 ? id(w, -v - 1) : id(w, v + 1);
      testing::addTriangle(m, a, c, d);
      testing::addTriangle(m, a, d, b);
    }
  }
  return m;
}

TEST(FlipOut, AMoebiusStripCannotBeOriented) {
  const TriangleMesh mesh = built(moebius(24));
  ASSERT_EQ(mesh.nonManifoldEdges(), 0);
  IntrinsicTriangulation triangulation(mesh);
  triangulation.clear();
  bool refused = false;
  for (int v = 0; v < mesh.numVertices() && !refused; ++v) {
    refused = !triangulation.prepare(triangulation.addVertex(v));
  }
  EXPECT_TRUE(refused);
  // Half of it can: a path there is shortened.
  std::vector<SurfacePoint> path = edgePath(mesh, 1, 3 * 10 + 1);
  FlipOutShortener flipOut(mesh);
  const std::vector<SurfacePoint> before = path;
  const FlipOutReport report = flipOut.shorten(path, 1000000, JointOrder::AlongThePath, {});
  expectOnSurface(mesh, path);
  if (!report.shortened) EXPECT_EQ(path.size(), before.size());
}

TEST(IntrinsicTriangulation, RandomFlipsOnAPlaneKeepEveryEdgeTraceable) {
  // Random flips around the middle of a jittered plane grid, each edge then
  // traced: on a plane an intrinsic edge is the straight segment between its
  // mesh vertices, so its length is their distance and every mesh edge it
  // crosses lies on that segment. The flips strip vertices of every mesh
  // edge they had and of every signpost found since: a flip that takes a
  // vertex's last known signpost away must hand it on, or the trace of
  // that vertex's edges has no direction to start from.
  const int n = 14;
  MeshArrays arrays;
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) testing::addPoint(arrays, i + jitter(random), j + jitter(random), 0);
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::int64_t v = j * n + i;
      testing::addTriangle(arrays, v, v + 1, v + n + 1);
      testing::addTriangle(arrays, v, v + n + 1, v + n);
    }
  }
  const TriangleMesh mesh = built(arrays);
  IntrinsicTriangulation tri(mesh);
  // The vertices 3 or more rows from the grid's border: flips among them
  // keep to faces of prepared vertices.
  std::vector<int> inner;
  for (int j = 3; j < n - 3; ++j)
    for (int i = 3; i < n - 3; ++i) inner.push_back(tri.addVertex(j * n + i));
  for (int v : inner) ASSERT_TRUE(tri.prepare(v));
  auto innerVertex = [&](int v) {
    for (int w : inner)
      if (w == v) return true;
    return false;
  };
  int flips = 0, stripped = 0;
  std::vector<SurfacePoint> crossings;
  for (int round = 0; round < 40; ++round) {
    for (int attempt = 0; attempt < 1000; ++attempt) {
      const int h = std::uniform_int_distribution<int>(0, tri.numHalfedges() - 1)(random);
      if (!tri.hasFace(h) || !tri.hasFace(tri.twin(h))) continue;
      if (!innerVertex(tri.tail(h)) || !innerVertex(tri.head(h))) continue;
      if (tri.flip(h)) ++flips;
    }
    for (int v : inner) {
      bool anyOriginal = false;
      for (int h = 0; h < tri.numHalfedges(); ++h)
        if (tri.hasFace(h) && tri.tail(h) == v && tri.original(h)) anyOriginal = true;
      if (!anyOriginal) ++stripped;
    }
    for (int h = 0; h < tri.numHalfedges(); ++h) {
      if (!tri.hasFace(h) || !innerVertex(tri.tail(h))) continue;
      const Vec3 a = mesh.position(tri.meshVertex(tri.tail(h)));
      const Vec3 b = mesh.position(tri.meshVertex(tri.head(h)));
      ASSERT_TRUE(tri.trace(h, crossings)) << "round " << round << ", halfedge " << h;
      EXPECT_NEAR(tri.length(h), distance(a, b), 1e-12);
      for (const SurfacePoint& p : crossings) EXPECT_LT(offSegment(positionOf(mesh, p), a, b), 1e-10);
    }
  }
  EXPECT_GT(flips, 400);
  // The case the hand-over is for did occur (counted once per round it held).
  EXPECT_GT(stripped, 10);
}

// The bumpy terrain of the long-path benchmark (Tools/benchmark/make_terrain_grid.py),
// its bumps scaled by `bumps` (0: a regular plane grid, every cell cut the
// same way).
MeshArrays terrain(int n, double bumps = 1) {
  MeshArrays m;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = 10.0 * i / (n - 1), y = 10.0 * j / (n - 1);
      testing::addPoint(m, x, y,
                        bumps * (0.3 * std::sin(1.7 * x) * std::cos(1.3 * y) +
                                 0.2 * std::sin(0.9 * x + 2.1 * y)));
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const std::int64_t v = j * n + i;
      testing::addTriangle(m, v, v + 1, v + n + 1);
      testing::addTriangle(m, v, v + n + 1, v + n);
    }
  }
  return m;
}

TEST(FlipOut, ALongSweepAcrossAFlatGrid) {
  // On a grid whose cells are all cut the same way the shortest edge path
  // runs far from the straight line, and the flips sweep across hundreds of
  // flat vertices to reach it.
  const int n = 80;
  const MeshArrays arrays = terrain(n, 0);
  const TriangleMesh mesh = built(arrays);
  FlipOutShortener flipOut(mesh);
  for (int row : {15, 30, 50}) {
    const int a = 0, b = row * n + (n - 1);
    std::vector<SurfacePoint> path = edgePath(mesh, a, b);
    const FlipOutReport report =
        flipOut.shorten(path, 10000000, kOrders[row == 30 ? 1 : 0], {});
    ASSERT_TRUE(report.shortened) << "row " << row;
    EXPECT_GT(report.flipOuts, 200) << "row " << row;
    const Vec3 pa = mesh.position(a), pb = mesh.position(b);
    const double exact = distance(pa, pb);
    EXPECT_NEAR(PathRelaxer::length(mesh, path), exact, 1e-12 * exact) << "row " << row;
    for (const SurfacePoint& p : path) {
      EXPECT_LT(offSegment(positionOf(mesh, p), pa, pb), 1e-9) << "row " << row;
    }
    expectOnSurface(mesh, path);
  }
}

// The corner to corner leg of the long-path benchmark on terrain(n).
std::vector<SurfacePoint> oppositeCorners(int n) {
  return {SurfacePoint::atVertex(0), SurfacePoint::atVertex(n * n - 1)};
}

TEST(FlipStarts, TheRelaxationsGeodesicInAFewPasses) {
  const int n = 90;
  const TriangleMesh mesh = built(terrain(n));
  const std::vector<SurfacePoint> ends = oppositeCorners(n);
  GeodesicSolver solver(mesh);
  // Without flips the edge start crawls for hundreds of passes, the start
  // across faces for dozens.
  for (const auto& [start, crawl] :
       {std::pair{StartPath::Edges, 100}, std::pair{StartPath::AcrossFaces, 20}}) {
    GeodesicOptions options;
    options.start = start;
    options.flipStarts = false;
    const GeodesicResult relaxed = solver.computePath(ends, options);
    options.flipStarts = true;
    const GeodesicResult flipped = solver.computePath(ends, options);
    ASSERT_TRUE(relaxed.status.ok());
    ASSERT_TRUE(flipped.status.ok());
    EXPECT_TRUE(relaxed.locallyShortest);
    EXPECT_TRUE(flipped.locallyShortest);
    EXPECT_NEAR(flipped.length, relaxed.length, 1e-12 * relaxed.length);
    EXPECT_GT(relaxed.iterations, crawl);
    EXPECT_LE(flipped.iterations, 3);
    std::vector<SurfacePoint> points;
    for (const PathPoint& p : flipped.points) points.push_back(p.where);
    expectOnSurface(mesh, points);
  }
}

TEST(FlipStarts, ReportsProgressAndStopsWhenCancelled) {
  const int n = 120;
  const TriangleMesh mesh = built(terrain(n));
  const std::vector<SurfacePoint> ends = oppositeCorners(n);
  GeodesicOptions options;
  options.start = StartPath::Edges;
  std::vector<double> reported;
  options.progress = [&](double done) {
    reported.push_back(done);
    return false;  // cancel at once
  };
  GeodesicSolver solver(mesh);
  const GeodesicResult result = solver.computePath(ends, options);
  EXPECT_FALSE(result.status.ok());
  EXPECT_TRUE(result.points.empty());
  // The first report comes from the flips (no pass has run: 0 done), and
  // cancelling there ends the path: no pass reports after it.
  ASSERT_EQ(reported.size(), 1u);
  EXPECT_EQ(reported[0], 0.0);
}

}  // namespace
}  // namespace geodesic
