// Polygons into triangles, the same way in every front end. The VTK filter
// and the pip package's filter used vtkPolygon's ear cut, whose choice of
// ears (and so the corner order of the triangles) differs between VTK 9.2
// and 9.4+: the same polygon mesh gave the two filters different triangles,
// and on a mirror-symmetric mesh mirror-image paths. Triangulated here, with
// no VTK, the triangles depend only on the polygon's points.
//
// Method: ear clipping (Meisters, "Polygons have ears", Amer. Math. Monthly
// 82, 1975; as in Eberly, "Triangulation by Ear Clipping", Geometric Tools
// 2002) on the polygon projected to its best-fit plane, whose normal is
// Newell's (Sutherland, Sproull and Schumacker, "A characterization of ten
// hidden-surface algorithms", 1974; the normal a non-planar polygon's
// winding defines). Each step clips the ear whose 3D triangle is the best
// shaped (area over the sum of squared edge lengths; a tie goes to the
// corner first in the polygon), so that a non-planar polygon is split along
// its better diagonal and collinear corners never make a flat triangle.
// Deterministic: the same points give the same triangles, corners in the
// polygon's own winding. A polygon it refuses (no ear left: self-
// intersecting; zero area: all corners collinear, or a bow tie) is split
// into a fan from its first corner, and counted, for the front ends' warning.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace geodesic {

// Appends the n - 2 triangles (3 point ids each) of the polygon `ids[0..n)`
// (n >= 3) to `triangles` by ear clipping, `points` holding 3 doubles per
// point, every id in range. Returns false, appending nothing, when it refuses
// the polygon.
bool earClipPolygon(const double* points, const std::int64_t* ids, std::size_t n,
                    std::vector<std::int64_t>& triangles);

struct PolygonTriangles {
  std::vector<std::int64_t> triangles;  // 3 point ids per triangle
  std::vector<std::int64_t> polygon;    // the polygon (its index in the list) of each triangle
  std::int64_t fanned = 0;              // polygons earClipPolygon refused (fan used)
  std::int64_t skipped = 0;             // polygons with fewer than 3 corners (no triangle)
};

// The triangles of the polygons of a VTK-style cell array: polygon p has the
// corners connectivity[offsets[p] .. offsets[p + 1]). Triangles are kept as
// they are, larger polygons ear-clipped (fanned if refused). A polygon naming
// a point outside [0, numPoints) has no coordinates to clip: it is fanned
// without being counted, so that the mesh builder reports that corner.
PolygonTriangles triangulatePolygons(const double* points, std::int64_t numPoints,
                                     const std::int64_t* offsets, std::size_t numPolygons,
                                     const std::int64_t* connectivity);

}  // namespace geodesic
