#include "vtkSurfaceGeodesicPath.h"

#include "vtkSurfaceGeodesicConversion.h"
#include "vtkSurfaceGeodesicGather.h"

#include "vtkDataObject.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include "geodesic/front_end.h"
#include "geodesic/geodesic_solver.h"

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSurfaceGeodesicPath);


struct vtkSurfaceGeodesicPath::vtkInternals
{
  vtkSmartPointer<vtkIdList> WaypointIds;
  vtkSmartPointer<vtkPoints> Waypoints;

  // Topology cache, keyed on the input's identity and modification time.
  // The solver refers to Mesh, so it is destroyed before Mesh is rebuilt.
  std::unique_ptr<geodesic::GeodesicSolver> Solver;
  geodesic::TriangleMesh Mesh;
  std::vector<vtkIdType> TriangleCell; // input cell of each core input triangle
  const vtkPolyData* Input = nullptr;  // compared, never dereferenced
  vtkMTimeType InputMTime = 0;
  std::string BuildError; // why the cached input has no usable topology
  vtksurfacegeodesics::SurfaceGatherer Gatherer; // parallel runs only

  // Rebuilds the topology if the input changed; returns true if it did.
  bool Update(vtkPolyData* input, std::vector<std::string>& warnings)
  {
    if (input == this->Input && input->GetMTime() == this->InputMTime)
    {
      return false;
    }
    this->Solver.reset();
    this->Mesh = geodesic::TriangleMesh();
    this->TriangleCell.clear();
    this->BuildError.clear();
    this->Input = input;
    this->InputMTime = input->GetMTime();

    vtksurfacegeodesics::SurfaceArrays arrays;
    if (!vtksurfacegeodesics::ConvertSurface(input, arrays, this->BuildError))
    {
      return true;
    }
    if (arrays.NumberOfVerts + arrays.NumberOfLines > 0)
    {
      warnings.push_back("The input's " + std::to_string(arrays.NumberOfVerts) +
        " vertex and " + std::to_string(arrays.NumberOfLines) +
        " line cells are ignored: only polygons and triangle strips define the surface.");
    }
    if (arrays.SkippedCells > 0)
    {
      warnings.push_back(std::to_string(arrays.SkippedCells) +
        " polygons or strips with fewer than 3 points are ignored.");
    }
    if (arrays.FanTriangulated > 0)
    {
      warnings.push_back(std::to_string(arrays.FanTriangulated) +
        " polygons could not be ear-cut (self-intersecting or degenerate) and were split into "
        "fans; apply Triangulate upstream for control over the triangulation.");
    }
    geodesic::Status status =
      geodesic::buildFrontEndMesh(arrays.Points, arrays.Triangles, this->Mesh, warnings);
    if (!status.ok())
    {
      this->BuildError = status.message;
      return true;
    }
    this->TriangleCell = std::move(arrays.TriangleCell);
    this->Solver.reset(new geodesic::GeodesicSolver(this->Mesh));
    return true;
  }

  bool AddVertex(vtkIdType id, const char* what, std::vector<geodesic::SurfacePoint>& out,
    std::string& error) const
  {
    geodesic::Status status = geodesic::addVertexWaypoint(this->Mesh, id, what, out);
    error = status.message;
    return status.ok();
  }

  bool AddCoordinate(const double x[3], const std::string& what,
    std::vector<geodesic::SurfacePoint>& out, std::string& error)
  {
    geodesic::Status status = geodesic::addCoordinateWaypoint(*this->Solver, x, what, out);
    error = status.message;
    return status.ok();
  }

  bool AddPoints(vtkPoints* points, const std::string& what,
    std::vector<geodesic::SurfacePoint>& out, std::string& error)
  {
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      double x[3];
      points->GetPoint(i, x);
      if (!this->AddCoordinate(x, what + " point " + std::to_string(i), out, error))
      {
        return false;
      }
    }
    return true;
  }
};

//------------------------------------------------------------------------------
vtkSurfaceGeodesicPath::vtkSurfaceGeodesicPath()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(1);
}

vtkSurfaceGeodesicPath::~vtkSurfaceGeodesicPath()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
void vtkSurfaceGeodesicPath::SetWaypointIds(vtkIdList* ids)
{
  if (this->Internals->WaypointIds != ids)
  {
    this->Internals->WaypointIds = ids;
    this->Modified();
  }
}

vtkIdList* vtkSurfaceGeodesicPath::GetWaypointIds()
{
  return this->Internals->WaypointIds;
}

void vtkSurfaceGeodesicPath::AddWaypointId(vtkIdType id)
{
  if (!this->Internals->WaypointIds)
  {
    this->Internals->WaypointIds = vtkSmartPointer<vtkIdList>::New();
  }
  this->Internals->WaypointIds->InsertNextId(id);
  this->Modified();
}

