// TriangleMesh::VertexOrder::Spatial, the order the front ends build: the
// same mesh renumbered (a permutation of the input points, faces kept with
// their corners), the same paths as in the input's order up to rounding,
// messages and front-end output in input point ids.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

#include "geodesic/default_endpoints.h"
#include "geodesic/front_end.h"
#include "geodesic/geodesic_solver.h"
#include "geodesic/triangle_mesh.h"
#include "spatial_order.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

using testing::MeshArrays;

// The points of `m` in a random order (the triangles renamed with them): an
// input numbered with no regard to space, as a mesh that was subdivided or
// scanned.
MeshArrays shuffled(const MeshArrays& m, unsigned seed) {
  const std::size_t n = m.points.size() / 3;
  std::vector<std::int64_t> to(n);
  std::iota(to.begin(), to.end(), 0);
  testing::Random random(seed);
  for (std::size_t i = n; i > 1; --i) {
    std::swap(to[i - 1], to[static_cast<std::size_t>(random.uniform() * i)]);
  }
  MeshArrays out;
  out.points.resize(m.points.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) out.points[3 * to[i] + k] = m.points[3 * i + k];
  }
  for (std::int64_t v : m.triangles) out.triangles.push_back(to[v]);
  return out;
}

Vec3 inputPoint(const MeshArrays& m, std::int64_t i) {
  return {m.points[3 * i], m.points[3 * i + 1], m.points[3 * i + 2]};
}

bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

TEST(VertexOrder, SpatialIsTheInputRenumbered) {
  const MeshArrays input = shuffled(testing::icosphere(3), 5);
  TriangleMesh given, spatial;
  ASSERT_TRUE(TriangleMesh::build(input.points, input.triangles, given).ok());
  ASSERT_TRUE(TriangleMesh::build(input.points, input.triangles, spatial,
                                  TriangleMesh::VertexOrder::Spatial)
                  .ok());
  ASSERT_EQ(spatial.numVertices(), given.numVertices());
  ASSERT_EQ(spatial.numFaces(), given.numFaces());
  EXPECT_EQ(spatial.numEdges(), given.numEdges());
  EXPECT_EQ(spatial.boundaryEdges(), given.boundaryEdges());
  int moved = 0;
  for (int v = 0; v < spatial.numVertices(); ++v) {
    const std::int64_t i = spatial.inputVertex(v);
    ASSERT_GE(i, 0);
    ASSERT_LT(i, spatial.numVertices());
    EXPECT_EQ(spatial.meshVertex(i), v);
    EXPECT_TRUE(same(spatial.position(v), inputPoint(input, i)));
    EXPECT_EQ(given.inputVertex(v), v);
    EXPECT_EQ(given.meshVertex(v), v);
    moved += i != v;
  }
  EXPECT_GT(moved, spatial.numVertices() / 2);
  // Each face is an input triangle, its corners in their input order.
  std::vector<int> seen(spatial.numFaces(), 0);
  for (int f = 0; f < spatial.numFaces(); ++f) {
    const std::int64_t t = spatial.inputTriangle(f);
    ++seen[t];
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(spatial.inputVertex(spatial.faceVertices(f)[k]), input.triangles[3 * t + k]);
    }
  }
  EXPECT_TRUE(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
  // Neighbours in space are neighbours in memory: the mean id gap along an
  // edge is a small fraction of the input's.
  auto meanGap = [](const TriangleMesh& mesh) {
    double sum = 0;
    for (int e = 0; e < mesh.numEdges(); ++e) {
      sum += std::abs(mesh.edgeVertices(e)[0] - mesh.edgeVertices(e)[1]);
    }
    return sum / mesh.numEdges();
  };
  EXPECT_LT(meanGap(spatial), 0.25 * meanGap(given));
  // Built again from its own order, nothing moves.
  std::vector<double> points;
  for (int v = 0; v < spatial.numVertices(); ++v) {
    const Vec3& p = spatial.position(v);
    points.insert(points.end(), {p.x, p.y, p.z});
  }
  std::vector<std::int64_t> triangles;
  for (int f = 0; f < spatial.numFaces(); ++f) {
    for (int v : spatial.faceVertices(f)) triangles.push_back(v);
  }
  TriangleMesh again;
  ASSERT_TRUE(
      TriangleMesh::build(points, triangles, again, TriangleMesh::VertexOrder::Spatial).ok());
  for (int v = 0; v < again.numVertices(); ++v) EXPECT_EQ(again.inputVertex(v), v);
}

