// PLY reader of geodesic-path (see mesh_parsers.h): ASCII and binary (both
// byte orders), every scalar type of the format.
#include "mesh_parser_support.h"
#include "mesh_parsers.h"

#include <vtkPolyData.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

namespace geodesic_path
{

namespace
{
enum class Format
{
  Ascii,
  LittleEndian,
  BigEndian
};

// Size in bytes of a PLY scalar type, 0 for an unknown name.
int TypeSize(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
  {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
  {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" ||
    type == "float" || type == "float32")
  {
    return 4;
  }
  if (type == "double" || type == "float64")
  {
    return 8;
  }
  return 0;
}

struct Property
{
  std::string Name;
  std::string Type;      // of the value, or of the list items
  std::string CountType; // lists only
  bool IsList() const { return !this->CountType.empty(); }
};

struct Element
{
  std::string Name;
  std::uint64_t Count = 0;
  std::vector<Property> Properties;
};

// Reads PLY scalars from the body, ASCII tokens or binary bytes.
class BodyReader
{
public:
  BodyReader(const std::string& bytes, std::size_t offset, Format format)
    : Bytes(bytes)
    , Offset(offset)
    , Mode(format)
  {
  }

  // The next value of `type`; false with `error` set at its byte.
  bool Next(const std::string& type, double& value, std::string& error)
  {
    if (this->Mode == Format::Ascii)
    {
      while (this->Offset < this->Bytes.size() &&
        std::isspace(static_cast<unsigned char>(this->Bytes[this->Offset])))
      {
        ++this->Offset;
      }
      const std::size_t begin = this->Offset;
      while (this->Offset < this->Bytes.size() &&
        !std::isspace(static_cast<unsigned char>(this->Bytes[this->Offset])))
      {
        ++this->Offset;
      }
      if (begin == this->Offset)
      {
        error = AtByte(begin) + "the file ends before the data the header declares";
        return false;
      }
      const std::string token = this->Bytes.substr(begin, this->Offset - begin);
      if (!ParseFiniteDouble(token, value))
      {
        error = AtByte(begin) + "'" + token + "' is not a finite number";
        return false;
      }
      return true;
    }
    const int size = TypeSize(type);
    if (this->Offset + size > this->Bytes.size())
    {
      error = AtByte(this->Offset) + "the file ends before the data the header declares";
      return false;
    }
    unsigned char raw[8];
    std::memcpy(raw, this->Bytes.data() + this->Offset, size);
    const bool swap = (this->Mode == Format::BigEndian) != IsBigEndianHost();
    if (swap)
    {
      for (int i = 0; i < size / 2; ++i)
      {
        std::swap(raw[i], raw[size - 1 - i]);
      }
    }
    this->Offset += size;
    value = Decode(type, raw);
    if (!std::isfinite(value))
    {
      error = AtByte(this->Offset - size) + "a non-finite " + type + " value";
      return false;
    }
    return true;
  }

  std::size_t Position() const { return this->Offset; }

private:
  static bool IsBigEndianHost()
  {
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    return first == 0;
  }

  template <typename T>
  static double As(const unsigned char* raw)
  {
    T value;
    std::memcpy(&value, raw, sizeof(T));
    return static_cast<double>(value);
  }

  static double Decode(const std::string& type, const unsigned char* raw)
  {
    if (type == "char" || type == "int8") return As<std::int8_t>(raw);
    if (type == "uchar" || type == "uint8") return As<std::uint8_t>(raw);
    if (type == "short" || type == "int16") return As<std::int16_t>(raw);
    if (type == "ushort" || type == "uint16") return As<std::uint16_t>(raw);
    if (type == "int" || type == "int32") return As<std::int32_t>(raw);
    if (type == "uint" || type == "uint32") return As<std::uint32_t>(raw);
    if (type == "float" || type == "float32") return As<float>(raw);
    return As<double>(raw);
  }

  const std::string& Bytes;
  std::size_t Offset;
  Format Mode;
};

// Parses the header up to end_header; `bodyStart` is the first body byte.
bool ParseHeader(const std::string& bytes, Format& format, std::vector<Element>& elements,
  std::size_t& bodyStart, std::string& error)
{
  std::size_t offset = 0;
  std::size_t lineNumber = 0;
  bool sawFormat = false;
  while (true)
  {
    const std::size_t eol = bytes.find('\n', offset);
    if (eol == std::string::npos)
    {
      error = "the header has no 'end_header' line";
      return false;
    }
    std::string line = bytes.substr(offset, eol - offset);
    offset = eol + 1;
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    const std::vector<std::string> tokens = SplitTokens(line);
    if (lineNumber == 1)
    {
      if (tokens.size() != 1 || tokens[0] != "ply")
      {
        error = AtLine(1) + "not a PLY file (the first line is not 'ply')";
        return false;
      }
      continue;
    }
    if (tokens.empty() || tokens[0] == "comment" || tokens[0] == "obj_info")
    {
      continue;
    }
    if (tokens[0] == "end_header")
    {
      break;
    }
    if (tokens[0] == "format")
    {
      if (tokens.size() != 3 || (tokens[1] != "ascii" && tokens[1] != "binary_little_endian" &&
                                  tokens[1] != "binary_big_endian"))
      {
        error = AtLine(lineNumber) + "unknown format '" + line + "'";
        return false;
      }
      format = tokens[1] == "ascii" ? Format::Ascii
        : tokens[1] == "binary_little_endian" ? Format::LittleEndian
                                              : Format::BigEndian;
      sawFormat = true;
    }
    else if (tokens[0] == "element")
    {
      long long count = -1;
      if (tokens.size() != 3 || !ParseInteger(tokens[2], count) || count < 0)
      {
        error = AtLine(lineNumber) + "an element needs a name and a count >= 0, got '" + line + "'";
        return false;
      }
      elements.push_back({ tokens[1], static_cast<std::uint64_t>(count), {} });
    }
    else if (tokens[0] == "property")
    {
      if (elements.empty())
      {
        error = AtLine(lineNumber) + "a property before any element";
        return false;
      }
      Property property;
      if (tokens.size() == 5 && tokens[1] == "list" && TypeSize(tokens[2]) > 0 &&
        TypeSize(tokens[3]) > 0)
      {
        property = { tokens[4], tokens[3], tokens[2] };
      }
      else if (tokens.size() == 3 && TypeSize(tokens[1]) > 0)
      {
        property = { tokens[2], tokens[1], "" };
      }
      else
      {
        error = AtLine(lineNumber) + "unknown property '" + line + "'";
        return false;
      }
      elements.back().Properties.push_back(property);
    }
    else
    {
      error = AtLine(lineNumber) + "unknown header line '" + line + "'";
      return false;
    }
  }
  if (!sawFormat)
  {
    error = "the header has no 'format' line";
    return false;
  }
  bodyStart = offset;
  return true;
}

// The smallest number of body bytes `element` can take (lists empty).
std::uint64_t MinimumBytes(const Element& element, Format format)
{
  std::uint64_t record = 0;
  for (const Property& p : element.Properties)
  {
    record += format == Format::Ascii ? 2 : TypeSize(p.IsList() ? p.CountType : p.Type);
  }
  return record;
}
} // namespace

vtkSmartPointer<vtkPolyData> ReadPly(const std::string& path, std::string& error)
{
  std::string bytes;
  if (!ReadWholeFile(path, bytes, error))
  {
    return nullptr;
  }
  Format format = Format::Ascii;
  std::vector<Element> elements;
  std::size_t bodyStart = 0;
  if (!ParseHeader(bytes, format, elements, bodyStart, error))
  {
    return nullptr;
  }
  // Counts against the file size, before anything is allocated: a header may
  // claim billions of elements in a file of a few bytes.
  const std::uint64_t available = bytes.size() - bodyStart;
  std::uint64_t needed = 0;
  for (const Element& element : elements)
  {
    const std::uint64_t record = MinimumBytes(element, format);
    if (record > 0 && element.Count > (available - std::min(needed, available)) / record)
    {
      error = AtByte(bodyStart) + "the header declares " + std::to_string(element.Count) + " " +
        element.Name + " elements, at least " + std::to_string(record) + " bytes each, but " +
        "only " + std::to_string(available) + " bytes follow the header";
      return nullptr;
    }
    needed += element.Count * record;
  }

  std::vector<double> points;
  std::vector<vtkIdType> polygons;
  std::uint64_t vertexCount = 0;
  bool haveVertices = false;
  BodyReader body(bytes, bodyStart, format);
  for (const Element& element : elements)
  {
    const bool isVertex = element.Name == "vertex";
    const bool isFace = element.Name == "face";
    int xyz[3] = { -1, -1, -1 };
    int indexList = -1;
    for (int p = 0; p < static_cast<int>(element.Properties.size()); ++p)
    {
      const Property& property = element.Properties[p];
      for (int c = 0; c < 3 && isVertex && !property.IsList(); ++c)
      {
        if (property.Name == std::string(1, static_cast<char>('x' + c)))
        {
          xyz[c] = p;
        }
      }
      if (isFace && property.IsList() &&
        (property.Name == "vertex_indices" || property.Name == "vertex_index"))
      {
        indexList = p;
      }
    }
    if (isVertex && (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0))
    {
      error = "the vertex element has no x, y and z properties";
      return nullptr;
    }
    if (isFace && indexList < 0)
    {
      error = "the face element has no vertex_indices list";
      return nullptr;
    }
    if (isVertex)
    {
      points.reserve(3 * element.Count);
      vertexCount = element.Count;
      haveVertices = true;
    }
    for (std::uint64_t i = 0; i < element.Count; ++i)
    {
      double x[3] = { 0, 0, 0 };
      for (int p = 0; p < static_cast<int>(element.Properties.size()); ++p)
      {
        const Property& property = element.Properties[p];
        double value = 0.0;
        const std::size_t at = body.Position();
        if (!body.Next(property.IsList() ? property.CountType : property.Type, value, error))
        {
          return nullptr;
        }
        if (!property.IsList())
        {
          for (int c = 0; c < 3; ++c)
          {
            x[c] = p == xyz[c] ? value : x[c];
          }
          continue;
        }
        if (value < 0 || value != std::floor(value) || value > 1e6)
        {
          error = AtByte(at) + "a list count of " + std::to_string(value) + " in element " +
            element.Name + " " + std::to_string(i);
          return nullptr;
        }
        const auto n = static_cast<vtkIdType>(value);
        if (p == indexList)
        {
          if (n < 3)
          {
            error = AtByte(at) + "face " + std::to_string(i) + " has " + std::to_string(n) +
              " corners; a face needs at least 3";
            return nullptr;
          }
          polygons.push_back(n);
        }
        for (vtkIdType k = 0; k < n; ++k)
        {
          const std::size_t itemAt = body.Position();
          if (!body.Next(property.Type, value, error))
          {
            return nullptr;
          }
          if (p != indexList)
          {
            continue;
          }
          if (!haveVertices || value < 0 || value != std::floor(value) ||
            value >= static_cast<double>(vertexCount))
          {
            error = AtByte(itemAt) + "face " + std::to_string(i) + " refers to vertex " +
              std::to_string(static_cast<long long>(value)) + " but the file has " +
              std::to_string(vertexCount) + " vertices";
            return nullptr;
          }
          polygons.push_back(static_cast<vtkIdType>(value));
        }
      }
      if (isVertex)
      {
        points.insert(points.end(), x, x + 3);
      }
    }
  }
  if (points.empty())
  {
    error = "the file has no vertices";
    return nullptr;
  }
  return MakePolyData(points, polygons);
}

} // namespace geodesic_path
