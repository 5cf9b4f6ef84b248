// What every front end of the core (the VTK filter, the Python extension)
// does the same way: building the mesh from a converted surface with the
// same warnings and errors, checking the endpoints a user gave, and
// describing each path point by the mesh element it lies in. Sharing it
// keeps the user-facing sentences and output arrays identical across the
// front ends.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geodesic/geodesic_solver.h"
#include "geodesic/status.h"
#include "geodesic/surface_point.h"
#include "geodesic/triangle_mesh.h"

namespace geodesic {

// The error for a surface without polygons or strips (counts of the input).
std::string noSurfaceMessage(long long numPoints, long long numPolygons, long long numStrips);

// The warning for `count` polygons that ear clipping refused and that were
// fanned (geodesic/polygon_triangulation.h).
std::string fannedPolygonsWarning(long long count);

// Builds `mesh` from flat arrays (3 doubles per point, 3 ids per triangle),
// its vertices in spatial order (TriangleMesh::VertexOrder::Spatial: the ids
// below are the input's, translated here), and appends the warnings a front end reports (degenerate triangles
// dropped, non-manifold edges). On failure (too large, invalid, every
// triangle degenerate) the status says why, in one sentence for the user.
Status buildFrontEndMesh(const std::vector<double>& points, const std::vector<std::int64_t>& triangles,
                         TriangleMesh& mesh, std::vector<std::string>& warnings);

// "(x, y, z)" with the default stream precision, as the filter prints points.
std::string formatPoint(const double x[3]);

// Checks a vertex-id endpoint named `what` (e.g. "StartVertex",
// "WaypointIds[2]"), an input point id, and appends its vertex to `out`.
// With coincident points welded, `standsFor` is the input point the id was
// welded into (-1: the id itself).
Status addVertexWaypoint(const TriangleMesh& mesh, long long id, const std::string& what,
                         std::vector<SurfacePoint>& out, long long standsFor = -1);

// Checks a coordinate endpoint named `what`, projects it to the surface and
// appends the closest surface point to `out`.
Status addCoordinateWaypoint(GeodesicSolver& solver, const double x[3], const std::string& what,
                             std::vector<SurfacePoint>& out);

// The error when `source` (e.g. "WaypointIds") gives fewer than two points.
std::string tooFewWaypointsMessage(const std::string& source, std::size_t count);

// The error when the solver fails on the waypoints of `source`.
std::string pathFailureMessage(const std::string& source, const Status& status);

// The warning when the relaxation stopped at its cap.
std::string notConvergedWarning(const GeodesicResult& result);

// The warning when the global mode could not certify the path.
std::string notGloballyShortestWarning(const GeodesicResult& result);

// The length annotation of a path, "Geodesic length: L (verdict)", from its
// GeodesicLength and its GloballyShortest and LocallyShortest field values
// (1 or 0; -1 when missing, as GloballyShortest in files of older versions).
std::string lengthAnnotationText(double length, double globallyShortest, double locallyShortest);

// Where each point of a path lies, as the filter outputs it: `type` 0 vertex,
// 1 edge, 2 face; `element` the vertex's input point id, or for an edge or face point the
// input triangle index (TriangleMesh::inputTriangle) of the face or of a face
// containing the edge; `vertices` the 3 input point ids of the vertex, edge or triangle
// (-1 unused) and `weights` their weights; `arcLength` the distance along
// the path from its start.
struct PathElements {
  std::vector<int> type;
  std::vector<std::int64_t> element;
  std::vector<std::array<std::int64_t, 3>> vertices;
  std::vector<std::array<double, 3>> weights;
  std::vector<double> arcLength;
};
PathElements describePath(const GeodesicResult& result, const TriangleMesh& mesh);
// The face describePath names for an edge or face point: the face itself, or
// of the faces holding the edge the first in the input (whatever the mesh's
// own order); kNone for a vertex.
int describedFace(const TriangleMesh& mesh, const SurfacePoint& where);

}  // namespace geodesic