// Spatial order on an input with triangles to drop (repeated corners, three
// points on a line) among the kept ones: every kept triangle is a face once,
// its corners renamed in their input order, the faces sorted by their
// smallest vertex and, for one smallest vertex, in input order; the dropped
// ones are counted and gone; the rest of the topology is the input order's.
TEST(VertexOrder, SpatialFacesAreTheKeptTrianglesSorted) {
  MeshArrays input = shuffled(testing::icosphere(3), 9);
  const std::int64_t line = input.numVertices();
  input.points.insert(input.points.end(), {0, 0, 3, 0.5, 0, 3, 1, 0, 3});  // on a line
  MeshArrays mixed;
  mixed.points = input.points;
  std::vector<bool> degenerate;
  for (int t = 0; t < input.numFaces(); ++t) {
    const std::int64_t* c = &input.triangles[3 * t];
    if (t % 7 == 3) {
      mixed.triangles.insert(mixed.triangles.end(), {c[0], c[1], c[0]});
      degenerate.push_back(true);
    }
    if (t == 40) {
      mixed.triangles.insert(mixed.triangles.end(), {line, line + 1, line + 2});
      degenerate.push_back(true);
    }
    mixed.triangles.insert(mixed.triangles.end(), {c[0], c[1], c[2]});
    degenerate.push_back(false);
  }
  const int dropped = static_cast<int>(std::count(degenerate.begin(), degenerate.end(), true));
  TriangleMesh given, spatial;
  ASSERT_TRUE(TriangleMesh::build(mixed.points, mixed.triangles, given).ok());
  ASSERT_TRUE(TriangleMesh::build(mixed.points, mixed.triangles, spatial,
                                  TriangleMesh::VertexOrder::Spatial)
                  .ok());
  EXPECT_EQ(spatial.droppedFaces(), dropped);
  EXPECT_EQ(given.droppedFaces(), dropped);
  ASSERT_EQ(spatial.numFaces(), input.numFaces());
  EXPECT_EQ(spatial.numEdges(), given.numEdges());
  EXPECT_EQ(spatial.boundaryEdges(), given.boundaryEdges());
  EXPECT_EQ(spatial.numComponents(), given.numComponents());
  for (int v = 0; v < spatial.numVertices(); ++v) {
    EXPECT_TRUE(same(spatial.position(v), inputPoint(mixed, spatial.inputVertex(v))));
  }
  std::vector<int> seen(degenerate.size(), 0);
  int previousSmallest = -1;
  std::int64_t previousInput = -1;
  for (int f = 0; f < spatial.numFaces(); ++f) {
    const std::int64_t t = spatial.inputTriangle(f);
    ASSERT_GE(t, 0);
    ASSERT_LT(t, static_cast<std::int64_t>(degenerate.size()));
    EXPECT_FALSE(degenerate[t]) << "face " << f << " is dropped triangle " << t;
    ++seen[t];
    const auto& fv = spatial.faceVertices(f);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(spatial.inputVertex(fv[k]), mixed.triangles[3 * t + k]);
    }
    const int smallest = std::min({fv[0], fv[1], fv[2]});
    EXPECT_GE(smallest, previousSmallest) << "face " << f;
    if (smallest == previousSmallest) EXPECT_GT(t, previousInput) << "face " << f;
    previousSmallest = smallest;
    previousInput = t;
  }
  for (std::size_t t = 0; t < degenerate.size(); ++t) {
    EXPECT_EQ(seen[t], degenerate[t] ? 0 : 1) << "triangle " << t;
  }
}

