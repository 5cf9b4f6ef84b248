#include "vtkSurfaceGeodesicEndpoints.h"

#include "vtkSurfaceGeodesicTopology.h"

#include "vtkIdList.h"
#include "vtkPoints.h"

#include "geodesic/default_endpoints.h"

#include <cmath>
#include <sstream>

namespace vtksurfacegeodesics
{

namespace
{
std::string FormatPoint(const double x[3])
{
  std::ostringstream s;
  s << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return s.str();
}

bool AddVertex(const SurfaceTopology& topology, vtkIdType id, const std::string& what,
  std::vector<geodesic::SurfacePoint>& out, std::string& error)
{
  const geodesic::TriangleMesh& mesh = topology.Mesh();
  if (id < 0 || id >= mesh.numVertices())
  {
    error = what + " = " + std::to_string(id) +
      " is not a point id of the input (valid ids: 0 to " +
      std::to_string(mesh.numVertices() - 1) + "): set a valid id" +
      (id == -1 ? " (-1 means unset)" : "") + " or give coordinates instead.";
    return false;
  }
  // A welded duplicate stands for the vertex of its representative.
  const int vertex = static_cast<int>(topology.Representative(id));
  if (mesh.vertexFace(vertex) == geodesic::TriangleMesh::kNone)
  {
    error = what + " = " + std::to_string(id) +
      " is a point that no polygon uses: pick a point of the surface.";
    return false;
  }
  out.push_back(geodesic::SurfacePoint::atVertex(vertex));
  return true;
}

bool AddCoordinate(SurfaceTopology& topology, const double x[3], const std::string& what,
  std::vector<geodesic::SurfacePoint>& out, std::string& error)
{
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
  {
    error = what + " = " + FormatPoint(x) + " is not a finite coordinate: give a real point.";
    return false;
  }
  geodesic::SurfacePoint point;
  geodesic::Status status =
    topology.Solver().projectToSurface(geodesic::Vec3(x[0], x[1], x[2]), point);
  if (!status.ok())
  {
    error = "Cannot project " + what + " = " + FormatPoint(x) + " to the surface: " + status.message;
    return false;
  }
  out.push_back(point);
  return true;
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
  const geodesic::DefaultEndpoints ends = geodesic::findDefaultEndpoints(topology.Mesh());
  start = ends.start;
  end = ends.end;
  return ends.start != geodesic::TriangleMesh::kNone;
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
    out.Error = out.SourceName + " gives " + std::to_string(out.Waypoints.size()) +
      " waypoint; a path needs at least two.";
    return false;
  }
  return true;
}

} // namespace vtksurfacegeodesics