void vtkSurfaceGeodesicPath::RemoveAllWaypointIds()
{
  if (this->Internals->WaypointIds)
  {
    this->Internals->WaypointIds = nullptr;
    this->Modified();
  }
}

void vtkSurfaceGeodesicPath::SetWaypoints(vtkPoints* points)
{
  if (this->Internals->Waypoints != points)
  {
    this->Internals->Waypoints = points;
    this->Modified();
  }
}

vtkPoints* vtkSurfaceGeodesicPath::GetWaypoints()
{
  return this->Internals->Waypoints;
}

void vtkSurfaceGeodesicPath::AddWaypoint(double x, double y, double z)
{
  if (!this->Internals->Waypoints)
  {
    this->Internals->Waypoints = vtkSmartPointer<vtkPoints>::New();
    this->Internals->Waypoints->SetDataTypeToDouble();
  }
  this->Internals->Waypoints->InsertNextPoint(x, y, z);
  this->Modified();
}

void vtkSurfaceGeodesicPath::RemoveAllWaypoints()
{
  if (this->Internals->Waypoints)
  {
    this->Internals->Waypoints = nullptr;
    this->Modified();
  }
}

void vtkSurfaceGeodesicPath::SetWaypointsConnection(vtkAlgorithmOutput* output)
{
  this->SetInputConnection(1, output);
}

void vtkSurfaceGeodesicPath::SetWaypointsData(vtkDataObject* data)
{
  this->SetInputData(1, data);
}

vtkMTimeType vtkSurfaceGeodesicPath::GetMTime()
{
  vtkMTimeType mtime = this->Superclass::GetMTime();
  if (this->Internals->WaypointIds)
  {
    mtime = std::max(mtime, this->Internals->WaypointIds->GetMTime());
  }
  if (this->Internals->Waypoints)
  {
    mtime = std::max(mtime, this->Internals->Waypoints->GetMTime());
  }
  return mtime;
}

//------------------------------------------------------------------------------
int vtkSurfaceGeodesicPath::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
    return 1;
  }
  return 0;
}

