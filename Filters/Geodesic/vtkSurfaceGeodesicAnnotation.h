// The text annotation of vtkSurfaceGeodesicPath (output port 1), internal to
// the module (not wrapped): what a render view shows of the path, its length
// and how far it is certified shortest, as a one-row vtkTable.
#ifndef vtkSurfaceGeodesicAnnotation_h
#define vtkSurfaceGeodesicAnnotation_h

#include <string>

class vtkPolyData;
class vtkTable;

namespace vtksurfacegeodesics
{

class OutputReuse;

// "Geodesic length: 0.701501 (certified globally shortest)", or "(locally
// shortest, not certified globally shortest)", ... for a path output of the
// filter (field data GeodesicLength, LocallyShortest and, when present,
// GloballyShortest), "" for an empty output.
std::string LengthAnnotation(vtkPolyData* path);

// Makes `table` one row of the string column "Text" holding `text`, the
// column from `reuse` (the filter's for this output).
void SetAnnotationText(vtkTable* table, const std::string& text, OutputReuse& reuse);

} // namespace vtksurfacegeodesics

#endif
