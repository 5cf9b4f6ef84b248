#include "vtkSurfaceGeodesicPath.h"

#include "vtkSurfaceGeodesicAnnotation.h"
#include "vtkSurfaceGeodesicConversion.h"
#include "vtkSurfaceGeodesicEndpoints.h"
#include "vtkSurfaceGeodesicGather.h"
#include "vtkSurfaceGeodesicOutputReuse.h"
#include "vtkSurfaceGeodesicTopology.h"

#include "vtkDataObject.h"
#include "vtkDataSet.h"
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
#include "vtkTable.h"

#include "geodesic/batch_paths.h"
#include "geodesic/front_end.h"
#include "geodesic/geodesic_solver.h"

#include <algorithm>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkSurfaceGeodesicPath);

namespace
{
// (x, y, z) -> (x, x, y, y, z, z) in `ranges`, which it returns.
double* AsRanges(const double x[3], double ranges[6])
{
  for (int c = 0; c < 3; ++c)
  {
    ranges[2 * c] = ranges[2 * c + 1] = x[c];
  }
  return ranges;
}
} // namespace

struct vtkSurfaceGeodesicPath::vtkInternals
{
  vtkSmartPointer<vtkIdList> WaypointIds;
  vtkSmartPointer<vtkPoints> Waypoints;
  vtksurfacegeodesics::SurfaceTopology Topology;
  vtksurfacegeodesics::SurfaceGatherer Gatherer; // parallel runs only
  // Under MPI, the defaults come from this rank's piece, while Topology holds
  // the gathered surface: a cache of their own keeps Topology's.
  vtksurfacegeodesics::SurfaceTopology PieceTopology;
  // The input the default endpoints were computed for (compared only).
  const vtkDataObject* DefaultsInput = nullptr;
  vtkMTimeType DefaultsMTime = 0;
  // The objects of the last outputs, refilled by the next update when
  // nobody else holds them (vtkSurfaceGeodesicOutputReuse.h).
  vtksurfacegeodesics::OutputReuse PathObjects, AnnotationObjects, MarkerObjects;
  // Those of the empty outputs every update starts from (and fails with).
  vtksurfacegeodesics::OutputReuse EmptyPathObjects, EmptyMarkerObjects;
};

//------------------------------------------------------------------------------
vtkSurfaceGeodesicPath::vtkSurfaceGeodesicPath()
  : Internals(new vtkInternals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3); // the path, its text annotation, its waypoints
}

vtkSurfaceGeodesicPath::~vtkSurfaceGeodesicPath()
{
  delete this->Internals;
}

//------------------------------------------------------------------------------
vtkTable* vtkSurfaceGeodesicPath::GetAnnotationOutput()
{
  return vtkTable::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* vtkSurfaceGeodesicPath::GetWaypointMarkersOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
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
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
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

int vtkSurfaceGeodesicPath::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 ? "vtkTable" : "vtkPolyData");
  return 1;
}

//------------------------------------------------------------------------------
bool vtkSurfaceGeodesicPath::UpdateTopology(vtkDataSet* input)
{
  std::vector<std::string> warnings;
  if (this->Internals->Topology.Update(input, this->MergeCoincidentPoints, this->MergeTolerance, warnings))
  {
    ++this->TopologyBuildCount;
    for (const std::string& warning : warnings)
    {
      vtkWarningMacro(<< warning);
    }
  }
  return this->Internals->Topology.BuildError().empty();
}

