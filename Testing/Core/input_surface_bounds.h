// Independent bounds on the input's own surface, for the stress family
// (degenerate_meshes.h): computed on the triangles as given, with no
// welding, no repair and no TriangleMesh, so that they know nothing of what
// the core does to a mesh.
//  - edgeGraphDistances: the shortest paths along the input's edges, every
//    triangle's included (degenerate ones, zero-length edges): no geodesic
//    the core returns may be longer.
//  - steinerGraphDistances: the shortest paths in a Steiner graph on the
//    input's triangles (segments inside one triangle between its corners and
//    `perEdge` points on each of its edges, shared by every triangle on the
//    edge): every graph path lies on the input's surface, so a path the
//    core certifies globally shortest may not be longer.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <utility>
#include <vector>

#include "geodesic/vec3.h"

namespace geodesic {
namespace testing {
namespace detail {

inline Vec3 pointAt(const std::vector<double>& points, std::int64_t i) {
  return {points[3 * i], points[3 * i + 1], points[3 * i + 2]};
}

inline std::vector<double> dijkstra(const std::vector<std::vector<std::pair<int, double>>>& arcs,
                                    int source) {
  std::vector<double> d(arcs.size(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  d[source] = 0;
  queue.push({0, source});
  while (!queue.empty()) {
    const auto [du, u] = queue.top();
    queue.pop();
    if (du > d[u]) continue;
    for (const auto& [v, w] : arcs[u]) {
      if (du + w < d[v]) {
        d[v] = du + w;
        queue.push({d[v], v});
      }
    }
  }
  return d;
}

}  // namespace detail

// Distances from input point `source` to every input point along edges.
inline std::vector<double> edgeGraphDistances(const std::vector<double>& points,
                                              const std::vector<std::int64_t>& triangles,
                                              std::int64_t source) {
  std::vector<std::vector<std::pair<int, double>>> arcs(points.size() / 3);
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      const std::int64_t a = triangles[t + k], b = triangles[t + (k + 1) % 3];
      const double w = distance(detail::pointAt(points, a), detail::pointAt(points, b));
      arcs[a].push_back({static_cast<int>(b), w});
      arcs[b].push_back({static_cast<int>(a), w});
    }
  }
  return detail::dijkstra(arcs, static_cast<int>(source));
}

// Distances from input point `source` to every input point in the Steiner
// graph (the first points.size() / 3 entries of the graph's distances).
inline std::vector<double> steinerGraphDistances(const std::vector<double>& points,
                                                 const std::vector<std::int64_t>& triangles,
                                                 std::int64_t source, int perEdge) {
  std::vector<Vec3> nodes;
  const std::size_t numPoints = points.size() / 3;
  for (std::size_t i = 0; i < numPoints; ++i) nodes.push_back(detail::pointAt(points, i));
  std::map<std::pair<std::int64_t, std::int64_t>, std::vector<int>> edgeNodes;
  std::vector<std::vector<std::pair<int, double>>> arcs;
  std::vector<int> face;
  for (std::size_t t = 0; t < triangles.size(); t += 3) {
    face.assign(triangles.begin() + t, triangles.begin() + t + 3);
    for (int k = 0; k < 3; ++k) {
      std::int64_t a = triangles[t + k], b = triangles[t + (k + 1) % 3];
      if (a > b) std::swap(a, b);
      auto found = edgeNodes.find({a, b});
      if (found == edgeNodes.end()) {
        std::vector<int> ids;
        for (int i = 1; i <= perEdge; ++i) {
          const double s = double(i) / (perEdge + 1);
          nodes.push_back(nodes[a] * (1 - s) + nodes[b] * s);
          ids.push_back(static_cast<int>(nodes.size()) - 1);
        }
        found = edgeNodes.emplace(std::make_pair(a, b), ids).first;
      }
      face.insert(face.end(), found->second.begin(), found->second.end());
    }
    arcs.resize(nodes.size());
    for (std::size_t i = 0; i < face.size(); ++i) {
      for (std::size_t j = i + 1; j < face.size(); ++j) {
        const double w = distance(nodes[face[i]], nodes[face[j]]);
        arcs[face[i]].push_back({face[j], w});
        arcs[face[j]].push_back({face[i], w});
      }
    }
  }
  arcs.resize(nodes.size());
  std::vector<double> d = detail::dijkstra(arcs, static_cast<int>(source));
  d.resize(numPoints);
  return d;
}

}  // namespace testing
}  // namespace geodesic
