#include "vtkSurfaceGeodesicConversion.h"

#include "vtkSurfaceGeodesicOutputReuse.h"
#include "vtkSurfaceGeodesicTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkCellData.h"
#include "vtkSmartPointer.h"

#include "geodesic/front_end.h"
#include "geodesic/polygon_triangulation.h"

namespace vtksurfacegeodesics
{

namespace
{
void AddTriangle(SurfaceArrays& out, vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType cell)
{
  out.Triangles.push_back(a);
  out.Triangles.push_back(b);
  out.Triangles.push_back(c);
  out.TriangleCell.push_back(cell);
}
} // namespace

bool ConvertSurface(vtkPolyData* input, SurfaceArrays& out, std::string& error)
{
  out = SurfaceArrays();
  const vtkIdType numPoints = input ? input->GetNumberOfPoints() : 0;
  const vtkIdType numPolys = input ? input->GetNumberOfPolys() : 0;
  const vtkIdType numStrips = input ? input->GetNumberOfStrips() : 0;
  if (!input || numPoints == 0 || numPolys + numStrips == 0)
  {
    error = geodesic::noSurfaceMessage(numPoints, numPolys, numStrips);
    return false;
  }
  out.NumberOfVerts = input->GetNumberOfVerts();
  out.NumberOfLines = input->GetNumberOfLines();

  vtkPoints* points = input->GetPoints();
  out.Points.resize(3 * static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    points->GetPoint(i, &out.Points[3 * i]);
  }

  // Cell ids of vtkPolyData: verts, then lines, then polys, then strips.
  // The polygons are triangulated by the core (not vtkPolygon's ear cut,
  // whose triangles differ between VTK versions), as in the pip package.
  const vtkIdType firstPoly = out.NumberOfVerts + out.NumberOfLines;
  if (numPolys > 0)
  {
    std::vector<std::int64_t> offsets, connectivity;
    const std::int64_t* offsetData;
    const std::int64_t* connectivityData;
    vtkCellArray* polys = input->GetPolys();
    // 64-bit storage is read in place (its long long and std::int64_t are
    // the same integers under two names); 32-bit storage is widened.
    static_assert(sizeof(vtkTypeInt64) == sizeof(std::int64_t), "64-bit cell array storage");
    if (polys->IsStorage64Bit())
    {
      offsetData = reinterpret_cast<const std::int64_t*>(polys->GetOffsetsArray64()->GetPointer(0));
      connectivityData =
        reinterpret_cast<const std::int64_t*>(polys->GetConnectivityArray64()->GetPointer(0));
    }
    else
    {
      const auto* o = polys->GetOffsetsArray32()->GetPointer(0);
      const auto* c = polys->GetConnectivityArray32()->GetPointer(0);
      offsets.assign(o, o + numPolys + 1);
      connectivity.assign(c, c + polys->GetNumberOfConnectivityIds());
      offsetData = offsets.data();
      connectivityData = connectivity.data();
    }
    geodesic::PolygonTriangles triangulated = geodesic::triangulatePolygons(out.Points.data(),
      numPoints, offsetData, static_cast<std::size_t>(numPolys), connectivityData);
    out.Triangles = std::move(triangulated.triangles);
    out.TriangleCell.reserve(triangulated.polygon.size());
    for (const std::int64_t polygon : triangulated.polygon)
    {
      out.TriangleCell.push_back(firstPoly + polygon);
    }
    out.FanTriangulated = triangulated.fanned;
    out.SkippedCells = triangulated.skipped;
  }

  out.Triangles.reserve(out.Triangles.size() + 3 * static_cast<std::size_t>(numStrips));
  vtkIdType cellId = firstPoly + numPolys;
  auto strips = vtk::TakeSmartPointer(input->GetStrips()->NewIterator());
  for (strips->GoToFirstCell(); !strips->IsDoneWithTraversal(); strips->GoToNextCell(), ++cellId)
  {
    vtkIdType n;
    const vtkIdType* ids;
    strips->GetCurrentCell(n, ids);
    if (n < 3)
    {
      ++out.SkippedCells;
      continue;
    }
    for (vtkIdType k = 0; k + 2 < n; ++k)
    {
      // Alternate the winding like vtkTriangleStrip::Decompose (the core
      // does not need consistent orientation, but the output stays faithful).
      if (k % 2 == 0)
      {
        AddTriangle(out, ids[k], ids[k + 1], ids[k + 2], cellId);
      }
      else
      {
        AddTriangle(out, ids[k + 1], ids[k], ids[k + 2], cellId);
      }
    }
  }

  if (out.TriangleCell.empty())
  {
    error = "The input's " + std::to_string(numPolys + numStrips) +
      " polygons and strips all have fewer than 3 points: there is no surface to follow.";
    return false;
  }
  return true;
}

vtkSmartPointer<vtkPolyData> OuterSurface(vtkDataSet* input)
{
  if (!input || vtkPolyData::SafeDownCast(input))
  {
    return vtkPolyData::SafeDownCast(input);
  }
  vtkNew<vtkDataSetSurfaceFilter> surfaceFilter;
  surfaceFilter->SetInputData(input);
  surfaceFilter->Update();
  return surfaceFilter->GetOutput();
}

bool ConvertDataSet(vtkDataSet* input, SurfaceArrays& out, std::string& error)
{
  if (auto* polyData = vtkPolyData::SafeDownCast(input))
  {
    return ConvertSurface(polyData, out, error);
  }
  if (!input || input->GetNumberOfCells() == 0)
  {
    error = "The input " + std::string(input ? input->GetClassName() : "dataset") + " has " +
      std::to_string(input ? input->GetNumberOfPoints() : 0) +
      " points and no cells: there is no surface to follow.";
    return false;
  }
  vtkNew<vtkDataSetSurfaceFilter> surfaceFilter;
  surfaceFilter->SetInputData(input);
  surfaceFilter->PassThroughPointIdsOn();
  surfaceFilter->PassThroughCellIdsOn();
  surfaceFilter->Update();
  vtkPolyData* surface = surfaceFilter->GetOutput();
  if (!ConvertSurface(surface, out, error))
  {
    error = "The outer surface of the input " + std::string(input->GetClassName()) + " (" +
      std::to_string(input->GetNumberOfCells()) + " cells) has no polygons: " +
      "there is no surface to follow.";
    return false;
  }
  vtkDataArray* pointIds = surface->GetPointData()->GetArray(surfaceFilter->GetOriginalPointIdsName());
  vtkDataArray* cellIds = surface->GetCellData()->GetArray(surfaceFilter->GetOriginalCellIdsName());
  if (!pointIds || !cellIds)
  {
    error = "vtkDataSetSurfaceFilter did not pass the original point and cell ids through.";
    return false;
  }
  for (std::int64_t& id : out.Triangles)
  {
    id = static_cast<std::int64_t>(pointIds->GetComponent(id, 0));
  }
  for (vtkIdType& cell : out.TriangleCell)
  {
    cell = static_cast<vtkIdType>(cellIds->GetComponent(cell, 0));
  }
  const vtkIdType numPoints = input->GetNumberOfPoints();
  out.Points.resize(3 * static_cast<std::size_t>(numPoints));
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    input->GetPoint(i, &out.Points[3 * i]);
  }
  // Vertex and line cells of the surface come from the input's own 0D/1D
  // cells: the counts stay meaningful for the warning.
  return true;
}