// mortonOrder against a plain reading of its contract: cells of 1/1023 of
// the largest extent of the finite points' box, their three coordinates'
// bits interleaved (x lowest), ids in increasing order within a cell, the
// non-finite points last. Clusters of points in one cell and repeated points
// test the order within a cell, which the radix sort must keep.
TEST(VertexOrder, MortonOrderIsByCellThenId) {
  testing::Random random(17);
  std::vector<Vec3> points;
  for (int i = 0; i < 6000; ++i) {
    points.push_back({random.uniform(-2, 3), random.uniform(0, 1), random.uniform(5, 5.5)});
  }
  for (int i = 0; i < 400; ++i) {  // a cluster well inside one cell
    points.push_back({0.5 + 1e-6 * random.uniform(), 0.25, 5.25 + 1e-6 * random.uniform()});
  }
  for (int i = 0; i < 300; ++i) {  // repeats of earlier points, shuffled in
    const std::size_t at = static_cast<std::size_t>(random.uniform() * points.size());
    points.insert(points.begin() + static_cast<std::ptrdiff_t>(at),
                  points[static_cast<std::size_t>(random.uniform() * points.size())]);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 40; ++i) {
    const std::size_t at = static_cast<std::size_t>(random.uniform() * points.size());
    points.insert(points.begin() + static_cast<std::ptrdiff_t>(at),
                  i % 2 ? Vec3(nan, 0, 0) : Vec3(1, -inf, 0));
  }
  const int n = static_cast<int>(points.size());

  Vec3 lo(inf, inf, inf), hi(-inf, -inf, -inf);
  for (const Vec3& p : points) {
    if (!isFinite(p)) continue;
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const double scale = 1023 / std::max({hi.x - lo.x, hi.y - lo.y, hi.z - lo.z});
  auto code = [&](const Vec3& p) -> std::uint64_t {
    if (!isFinite(p)) return std::uint64_t{1} << 30;
    const double c[3] = {p.x - lo.x, p.y - lo.y, p.z - lo.z};
    std::uint64_t out = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const auto cell = static_cast<std::uint64_t>(std::clamp(c[axis] * scale, 0.0, 1023.0));
      for (int bit = 0; bit < 10; ++bit) out |= ((cell >> bit) & 1) << (3 * bit + axis);
    }
    return out;
  };
  std::vector<int> expected(n);
  std::iota(expected.begin(), expected.end(), 0);
  std::stable_sort(expected.begin(), expected.end(),
                   [&](int a, int b) { return code(points[a]) < code(points[b]); });

  EXPECT_EQ(mortonOrder(points.data(), n), expected);
  // Points already in that order come out in it.
  std::vector<Vec3> ordered;
  for (int v : expected) ordered.push_back(points[v]);
  std::vector<int> identity(n);
  std::iota(identity.begin(), identity.end(), 0);
  EXPECT_EQ(mortonOrder(ordered.data(), n), identity);
}

TEST(VertexOrder, MessagesNameInputPoints) {
  MeshArrays bad = shuffled(testing::planeWithRandomInteriorVertices(6, 3), 2);
  const std::size_t last = bad.points.size() / 3 - 1;
  for (int k = 0; k < 3; ++k) bad.points[3 * bad.triangles[7] + k] = std::nan("");
  bad.triangles[3 * 9 + 1] = static_cast<std::int64_t>(last + 5);
  for (TriangleMesh::VertexOrder order :
       {TriangleMesh::VertexOrder::AsGiven, TriangleMesh::VertexOrder::Spatial}) {
    TriangleMesh mesh;
    MeshArrays nan = bad;
    nan.triangles[3 * 9 + 1] = 0;
    const Status nanStatus = TriangleMesh::build(nan.points, nan.triangles, mesh, order);
    EXPECT_FALSE(nanStatus.ok());
    EXPECT_NE(nanStatus.message.find("point " + std::to_string(bad.triangles[7]) +
                                     " (used by triangle 2)"),
              std::string::npos)
        << nanStatus.message;
    MeshArrays range = bad;
    for (int k = 0; k < 3; ++k) range.points[3 * range.triangles[7] + k] = 0.5;
    const Status rangeStatus = TriangleMesh::build(range.points, range.triangles, mesh, order);
    EXPECT_FALSE(rangeStatus.ok());
    EXPECT_NE(rangeStatus.message.find("triangle 9 refers to point " + std::to_string(last + 5)),
              std::string::npos)
        << rangeStatus.message;
  }
}

