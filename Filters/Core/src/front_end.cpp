#include "geodesic/front_end.h"

#include "edge_faces.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace geodesic {

std::string noSurfaceMessage(long long numPoints, long long numPolygons, long long numStrips) {
  return "The input has no polygons or triangle strips (" + std::to_string(numPoints) +
         " points, " + std::to_string(numPolygons) + " polygons, " + std::to_string(numStrips) +
         " strips): connect a surface mesh, or a dataset of 2D or 3D cells (its outer surface is used).";
}

std::string fannedPolygonsWarning(long long count) {
  return std::to_string(count) +
         " polygons could not be ear-cut (self-intersecting or degenerate) and were split into fans; apply "
         "Triangulate upstream for control over the triangulation.";
}

Status buildFrontEndMesh(const std::vector<double>& points, const std::vector<std::int64_t>& triangles,
                         TriangleMesh& mesh, std::vector<std::string>& warnings) {
  const std::size_t numTriangles = triangles.size() / 3;
  constexpr auto kMaxInt = static_cast<std::size_t>(std::numeric_limits<int>::max());
  if (points.size() / 3 > kMaxInt || numTriangles > kMaxInt) {
    return Status::error(StatusCode::InvalidMesh,
                         "The input is too large for the geodesic core (more than 2^31 points "
                         "or triangles): decimate or clip it first.");
  }
  // Vertices in spatial order: users' ids are translated by
  // addVertexWaypoint and describePath.
  Status status = TriangleMesh::build(points, triangles, mesh, TriangleMesh::VertexOrder::Spatial);
  if (!status.ok()) {
    return Status::error(status.code,
                         "The input surface is not a valid triangle mesh: " + status.message);
  }
  if (mesh.numFaces() == 0) {
    return Status::error(StatusCode::InvalidMesh,
                         "All " + std::to_string(numTriangles) +
                             " triangles of the input are degenerate (zero area): there is no "
                             "surface to follow.");
  }
  const int degenerate = mesh.droppedFaces() - mesh.duplicateFaces();
  if (degenerate > 0) {
    std::string text = std::to_string(degenerate) +
                       " degenerate triangles (zero area or repeated points) are ignored";
    if (mesh.flatFacesJoined() > 0) {
      text += "; " + std::to_string(mesh.flatFacesJoined()) +
              " of them, flat (three points on a line), are replaced by their edges, so that the "
              "triangles around them stay joined";
    }
    warnings.push_back(text + ".");
  }
  if (!mesh.lostFaces().empty()) {
    warnings.push_back(std::to_string(mesh.lostFaces().size()) +
                       " flat triangles cannot be kept as connections: a path that could pass "
                       "where they are is not certified globally shortest (if they join copies of "
                       "a point, raise MergeTolerance to weld them).");
  }
  if (mesh.duplicateFaces() > 0) {
    warnings.push_back(std::to_string(mesh.duplicateFaces()) +
                       " triangles repeat the three points of another and are ignored.");
  }
  if (mesh.nonManifoldEdges() > 0) {
    warnings.push_back(std::to_string(mesh.nonManifoldEdges()) +
                       " non-manifold edges are treated as cuts: the path may run along them, "
                       "not across, and a path that could cross one is not certified globally "
                       "shortest.");
  }
  return Status::success();
}

std::string formatPoint(const double x[3]) {
  std::ostringstream s;
  s << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return s.str();
}

Status addVertexWaypoint(const TriangleMesh& mesh, long long id, const std::string& what,
                         std::vector<SurfacePoint>& out, long long standsFor) {
  if (id < 0 || id >= mesh.numVertices()) {
    return Status::error(StatusCode::InvalidEndpoint,
                         what + " = " + std::to_string(id) +
                             " is not a point id of the input (valid ids: 0 to " +
                             std::to_string(mesh.numVertices() - 1) + "): set a valid id" +
                             (id == -1 ? " (-1 means unset)" : "") +
                             " or give coordinates instead.");
  }
  const int vertex = mesh.meshVertex(standsFor >= 0 ? standsFor : id);
  if (mesh.vertexFace(vertex) == TriangleMesh::kNone) {
    // Its triangles may exist but all be degenerate (the copies of a point
    // that welding did not merge, each with needles only).
    const std::string degenerate =
        mesh.droppedFaces() > 0
            ? ", or whose polygons are all degenerate (zero area): pick a point of the surface, "
              "or raise MergeTolerance to weld it to the points it nearly coincides with."
            : ": pick a point of the surface.";
    return Status::error(StatusCode::InvalidEndpoint, what + " = " + std::to_string(id) +
                                                          " is a point that no polygon uses" +
                                                          degenerate);
  }
  out.push_back(SurfacePoint::atVertex(vertex));
  return Status::success();
}