//------------------------------------------------------------------------------
int vtkSurfaceGeodesicPath::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  this->EndpointSource = 0;
  // Every error leaves the output empty and returns 1, so that a bad
  // endpoint does not break the pipeline downstream.
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    output->Initialize();
    return 1;
  };
  vtkInternals& internals = *this->Internals;
  // In parallel (ParaView under MPI) the surface arrives split across the
  // ranks, and a geodesic may cross any piece boundary: every rank sends its
  // piece (and its Waypoints points) to rank 0, which computes the path on
  // the whole surface; the other ranks output an empty polydata.
  vtkSmartPointer<vtkPoints> gatheredWaypoints;
  if (vtkMultiProcessController* controller =
        vtksurfacegeodesics::SurfaceGatherer::GetController(outputVector->GetInformationObject(0)))
  {
    input = internals.Gatherer.GatherSurface(controller, input);
    if (this->GetNumberOfInputConnections(1) > 0)
    {
      gatheredWaypoints = vtksurfacegeodesics::SurfaceGatherer::GatherPoints(
        controller, vtkPointSet::GetData(inputVector[1], 0));
    }
    if (controller->GetLocalProcessId() != 0)
    {
      return 1;
    }
    vtkDebugMacro(<< "Gathered " << controller->GetNumberOfProcesses() << " pieces: "
                  << (input ? input->GetNumberOfPoints() : 0) << " points, merged by "
                  << internals.Gatherer.GetMergeKey() << ".");
  }
  if (!input)
  {
    return fail("No input surface: connect a vtkPolyData to input port 0.");
  }

  std::vector<std::string> warnings;
  if (internals.Update(input, warnings))
  {
    ++this->TopologyBuildCount;
    for (const std::string& warning : warnings)
    {
      vtkWarningMacro(<< warning);
    }
  }
  if (!internals.BuildError.empty())
  {
    return fail(internals.BuildError);
  }
  this->UpdateProgress(0.05);

  // Endpoints, in the documented order of precedence.
  std::vector<geodesic::SurfacePoint> waypoints;
  std::string error;
  std::string source;
  bool ok = true;
  if (this->GetNumberOfInputConnections(1) > 0)
  {
    this->EndpointSource = 1;
    source = "the Waypoints input (port 1)";
    vtkPointSet* waypointInput = vtkPointSet::GetData(inputVector[1], 0);
    vtkPoints* points = gatheredWaypoints ? gatheredWaypoints.Get()
      : waypointInput                     ? waypointInput->GetPoints()
                                          : nullptr;
    if (!points || points->GetNumberOfPoints() == 0)
    {
      return fail("The Waypoints input (port 1) has no points: give it at least two, or "
                  "disconnect it to use the other endpoint settings.");
    }
    ok = internals.AddPoints(points, "Waypoints input", waypoints, error);
  }
  else if (internals.Waypoints && internals.Waypoints->GetNumberOfPoints() > 0)
  {
    this->EndpointSource = 2;
    source = "Waypoints";
    ok = internals.AddPoints(internals.Waypoints, "Waypoints", waypoints, error);
  }
  else if (internals.WaypointIds && internals.WaypointIds->GetNumberOfIds() > 0)
  {
    this->EndpointSource = 3;
    source = "WaypointIds";
    for (vtkIdType i = 0; ok && i < internals.WaypointIds->GetNumberOfIds(); ++i)
    {
      const std::string what = "WaypointIds[" + std::to_string(i) + "]";
      ok = internals.AddVertex(internals.WaypointIds->GetId(i), what.c_str(), waypoints, error);
    }
  }
  else if (this->UseCoordinates)
  {
    this->EndpointSource = 4;
    source = "StartPoint/EndPoint";
    ok = internals.AddCoordinate(this->StartPoint, "StartPoint", waypoints, error) &&
      internals.AddCoordinate(this->EndPoint, "EndPoint", waypoints, error);
  }
  else
  {
    this->EndpointSource = 5;
    source = "StartVertex/EndVertex";
    ok = internals.AddVertex(this->StartVertex, "StartVertex", waypoints, error) &&
      internals.AddVertex(this->EndVertex, "EndVertex", waypoints, error);
  }
  if (!ok)
  {
    return fail(error);
  }
  if (waypoints.size() < 2)
  {
    return fail(geodesic::tooFewWaypointsMessage(source, waypoints.size()));
  }

  geodesic::GeodesicOptions options;
  options.maxIterations = this->MaximumIterations;
  options.lengthTolerance = this->ConvergenceTolerance;
  options.closedLoop = this->ClosedLoop;
  options.relax = !this->OutputInitialPath;
  options.global = this->Global && !this->OutputInitialPath;
  options.progress = [this](double fraction) {
    this->UpdateProgress(0.05 + 0.9 * fraction);
    return !this->GetAbortExecute();
  };
  geodesic::GeodesicResult result = internals.Solver->computePath(waypoints, options);
  if (this->GetAbortExecute())
  {
    // Cancelled (AbortExecuteOn() during the run): an empty output, as VTK's
    // filters leave it; not an error.
    output->Initialize();
    return 1;
  }
  if (result.status.code == geodesic::StatusCode::NotConverged)
  {
    vtkWarningMacro(<< geodesic::notConvergedWarning(result));
  }
  else if (!result.status.ok())
  {
    return fail(geodesic::pathFailureMessage(source, result.status));
  }
  if (result.points.empty())
  {
    return fail("The geodesic core returned an empty path for " + source + ".");
  }
  if (options.global && !result.globallyShortest)
  {
    vtkWarningMacro(<< geodesic::notGloballyShortestWarning(result));
  }

  vtksurfacegeodesics::BuildPathOutput(
    result, internals.Mesh, internals.TriangleCell, this->SplitLegs, output);
  this->UpdateProgress(1.0);
  return 1;
}

//------------------------------------------------------------------------------
void vtkSurfaceGeodesicPath::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StartVertex: " << this->StartVertex << "\n";
  os << indent << "EndVertex: " << this->EndVertex << "\n";
  os << indent << "WaypointIds: "
     << (this->Internals->WaypointIds ? this->Internals->WaypointIds->GetNumberOfIds() : 0)
     << " ids\n";
  os << indent << "StartPoint: " << geodesic::formatPoint(this->StartPoint) << "\n";
  os << indent << "EndPoint: " << geodesic::formatPoint(this->EndPoint) << "\n";
  os << indent << "UseCoordinates: " << this->UseCoordinates << "\n";
  os << indent << "Waypoints: "
     << (this->Internals->Waypoints ? this->Internals->Waypoints->GetNumberOfPoints() : 0)
     << " points\n";
  os << indent << "ClosedLoop: " << this->ClosedLoop << "\n";
  os << indent << "Global: " << this->Global << "\n";
  os << indent << "MaximumIterations: " << this->MaximumIterations << "\n";
  os << indent << "ConvergenceTolerance: " << this->ConvergenceTolerance << "\n";
  os << indent << "OutputInitialPath: " << this->OutputInitialPath << "\n";
  os << indent << "SplitLegs: " << this->SplitLegs << "\n";
  os << indent << "TopologyBuildCount: " << this->TopologyBuildCount << "\n";
  os << indent << "EndpointSource: " << this->EndpointSource << "\n";
}