void vtkSurfaceGeodesicPath::UpdateDefaultEndpoints()
{
  vtkInternals& internals = *this->Internals;
  vtkDataSet* input = this->GetNumberOfInputConnections(0) > 0
    ? vtkDataSet::SafeDownCast(this->GetInputDataObject(0, 0))
    : nullptr;
  if (input == internals.DefaultsInput && input && input->GetMTime() == internals.DefaultsMTime)
  {
    return;
  }
  internals.DefaultsInput = input;
  internals.DefaultsMTime = input ? input->GetMTime() : 0;
  const double lower[3] = { 0.0, 0.0, 0.0 }, upper[3] = { 1.0, 1.0, 1.0 };
  std::copy(lower, lower + 3, this->DefaultStartPoint);
  std::copy(upper, upper + 3, this->DefaultEndPoint);
  vtkIdType start = -1, end = -1;
  if (!input || input->GetNumberOfPoints() == 0)
  {
    return;
  }
  // Serially the topology built here is the one RequestData then reuses.
  vtkMultiProcessController* global = vtkMultiProcessController::GetGlobalController();
  const bool parallel = global && global->GetNumberOfProcesses() > 1;
  vtksurfacegeodesics::SurfaceTopology& topology =
    parallel ? internals.PieceTopology : internals.Topology;
  std::vector<std::string> warnings; // RequestData reports them
  if (parallel)
  {
    topology.Update(input, this->MergeCoincidentPoints, this->MergeTolerance, warnings);
  }
  else
  {
    this->UpdateTopology(input);
  }
  if (!topology.BuildError().empty() ||
    !vtksurfacegeodesics::DefaultEndpointVertices(topology, start, end))
  {
    return;
  }
  const geodesic::TriangleMesh& mesh = topology.Mesh();
  const geodesic::Vec3& a = mesh.position(mesh.meshVertex(start));
  const geodesic::Vec3& b = mesh.position(mesh.meshVertex(end));
  this->DefaultStartPoint[0] = a.x;
  this->DefaultStartPoint[1] = a.y;
  this->DefaultStartPoint[2] = a.z;
  this->DefaultEndPoint[0] = b.x;
  this->DefaultEndPoint[1] = b.y;
  this->DefaultEndPoint[2] = b.z;
}

double* vtkSurfaceGeodesicPath::GetDefaultStartPoint()
{
  this->UpdateDefaultEndpoints();
  return this->DefaultStartPoint;
}

double* vtkSurfaceGeodesicPath::GetDefaultEndPoint()
{
  this->UpdateDefaultEndpoints();
  return this->DefaultEndPoint;
}

double* vtkSurfaceGeodesicPath::GetDefaultStartPointRange()
{
  this->UpdateDefaultEndpoints();
  return AsRanges(this->DefaultStartPoint, this->DefaultStartPointRange);
}

double* vtkSurfaceGeodesicPath::GetDefaultEndPointRange()
{
  this->UpdateDefaultEndpoints();
  return AsRanges(this->DefaultEndPoint, this->DefaultEndPointRange);
}