Status addCoordinateWaypoint(GeodesicSolver& solver, const double x[3], const std::string& what,
                             std::vector<SurfacePoint>& out) {
  if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2])) {
    return Status::error(StatusCode::InvalidEndpoint,
                         what + " = " + formatPoint(x) +
                             " is not a finite coordinate: give a real point.");
  }
  SurfacePoint point;
  Status status = solver.projectToSurface(Vec3(x[0], x[1], x[2]), point);
  if (!status.ok()) {
    return Status::error(status.code, "Cannot project " + what + " = " + formatPoint(x) +
                                          " to the surface: " + status.message);
  }
  out.push_back(point);
  return Status::success();
}

std::string tooFewWaypointsMessage(const std::string& source, std::size_t count) {
  return source + " gives " + std::to_string(count) + " waypoint; a path needs at least two.";
}

std::string pathFailureMessage(const std::string& source, const Status& status) {
  return "Cannot compute a path through " + source + ": " + status.message;
}

std::string notConvergedWarning(const GeodesicResult& result) {
  return "The path is not fully relaxed after " + std::to_string(result.iterations) +
         " iterations: " + result.status.message +
         " Raise MaximumIterations or lower ConvergenceTolerance.";
}

std::string notGloballyShortestWarning(const GeodesicResult& result) {
  return "The path is not certified globally shortest: " + result.notGloballyShortestReason + ".";
}

std::string lengthAnnotationText(double length, double globallyShortest, double locallyShortest) {
  // Not locally shortest: stopped by a cap, or passing an edge the mesh cuts
  // (GeodesicResult::notShortestReason says which).
  const char* verdict = globallyShortest == 1.0   ? "certified globally shortest"
                        : locallyShortest != 1.0  ? "not proven locally shortest"
                        : globallyShortest == 0.0 ? "locally shortest, not certified globally shortest"
                                                  : "locally shortest";
  char text[160];
  std::snprintf(text, sizeof(text), "Geodesic length: %.6g (%s)", length, verdict);
  return text;
}

int describedFace(const TriangleMesh& mesh, const SurfacePoint& where) {
  if (where.kind == SurfacePoint::Kind::Face) return where.id;
  if (where.kind != SurfacePoint::Kind::Edge) return TriangleMesh::kNone;
  int face = TriangleMesh::kNone;
  anyFaceOfEdge(mesh, where.id, [&](int f) {
    if (face == TriangleMesh::kNone || mesh.inputTriangle(f) < mesh.inputTriangle(face)) face = f;
    return false;
  });
  return face;
}

PathElements describePath(const GeodesicResult& result, const TriangleMesh& mesh) {
  PathElements out;
  const std::size_t n = result.points.size();
  out.type.resize(n);
  out.element.resize(n);
  out.vertices.assign(n, {{-1, -1, -1}});
  out.weights.assign(n, {{0.0, 0.0, 0.0}});
  out.arcLength.resize(n);
  double arc = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const PathPoint& p = result.points[i];
    if (i > 0) {
      arc += distance(result.points[i - 1].position, p.position);
    }
    out.arcLength[i] = arc;
    const SurfacePoint& where = p.where;
    if (where.kind == SurfacePoint::Kind::Vertex) {
      out.type[i] = 0;
      out.element[i] = mesh.inputVertex(where.id);
      out.vertices[i][0] = mesh.inputVertex(where.id);
      out.weights[i][0] = 1.0;
    } else if (where.kind == SurfacePoint::Kind::Edge) {
      out.type[i] = 1;
      // The smaller input id first, whatever the mesh's own numbering.
      const auto& ev = mesh.edgeVertices(where.id);
      const std::int64_t a = mesh.inputVertex(ev[0]), b = mesh.inputVertex(ev[1]);
      const double t = where.edgeT();  // from ev[0] to ev[1]
      if (a < b) {
        out.vertices[i] = {{a, b, -1}};
        out.weights[i] = {{1.0 - t, t, 0.0}};
      } else {
        out.vertices[i] = {{b, a, -1}};
        out.weights[i] = {{t, 1.0 - t, 0.0}};
      }
      out.element[i] = mesh.inputTriangle(describedFace(mesh, where));
    } else {
      out.type[i] = 2;
      const auto& fv = mesh.faceVertices(where.id);
      for (int k = 0; k < 3; ++k) {
        out.vertices[i][k] = mesh.inputVertex(fv[k]);
        out.weights[i][k] = where.coords[k];
      }
      out.element[i] = mesh.inputTriangle(where.id);
    }
  }
  return out;
}

}  // namespace geodesic
