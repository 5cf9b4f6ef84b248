// Landmark lower bounds of graph distances for the initial-path search (the
// ALT method: A*, Landmarks, Triangle inequality; Goldberg and Harrelson,
// "Computing the shortest path: A* search meets graph theory", SODA 2005).
//
// For every vertex, its distances to a few landmark vertices, computed once
// per mesh by full Dijkstra searches of one graph (the edge graph, or the
// graph with the links across faces). By the triangle inequality,
// d(v, t) >= |d(L, t) - d(L, v)| for every landmark L. Why: on far-apart
// pairs of a curved surface (the bunny's far side) the straight line to the
// goal is a weak bound and the A* search settles a large part of the mesh; a
// landmark behind the goal or behind the start bounds the distance around the
// body. The two graphs have bounds of their own: edge paths are several
// percent longer than paths across faces, and the edge search, bounded by
// the across-face distances only, settled about as much as without them.
//
// Stored as float (the bounds subtract a slack covering their rounding, by
// which they may also be inconsistent: the search raises its heuristics
// along arcs and reopens vertices, edge_path.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace geodesic {

class SearchGraph;
class TriangleMesh;

class LandmarkBounds {
 public:
  // Landmarks per graph at most. Each costs a Dijkstra search of the whole
  // graph at setup (about 0.1 s per million triangles).
  static constexpr int kMaxCount = 4;

  LandmarkBounds() = default;
  // `count` landmarks (at most kMaxCount) chosen by farthest-point sampling
  // over the graph's vertices (search ids) in components of at least a
  // hundredth of the vertices, with distances over its edge arcs only or
  // over all its arcs.
  LandmarkBounds(const SearchGraph& graph, const TriangleMesh& mesh, bool acrossFaces, int count);

  bool empty() const { return distances_.empty(); }

  // What a search needs of its goal, a surface point joined to graph
  // vertices g at costs c_g (Links: items with `vertex` and `cost`): per
  // landmark, d(v, goal) = min_g d(v, g) + c_g >= max(d(L, v) - above,
  // below - d(L, v)) with above = max_g d(L, g) - c_g, below = min_g d(L, g) + c_g.
  struct Goal {
    float above[kMaxCount];
    float below[kMaxCount];
  };
  template <class Links>
  Goal goal(const Links& links) const {
    Goal g;
    for (int k = 0; k < count_; ++k) {
      g.above[k] = -std::numeric_limits<float>::infinity();
      g.below[k] = std::numeric_limits<float>::infinity();
      for (const auto& l : links) {
        const float d = distances_.empty() ? 0.0f : distances_[index(l.vertex, k)];
        g.above[k] = std::max(g.above[k], d - static_cast<float>(l.cost));
        g.below[k] = std::min(g.below[k], d + static_cast<float>(l.cost));
      }
    }
    return g;
  }
  // A lower bound of the distance from search vertex s to the goal (0
  // without landmarks); consistent up to slack().
  double lowerBound(int s, const Goal& g) const {
    if (distances_.empty()) return 0;
    float best = 0;
    for (int k = 0; k < count_; ++k) {
      const float d = distances_[index(s, k)];
      best = std::max(best, std::max(d - g.above[k], g.below[k] - d));
    }
    return double(best) - slack_;
  }
  double slack() const { return slack_; }

  std::size_t memoryBytes() const { return distances_.capacity() * sizeof(float); }

 private:
  std::size_t index(int s, int k) const { return std::size_t(s) * count_ + k; }

  int count_ = 0;
  std::vector<float> distances_;  // count_ per vertex, vertex by vertex
  double slack_ = 0;
};

}  // namespace geodesic