void BuildPathOutput(const geodesic::GeodesicResult& result, const SurfaceTopology& topology,
  bool splitLegs, vtkPolyData* output, OutputReuse& reuse)
{
  const geodesic::TriangleMesh& mesh = topology.Mesh();
  // Output: double-precision points along the path, with where each lies.
  const vtkIdType n = static_cast<vtkIdType>(result.points.size());
  vtkSmartPointer<vtkPoints> points = reuse.Points(n);
  auto arcLength = reuse.Array<vtkDoubleArray>("ArcLength", 1, n);
  auto elementType = reuse.Array<vtkIntArray>("ElementType", 1, n);
  auto elementId = reuse.Array<vtkIdTypeArray>("ElementId", 1, n);
  auto elementVertices = reuse.Array<vtkIdTypeArray>("ElementVertices", 3, n);
  auto parametric = reuse.Array<vtkDoubleArray>("ParametricCoordinates", 3, n);
  // PyVista's name (its geodesic() adds it): scripts index the input with it.
  auto originalIds = reuse.Array<vtkIdTypeArray>("vtkOriginalPointIds", 1, n);

  const geodesic::PathElements elements = geodesic::describePath(result, mesh);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const geodesic::Vec3& x = result.points[i].position;
    points->SetPoint(i, x.x, x.y, x.z);
    arcLength->SetValue(i, elements.arcLength[i]);
    const int type = elements.type[i];
    // Ids as the input names them: a vertex keeps its point id (welding keeps
    // one of each group of coincident points); an edge or face point names
    // the input cell of the face holding it and that cell's own corner ids.
    vtkIdType id = elements.element[i];
    vtkIdType vertices[3] = { elements.vertices[i][0], -1, -1 };
    if (type != 0)
    {
      const geodesic::SurfacePoint& where = result.points[i].where;
      const int face = geodesic::describedFace(mesh, where);
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t v = elements.vertices[i][k];
        vertices[k] = v < 0 ? -1 : topology.InputCorner(face, static_cast<int>(v));
      }
      id = topology.InputCell(face);
    }
    elementType->SetValue(i, type);
    elementId->SetValue(i, id);
    elementVertices->SetTypedTuple(i, vertices);
    parametric->SetTypedTuple(i, elements.weights[i].data());
    originalIds->SetValue(i, type == 0 ? id : -1);
  }

  // One polyline, or one per leg; consecutive legs share their waypoint.
  vtkSmartPointer<vtkCellArray> lines = reuse.Cells();
  std::vector<vtkIdType> starts;
  if (splitLegs)
  {
    for (int s : result.legStarts)
    {
      starts.push_back(s);
    }
  }
  if (starts.empty() || starts.front() != 0)
  {
    starts.insert(starts.begin(), 0);
  }
  for (std::size_t leg = 0; leg < starts.size(); ++leg)
  {
    const vtkIdType begin = starts[leg];
    const vtkIdType end = leg + 1 < starts.size() ? starts[leg + 1] : n - 1;
    lines->InsertNextCell(end - begin + 1);
    for (vtkIdType i = begin; i <= end; ++i)
    {
      lines->InsertCellPoint(i);
    }
  }

  output->SetPoints(points);
  output->SetLines(lines);
  vtkPointData* pd = output->GetPointData();
  pd->AddArray(arcLength);
  pd->AddArray(elementType);
  pd->AddArray(elementId);
  pd->AddArray(elementVertices);
  pd->AddArray(parametric);
  pd->AddArray(originalIds);
  pd->SetActiveScalars("ArcLength");

  auto addField = [output, &reuse](auto array, double value) {
    array->SetTuple1(0, value);
    output->GetFieldData()->AddArray(array);
  };
  addField(reuse.Array<vtkDoubleArray>("GeodesicLength", 1, 1), result.length);
  addField(reuse.Array<vtkDoubleArray>("InitialPathLength", 1, 1), result.initialLength);
  addField(reuse.Array<vtkIntArray>("Iterations", 1, 1), result.iterations);
  addField(reuse.Array<vtkIntArray>("LocallyShortest", 1, 1), result.locallyShortest ? 1 : 0);
  addField(reuse.Array<vtkIntArray>("GloballyShortest", 1, 1), result.globallyShortest ? 1 : 0);
}

