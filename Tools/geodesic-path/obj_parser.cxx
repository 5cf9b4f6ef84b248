// OBJ reader of geodesic-path (see mesh_parsers.h).
#include "mesh_parser_support.h"
#include "mesh_parsers.h"

#include <vtkPolyData.h>

#include <sstream>

namespace geodesic_path
{

namespace
{
struct Corner
{
  long long Index[3] = { 0, 0, 0 }; // v, vt, vn as written; 0 when absent
};

// "7", "7/3", "7//2", "7/3/2" -> the written indices; false when malformed.
bool ParseCorner(const std::string& token, Corner& corner)
{
  std::size_t begin = 0;
  for (int part = 0; part < 3; ++part)
  {
    const std::size_t slash = token.find('/', begin);
    const std::string field =
      token.substr(begin, slash == std::string::npos ? std::string::npos : slash - begin);
    if (field.empty())
    {
      if (part == 0 || (slash == std::string::npos && part > 0))
      {
        return false; // "/3", or a trailing "7/"
      }
    }
    else if (!ParseInteger(field, corner.Index[part]) || corner.Index[part] == 0)
    {
      return false;
    }
    if (slash == std::string::npos)
    {
      return true;
    }
    begin = slash + 1;
  }
  return false; // more than two slashes
}

// A written 1-based or negative (relative) index into `count` items seen so
// far -> 0-based, or -1 when it names an item that does not exist.
long long Resolve(long long written, long long count)
{
  const long long index = written > 0 ? written - 1 : count + written;
  return index >= 0 && index < count ? index : -1;
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadObj(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadWholeFile(path, bytes, error))
  {
    return nullptr;
  }
  std::vector<double> points;
  std::vector<vtkIdType> polygons;
  long long textures = 0, normals = 0;
  std::istringstream in(bytes);
  std::size_t lineNumber = 0;
  for (std::string line; std::getline(in, line);)
  {
    ++lineNumber;
    if (line.find('\0') != std::string::npos)
    {
      error = AtLine(lineNumber) + "a NUL byte: this is not a text OBJ file";
      return nullptr;
    }
    const std::vector<std::string> tokens = SplitTokens(line);
    if (tokens.empty() || tokens[0][0] == '#')
    {
      continue;
    }
    const std::string& keyword = tokens[0];
    if (keyword == "v")
    {
      // x y z [w]; some files append r g b colours: only x y z are used.
      double x[3];
      if (tokens.size() < 4 || !ParseFiniteDouble(tokens[1], x[0]) ||
        !ParseFiniteDouble(tokens[2], x[1]) || !ParseFiniteDouble(tokens[3], x[2]))
      {
        error = AtLine(lineNumber) + "a vertex needs three finite numbers, got '" + line + "'";
        return nullptr;
      }
      points.insert(points.end(), x, x + 3);
    }
    else if (keyword == "vt")
    {
      ++textures;
    }
    else if (keyword == "vn")
    {
      ++normals;
    }
    else if (keyword == "f")
    {
      if (tokens.size() < 4)
      {
        error = AtLine(lineNumber) + "a face needs at least 3 corners, got " +
          std::to_string(tokens.size() - 1);
        return nullptr;
      }
      const long long vertices = static_cast<long long>(points.size() / 3);
      polygons.push_back(static_cast<vtkIdType>(tokens.size() - 1));
      for (std::size_t k = 1; k < tokens.size(); ++k)
      {
        Corner corner;
        if (!ParseCorner(tokens[k], corner))
        {
          error = AtLine(lineNumber) + "'" + tokens[k] + "' is not a face corner (v, v/vt, "
            "v//vn or v/vt/vn with non-zero integers)";
          return nullptr;
        }
        const long long counts[3] = { vertices, textures, normals };
        const char* names[3] = { "vertex", "texture coordinate", "normal" };
        const char* lines[3] = { "v", "vt", "vn" };
        for (int part = 0; part < 3; ++part)
        {
          if (corner.Index[part] != 0 && Resolve(corner.Index[part], counts[part]) < 0)
          {
            error = AtLine(lineNumber) + "the face refers to " + names[part] + " " +
              std::to_string(corner.Index[part]) + " but only " + std::to_string(counts[part]) +
              " '" + lines[part] + "' lines come before it";
            return nullptr;
          }
        }
        polygons.push_back(static_cast<vtkIdType>(Resolve(corner.Index[0], vertices)));
      }
    }
    // Other statements (o, g, s, usemtl, mtllib, l, p, ...) do not change the
    // surface.
  }
  if (points.empty())
  {
    error = "the file has no 'v' lines";
    return nullptr;
  }
  return MakePolyData(points, polygons);
}

} // namespace geodesic_path
