// Conversion of a vtkPolyData surface into the flat arrays of the geodesic
// core (geodesic::TriangleMesh::build). Internal to the module: not wrapped.
#ifndef vtkSurfaceGeodesicMesh_h
#define vtkSurfaceGeodesicMesh_h

#include "vtkType.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;

namespace vtksurfacegeodesics
{

struct SurfaceArrays
{
  std::vector<double> Points;          // 3 per input point (all points, so ids match)
  std::vector<std::int64_t> Triangles; // 3 point ids per triangle
  std::vector<vtkIdType> TriangleCell; // input cell id of each triangle
  vtkIdType NumberOfVerts = 0;         // ignored vertex cells
  vtkIdType NumberOfLines = 0;         // ignored line cells
  vtkIdType FanTriangulated = 0;       // polygons the ear cut rejected (fan used)
  vtkIdType SkippedCells = 0;          // polygons / strips with fewer than 3 points
};

// Triangulates the polygons (ear cut via vtkPolygon, fan as fallback) and
// triangle strips of `input`. Cell ids follow vtkPolyData's numbering
// (verts, lines, polys, strips). Returns false with `error` set when the
// input has no polygon or strip to build a surface from.
bool ConvertSurface(vtkPolyData* input, SurfaceArrays& out, std::string& error);

} // namespace vtksurfacegeodesics

#endif
