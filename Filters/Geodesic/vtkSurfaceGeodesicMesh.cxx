#include "vtkSurfaceGeodesicMesh.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolygon.h"
#include "vtkSmartPointer.h"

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
    error = "The input has no polygons or triangle strips (" + std::to_string(numPoints) +
      " points, " + std::to_string(numPolys) + " polygons, " + std::to_string(numStrips) +
      " strips): connect a surface mesh, or apply Extract Surface to a volume mesh first.";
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
  out.Triangles.reserve(3 * static_cast<std::size_t>(numPolys + numStrips));

  // Cell ids of vtkPolyData: verts, then lines, then polys, then strips.
  vtkIdType cellId = out.NumberOfVerts + out.NumberOfLines;
  vtkNew<vtkPolygon> polygon;
  vtkNew<vtkIdList> localTriangles;
  auto polys = vtk::TakeSmartPointer(input->GetPolys()->NewIterator());
  for (polys->GoToFirstCell(); !polys->IsDoneWithTraversal(); polys->GoToNextCell(), ++cellId)
  {
    vtkIdType n;
    const vtkIdType* ids;
    polys->GetCurrentCell(n, ids);
    if (n < 3)
    {
      ++out.SkippedCells;
      continue;
    }
    if (n == 3)
    {
      AddTriangle(out, ids[0], ids[1], ids[2], cellId);
      continue;
    }
    // Ear cut handles non-convex polygons; a fan is only the fallback for
    // polygons it rejects (e.g. self-intersecting or degenerate ones).
    polygon->GetPointIds()->SetNumberOfIds(n);
    polygon->GetPoints()->SetNumberOfPoints(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      polygon->GetPointIds()->SetId(k, ids[k]);
      polygon->GetPoints()->SetPoint(k, points->GetPoint(ids[k]));
    }
    localTriangles->Reset();
    if (polygon->Triangulate(localTriangles) && localTriangles->GetNumberOfIds() == 3 * (n - 2))
    {
      for (vtkIdType t = 0; t < localTriangles->GetNumberOfIds(); t += 3)
      {
        AddTriangle(out, ids[localTriangles->GetId(t)], ids[localTriangles->GetId(t + 1)],
          ids[localTriangles->GetId(t + 2)], cellId);
      }
    }
    else
    {
      ++out.FanTriangulated;
      for (vtkIdType k = 1; k + 1 < n; ++k)
      {
        AddTriangle(out, ids[0], ids[k], ids[k + 1], cellId);
      }
    }
  }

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

} // namespace vtksurfacegeodesics
