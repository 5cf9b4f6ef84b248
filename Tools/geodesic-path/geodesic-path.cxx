// geodesic-path: the SurfaceGeodesics pipeline on the command line.
//
// mesh file (.vtp .vtk .stl .obj .ply) -> vtkSurfaceGeodesicPath -> polyline
// file (.vtp .vtk), plus a one-line summary on stdout. The path is the
// certified shortest path (the filter's global mode), or with --local the
// locally-shortest geodesic of D. Eberly, "Geodesics on Triangle Meshes".
// With --pairs, many paths at once: one per line of a CSV file, on all cores,
// lengths and status as CSV (pairs_mode.h).
#include "exit_codes.h"
#include "mesh_io.h"
#include "pairs_mode.h"

#include <vtkAlgorithm.h>
#include <vtkDataArray.h>
#include <vtkDataSet.h>
#include <vtkFieldData.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSurfaceGeodesicPath.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{

using namespace geodesic_path; // ExitCode

const char* const kUsage =
  R"(usage: geodesic-path MESH (--ids ID ID [ID ...] | --points X,Y,Z X,Y,Z [X,Y,Z ...])
                     [-o PATH] [--loop] [--max-iterations N] [--tolerance T]
                     [--initial] [--split-legs] [--global | --local] [--threads N]
       geodesic-path MESH --pairs PAIRS.csv [-o OUT.csv] [--threads N]
                     [--max-iterations N] [--tolerance T] [--initial]
                     [--global | --local]

Computes the shortest geodesic path over the triangle mesh MESH (.vtp .vtk
.stl .obj .ply) through the given waypoints, in order, with the VTK filter
vtkSurfaceGeodesicPath, and prints one summary line:
  length=L initial_length=L0 iterations=N locally_shortest=yes|no
  globally_shortest=yes|no points=P

  --ids ID ...          waypoints as 0-based point ids of the mesh (for .obj:
                        the `v` lines of the file; for .ply: its vertices;
                        for .stl: the corners in order of first appearance,
                        repeated corners merged)
  --points X,Y,Z ...    waypoints as coordinates, each projected to the closest
                        point of the surface (on a face or an edge)
  -o, --output PATH     write the path polyline (.vtp XML or .vtk legacy) with
                        point data ArcLength, ElementType, ElementId,
                        ElementVertices, ParametricCoordinates and field data
                        GeodesicLength, InitialPathLength, Iterations,
                        LocallyShortest, GloballyShortest; on failure an
                        empty polydata
  --loop                close the path back to the first waypoint
  --max-iterations N    cap on the relaxation passes (default 10000)
  --tolerance T         stop when a pass shortens the path by less than this
                        fraction of its length, 0 <= T <= 1 (default 0: relax
                        until no path vertex can be bypassed)
  --initial             output the initial shortest edge path instead
  --split-legs          one polyline cell per leg between waypoints
  --global              (the default) each leg the globally shortest path,
                        certified by an exact search (globally_shortest=yes)
  --local               only the local geodesic of Eberly's relaxation:
                        faster, but not always the shortest path
  --threads N           threads for the legs between waypoints, or for the
                        pairs (default 0: all cores); the paths do not
                        depend on it
  --pairs PAIRS.csv     one path per line of the CSV file PAIRS.csv, whose
                        header names the columns: source,target (point ids)
                        or source_x,source_y,source_z,target_x,target_y,
                        target_z (coordinates); other columns are ignored.
                        Writes CSV to stdout (or -o OUT.csv), one row per
                        pair in order:
  line,length,initial_length,iterations,locally_shortest,globally_shortest,points,status,message
                        where line is the pair's line in PAIRS.csv and
                        status ok, not_converged or error (message: why)
  -h, --help            show this help

Exit status: 0 success, 1 no path (with --pairs: for some pair), 2 usage
error (or a malformed PAIRS.csv, with its line), 3 unreadable mesh,
4 unwritable output.
)";

struct Options
{
  std::string mesh;
  std::string output;
  std::string pairs; // --pairs file
  int threads = 0;
  std::vector<vtkIdType> ids;
  std::vector<std::array<double, 3>> points;
  bool haveIds = false;
  bool havePoints = false;
  bool loop = false;
  bool initial = false;
  bool splitLegs = false;
  bool global = true;
  int maxIterations = -1; // -1: the filter's default
  double tolerance = -1.0;
};

int Usage(const std::string& message)
{
  std::cerr << "geodesic-path: " << message << "\n"
            << "Try 'geodesic-path --help' for the usage.\n";
  return UsageError;
}

bool ParseLong(const std::string& text, long long& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  errno = 0;
  value = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && *end == '\0';
}

