// The --pairs mode (pairs_mode.h). Endpoints are resolved one pair at a time
// on the calling thread, exactly as the filter resolves StartVertex/EndVertex
// or StartPoint/EndPoint (so that a bad id gets the filter's sentence); the
// paths then run as one batch, each pair a query.
#include "pairs_mode.h"

#include "exit_codes.h"
#include "vtkSurfaceGeodesicEndpoints.h"
#include "vtkSurfaceGeodesicTopology.h"

#include <vtkDataSet.h>

#include "geodesic/batch_paths.h"
#include "geodesic/front_end.h"

#include <cstdio>
#include <iostream>

namespace geodesic_path
{
namespace
{

std::string Quoted(const std::string& text)
{
  std::string quoted = "\"";
  for (char c : text)
  {
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  }
  return quoted + "\"";
}

struct Row
{
  int Line = 0;
  int Query = -1; // index of its query, -1: no path
  std::string Source;
  std::string Message;
};

void WriteRow(std::FILE* out, const Row& row, const geodesic::GeodesicResult* result)
{
  std::fprintf(out, "%d,", row.Line);
  if (!result || result->points.empty())
  {
    std::fprintf(out, ",,,,,,error,%s\n", Quoted(row.Message).c_str());
    return;
  }
  const bool notConverged = result->status.code == geodesic::StatusCode::NotConverged;
  std::fprintf(out, "%.17g,%.17g,%d,%s,%s,%zu,%s,%s\n", result->length, result->initialLength,
    result->iterations, result->locallyShortest ? "yes" : "no",
    result->globallyShortest ? "yes" : "no", result->points.size(),
    notConverged ? "not_converged" : "ok", Quoted(row.Message).c_str());
}

} // namespace

int RunPairs(vtkDataSet* surface, const PairsFile& pairs, const PairsSettings& settings)
{
  if (!surface)
  {
    std::cerr << "geodesic-path: error: the mesh file holds no dataset\n";
    return PathFailed;
  }
  vtksurfacegeodesics::SurfaceTopology topology;
  std::vector<std::string> warnings;
  topology.Update(surface, true, geodesic::kDefaultMergeTolerance, warnings);
  for (const std::string& warning : warnings)
  {
    std::cerr << "geodesic-path: warning: " << warning << "\n";
  }
  if (!topology.BuildError().empty())
  {
    std::cerr << "geodesic-path: error: " << topology.BuildError() << "\n";
    return PathFailed;
  }

  geodesic::GeodesicOptions options;
  if (settings.MaxIterations >= 0)
  {
    options.maxIterations = settings.MaxIterations;
  }
  if (settings.Tolerance >= 0.0)
  {
    options.lengthTolerance = settings.Tolerance;
  }
  options.relax = !settings.Initial;
  options.global = settings.Global && !settings.Initial;

  std::vector<Row> rows;
  std::vector<geodesic::PathQuery> queries;
  for (const EndpointPair& pair : pairs.Pairs)
  {
    vtksurfacegeodesics::EndpointSettings endpoints;
    endpoints.UseCoordinates = pairs.Coordinates;
    endpoints.StartPoint = pair.SourcePoint.data();
    endpoints.EndPoint = pair.TargetPoint.data();
    endpoints.StartVertex = pair.Source;
    endpoints.EndVertex = pair.Target;
    vtksurfacegeodesics::ResolvedEndpoints resolved;
    Row row;
    row.Line = pair.Line;
    if (vtksurfacegeodesics::ResolveEndpoints(endpoints, topology, resolved))
    {
      row.Query = static_cast<int>(queries.size());
      row.Source = resolved.SourceName;
      queries.push_back({ resolved.Waypoints, options });
    }
    else
    {
      row.Message = resolved.Error;
    }
    rows.push_back(row);
  }

  geodesic::BatchOptions batchOptions;
  batchOptions.threads = settings.Threads;
  const std::vector<geodesic::GeodesicResult> results =
    topology.Batch().computePaths(queries, batchOptions);

  std::FILE* out = settings.Output.empty() ? stdout : std::fopen(settings.Output.c_str(), "w");
  if (!out)
  {
    std::cerr << "geodesic-path: cannot write '" << settings.Output << "'\n";
    return WriteFailed;
  }
  std::fprintf(out, "line,length,initial_length,iterations,locally_shortest,globally_shortest,"
                    "points,status,message\n");
  bool allPaths = true;
  for (Row& row : rows)
  {
    const geodesic::GeodesicResult* result = row.Query >= 0 ? &results[row.Query] : nullptr;
    if (result && result->status.code == geodesic::StatusCode::NotConverged)
    {
      row.Message = geodesic::notConvergedWarning(*result);
    }
    else if (result && !result->status.ok())
    {
      row.Message = geodesic::pathFailureMessage(row.Source, result->status);
    }
    else if (result && options.global && !result->globallyShortest)
    {
      row.Message = geodesic::notGloballyShortestWarning(*result);
    }
    allPaths = allPaths && result && !result->points.empty();
    WriteRow(out, row, result);
  }
  const bool written = std::fflush(out) == 0 && !std::ferror(out);
  if (out != stdout)
  {
    std::fclose(out);
  }
  if (!written)
  {
    std::cerr << "geodesic-path: cannot write '" << (settings.Output.empty() ? "stdout" : settings.Output)
              << "'\n";
    return WriteFailed;
  }
  return allPaths ? Success : PathFailed;
}

} // namespace geodesic_path
