#include "mesh_parser_support.h"

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace geodesic_path
{

bool ReadWholeFile(const std::string& path, std::string& bytes, std::string& error)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    error = "cannot open '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad())
  {
    error = "cannot read '" + path + "'";
    return false;
  }
  bytes = content.str();
  return true;
}

bool ParseFiniteDouble(const std::string& text, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return *end == '\0' && errno != ERANGE && std::isfinite(value);
}

bool ParseInteger(const std::string& text, long long& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  return *end == '\0' && errno != ERANGE;
}

std::vector<std::string> SplitTokens(const std::string& line)
{
  std::vector<std::string> tokens;
  std::istringstream fields(line);
  for (std::string token; fields >> token;)
  {
    tokens.push_back(token);
  }
  return tokens;
}

vtkSmartPointer<vtkPolyData> MakePolyData(
  const std::vector<double>& points, const std::vector<vtkIdType>& polygonRecords)
{
  vtkNew<vtkDoubleArray> coordinates;
  coordinates->SetNumberOfComponents(3);
  coordinates->SetNumberOfTuples(static_cast<vtkIdType>(points.size() / 3));
  std::copy(points.begin(), points.end(), coordinates->GetPointer(0));
  vtkNew<vtkPoints> vtkpoints;
  vtkpoints->SetData(coordinates);
  vtkNew<vtkIdTypeArray> legacy;
  legacy->SetNumberOfValues(static_cast<vtkIdType>(polygonRecords.size()));
  std::copy(polygonRecords.begin(), polygonRecords.end(), legacy->GetPointer(0));
  vtkNew<vtkCellArray> polygons;
  polygons->ImportLegacyFormat(legacy);
  auto mesh = vtkSmartPointer<vtkPolyData>::New();
  mesh->SetPoints(vtkpoints);
  mesh->SetPolys(polygons);
  return mesh;
}

std::string AtLine(std::size_t line)
{
  return "line " + std::to_string(line) + ": ";
}

std::string AtByte(std::uint64_t byte)
{
  return "byte " + std::to_string(byte) + ": ";
}

} // namespace geodesic_path