bool ParseDouble(const std::string& text, double& value)
{
  if (text.empty())
  {
    return false;
  }
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return *end == '\0';
}

// "x,y,z" -> three numbers.
bool ParsePoint(const std::string& text, std::array<double, 3>& x)
{
  const std::size_t a = text.find(',');
  const std::size_t b = a == std::string::npos ? a : text.find(',', a + 1);
  if (b == std::string::npos || text.find(',', b + 1) != std::string::npos)
  {
    return false;
  }
  return ParseDouble(text.substr(0, a), x[0]) && ParseDouble(text.substr(a + 1, b - a - 1), x[1]) &&
    ParseDouble(text.substr(b + 1), x[2]);
}

// Returns -1 when the command line is fine, else the exit code to return.
int ParseArguments(int argc, char* argv[], Options& options)
{
  std::vector<std::string> args(argv + 1, argv + argc);
  for (std::size_t i = 0; i < args.size(); ++i)
  {
    const std::string& arg = args[i];
    // The option's argument, if there is one.
    auto value = [&](std::string& out) {
      if (i + 1 >= args.size())
      {
        return false;
      }
      out = args[++i];
      return true;
    };
    std::string text;
    if (arg == "-h" || arg == "--help")
    {
      std::cout << kUsage;
      return Success;
    }
    else if (arg == "--ids")
    {
      options.haveIds = true;
      long long id = 0;
      while (i + 1 < args.size() && ParseLong(args[i + 1], id))
      {
        if (id < 0)
        {
          return Usage("--ids: '" + args[i + 1] + "' is negative; point ids start at 0");
        }
        options.ids.push_back(static_cast<vtkIdType>(id));
        ++i;
      }
    }
    else if (arg == "--points")
    {
      options.havePoints = true;
      std::array<double, 3> x{};
      while (i + 1 < args.size() && ParsePoint(args[i + 1], x))
      {
        options.points.push_back(x);
        ++i;
      }
      if (i + 1 < args.size() && args[i + 1].find(',') != std::string::npos)
      {
        return Usage("--points: '" + args[i + 1] + "' is not of the form X,Y,Z");
      }
    }
    else if (arg == "-o" || arg == "--output")
    {
      if (!value(options.output) || options.output.empty())
      {
        return Usage(arg + " needs a file name");
      }
    }
    else if (arg == "--loop")
    {
      options.loop = true;
    }
    else if (arg == "--initial")
    {
      options.initial = true;
    }
    else if (arg == "--split-legs")
    {
      options.splitLegs = true;
    }
    else if (arg == "--global" || arg == "--local")
    {
      options.global = arg == "--global";
    }
    else if (arg == "--pairs")
    {
      if (!value(options.pairs) || options.pairs.empty())
      {
        return Usage("--pairs needs a CSV file name");
      }
    }
    else if (arg == "--threads")
    {
      long long n = 0;
      if (!value(text) || !ParseLong(text, n) || n < 0 || n > 2147483647LL)
      {
        return Usage("--threads needs a whole number N >= 0 (0: all cores)");
      }
      options.threads = static_cast<int>(n);
    }
    else if (arg == "--max-iterations")
    {
      long long n = 0;
      if (!value(text) || !ParseLong(text, n) || n < 0 || n > 2147483647LL)
      {
        return Usage("--max-iterations needs a whole number N >= 0");
      }
      options.maxIterations = static_cast<int>(n);
    }
    else if (arg == "--tolerance")
    {
      double t = 0.0;
      if (!value(text) || !ParseDouble(text, t) || !(t >= 0.0 && t <= 1.0))
      {
        return Usage("--tolerance needs a number T with 0 <= T <= 1");
      }
      options.tolerance = t;
    }
    else if (arg.size() > 1 && arg[0] == '-')
    {
      return Usage("unknown option '" + arg + "'");
    }
    else if (options.mesh.empty())
    {
      options.mesh = arg;
    }
    else
    {
      return Usage("unexpected argument '" + arg + "' (one mesh file only)");
    }
  }

  if (options.mesh.empty())
  {
    return Usage("no mesh file given");
  }
  if (!options.pairs.empty())
  {
    if (options.haveIds || options.havePoints || options.loop || options.splitLegs)
    {
      return Usage("--pairs takes the endpoints from its file: no --ids, --points, --loop or "
                   "--split-legs with it");
    }
    if (!options.output.empty() && geodesic_path::Extension(options.output) != ".csv")
    {
      return Usage("-o '" + options.output + "': with --pairs the output is a .csv file");
    }
    return -1;
  }
  if (options.haveIds == options.havePoints)
  {
    return Usage("give the waypoints with either --ids or --points (or a file with --pairs)");
  }
  const std::size_t count = options.haveIds ? options.ids.size() : options.points.size();
  if (count < 2)
  {
    return Usage(std::string(options.haveIds ? "--ids" : "--points") +
      " needs at least two waypoints, got " + std::to_string(count));
  }
  if (!options.output.empty())
  {
    const std::string extension = geodesic_path::Extension(options.output);
    if (extension != ".vtp" && extension != ".vtk")
    {
      return Usage("-o '" + options.output + "': the path is written as .vtp or .vtk");
    }
  }
  return -1;
}

