#include "vtkSurfaceGeodesicTopology.h"

#include "vtkSurfaceGeodesicConversion.h"

#include "vtkDataSet.h"

#include "geodesic/front_end.h"

#include <limits>

namespace vtksurfacegeodesics
{

bool SurfaceTopology::Update(vtkDataSet* input, bool mergeCoincidentPoints, double mergeTolerance,
  std::vector<std::string>& warnings)
{
  if (input == this->Input && input->GetMTime() == this->InputMTime &&
    mergeCoincidentPoints == this->Merge && mergeTolerance == this->Tolerance)
  {
    return false;
  }
  this->BatchData.reset();
  this->MeshData = geodesic::TriangleMesh();
  this->TriangleCells.clear();
  this->Welding = geodesic::PointWelding();
  this->InputTriangles.clear();
  this->Coincident = 0;
  this->Error.clear();
  this->Input = input;
  this->InputMTime = input->GetMTime();
  this->Merge = mergeCoincidentPoints;
  this->Tolerance = mergeTolerance;

  SurfaceArrays arrays;
  if (!ConvertDataSet(input, arrays, this->Error))
  {
    return true;
  }
  if (arrays.NumberOfVerts + arrays.NumberOfLines > 0)
  {
    warnings.push_back("The input's " + std::to_string(arrays.NumberOfVerts) + " vertex and " +
      std::to_string(arrays.NumberOfLines) +
      " line cells are ignored: only polygons and triangle strips define the surface.");
  }
  if (arrays.SkippedCells > 0)
  {
    warnings.push_back(std::to_string(arrays.SkippedCells) +
      " polygons or strips with fewer than 3 points are ignored.");
  }
  if (arrays.FanTriangulated > 0)
  {
    warnings.push_back(geodesic::fannedPolygonsWarning(arrays.FanTriangulated));
  }
  // Welding is computed either way: with it off, the count of exactly
  // coincident points is what tells a soup apart from a surface that is
  // really slit.
  geodesic::PointWelding welding = geodesic::weldCoincidentPoints(arrays.Points,
    mergeCoincidentPoints ? geodesic::absoluteMergeTolerance(arrays.Points, mergeTolerance) : 0.0);
  this->Coincident = welding.weldedPoints;
  if (mergeCoincidentPoints && welding.weldedPoints > 0)
  {
    this->InputTriangles = arrays.Triangles;
    geodesic::applyWelding(welding, arrays.Triangles);
    this->Welding = std::move(welding);
  }

  // The same checks, errors and warnings as the pip package's filter.
  const geodesic::Status status =
    geodesic::buildFrontEndMesh(arrays.Points, arrays.Triangles, this->MeshData, warnings);
  if (!status.ok())
  {
    this->MeshData = geodesic::TriangleMesh();
    this->Error = status.message;
    return true;
  }
  this->TriangleCells = std::move(arrays.TriangleCell);
  this->BatchData.reset(new geodesic::PathBatch(this->MeshData));
  return true;
}

vtkIdType SurfaceTopology::InputCorner(int face, int vertex) const
{
  if (this->InputTriangles.empty())
  {
    return vertex;
  }
  const std::int64_t* corners = &this->InputTriangles[3 * this->MeshData.inputTriangle(face)];
  for (int k = 0; k < 3; ++k)
  {
    if (this->Welding.representative[corners[k]] == vertex)
    {
      return corners[k];
    }
  }
  return vertex; // not a corner of the face: not reached for face and edge points
}

std::string SurfaceTopology::SoupHint() const
{
  if (this->Merge || this->Coincident == 0)
  {
    return "";
  }
  return " The input looks like a triangle soup: " + std::to_string(this->Coincident) + " of its " +
    std::to_string(this->NumberOfPoints()) +
    " points coincide exactly with another point, so the faces there are not connected; turn "
    "MergeCoincidentPoints on (the default) to weld them.";
}

} // namespace vtksurfacegeodesics
