// Welding of exactly coincident points. Meshes from OBJ files with texture
// coordinates or normals, glTF and many STL pipelines arrive as a "soup":
// every face corner is its own point, so the faces share no vertex and the
// surface falls apart into separate triangles. Welding gives every point the
// id of one representative with the same coordinates, which reconnects the
// faces while keeping the input's own point ids.
#pragma once

#include <cstdint>
#include <vector>

namespace geodesic {

struct PointWelding {
  // representative[i]: the smallest index whose coordinates equal those of
  // point i bit for bit up to the sign of zero (i itself when it has no twin,
  // and for points with a non-finite coordinate, which are never welded).
  std::vector<std::int64_t> representative;
  // Points whose representative is another point.
  std::int64_t weldedPoints = 0;
};

// Welds the points of `points` (3 doubles per point): exact coincidence, no
// tolerance, so that distinct points are never merged. O(n log n).
PointWelding weldCoincidentPoints(const std::vector<double>& points);

// Rewrites `triangles` (3 point indices per triangle) to the representatives.
// Indices outside [0, representative.size()) are left as they are, for the
// mesh builder to report.
void applyWelding(const PointWelding& welding, std::vector<std::int64_t>& triangles);

}  // namespace geodesic
