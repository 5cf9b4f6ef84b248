// An independent upper bound on the geodesic distance for the global-mode
// tests: the shortest path in a Steiner graph on the same faces. Every edge
// of the graph is a straight segment inside one face (between its corners,
// `perEdge` evenly spaced points on each of its edges, and the two end
// points when they lie in it), so every graph path is a real surface path
// and its length is at least the exact distance. Cut edges (boundary or
// non-manifold) get their own points in each face, so no graph path crosses
// them, as no surface path does.
#pragma once

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <vector>

#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {
namespace testing {

inline double steinerDistance(const TriangleMesh& mesh, const SurfacePoint& a,
                              const SurfacePoint& b, int perEdge) {
  std::vector<Vec3> nodes;
  std::vector<std::vector<int>> faceNodes(mesh.numFaces());
  for (int v = 0; v < mesh.numVertices(); ++v) nodes.push_back(mesh.position(v));
  std::map<int, std::vector<int>> sharedEdgeNodes;  // manifold edges: one set of points
  for (int f = 0; f < mesh.numFaces(); ++f) {
    for (int v : mesh.faceVertices(f)) faceNodes[f].push_back(v);
    for (int k = 0; k < 3; ++k) {
      const int e = mesh.faceEdge(f, k);
      std::vector<int>* ids = nullptr;
      std::vector<int> own;
      if (!mesh.isCutEdge(e)) {
        auto found = sharedEdgeNodes.find(e);
        if (found != sharedEdgeNodes.end()) {
          faceNodes[f].insert(faceNodes[f].end(), found->second.begin(), found->second.end());
          continue;
        }
        ids = &sharedEdgeNodes[e];
      } else {
        ids = &own;
      }
      const auto& ev = mesh.edgeVertices(e);
      for (int i = 1; i <= perEdge; ++i) {
        const double t = double(i) / (perEdge + 1);
        nodes.push_back(mesh.position(ev[0]) * (1 - t) + mesh.position(ev[1]) * t);
        ids->push_back(static_cast<int>(nodes.size()) - 1);
      }
      faceNodes[f].insert(faceNodes[f].end(), ids->begin(), ids->end());
    }
  }
  auto addEnd = [&](const SurfacePoint& p) {
    if (p.kind == SurfacePoint::Kind::Vertex) return p.id;
    nodes.push_back(positionOf(mesh, p));
    const int id = static_cast<int>(nodes.size()) - 1;
    for (int f = 0; f < mesh.numFaces(); ++f) {
      if (faceContains(mesh, f, p)) faceNodes[f].push_back(id);
    }
    return id;
  };
  const int source = addEnd(a), target = addEnd(b);
  std::vector<std::vector<int>> facesOf(nodes.size());
  for (int f = 0; f < mesh.numFaces(); ++f) {
    for (int n : faceNodes[f]) facesOf[n].push_back(f);
  }
  std::vector<double> dist(nodes.size(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  dist[source] = 0;
  queue.push({0, source});
  while (!queue.empty()) {
    const auto [d, n] = queue.top();
    queue.pop();
    if (d > dist[n]) continue;
    if (n == target) return d;
    for (int f : facesOf[n]) {
      for (int m : faceNodes[f]) {
        const double nd = d + distance(nodes[n], nodes[m]);
        if (nd < dist[m]) {
          dist[m] = nd;
          queue.push({nd, m});
        }
      }
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace testing
}  // namespace geodesic
