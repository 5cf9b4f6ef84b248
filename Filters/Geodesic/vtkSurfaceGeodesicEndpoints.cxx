#include "vtkSurfaceGeodesicEndpoints.h"

#include "vtkSurfaceGeodesicTopology.h"

#include "vtkIdList.h"
#include "vtkPoints.h"

#include "geodesic/default_endpoints.h"
#include "geodesic/front_end.h"

namespace vtksurfacegeodesics
{

namespace
{
bool AddVertex(const SurfaceTopology& topology, vtkIdType id, const std::string& what,
  std::vector<geodesic::SurfacePoint>& out, std::string& error)
{
  // A welded duplicate stands for the vertex of its representative.
  const bool inRange = id >= 0 && id < topology.Mesh().numVertices();
  const geodesic::Status status = geodesic::addVertexWaypoint(
    topology.Mesh(), id, what, out, inRange ? topology.Representative(id) : -1);
  error = status.message;
  return status.ok();
}

bool AddCoordinate(SurfaceTopology& topology, const double x[3], const std::string& what,
  std::vector<geodesic::SurfacePoint>& out, std::string& error)
{
  const geodesic::Status status = geodesic::addCoordinateWaypoint(topology.Solver(), x, what, out);
  error = status.message;
  return status.ok();
}

bool AddPoints(SurfaceTopology& topology, vtkPoints* points, const std::string& what,
  std::vector<geodesic::SurfacePoint>& out, std::string& error)
{
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    double x[3];
    points->GetPoint(i, x);
    if (!AddCoordinate(topology, x, what + " point " + std::to_string(i), out, error))
    {
      return false;
    }
  }
  return true;
}
} // namespace

bool DefaultEndpointVertices(const SurfaceTopology& topology, vtkIdType& start, vtkIdType& end)
{
  const geodesic::TriangleMesh& mesh = topology.Mesh();
  const geodesic::DefaultEndpoints ends = geodesic::findDefaultEndpoints(mesh);
  if (ends.start == geodesic::TriangleMesh::kNone)
  {
    return false;
  }
  start = mesh.inputVertex(ends.start);
  end = mesh.inputVertex(ends.end);
  return true;
}

bool ResolveEndpoints(
  const EndpointSettings& settings, SurfaceTopology& topology, ResolvedEndpoints& out)
{
  out = ResolvedEndpoints();
  bool ok = true;
  if (settings.PortConnected)
  {
    out.Source = PortSource;
    out.SourceName = "the Waypoints input (port 1)";
    if (!settings.PortPoints || settings.PortPoints->GetNumberOfPoints() == 0)
    {
      out.Error = "The Waypoints input (port 1) has no points: give it at least two, or "
                  "disconnect it to use the other endpoint settings.";
      return false;
    }
    ok = AddPoints(topology, settings.PortPoints, "Waypoints input", out.Waypoints, out.Error);
  }
  else if (settings.Waypoints && settings.Waypoints->GetNumberOfPoints() > 0)
  {
    out.Source = WaypointsSource;
    out.SourceName = "Waypoints";
    ok = AddPoints(topology, settings.Waypoints, "Waypoints", out.Waypoints, out.Error);
  }
  else if (settings.WaypointIds && settings.WaypointIds->GetNumberOfIds() > 0)
  {
    out.Source = WaypointIdsSource;
    out.SourceName = "WaypointIds";
    for (vtkIdType i = 0; ok && i < settings.WaypointIds->GetNumberOfIds(); ++i)
    {
      ok = AddVertex(topology, settings.WaypointIds->GetId(i),
        "WaypointIds[" + std::to_string(i) + "]", out.Waypoints, out.Error);
    }
  }
  else if (settings.UseCoordinates)
  {
    out.Source = CoordinatesSource;
    out.SourceName = "StartPoint/EndPoint";
    ok = AddCoordinate(topology, settings.StartPoint, "StartPoint", out.Waypoints, out.Error) &&
      AddCoordinate(topology, settings.EndPoint, "EndPoint", out.Waypoints, out.Error);
  }
  else if (settings.StartVertex == -1 && settings.EndVertex == -1)
  {
    // Nothing set: a path that shows something on the first run.
    out.Source = DefaultSource;
    out.SourceName = "the default endpoints (far apart on the largest piece)";
    vtkIdType start = -1, end = -1;
    ok = DefaultEndpointVertices(topology, start, end) &&
      AddVertex(topology, start, "default start", out.Waypoints, out.Error) &&
      AddVertex(topology, end, "default end", out.Waypoints, out.Error);
  }
  else
  {
    out.Source = VerticesSource;
    out.SourceName = "StartVertex/EndVertex";
    ok = AddVertex(topology, settings.StartVertex, "StartVertex", out.Waypoints, out.Error) &&
      AddVertex(topology, settings.EndVertex, "EndVertex", out.Waypoints, out.Error);
  }
  if (!ok)
  {
    return false;
  }
  if (out.Waypoints.size() < 2)
  {
    out.Error = geodesic::tooFewWaypointsMessage(out.SourceName, out.Waypoints.size());
    return false;
  }
  return true;
}

} // namespace vtksurfacegeodesics