// The same paths, in the local and the global mode, between the same input
// points: lengths equal to rounding (edge points are parameterized from the
// other end of an edge when its ends swap order), the same claims.
TEST(VertexOrder, SamePathsAsInTheInputOrder) {
  const MeshArrays meshes[] = {shuffled(testing::perturbed(testing::icosphere(4), 0.2, 3), 1),
                               shuffled(testing::planeWithRandomInteriorVertices(14, 4), 2),
                               testing::saddle(12)};
  for (const MeshArrays& input : meshes) {
    TriangleMesh given, spatial;
    ASSERT_TRUE(TriangleMesh::build(input.points, input.triangles, given).ok());
    ASSERT_TRUE(TriangleMesh::build(input.points, input.triangles, spatial,
                                    TriangleMesh::VertexOrder::Spatial)
                    .ok());
    GeodesicSolver a(given), b(spatial);
    const int n = given.numVertices();
    testing::Random random(11);
    for (int q = 0; q < 12; ++q) {
      const int s = static_cast<int>(random.uniform() * n), t = static_cast<int>(random.uniform() * n);
      if (s == t) continue;
      for (bool global : {false, true}) {
        GeodesicOptions options;
        options.global = global;
        const GeodesicResult ra =
            a.computePath({SurfacePoint::atVertex(s), SurfacePoint::atVertex(t)}, options);
        const GeodesicResult rb = b.computePath(
            {SurfacePoint::atVertex(spatial.meshVertex(s)), SurfacePoint::atVertex(spatial.meshVertex(t))},
            options);
        ASSERT_TRUE(ra.status.ok()) << ra.status.message;
        ASSERT_TRUE(rb.status.ok()) << rb.status.message;
        EXPECT_NEAR(rb.length, ra.length, 1e-12 * ra.length) << s << " -> " << t;
        EXPECT_EQ(rb.initialLength, ra.initialLength) << s << " -> " << t;
        EXPECT_EQ(rb.locallyShortest, ra.locallyShortest);
        EXPECT_EQ(rb.globallyShortest, ra.globallyShortest);
        EXPECT_TRUE(same(rb.points.front().position, ra.points.front().position));
        EXPECT_TRUE(same(rb.points.back().position, ra.points.back().position));
      }
    }
  }
}

// What a front end gets: ids of input points, the same default endpoints.
TEST(VertexOrder, FrontEndsSpeakInputIds) {
  const MeshArrays input = shuffled(testing::perturbed(testing::icosphere(3), 0.15, 8), 4);
  TriangleMesh mesh, given;
  std::vector<std::string> warnings;
  ASSERT_TRUE(buildFrontEndMesh(input.points, input.triangles, mesh, warnings).ok());
  ASSERT_TRUE(TriangleMesh::build(input.points, input.triangles, given).ok());
  ASSERT_NE(mesh.inputVertex(0), 0);  // the front end renumbers
  std::vector<SurfacePoint> waypoints;
  ASSERT_TRUE(addVertexWaypoint(mesh, 17, "StartVertex", waypoints).ok());
  ASSERT_TRUE(addVertexWaypoint(mesh, 300, "EndVertex", waypoints).ok());
  EXPECT_TRUE(same(mesh.position(waypoints[0].id), inputPoint(input, 17)));
  EXPECT_TRUE(same(mesh.position(waypoints[1].id), inputPoint(input, 300)));
  GeodesicSolver solver(mesh);
  const GeodesicResult result = solver.computePath(waypoints, {});
  ASSERT_TRUE(result.status.ok()) << result.status.message;
  const PathElements elements = describePath(result, mesh);
  ASSERT_EQ(elements.type.front(), 0);
  EXPECT_EQ(elements.element.front(), 17);
  EXPECT_EQ(elements.element.back(), 300);
  int edgePoints = 0;
  for (std::size_t i = 0; i < result.points.size(); ++i) {
    // Each point is the weighted sum of the input points named.
    Vec3 sum(0, 0, 0);
    for (int k = 0; k < 3; ++k) {
      if (elements.vertices[i][k] < 0) continue;
      sum = sum + inputPoint(input, elements.vertices[i][k]) * elements.weights[i][k];
    }
    EXPECT_LT(distance(sum, result.points[i].position), 1e-12) << i;
    if (elements.type[i] == 1) {
      ++edgePoints;
      // An edge is named by its smaller input point first, and by the input
      // triangle holding it that comes first.
      EXPECT_LT(elements.vertices[i][0], elements.vertices[i][1]);
      const std::int64_t t = elements.element[i];
      int corners = 0;
      for (int k = 0; k < 3; ++k) {
        const std::int64_t c = input.triangles[3 * t + k];
        corners += c == elements.vertices[i][0] || c == elements.vertices[i][1];
      }
      EXPECT_EQ(corners, 2);
    }
  }
  EXPECT_GT(edgePoints, 0);
  const DefaultEndpoints ends = findDefaultEndpoints(mesh), givenEnds = findDefaultEndpoints(given);
  ASSERT_NE(ends.start, TriangleMesh::kNone);
  EXPECT_EQ(mesh.inputVertex(ends.start), givenEnds.start);
  EXPECT_EQ(mesh.inputVertex(ends.end), givenEnds.end);
}

}  // namespace
}  // namespace geodesic
