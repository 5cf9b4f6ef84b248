// Flat triangles replaced by their edges.
//
// A triangle whose three corners are distinct but lie on one line (within
// rounding: TriangleMesh's degeneracy test) has no area, yet it joins the
// faces around it: its middle corner lies on its longest edge, so the face
// across that edge meets the faces across the two short edges along the
// whole segment. Dropping it would cut the surface open there (and a path
// certified on the cut surface could be longer than the input's shortest).
// Instead, the faces that share an edge of a flat triangle are split at the
// flat triangles' corners that lie inside that edge (each face into a fan
// from its opposite corner), so that they share the pieces of the segment
// with the faces on the other side, and the flat triangles are left out.
//
// Flat triangles sharing edges form clusters along one line (a stack of
// slivers, a cap next to a needle); every edge of a cluster is split at all
// of the cluster's corners inside it. A cluster of more than
// kLargestFlatCluster corners is not resolved: its triangles stay, for the
// builder to drop as degenerate (and the global mode to take into account).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geodesic/vec3.h"

namespace geodesic {

constexpr int kLargestFlatCluster = 256;

struct FlatTriangleRepair {
  std::vector<std::int64_t> triangles;  // 3 point ids per triangle
  std::vector<int> origin;              // the input triangle each comes from
  int resolved = 0;                     // flat triangles replaced by their edges
  int splitFaces = 0;                   // faces split at flat triangles' corners
  // The corners inside each split edge, from its smaller id to its larger
  // (key: edgeKey below); the faces along it are split at them.
  std::unordered_map<std::uint64_t, std::vector<std::int64_t>> cornersInside;

  static std::uint64_t edgeKey(std::int64_t a, std::int64_t b) {
    if (a > b) std::swap(a, b);
    return (static_cast<std::uint64_t>(a) << 32) ^ static_cast<std::uint64_t>(b);
  }
  // The corners inside edge a-b where it was split, null where it was not.
  const std::vector<std::int64_t>* cornersInsideEdge(std::int64_t a, std::int64_t b) const {
    auto found = cornersInside.find(edgeKey(a, b));
    return found == cornersInside.end() ? nullptr : &found->second;
  }
};

// `flat`: the indices of the flat triangles (three distinct corners) of
// `triangles`, whose ids index `positions` and are valid. The repaired list
// holds every other triangle, split where it shares an edge of a resolved
// flat triangle, and the unresolved flat triangles as they are. Triangles
// with a repeated corner pass as they are (split, their pieces would be flat
// triangles on the line, which the builder would count as lost).
FlatTriangleRepair replaceFlatTriangles(const std::vector<Vec3>& positions,
                                        const std::vector<std::int64_t>& triangles,
                                        const std::vector<std::int64_t>& flat);

}  // namespace geodesic