void EmptyOutput(vtkPolyData* output, OutputReuse& reuse)
{
  output->Initialize();
  output->SetPoints(reuse.Points(0));
  output->SetLines(reuse.Cells());
}

void BuildWaypointMarkers(
  const geodesic::GeodesicResult& result, bool closedLoop, vtkPolyData* output, OutputReuse& reuse)
{
  std::vector<vtkIdType> indices;
  for (int start : result.legStarts)
  {
    indices.push_back(start);
  }
  if (indices.empty() || indices.front() != 0)
  {
    indices.insert(indices.begin(), 0);
  }
  const vtkIdType last = static_cast<vtkIdType>(result.points.size()) - 1;
  if (!closedLoop && last > indices.back())
  {
    indices.push_back(last);
  }
  const vtkIdType n = static_cast<vtkIdType>(indices.size());
  vtkSmartPointer<vtkPoints> points = reuse.Points(n);
  vtkSmartPointer<vtkCellArray> vertices = reuse.Cells();
  auto waypointIndex = reuse.Array<vtkIntArray>("WaypointIndex", 1, n);
  for (vtkIdType k = 0; k < n; ++k)
  {
    const geodesic::Vec3& x = result.points[indices[k]].position;
    points->SetPoint(k, x.x, x.y, x.z);
    vertices->InsertNextCell(1, &k);
    waypointIndex->SetValue(k, static_cast<int>(k));
  }
  output->SetPoints(points);
  output->SetVerts(vertices);
  output->GetPointData()->AddArray(waypointIndex);
}

} // namespace vtksurfacegeodesics
