// Reading the pairs file (pairs_csv.h): the header is matched by name, every
// data line must have the header's number of fields, ids are whole numbers
// from 0 and coordinates finite numbers (what the surface then makes of them, e.g.
// an id past the last point, is the path's error, not the file's).
#include "pairs_csv.h"

#include "mesh_parser_support.h"

#include <fstream>
#include <map>

namespace geodesic_path
{
namespace
{

std::string Trim(const std::string& text)
{
  const std::size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos)
  {
    return "";
  }
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

std::vector<std::string> SplitFields(const std::string& line)
{
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (;;)
  {
    const std::size_t comma = line.find(',', start);
    fields.push_back(Trim(line.substr(start, comma - start)));
    if (comma == std::string::npos)
    {
      return fields;
    }
    start = comma + 1;
  }
}

// A point id: a whole number from 0.
bool ParseId(const std::string& text, long long& value)
{
  return ParseInteger(text, value) && value >= 0;
}

const char* const kIdColumns[] = { "source", "target" };
const char* const kPointColumns[] = { "source_x", "source_y", "source_z", "target_x", "target_y",
  "target_z" };

} // namespace

bool ReadPairsFile(const std::string& path, PairsFile& pairs, std::string& error)
{
  std::ifstream in(path);
  if (!in)
  {
    error = "cannot open the pairs file '" + path + "'";
    return false;
  }
  const std::string where = "'" + path + "' ";
  std::string line;
  int lineNumber = 0;
  // The header: the first line that is not blank.
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line))
  {
    ++lineNumber;
    if (!Trim(line).empty())
    {
      header = SplitFields(line);
    }
  }
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i)
  {
    if (!column.emplace(header[i], i).second)
    {
      error = where + "line " + std::to_string(lineNumber) + ": the header names column '" +
        header[i] + "' twice";
      return false;
    }
  }
  const bool ids = column.count("source") || column.count("target");
  const bool points = column.count("source_x") || column.count("target_x");
  if (ids == points)
  {
    error = where + (header.empty() ? std::string("is empty") : "line " + std::to_string(lineNumber)) +
      ": the first line must be a header naming the columns source,target (point ids) or "
      "source_x,source_y,source_z,target_x,target_y,target_z (coordinates)";
    return false;
  }
  pairs.Coordinates = points;
  std::vector<std::size_t> wanted;
  for (const char* name : points ? std::vector<const char*>(std::begin(kPointColumns), std::end(kPointColumns))
                                 : std::vector<const char*>(std::begin(kIdColumns), std::end(kIdColumns)))
  {
    if (!column.count(name))
    {
      error = where + "line " + std::to_string(lineNumber) + ": the header has no column '" + name + "'";
      return false;
    }
    wanted.push_back(column[name]);
  }

  while (std::getline(in, line))
  {
    ++lineNumber;
    if (Trim(line).empty())
    {
      continue;
    }
    const std::string at = where + "line " + std::to_string(lineNumber) + ": ";
    const std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != header.size())
    {
      error = at + std::to_string(fields.size()) + " fields, but the header has " +
        std::to_string(header.size());
      return false;
    }
    EndpointPair pair;
    pair.Line = lineNumber;
    for (std::size_t k = 0; k < wanted.size(); ++k)
    {
      const std::string& text = fields[wanted[k]];
      const bool parsed = points
        ? ParseFiniteDouble(text, k < 3 ? pair.SourcePoint[k] : pair.TargetPoint[k - 3])
        : ParseId(text, k == 0 ? pair.Source : pair.Target);
      if (!parsed)
      {
        error = at + "'" + text + "' in column " + header[wanted[k]] + " is not " +
          (points ? "a finite number" : "a point id (a whole number from 0)");
        return false;
      }
    }
    pairs.Pairs.push_back(pair);
  }
  return true;
}

} // namespace geodesic_path
