// Shared pieces of the mesh readers (mesh_parsers.h): reading a whole file,
// parsing numbers strictly, and building the output polydata.
#ifndef geodesic_path_mesh_parser_support_h
#define geodesic_path_mesh_parser_support_h

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <cstdint>
#include <string>
#include <vector>

class vtkPolyData;

namespace geodesic_path
{

// The file's bytes; false with `error` set when it cannot be read.
bool ReadWholeFile(const std::string& path, std::string& bytes, std::string& error);

// Whole-token parses: the text must be a finite number / an integer, nothing
// else ("1e400", "nan", "1.5x" are refused).
bool ParseFiniteDouble(const std::string& text, double& value);
bool ParseInteger(const std::string& text, long long& value);

// Whitespace-separated tokens of one line.
std::vector<std::string> SplitTokens(const std::string& line);

// Polydata with double points (3 per point) and polygons given as a flat
// list of (count, ids...) records.
vtkSmartPointer<vtkPolyData> MakePolyData(
  const std::vector<double>& points, const std::vector<vtkIdType>& polygonRecords);

// "line 12: " / "byte 84: " prefixes of the error messages.
std::string AtLine(std::size_t line);
std::string AtByte(std::uint64_t byte);

} // namespace geodesic_path

#endif
