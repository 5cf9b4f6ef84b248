// Welding of coincident points. Meshes from OBJ files with texture
// coordinates or normals, glTF and many STL pipelines arrive as a "soup":
// every face corner is its own point, so the faces share no vertex and the
// surface falls apart into separate triangles. Meshes made by other tools
// often repeat a point with coordinates that differ in their last bits (the
// pole of a UV sphere, one copy per meridian, or the centre of a fan split
// into copies): those copies do not share the triangles between them, which
// are then needles with no usable shape, so the surface is cut open there.
// Welding gives every point the id of one representative among the points
// that coincide with it, which reconnects the faces while keeping the
// input's own point ids.
#pragma once

#include <cstdint>
#include <vector>

namespace geodesic {

// The front ends' default tolerance, relative to the diagonal of the box of
// the points: 1e-10. Coordinates are rounded to about 1.1e-16 of their
// magnitude, so copies of a point that differ by rounding are welded for
// meshes up to about a million times their own size away from the origin,
// while two distinct points of a real mesh are far apart at this scale (a
// mesh would need edges 1e-10 of its size: the 1e20 triangles of a uniform
// mesh of that resolution). 0 welds exactly coincident points only.
constexpr double kDefaultMergeTolerance = 1e-10;

struct PointWelding {
  // representative[i]: the smallest index among the points welded with
  // point i (i itself when it has no twin, and for points with a non-finite
  // coordinate, which are never welded).
  std::vector<std::int64_t> representative;
  // Points whose representative is another point.
  std::int64_t weldedPoints = 0;
};

// Welds the points of `points` (3 doubles per point) that lie within
// `tolerance` (absolute, in the mesh's units) of each other, and with it
// every chain of such points. 0: exact coincidence only (bit for bit up to
// the sign of zero); above 0, by columns of a grid in x and y (sorted by z
// in each); both O(n log n).
PointWelding weldCoincidentPoints(const std::vector<double>& points, double tolerance = 0);

// `relative` times the diagonal of the box of the finite points of `points`:
// the absolute tolerance of a relative one (MergeTolerance). 0 without
// finite points or with relative <= 0.
double absoluteMergeTolerance(const std::vector<double>& points, double relative);

// Rewrites `triangles` (3 point indices per triangle) to the representatives.
// Indices outside [0, representative.size()) are left as they are, for the
// mesh builder to report.
void applyWelding(const PointWelding& welding, std::vector<std::int64_t>& triangles);

}  // namespace geodesic
