// STL reader of geodesic-path (see mesh_parsers.h): binary (32-bit floats,
// as the format stores them) and ASCII (parsed in double precision).
#include "mesh_parser_support.h"
#include "mesh_parsers.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <sstream>

namespace geodesic_path
{

namespace
{
// Merges exactly repeated corners, numbering points by first appearance.
class CornerMerger
{
public:
  vtkIdType Add(const std::array<double, 3>& x)
  {
    auto inserted = this->Ids.emplace(x, static_cast<vtkIdType>(this->Points.size() / 3));
    if (inserted.second)
    {
      this->Points.insert(this->Points.end(), x.begin(), x.end());
    }
    return inserted.first->second;
  }
  std::vector<double> Points;

private:
  std::map<std::array<double, 3>, vtkIdType> Ids;
};

vtkSmartPointer<vtkPolyData> ReadBinary(const std::string& bytes, std::string& error)
{
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4); // little-endian by the format
  const std::uint64_t expected = 84 + 50 * static_cast<std::uint64_t>(count);
  if (expected != bytes.size())
  {
    error = AtByte(80) + "the binary header declares " + std::to_string(count) +
      " triangles, which take " + std::to_string(expected) + " bytes, but the file has " +
      std::to_string(bytes.size());
    return nullptr;
  }
  CornerMerger corners;
  std::vector<vtkIdType> polygons;
  polygons.reserve(4 * static_cast<std::size_t>(count));
  for (std::uint32_t t = 0; t < count; ++t)
  {
    const std::size_t record = 84 + 50 * static_cast<std::size_t>(t);
    polygons.push_back(3);
    for (int k = 0; k < 3; ++k)
    {
      float v[3];
      std::memcpy(v, bytes.data() + record + 12 + 12 * k, 12);
      if (!std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
      {
        error = AtByte(record + 12 + 12 * k) + "triangle " + std::to_string(t) +
          " has a non-finite corner";
        return nullptr;
      }
      polygons.push_back(corners.Add({ v[0], v[1], v[2] }));
    }
  }
  if (corners.Points.empty())
  {
    error = "the file has no triangles";
    return nullptr;
  }
  return MakePolyData(corners.Points, polygons);
}

vtkSmartPointer<vtkPolyData> ReadAscii(const std::string& bytes, std::string& error)
{
  CornerMerger corners;
  std::vector<vtkIdType> polygons;
  std::istringstream in(bytes);
  std::size_t lineNumber = 0;
  int cornersInFacet = -1; // -1: outside a facet
  for (std::string line; std::getline(in, line);)
  {
    ++lineNumber;
    const std::vector<std::string> tokens = SplitTokens(line);
    if (tokens.empty())
    {
      continue;
    }
    const std::string& keyword = tokens[0];
    if (keyword == "facet")
    {
      if (cornersInFacet >= 0)
      {
        error = AtLine(lineNumber) + "a facet starts before the previous one ended";
        return nullptr;
      }
      cornersInFacet = 0;
    }
    else if (keyword == "vertex")
    {
      std::array<double, 3> x{};
      if (cornersInFacet < 0 || cornersInFacet >= 3)
      {
        error = AtLine(lineNumber) + (cornersInFacet < 0 ? "a vertex outside a facet"
                                                          : "a facet with more than 3 vertices");
        return nullptr;
      }
      if (tokens.size() != 4 || !ParseFiniteDouble(tokens[1], x[0]) ||
        !ParseFiniteDouble(tokens[2], x[1]) || !ParseFiniteDouble(tokens[3], x[2]))
      {
        error = AtLine(lineNumber) + "a vertex needs three finite numbers, got '" + line + "'";
        return nullptr;
      }
      if (cornersInFacet == 0)
      {
        polygons.push_back(3);
      }
      polygons.push_back(corners.Add(x));
      ++cornersInFacet;
    }
    else if (keyword == "endfacet")
    {
      if (cornersInFacet != 3)
      {
        error = AtLine(lineNumber) + "a facet with " + std::to_string(std::max(cornersInFacet, 0)) +
          " vertices; STL facets have 3";
        return nullptr;
      }
      cornersInFacet = -1;
    }
    else if (keyword != "solid" && keyword != "endsolid" && keyword != "outer" &&
      keyword != "endloop")
    {
      error = AtLine(lineNumber) + "unknown statement '" + keyword + "' in an ASCII STL file";
      return nullptr;
    }
  }
  if (cornersInFacet >= 0)
  {
    error = AtLine(lineNumber) + "the file ends inside a facet";
    return nullptr;
  }
  if (corners.Points.empty())
  {
    error = "the file has no facets";
    return nullptr;
  }
  return MakePolyData(corners.Points, polygons);
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadStl(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadWholeFile(path, bytes, error))
  {
    return nullptr;
  }
  // ASCII files start with "solid"; so do some binary headers, which then
  // have the exact binary size.
  bool binary = bytes.compare(0, 5, "solid") != 0;
  if (!binary && bytes.size() >= 84)
  {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + 80, 4);
    binary = 84 + 50 * static_cast<std::uint64_t>(count) == bytes.size();
  }
  if (binary && bytes.size() < 84)
  {
    error = AtByte(bytes.size()) + "a binary STL file needs an 84-byte header, the file has " +
      std::to_string(bytes.size()) + " bytes";
    return nullptr;
  }
  return binary ? ReadBinary(bytes, error) : ReadAscii(bytes, error);
}

} // namespace geodesic_path
