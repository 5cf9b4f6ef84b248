// Disjoint sets over indices 0..n-1 as a parent array, each set's root its
// smallest index: connected components (triangle_mesh.cpp), clusters of
// flat triangles (flat_triangles.cpp), points welded together
// (point_welding.cpp).
#pragma once

#include <algorithm>
#include <vector>

namespace geodesic {

// The root of v's set, halving the path on the way.
template <class Index>
Index findRoot(std::vector<Index>& parent, Index v) {
  while (parent[v] != v) {
    parent[v] = parent[parent[v]];
    v = parent[v];
  }
  return v;
}

// Joins the sets of a and b under the smaller of their roots.
template <class Index>
void joinSets(std::vector<Index>& parent, Index a, Index b) {
  const Index ra = findRoot(parent, a), rb = findRoot(parent, b);
  if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
}

}  // namespace geodesic