//------------------------------------------------------------------------------
// Validates and converts the inputs, calls the core, attaches the outputs;
// the topology (vtkSurfaceGeodesicTopology) and the endpoint precedence
// (vtkSurfaceGeodesicEndpoints) live in their own files.
int vtkSurfaceGeodesicPath::RequestData(vtkInformation* vtkNotUsed(request),
  vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkTable* annotation = vtkTable::GetData(outputVector, 1);
  vtkPolyData* markers = vtkPolyData::GetData(outputVector, 2);
  vtksurfacegeodesics::EmptyOutput(output, this->Internals->EmptyPathObjects);
  vtksurfacegeodesics::EmptyOutput(markers, this->Internals->EmptyMarkerObjects);
  vtksurfacegeodesics::SetAnnotationText(annotation, "", this->Internals->AnnotationObjects);
  this->EndpointSource = 0;
  vtkInternals& internals = *this->Internals;
  // Every error leaves the output empty and returns 1, so that a bad
  // endpoint does not break the pipeline downstream; a soup-looking input
  // with welding off gets the hint that names the option.
  auto fail = [&](const std::string& message) {
    const std::string text = message + internals.Topology.SoupHint();
    vtkErrorMacro(<< text);
    vtksurfacegeodesics::EmptyOutput(output, internals.EmptyPathObjects);
    if (this->ShowLengthAnnotation)
    {
      vtksurfacegeodesics::SetAnnotationText(
        annotation, "No geodesic path: " + text, internals.AnnotationObjects);
    }
    return 1;
  };
  // In parallel (ParaView under MPI) the surface arrives split across the
  // ranks, and a geodesic may cross any piece boundary: every rank sends the
  // surface of its piece (and its Waypoints points) to rank 0, which computes
  // the path on the whole surface; the other ranks output an empty polydata.
  vtkSmartPointer<vtkPoints> gatheredWaypoints;
  if (vtkMultiProcessController* controller =
        vtksurfacegeodesics::SurfaceGatherer::GetController(outputVector->GetInformationObject(0)))
  {
    vtkSmartPointer<vtkPolyData> piece = vtksurfacegeodesics::OuterSurface(input);
    input = internals.Gatherer.GatherSurface(controller, piece);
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
    return fail("No input surface: connect a dataset with a surface to input port 0.");
  }
  if (!this->UpdateTopology(input))
  {
    return fail(internals.Topology.BuildError());
  }
  this->UpdateProgress(0.05);

  vtksurfacegeodesics::EndpointSettings settings;
  settings.PortConnected = this->GetNumberOfInputConnections(1) > 0;
  if (settings.PortConnected)
  {
    vtkPointSet* waypointInput = vtkPointSet::GetData(inputVector[1], 0);
    settings.PortPoints = gatheredWaypoints ? gatheredWaypoints.Get()
      : waypointInput                       ? waypointInput->GetPoints()
                                            : nullptr;
  }
  settings.Waypoints = internals.Waypoints;
  settings.WaypointIds = internals.WaypointIds;
  settings.UseCoordinates = this->UseCoordinates;
  settings.StartPoint = this->StartPoint;
  settings.EndPoint = this->EndPoint;
  settings.StartVertex = this->StartVertex;
  settings.EndVertex = this->EndVertex;
  vtksurfacegeodesics::ResolvedEndpoints endpoints;
  const bool resolved =
    vtksurfacegeodesics::ResolveEndpoints(settings, internals.Topology, endpoints);
  this->EndpointSource = endpoints.Source;
  if (!resolved)
  {
    return fail(endpoints.Error);
  }

  geodesic::GeodesicOptions options;
  options.maxIterations = this->MaximumIterations;
  options.lengthTolerance = this->ConvergenceTolerance;
  options.closedLoop = this->ClosedLoop;
  options.relax = !this->OutputInitialPath;
  options.global = this->Global && !this->OutputInitialPath;
  // The legs of the path run in parallel (one leg: on this thread); the
  // batch calls the progress callback on this thread only.
  geodesic::BatchOptions batchOptions;
  batchOptions.threads = this->NumberOfThreads;
  batchOptions.progress = [this](double fraction) {
    this->UpdateProgress(0.05 + 0.9 * fraction);
    return !this->GetAbortExecute();
  };
  geodesic::GeodesicResult result =
    internals.Topology.Batch().computePaths({ { endpoints.Waypoints, options } }, batchOptions)
      .front();
  if (this->GetAbortExecute())
  {
    // Cancelled (AbortExecuteOn() during the run): an empty output, as VTK's
    // filters leave it; not an error.
    vtksurfacegeodesics::EmptyOutput(output, internals.EmptyPathObjects);
    return 1;
  }
  if (result.status.code == geodesic::StatusCode::NotConverged)
  {
    vtkWarningMacro(<< geodesic::notConvergedWarning(result));
  }
  else if (!result.status.ok())
  {
    return fail(geodesic::pathFailureMessage(endpoints.SourceName, result.status));
  }
  if (result.points.empty())
  {
    return fail("The geodesic core returned an empty path for " + endpoints.SourceName + ".");
  }
  if (options.global && !result.globallyShortest)
  {
    vtkWarningMacro(<< geodesic::notGloballyShortestWarning(result));
  }

  vtksurfacegeodesics::BuildPathOutput(
    result, internals.Topology, this->SplitLegs, output, internals.PathObjects);
  vtksurfacegeodesics::BuildWaypointMarkers(
    result, this->ClosedLoop, markers, internals.MarkerObjects);
  if (this->ShowLengthAnnotation)
  {
    vtksurfacegeodesics::SetAnnotationText(
      annotation, vtksurfacegeodesics::LengthAnnotation(output), internals.AnnotationObjects);
  }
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
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MergeCoincidentPoints: " << this->MergeCoincidentPoints << "\n";
  os << indent << "MergeTolerance: " << this->MergeTolerance << "\n";
  os << indent << "ShowLengthAnnotation: " << this->ShowLengthAnnotation << "\n";
  os << indent << "TopologyBuildCount: " << this->TopologyBuildCount << "\n";
  os << indent << "EndpointSource: " << this->EndpointSource << "\n";
}
