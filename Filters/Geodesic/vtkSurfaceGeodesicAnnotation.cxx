#include "vtkSurfaceGeodesicAnnotation.h"

#include "vtkSurfaceGeodesicOutputReuse.h"

#include "geodesic/front_end.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cstdio>

namespace vtksurfacegeodesics
{

namespace
{
// The field value, or -1 when the array is missing.
double FieldValue(vtkPolyData* path, const char* name)
{
  vtkDataArray* array = path->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : -1.0;
}
} // namespace

std::string LengthAnnotation(vtkPolyData* path)
{
  const double length = path ? FieldValue(path, "GeodesicLength") : -1.0;
  if (!path || path->GetNumberOfPoints() == 0 || length < 0.0)
  {
    return "";
  }
  // GloballyShortest is missing from outputs of older versions (files).
  return geodesic::lengthAnnotationText(
    length, FieldValue(path, "GloballyShortest"), FieldValue(path, "LocallyShortest"));
}

void SetAnnotationText(vtkTable* table, const std::string& text, OutputReuse& reuse)
{
  table->Initialize();
  auto column = reuse.Array<vtkStringArray>("Text", 1, 1);
  column->SetValue(0, text);
  table->AddColumn(column);
}

} // namespace vtksurfacegeodesics
