// Landmark selection and the landmarks' Dijkstra searches.
#include "landmark_bounds.h"

#include <cmath>

#include "geodesic/triangle_mesh.h"
#include "radix_heap.h"
#include "search_graph.h"

namespace geodesic {
namespace {

// Distances from `source` to every vertex (float weights summed in double,
// as the search sums them); unreached vertices stay infinite.
void distancesFrom(const SearchGraph& graph, int source, bool acrossFaces,
                   std::vector<double>& dist, RadixHeap& heap) {
  std::fill(dist.begin(), dist.end(), std::numeric_limits<double>::infinity());
  heap.clear();
  dist[source] = 0;
  heap.push(0, source);
  while (!heap.empty()) {
    const RadixHeap::Entry top = heap.pop();
    const int u = top.vertex;
    if (top.key > dist[u]) continue;  // stale: u was reached by a shorter path
    const int end = acrossFaces ? graph.arcEnd(u) : graph.acrossBegin(u);
    for (int a = graph.arcBegin(u); a < end; ++a) {
      const SearchGraph::Arc& arc = graph.arc(a);
      const double d = top.key + arc.length;
      if (d < dist[arc.to]) {
        dist[arc.to] = d;
        heap.push(d, arc.to);
        graph.prefetchArcs(arc.to);
      }
    }
  }
}

}  // namespace

LandmarkBounds::LandmarkBounds(const SearchGraph& graph, const TriangleMesh& mesh,
                               bool acrossFaces, int count) {
  const int n = graph.numVertices();
  // Components too small to matter get no landmark of their own (many
  // isolated vertices would take them all); their bounds are 0.
  std::vector<int> componentSize(mesh.numComponents(), 0);
  for (int v = 0; v < mesh.numVertices(); ++v) ++componentSize[mesh.component(v)];
  const int minSize = std::max(2, n / 100);
  auto eligible = [&](int s) {
    return graph.arcBegin(s) < graph.arcEnd(s) && isFinite(graph.position(s)) &&
           componentSize[mesh.component(graph.meshId(s))] >= minSize;
  };
  // The first landmark: the eligible vertex farthest from their centroid (an
  // extreme of the shape); each next one the vertex farthest from those
  // chosen (unreached ones first: a component without a landmark yet).
  Vec3 centroid(0, 0, 0);
  int counted = 0;
  for (int s = 0; s < n; ++s) {
    if (eligible(s)) centroid += graph.position(s), ++counted;
  }
  if (counted == 0) return;
  centroid *= 1.0 / counted;
  int next = -1;
  double farthest = -1;
  for (int s = 0; s < n; ++s) {
    const double d = eligible(s) ? distance(graph.position(s), centroid) : -1;
    if (d > farthest) farthest = d, next = s;
  }
  const double inf = std::numeric_limits<double>::infinity();
  // Unreached vertices keep 0: such a vertex and the goal lie in different
  // components, or both are unreached and the landmark bounds nothing.
  count_ = std::min(count, kMaxCount);
  distances_.assign(std::size_t(n) * count_, 0.0f);
  std::vector<double> dist(n), nearest(n, inf);
  RadixHeap heap;
  double largest = 0;
  for (int k = 0; k < count_; ++k) {
    distancesFrom(graph, next, acrossFaces, dist, heap);
    farthest = -1;
    for (int s = 0; s < n; ++s) {
      if (dist[s] < inf) {
        distances_[index(s, k)] = static_cast<float>(dist[s]);
        largest = std::max(largest, dist[s]);
      }
      nearest[s] = std::min(nearest[s], dist[s]);
      if (eligible(s) && nearest[s] > farthest) farthest = nearest[s], next = s;
    }
  }
  // A float distance is within largest * 2^-24 of its double, a goal's
  // above and below and the differences of the bound within a few times
  // that: 2^-20 covers them with room for the double sums' own rounding.
  slack_ = largest * std::ldexp(1.0, -20);
}

}  // namespace geodesic
