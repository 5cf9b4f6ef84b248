#include "vtkSurfaceGeodesicOutputReuse.h"

#include "vtkDataArray.h"

namespace vtksurfacegeodesics
{

vtkSmartPointer<vtkPoints> OutputReuse::Points(vtkIdType n)
{
  // Held by this alone (one reference each: the points, and their data by the points).
  vtkPoints* kept = this->KeptPoints;
  if (!kept || kept->GetReferenceCount() != 1 || kept->GetData()->GetReferenceCount() != 1 ||
    kept->GetDataType() != VTK_DOUBLE)
  {
    this->KeptPoints = vtkSmartPointer<vtkPoints>::New();
    this->KeptPoints->SetDataTypeToDouble();
  }
  this->KeptPoints->SetNumberOfPoints(n);
  this->KeptPoints->Modified();
  return this->KeptPoints;
}

vtkSmartPointer<vtkCellArray> OutputReuse::Cells()
{
  // Held by this alone, its offsets and connectivity too: Reset() empties
  // those arrays in place, under anyone who kept one.
  vtkCellArray* kept = this->KeptCells;
  if (!kept || kept->GetReferenceCount() != 1 || kept->GetOffsetsArray()->GetReferenceCount() != 1 ||
    kept->GetConnectivityArray()->GetReferenceCount() != 1)
  {
    this->KeptCells = vtkSmartPointer<vtkCellArray>::New();
    return this->KeptCells;
  }
  this->KeptCells->Reset();
  this->KeptCells->Modified();
  return this->KeptCells;
}

} // namespace vtksurfacegeodesics
