// The initial edge path against an independent Dijkstra search of the mesh
// edges, on a mesh large enough for the search's landmark bounds
// (Filters/Core/src/landmark_bounds.h): a bound that overestimated would
// return a longer path. On a cylinder the far pairs wrap around it, where the
// straight line to the target is a weak bound and the landmarks' decides.
// Every arc of the search graph names its tail (how the path is traced back).
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "geodesic/geodesic_solver.h"
#include "search_graph.h"
#include "test_meshes.h"

namespace geodesic {
namespace {

// Shortest path along mesh edges, in double, from the corners of the source's
// face (at their straight-line distance, as the search joins a face point)
// to those of the target's.
double edgeDistance(const TriangleMesh& mesh, const SurfacePoint& a, const SurfacePoint& b) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(mesh.numVertices(), inf);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  const Vec3 pa = positionOf(mesh, a), pb = positionOf(mesh, b);
  for (int v : mesh.faceVertices(a.id)) {
    dist[v] = distance(pa, mesh.position(v));
    queue.push({dist[v], v});
  }
  while (!queue.empty()) {
    const auto [d, u] = queue.top();
    queue.pop();
    if (d > dist[u]) continue;
    for (int i = mesh.neighborBegin(u); i < mesh.neighborEnd(u); ++i) {
      const int w = mesh.neighbor(i);
      const double dw = d + distance(mesh.position(u), mesh.position(w));
      if (dw < dist[w]) {
        dist[w] = dw;
        queue.push({dw, w});
      }
    }
  }
  double best = inf;
  for (int v : mesh.faceVertices(b.id)) best = std::min(best, dist[v] + distance(pb, mesh.position(v)));
  return best;
}

TEST(InitialPath, ShortestEdgePathWithLandmarkBounds) {
  // 160 x 81 = 12,960 vertices (landmarks from 1,000), jittered so that
  // edge paths have few ties.
  const testing::MeshArrays arrays =
      testing::perturbed(testing::cylinder(1.0, 3.0, 160, 80), 0.008, 5);
  testing::BuiltMesh b(arrays);
  GeodesicSolver solver(b.mesh);
  testing::Random random(17);
  GeodesicOptions edges, best;
  edges.start = StartPath::Edges;
  best.start = StartPath::BestOfBoth;
  std::vector<double> first;
  for (int k = 0; k < 12; ++k) {
    const SurfacePoint p = testing::randomFacePoint(b.mesh, random);
    const SurfacePoint q = testing::randomFacePoint(b.mesh, random);
    SCOPED_TRACE(::testing::Message() << "pair " << k);
    const double expected = edgeDistance(b.mesh, p, q);
    for (const GeodesicOptions* options : {&edges, &best}) {
      const GeodesicResult r = solver.computePath({p, q}, *options);
      ASSERT_TRUE(r.status.ok()) << r.status.message;
      // The search sums float weights: a path shortest in them may be
      // longer in double by their rounding, never shorter than the shortest.
      EXPECT_GE(r.initialLength, expected * (1 - 1e-12));
      EXPECT_LE(r.initialLength, expected * (1 + 1e-6));
      if (options == &best) first.push_back(r.length);
    }
  }
  // The same answers again, after other queries (no state kept between them).
  testing::Random again(17);
  for (int k = 0; k < 12; ++k) {
    const SurfacePoint p = testing::randomFacePoint(b.mesh, again);
    const SurfacePoint q = testing::randomFacePoint(b.mesh, again);
    EXPECT_EQ(solver.computePath({p, q}, best).length, first[k]) << "pair " << k;
  }
}

TEST(InitialPath, EveryArcKnowsItsTail) {
  // The search traces its path back through the arcs the vertices were
  // reached by (SearchGraph::arcTail): every arc must name the vertex whose
  // arcs hold it, also around vertices with none (points no triangle uses).
  testing::MeshArrays arrays = testing::perturbed(testing::cylinder(1.0, 3.0, 40, 30), 0.008, 3);
  testing::addPoint(arrays, 5, 5, 5);
  const int firstLoose = arrays.numVertices() - 1;
  testing::addPoint(arrays, 6, 5, 5);
  testing::BuiltMesh b(arrays);
  const SearchGraph graph(b.mesh, 1);
  int arcs = 0;
  for (int s = 0; s < graph.numVertices(); ++s) {
    for (int a = graph.arcBegin(s); a < graph.arcEnd(s); ++a, ++arcs) {
      ASSERT_EQ(graph.arcTail(a), s) << "arc " << a;
    }
  }
  const int loose = graph.searchId(b.mesh.meshVertex(firstLoose));
  EXPECT_EQ(graph.arcBegin(loose), graph.arcEnd(loose));
  EXPECT_GT(arcs, 6 * 40 * 30);
}

}  // namespace
}  // namespace geodesic
