// Conversions between VTK and the geodesic core, internal to the module (not
// wrapped): a vtkPolyData surface, or the outer surface of any other
// vtkDataSet, into the flat arrays of
// geodesic::TriangleMesh::build, and a geodesic::GeodesicResult into the
// filter's output polyline.
#ifndef vtkSurfaceGeodesicConversion_h
#define vtkSurfaceGeodesicConversion_h

#include "vtkSmartPointer.h"
#include "vtkType.h"

#include "geodesic/geodesic_solver.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkDataSet;
class vtkPolyData;

namespace vtksurfacegeodesics
{

class OutputReuse;
class SurfaceTopology;

struct SurfaceArrays
{
  std::vector<double> Points;          // 3 per input point (all points, so ids match)
  std::vector<std::int64_t> Triangles; // 3 point ids per triangle
  std::vector<vtkIdType> TriangleCell; // input cell id of each triangle
  vtkIdType NumberOfVerts = 0;         // ignored vertex cells
  vtkIdType NumberOfLines = 0;         // ignored line cells
  vtkIdType FanTriangulated = 0;       // polygons ear clipping refused (fan used)
  vtkIdType SkippedCells = 0;          // polygons / strips with fewer than 3 points
};

// Triangulates the polygons (geodesic/polygon_triangulation.h: ear clipping,
// fan as fallback, the same triangles with every VTK) and
// triangle strips of `input`. Cell ids follow vtkPolyData's numbering
// (verts, lines, polys, strips). Returns false with `error` set when the
// input has no polygon or strip to build a surface from.
bool ConvertSurface(vtkPolyData* input, SurfaceArrays& out, std::string& error);

// ConvertSurface for any vtkDataSet: polydata as it is; other datasets
// (unstructured grids, image data, ...) through vtkDataSetSurfaceFilter, with
// the triangles' point ids and cell ids mapped back to the input's, and
// Points holding all the input's points, so that ids keep meaning the
// input's points and cells.
bool ConvertDataSet(vtkDataSet* input, SurfaceArrays& out, std::string& error);

// `input` itself when it is a vtkPolyData (or null), else its outer surface
// from vtkDataSetSurfaceFilter, without id arrays (for the parallel gather,
// where local ids would be mistaken for shared ones).
vtkSmartPointer<vtkPolyData> OuterSurface(vtkDataSet* input);

// Fills `output` with the path: double-precision points, one vtkPolyLine (or
// one per leg with splitLegs; legs share their waypoint), the point arrays
// ArcLength, ElementType, ElementId, ElementVertices, ParametricCoordinates,
// vtkOriginalPointIds (the point id of a vertex, -1 elsewhere) and the field
// data GeodesicLength, InitialPathLength, Iterations, LocallyShortest,
// GloballyShortest (see vtkSurfaceGeodesicPath.h). Ids are the input's:
// `topology` maps mesh faces to input cells and their corners. The points,
// cells and arrays come from `reuse`, the filter's for this output: the last
// update's, refilled, when nobody else holds them
// (vtkSurfaceGeodesicOutputReuse.h).
void BuildPathOutput(const geodesic::GeodesicResult& result, const SurfaceTopology& topology,
  bool splitLegs, vtkPolyData* output, OutputReuse& reuse);

// Empties `output` as vtkDijkstraGraphGeodesicPath leaves it when there is
// no path: an empty vtkPoints (not null: code written for VTK's filters
// reads GetPoints()->GetNumberOfPoints()) and an empty line cell array,
// from `reuse` (one of its own: the filter empties its outputs at the start
// of every update, and made new ones each time).
void EmptyOutput(vtkPolyData* output, OutputReuse& reuse);

// Fills `output` with one vertex cell per waypoint of the path (its first
// point, the start of every further leg and, for an open path, its last
// point), with the point array WaypointIndex (0, 1, ...): markers for the
// start and end in a render view; with the objects of `reuse`, as above.
void BuildWaypointMarkers(const geodesic::GeodesicResult& result, bool closedLoop,
  vtkPolyData* output, OutputReuse& reuse);

} // namespace vtksurfacegeodesics

#endif