double FieldValue(vtkPolyData* path, const char* name)
{
  vtkDataArray* array = path->GetFieldData()->GetArray(name);
  return array && array->GetNumberOfTuples() > 0 ? array->GetTuple1(0) : 0.0;
}

} // namespace

int main(int argc, char* argv[])
{
  Options options;
  const int parsed = ParseArguments(argc, argv, options);
  if (parsed >= 0)
  {
    return parsed;
  }
  geodesic_path::MessageCollector* messages = geodesic_path::MessageCollector::Install();

  std::string error;
  geodesic_path::PairsFile pairs;
  if (!options.pairs.empty() && !geodesic_path::ReadPairsFile(options.pairs, pairs, error))
  {
    std::cerr << "geodesic-path: " << error << "\n";
    return UsageError;
  }
  geodesic_path::MeshSource mesh;
  if (!geodesic_path::ReadMesh(options.mesh, mesh, error))
  {
    std::cerr << "geodesic-path: " << error << "\n";
    return ReadFailed;
  }
  if (!options.pairs.empty())
  {
    geodesic_path::PairsSettings settings;
    settings.Output = options.output;
    settings.Threads = options.threads;
    settings.Global = options.global;
    settings.Initial = options.initial;
    settings.MaxIterations = options.maxIterations;
    settings.Tolerance = options.tolerance;
    return geodesic_path::RunPairs(
      vtkDataSet::SafeDownCast(mesh.Output->GetOutputDataObject(0)), pairs, settings);
  }

  vtkNew<vtkSurfaceGeodesicPath> filter;
  filter->SetInputConnection(mesh.Output->GetOutputPort());
  if (options.haveIds)
  {
    vtkNew<vtkIdList> ids;
    for (vtkIdType id : options.ids)
    {
      ids->InsertNextId(id);
    }
    filter->SetWaypointIds(ids);
  }
  else
  {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    for (const auto& x : options.points)
    {
      points->InsertNextPoint(x.data());
    }
    filter->SetWaypoints(points);
  }
  filter->SetClosedLoop(options.loop);
  filter->SetOutputInitialPath(options.initial);
  filter->SetSplitLegs(options.splitLegs);
  filter->SetNumberOfThreads(options.threads);
  filter->SetGlobal(options.global);
  if (options.maxIterations >= 0)
  {
    filter->SetMaximumIterations(options.maxIterations);
  }
  if (options.tolerance >= 0.0)
  {
    filter->SetConvergenceTolerance(options.tolerance);
  }
  filter->Update();

  vtkNew<vtkPolyData> path;
  path->DeepCopy(filter->GetOutput());
  for (const std::string& warning : messages->Warnings)
  {
    std::cerr << "geodesic-path: warning: " << warning << "\n";
  }
  const bool reported = !messages->Errors.empty();
  const bool failed = reported || path->GetNumberOfPoints() == 0;
  for (const std::string& message : messages->Errors)
  {
    std::cerr << "geodesic-path: error: " << message << "\n";
  }
  messages->Errors.clear();
  if (failed && !reported)
  {
    std::cerr << "geodesic-path: error: the filter produced an empty path\n";
  }

  // On failure the output file still gets written (empty), so that a stale
  // path from an earlier run is not mistaken for this run's result.
  if (!options.output.empty() && !geodesic_path::WritePath(path, options.output, error))
  {
    std::cerr << "geodesic-path: " << error << "\n";
    return WriteFailed;
  }
  if (failed)
  {
    return PathFailed;
  }

  std::printf("length=%.12g initial_length=%.12g iterations=%d locally_shortest=%s "
              "globally_shortest=%s points=%lld\n",
    FieldValue(path, "GeodesicLength"), FieldValue(path, "InitialPathLength"),
    static_cast<int>(FieldValue(path, "Iterations")),
    FieldValue(path, "LocallyShortest") != 0.0 ? "yes" : "no",
    FieldValue(path, "GloballyShortest") != 0.0 ? "yes" : "no",
    static_cast<long long>(path->GetNumberOfPoints()));
  return Success;
}
