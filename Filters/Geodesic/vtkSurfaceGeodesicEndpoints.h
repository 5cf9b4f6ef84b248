// Endpoint resolution of vtkSurfaceGeodesicPath, internal to the module (not
// wrapped): which of the filter's endpoint settings applies (the documented
// precedence), checked and turned into surface points of the topology.
#ifndef vtkSurfaceGeodesicEndpoints_h
#define vtkSurfaceGeodesicEndpoints_h

#include "vtkType.h"

#include "geodesic/surface_point.h"

#include <string>
#include <vector>

class vtkIdList;
class vtkPoints;

namespace vtksurfacegeodesics
{

class SurfaceTopology;

// The endpoint settings of the filter, highest precedence first.
struct EndpointSettings
{
  bool PortConnected = false;           // input port 1
  vtkPoints* PortPoints = nullptr;      // its points (gathered in parallel)
  vtkPoints* Waypoints = nullptr;       // SetWaypoints / AddWaypoint
  vtkIdList* WaypointIds = nullptr;     // SetWaypointIds / AddWaypointId
  bool UseCoordinates = false;          // StartPoint / EndPoint
  const double* StartPoint = nullptr;
  const double* EndPoint = nullptr;
  vtkIdType StartVertex = -1;           // both -1: the default endpoints
  vtkIdType EndVertex = -1;
};

// Where the waypoints came from (vtkSurfaceGeodesicPath::GetEndpointSource).
enum EndpointSource
{
  NoSource = 0,
  PortSource = 1,
  WaypointsSource = 2,
  WaypointIdsSource = 3,
  CoordinatesSource = 4,
  VerticesSource = 5,
  DefaultSource = 6,
};

struct ResolvedEndpoints
{
  std::vector<geodesic::SurfacePoint> Waypoints;
  EndpointSource Source = NoSource;
  std::string SourceName; // for messages: "the Waypoints input (port 1)", ...
  std::string Error;      // one sentence when resolution failed
};

// Resolves `settings` on `topology` (built without error). Returns false with
// out.Error set on an unusable endpoint or fewer than two waypoints.
bool ResolveEndpoints(
  const EndpointSettings& settings, SurfaceTopology& topology, ResolvedEndpoints& out);

// Two far-apart vertices of the largest connected piece of `topology` (see
// geodesic::findDefaultEndpoints), as input point ids; false when there is
// no face.
bool DefaultEndpointVertices(const SurfaceTopology& topology, vtkIdType& start, vtkIdType& end);

} // namespace vtksurfacegeodesics

#endif
